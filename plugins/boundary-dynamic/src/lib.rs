//! Dynamic boundary particles, the seed's "press./cont." model: two or more layers of boundary
//! particles that take part in the continuity (eq. 3) and pressure (eq. 5) sums and have their
//! density evolved like the fluid's, so the wall force comes from the pressure gradient. There is
//! no separate pair force.
//!
//! Settings: `layers` (default 2, a whole number from 1 to 8; the seed: "two or more layers
//! (depending on the kernel)").

use std::ffi::c_void;

use sphwave_plugin_api::{
    create, destroy_handle, guard, handle_ref, BoundaryLayoutC, Environment, ErrorBuf, Failure, PluginDescriptor,
    Setting, Settings, StrRef, ROLE_BOUNDARY,
};

const NAME: &str = "dynamic";
const KEYS: &[&str] = &["layers"];

/// The dynamic boundary's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dynamic {
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
}

impl Dynamic {
    /// From the settings (the environment is not needed).
    pub fn new(settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
        Ok(Dynamic { layers: settings.whole_number("layers", 2, 1..=8)? })
    }
}

unsafe extern "C" fn dynamic_create(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe { create(NAME, KEYS, settings, n_settings, env, handle_out, err, Dynamic::new) }
}

unsafe extern "C" fn dynamic_destroy(handle: *mut c_void) {
    unsafe { destroy_handle::<Dynamic>(handle) }
}

unsafe extern "C" fn dynamic_layout(handle: *const c_void, out: *mut BoundaryLayoutC, err: *mut ErrorBuf) -> i32 {
    unsafe {
        guard(err, || {
            let model = handle_ref::<Dynamic>(handle)?;
            let out = out.as_mut().ok_or_else(|| Failure::failed("null layout pointer"))?;
            *out = BoundaryLayoutC {
                layers: model.layers,
                first_layer_depth: 0.5,
                joins_sums: 1,
                pair_forces: 0,
                force_range: 0.0,
            };
            Ok(())
        })
    }
}

/// This plugin's descriptor; it has no `wall_acceleration`.
pub static DESCRIPTOR: PluginDescriptor = PluginDescriptor {
    role: ROLE_BOUNDARY,
    name: StrRef::new(NAME),
    description: StrRef::new(
        "Dynamic boundary particles in the continuity and pressure sums (the seed's press./cont.)",
    ),
    create: Some(dynamic_create),
    destroy: Some(dynamic_destroy),
    layout: Some(dynamic_layout),
    ..PluginDescriptor::EMPTY
};

sphwave_plugin_api::export_plugin!(DESCRIPTOR);
