//! One created plugin instance: the settings and environment handed to `create`, the opaque
//! handle it returns, the status-to-error mapping of every call, and `destroy` on drop.

use std::ffi::c_void;

use sphwave_plugin_api::{Environment, ErrorBuf, STATUS_BAD_SETTINGS, STATUS_OK, STATUS_PANICKED};

use super::descriptor::Descriptor;
use super::error::{PluginError, PluginErrorKind};
use super::library::PluginLibrary;
use crate::scene::PluginChoice;

/// What a plugin is told about the simulation when it is created (the C [`Environment`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PluginEnv {
    /// Reference density ρ0 [kg/m³].
    pub density: f64,
    /// Numerical sound speed c_s [m/s].
    pub sound_speed: f64,
    /// Initial particle spacing Δp [m].
    pub spacing: f64,
    /// Smoothing length h [m].
    pub smoothing_length: f64,
    /// Dynamic viscosity μ [Pa s].
    pub viscosity: f64,
    /// 2 or 3.
    pub dimension: u32,
    /// Gravity [m/s²], z = 0 in 2D.
    pub gravity: [f64; 3],
}

impl PluginEnv {
    /// The current version's environment.
    pub(super) fn to_c(self) -> Environment {
        Environment {
            size: std::mem::size_of::<Environment>() as u32,
            dimension: self.dimension,
            density: self.density,
            sound_speed: self.sound_speed,
            spacing: self.spacing,
            smoothing_length: self.smoothing_length,
            viscosity: self.viscosity,
            gravity: self.gravity,
        }
    }
}

/// A live plugin state. The handle is destroyed on drop; the library stays loaded.
#[derive(Debug)]
pub(crate) struct Instance {
    pub library: PluginLibrary,
    handle: *mut c_void,
}

// SAFETY: by the ABI's rules plugin state is immutable after `create` and its functions may be
// called from any thread, concurrently on disjoint data; the handle is only read by those calls.
unsafe impl Send for Instance {}
// SAFETY: as above.
unsafe impl Sync for Instance {}

impl Instance {
    /// Calls the plugin's `create` with the scenario's settings and the environment.
    pub fn create(library: PluginLibrary, choice: &PluginChoice, env: &PluginEnv) -> Result<Self, PluginError> {
        let mut handle: *mut c_void = std::ptr::null_mut();
        let mut err = ErrorBuf::new();
        // SAFETY: `handle` and `err` are valid and writable for the call.
        let status = unsafe { library.descriptor.create(&choice.settings, env, &mut handle, &mut err) };
        check_status(&library.name, "create", status, &err)?;
        if handle.is_null() {
            return Err(PluginError::new(
                &library.name,
                PluginErrorKind::Failed,
                "`create` succeeded but gave no handle",
            ));
        }
        Ok(Instance { library, handle })
    }

    /// The plugin's name.
    pub fn name(&self) -> &str {
        &self.library.name
    }

    /// Where the library was found.
    pub fn path(&self) -> &std::path::Path {
        &self.library.path
    }

    /// Runs `call(descriptor, handle, err)` and turns its status into a `Result`.
    pub fn call(
        &self,
        function: &str,
        call: impl FnOnce(&Descriptor, *const c_void, &mut ErrorBuf) -> i32,
    ) -> Result<(), PluginError> {
        let mut err = ErrorBuf::new();
        let status = call(&self.library.descriptor, self.handle, &mut err);
        check_status(self.name(), function, status, &err)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the handle came from `create` and is used no more.
        unsafe { self.library.descriptor.destroy(self.handle) };
    }
}

fn check_status(plugin: &str, function: &str, status: i32, err: &ErrorBuf) -> Result<(), PluginError> {
    if status == STATUS_OK {
        return Ok(());
    }
    let kind = match status {
        STATUS_BAD_SETTINGS => PluginErrorKind::BadSettings,
        STATUS_PANICKED => PluginErrorKind::Panicked,
        _ => PluginErrorKind::Failed,
    };
    let message = err.message();
    let message = if message.is_empty() { format!("status {status} and no message") } else { message };
    Err(PluginError::new(plugin, kind, format!("`{function}`: {message}")))
}
