//! A stiffened Tait equation of state: P = B [(ρ/ρ0)^γ − 1] + P_b, with B = ρ0 c_s² / γ (so the
//! sound speed at ρ0 is c_s) and a constant background pressure P_b, which keeps pressures
//! positive in weak tension (cf. seed eq. 7, which is the case P_b = 0).
//!
//! Settings: `gamma` (default 7, > 1) and `background` [Pa] (default 0, finite).
//!
//! Every exported function is one call of an API helper: `create` (settings, environment,
//! handle, panic guard), `destroy_handle`, and `guard` around the batch loop.

use std::ffi::c_void;

use sphwave_plugin_api::{
    create, destroy_handle, guard, handle_ref, input, output, Environment, ErrorBuf, Failure, PluginDescriptor,
    Setting, Settings, StrRef, ROLE_EOS,
};

/// The name scenarios use (`eos = stiffened`); it matches the file name `sphwave_eos_stiffened`.
const NAME: &str = "stiffened";
/// Every setting key this plugin accepts; any other is refused with this list.
const KEYS: &[&str] = &["gamma", "background"];

/// Immutable state made once by `create`; the host may call `pressure` from many threads.
struct Stiffened {
    density: f64,
    gamma: f64,
    scale: f64,
    background: f64,
}

impl Stiffened {
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let gamma = settings.number("gamma", 7.0)?;
        if gamma <= 1.0 {
            return Err(settings.error(format!("`gamma` must be greater than 1, got {gamma}")));
        }
        let background = settings.number("background", 0.0)?;
        if !(env.density > 0.0 && env.sound_speed > 0.0) {
            return Err(Failure::failed("needs a positive reference density and sound speed"));
        }
        let scale = env.density * env.sound_speed * env.sound_speed / gamma;
        Ok(Stiffened { density: env.density, gamma, scale, background })
    }

    fn pressure(&self, density: f64) -> f64 {
        self.scale * ((density / self.density).powf(self.gamma) - 1.0) + self.background
    }
}

unsafe extern "C" fn stiffened_create(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe { create(NAME, KEYS, settings, n_settings, env, handle_out, err, Stiffened::new) }
}

unsafe extern "C" fn stiffened_destroy(handle: *mut c_void) {
    unsafe { destroy_handle::<Stiffened>(handle) }
}

unsafe extern "C" fn stiffened_pressure(
    handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe {
        guard(err, || {
            let eos = handle_ref::<Stiffened>(handle)?;
            for (p, &rho) in output(pressure_out, n)?.iter_mut().zip(input(density, n)?) {
                *p = eos.pressure(rho);
            }
            Ok(())
        })
    }
}

/// What the host reads after the version check; fields this build does not set stay absent.
static DESCRIPTOR: PluginDescriptor = PluginDescriptor {
    role: ROLE_EOS,
    name: StrRef::new(NAME),
    description: StrRef::new("Tait equation of state with a background pressure"),
    create: Some(stiffened_create),
    destroy: Some(stiffened_destroy),
    pressure: Some(stiffened_pressure),
    ..PluginDescriptor::EMPTY
};

sphwave_plugin_api::export_plugin!(DESCRIPTOR);
