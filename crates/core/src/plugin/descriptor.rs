//! A checked plugin's descriptor in the ABI version it was built with, and every call whose C
//! structs differ between versions. The rest of the host calls these with its own Rust values
//! and never sees a version; version 1's marshalling is in `v1.rs`.

use std::ffi::c_void;

use sphwave_plugin_api::{
    BoundaryLayoutC, ErrorBuf, GhostBatch, PairBatch, PluginDescriptor, Setting, StrRef, SETTING_NUMBER, SETTING_WORD,
    STATUS_FAILED,
};

use super::instance::PluginEnv;
use super::v1;
use crate::scene::{PluginSetting, PluginValue};

/// The descriptor as the plugin was built: the current version, or version 1 adapted.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Descriptor {
    Current(PluginDescriptor),
    Version1(sphwave_plugin_api::v1::PluginDescriptor),
}

/// The functions a descriptor may provide, by their name in the ABI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Function {
    Create,
    Destroy,
    Pressure,
    Layout,
    WallAcceleration,
    WallDensity,
}

impl Descriptor {
    /// The ABI version the plugin was built with.
    pub fn version(&self) -> u32 {
        match self {
            Descriptor::Current(d) => d.abi_version,
            Descriptor::Version1(d) => d.abi_version,
        }
    }

    /// The role code.
    pub fn role(&self) -> u32 {
        match self {
            Descriptor::Current(d) => d.role,
            Descriptor::Version1(d) => d.role,
        }
    }

    /// The plugin's own name (static data of the library).
    pub fn name(&self) -> StrRef {
        match self {
            Descriptor::Current(d) => d.name,
            Descriptor::Version1(d) => d.name,
        }
    }

    /// The declared setting keys: pointer and count (null and 0 when the plugin does not say).
    pub fn setting_keys(&self) -> (*const StrRef, usize) {
        match self {
            Descriptor::Current(d) => (d.setting_keys, d.setting_key_count),
            Descriptor::Version1(d) => (d.setting_keys, d.setting_key_count),
        }
    }

    /// Whether the descriptor provides `function`; version 1 has no `wall_density`.
    pub fn has(&self, function: Function) -> bool {
        match self {
            Descriptor::Current(d) => match function {
                Function::Create => d.create.is_some(),
                Function::Destroy => d.destroy.is_some(),
                Function::Pressure => d.pressure.is_some(),
                Function::Layout => d.layout.is_some(),
                Function::WallAcceleration => d.wall_acceleration.is_some(),
                Function::WallDensity => d.wall_density.is_some(),
            },
            Descriptor::Version1(d) => v1::has(d, function),
        }
    }

    /// Whether a version-1 plugin fills the retired slot of symmetry-plane images.
    pub fn fills_retired_images(&self) -> bool {
        matches!(self, Descriptor::Version1(d) if d.retired_images.is_some())
    }

    /// `create` with the scenario's settings and the environment, in the plugin's version.
    ///
    /// # Safety
    /// `handle_out` and `err` are valid and writable for the call.
    pub unsafe fn create(
        &self,
        settings: &[PluginSetting],
        env: &PluginEnv,
        handle_out: *mut *mut c_void,
        err: &mut ErrorBuf,
    ) -> i32 {
        match self {
            Descriptor::Current(d) => {
                let Some(create) = d.create else { return absent(err, "create") };
                // The strings stay owned by `settings`, alive for the whole call.
                let c_settings: Vec<Setting> = settings.iter().map(current_setting).collect();
                let environment = env.to_c();
                // SAFETY: the arrays and structs are valid for the call, as the ABI describes.
                unsafe { create(c_settings.as_ptr(), c_settings.len(), &environment, handle_out, err) }
            }
            // SAFETY: passed on.
            Descriptor::Version1(d) => unsafe { v1::create(d, settings, env, handle_out, err) },
        }
    }

    /// `destroy`, when the plugin has one.
    ///
    /// # Safety
    /// `handle` came from this plugin's `create` and is used no more.
    pub unsafe fn destroy(&self, handle: *mut c_void) {
        let destroy = match self {
            Descriptor::Current(d) => d.destroy,
            Descriptor::Version1(d) => d.destroy,
        };
        if let Some(destroy) = destroy {
            // SAFETY: the caller vouches for the handle.
            unsafe { destroy(handle) };
        }
    }

    /// `pressure` over a batch (the same in every version).
    ///
    /// # Safety
    /// `handle` is live; `density` and `pressure` have the same length.
    pub unsafe fn pressure(
        &self,
        handle: *const c_void,
        density: &[f64],
        pressure: &mut [f64],
        err: &mut ErrorBuf,
    ) -> i32 {
        let f = match self {
            Descriptor::Current(d) => d.pressure,
            Descriptor::Version1(d) => d.pressure,
        };
        let Some(f) = f else { return absent(err, "pressure") };
        // SAFETY: both arrays hold `len` values for the whole call; the output is ours alone.
        unsafe { f(handle, density.as_ptr(), pressure.as_mut_ptr(), density.len(), err) }
    }

    /// `layout`, as the current struct: fields the plugin did not write keep their absent value.
    ///
    /// # Safety
    /// `handle` is live.
    pub unsafe fn layout(&self, handle: *const c_void, err: &mut ErrorBuf) -> (i32, BoundaryLayoutC) {
        let mut layout = BoundaryLayoutC::EMPTY;
        let status = match self {
            Descriptor::Current(d) => match d.layout {
                // SAFETY: `layout` is a valid, writable struct of its own `size`.
                Some(f) => unsafe { f(handle, &mut layout, err) },
                None => absent(err, "layout"),
            },
            // SAFETY: passed on.
            Descriptor::Version1(d) => unsafe { v1::layout(d, handle, &mut layout, err) },
        };
        (status, layout)
    }

    /// `wall_acceleration` over a batch of pairs.
    ///
    /// # Safety
    /// `handle` is live; the three slices have the same length.
    pub unsafe fn wall_acceleration(
        &self,
        handle: *const c_void,
        perpendicular: &[f64],
        tangential: &[f64],
        accel: &mut [f64],
        err: &mut ErrorBuf,
    ) -> i32 {
        match self {
            Descriptor::Current(d) => {
                let Some(f) = d.wall_acceleration else { return absent(err, "wall_acceleration") };
                let batch = PairBatch {
                    n: accel.len(),
                    perpendicular: perpendicular.as_ptr(),
                    tangential: tangential.as_ptr(),
                    ..PairBatch::EMPTY
                };
                // SAFETY: the batch's arrays and `accel` hold `n` values for the whole call.
                unsafe { f(handle, &batch, accel.as_mut_ptr(), err) }
            }
            // SAFETY: passed on.
            Descriptor::Version1(d) => unsafe {
                v1::wall_acceleration(d, handle, perpendicular, tangential, accel, err)
            },
        }
    }

    /// `wall_density` over a batch of ghost samples (current version only).
    ///
    /// # Safety
    /// `handle` is live; every array of `ghosts` and `density` hold `ghosts.n` values (`3 n` for
    /// vectors) for the call.
    pub unsafe fn wall_density(
        &self,
        handle: *const c_void,
        ghosts: &GhostBatch,
        density: &mut [f64],
        err: &mut ErrorBuf,
    ) -> i32 {
        match self {
            Descriptor::Current(PluginDescriptor { wall_density: Some(f), .. }) => {
                // SAFETY: the caller vouches for the arrays; `density` is ours alone.
                unsafe { f(handle, ghosts, density.as_mut_ptr(), err) }
            }
            _ => absent(err, "wall_density"),
        }
    }
}

/// A failure status for a call to a function the descriptor does not have (the host checks
/// presence at load, so this is a host bug, reported rather than a null call).
pub(super) fn absent(err: &mut ErrorBuf, function: &str) -> i32 {
    err.write(&format!("the descriptor has no `{function}` function"));
    STATUS_FAILED
}

/// The current version's C setting for one scenario setting (borrowing its strings).
fn current_setting(s: &PluginSetting) -> Setting {
    match &s.value {
        PluginValue::Number(v) => {
            Setting { key: StrRef::new(&s.key), kind: SETTING_NUMBER, number: *v, ..Setting::EMPTY }
        }
        PluginValue::Word(w) => {
            Setting { key: StrRef::new(&s.key), kind: SETTING_WORD, word: StrRef::new(w), ..Setting::EMPTY }
        }
    }
}
