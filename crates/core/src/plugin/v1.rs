//! Plugins built against ABI version 1, still loaded: their descriptor read with version 1's
//! layout, and each call made with the version-1 structs the host builds for it (settings without
//! a size, the layout without a size or ghost state, the pair batch without a size). A version-1
//! boundary model never has a ghost state.

use std::ffi::c_void;

use sphwave_plugin_api::v1::{self as abi, BoundaryLayoutC as LayoutV1, PairBatch as PairBatchV1, PluginDescriptor};
use sphwave_plugin_api::{read_whole_fields, BoundaryLayoutC, ErrorBuf, StrRef, SETTING_NUMBER, SETTING_WORD};

use super::descriptor::{absent, Function};
use super::instance::PluginEnv;
use crate::scene::{PluginSetting, PluginValue};

/// The smallest version-1 descriptor: every field up to `wall_acceleration` (the fields after it
/// were appended within version 1).
pub(super) const MIN_DESCRIPTOR_SIZE: usize =
    std::mem::offset_of!(PluginDescriptor, wall_acceleration) + std::mem::size_of::<usize>();

/// Reads a version-1 descriptor of `size` bytes (whole fields; later ones absent).
///
/// # Safety
/// `raw` points to the plugin's static descriptor, at least `size` bytes long.
pub(super) unsafe fn read(raw: *const PluginDescriptor, size: usize) -> PluginDescriptor {
    let mut descriptor = PluginDescriptor::EMPTY;
    // SAFETY: the caller vouches for `size` readable bytes.
    unsafe { read_whole_fields(raw, size, &mut descriptor) };
    descriptor
}

/// Whether a version-1 descriptor provides `function`.
pub(super) fn has(d: &PluginDescriptor, function: Function) -> bool {
    match function {
        Function::Create => d.create.is_some(),
        Function::Destroy => d.destroy.is_some(),
        Function::Pressure => d.pressure.is_some(),
        Function::Layout => d.layout.is_some(),
        Function::WallAcceleration => d.wall_acceleration.is_some(),
        Function::WallDensity => false,
    }
}

impl PluginEnv {
    /// Version 1's environment (the current one without gravity).
    fn to_v1(self) -> abi::Environment {
        abi::Environment {
            size: std::mem::size_of::<abi::Environment>() as u32,
            dimension: self.dimension,
            density: self.density,
            sound_speed: self.sound_speed,
            spacing: self.spacing,
            smoothing_length: self.smoothing_length,
            viscosity: self.viscosity,
        }
    }
}

/// `create` with version-1 settings and environment.
///
/// # Safety
/// `handle_out` is valid and writable for the call.
pub(super) unsafe fn create(
    d: &PluginDescriptor,
    settings: &[PluginSetting],
    env: &PluginEnv,
    handle_out: *mut *mut c_void,
    err: &mut ErrorBuf,
) -> i32 {
    let Some(create) = d.create else { return absent(err, "create") };
    // The strings stay owned by `settings`, alive for the whole call.
    let c_settings: Vec<abi::Setting> = settings
        .iter()
        .map(|s| match &s.value {
            PluginValue::Number(v) => {
                abi::Setting { key: StrRef::new(&s.key), kind: SETTING_NUMBER, number: *v, word: StrRef::EMPTY }
            }
            PluginValue::Word(w) => {
                abi::Setting { key: StrRef::new(&s.key), kind: SETTING_WORD, number: f64::NAN, word: StrRef::new(w) }
            }
        })
        .collect();
    let environment = env.to_v1();
    // SAFETY: the arrays and structs are valid for the call, as version 1 describes.
    unsafe { create(c_settings.as_ptr(), c_settings.len(), &environment, handle_out, err) }
}

/// `layout` into a version-1 struct, copied into the current one (no ghost state).
///
/// # Safety
/// `handle` is live.
pub(super) unsafe fn layout(
    d: &PluginDescriptor,
    handle: *const c_void,
    out: &mut BoundaryLayoutC,
    err: &mut ErrorBuf,
) -> i32 {
    let Some(f) = d.layout else { return absent(err, "layout") };
    let mut c =
        LayoutV1 { layers: 0, first_layer_depth: f64::NAN, joins_sums: 0, pair_forces: 0, force_range: f64::NAN };
    // SAFETY: `c` is a valid, writable version-1 layout for the call.
    let status = unsafe { f(handle, &mut c, err) };
    *out = BoundaryLayoutC {
        layers: c.layers,
        first_layer_depth: c.first_layer_depth,
        joins_sums: c.joins_sums,
        pair_forces: c.pair_forces,
        force_range: c.force_range,
        ghost_state: 0,
        ..BoundaryLayoutC::EMPTY
    };
    status
}

/// `wall_acceleration` with a version-1 pair batch.
///
/// # Safety
/// `handle` is live; the three slices have the same length.
pub(super) unsafe fn wall_acceleration(
    d: &PluginDescriptor,
    handle: *const c_void,
    perpendicular: &[f64],
    tangential: &[f64],
    accel: &mut [f64],
    err: &mut ErrorBuf,
) -> i32 {
    let Some(f) = d.wall_acceleration else { return absent(err, "wall_acceleration") };
    let batch = PairBatchV1 { n: accel.len(), perpendicular: perpendicular.as_ptr(), tangential: tangential.as_ptr() };
    // SAFETY: the batch's arrays and `accel` hold `n` values for the whole call.
    unsafe { f(handle, &batch, accel.as_mut_ptr(), err) }
}
