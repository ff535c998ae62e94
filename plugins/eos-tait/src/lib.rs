//! Tait equation of state, seed eq. (7): P = P0 [(ρ/ρ0)^γ − 1], with P0 = ρ0 c_s² / γ so that the
//! sound speed at ρ0 is c_s (Monaghan 1994; Silvester & Cleary, eq. 7, γ = 7).
//!
//! Settings: `gamma` (default 7, must be > 1).

use std::ffi::c_void;

use sphwave_plugin_api::{
    create, destroy_handle, guard, handle_ref, input, output, Environment, ErrorBuf, Failure, PluginDescriptor,
    Setting, Settings, StrRef, ROLE_EOS,
};

const NAME: &str = "tait";
const KEYS: &[&str] = &["gamma"];

/// The Tait equation with its constants resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tait {
    /// Reference density ρ0 [kg/m³].
    pub density: f64,
    /// Exponent γ.
    pub gamma: f64,
    /// Pressure scale P0 = ρ0 c_s² / γ [Pa].
    pub p0: f64,
}

impl Tait {
    /// From the settings and the host's environment.
    pub fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let gamma = settings.number("gamma", 7.0)?;
        if gamma <= 1.0 {
            return Err(settings.error(format!("`gamma` must be greater than 1, got {gamma}")));
        }
        check_environment(env)?;
        Ok(Tait { density: env.density, gamma, p0: env.density * env.sound_speed * env.sound_speed / gamma })
    }

    /// Seed eq. (7).
    pub fn pressure(&self, density: f64) -> f64 {
        self.p0 * ((density / self.density).powf(self.gamma) - 1.0)
    }
}

fn check_environment(env: &Environment) -> Result<(), Failure> {
    if !(env.density > 0.0 && env.density.is_finite() && env.sound_speed > 0.0 && env.sound_speed.is_finite()) {
        return Err(Failure::failed(format!(
            "needs a positive reference density and sound speed, got ρ0 = {} and c_s = {}",
            env.density, env.sound_speed
        )));
    }
    Ok(())
}

unsafe extern "C" fn tait_create(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe { create(NAME, KEYS, settings, n_settings, env, handle_out, err, Tait::new) }
}

unsafe extern "C" fn tait_destroy(handle: *mut c_void) {
    unsafe { destroy_handle::<Tait>(handle) }
}

unsafe extern "C" fn tait_pressure(
    handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe {
        guard(err, || {
            let tait = handle_ref::<Tait>(handle)?;
            for (p, &rho) in output(pressure_out, n)?.iter_mut().zip(input(density, n)?) {
                *p = tait.pressure(rho);
            }
            Ok(())
        })
    }
}

/// This plugin's descriptor.
pub static DESCRIPTOR: PluginDescriptor = PluginDescriptor {
    role: ROLE_EOS,
    name: StrRef::new(NAME),
    description: StrRef::new("Tait equation of state, P = P0 [(rho/rho0)^gamma - 1] (seed eq. 7)"),
    create: Some(tait_create),
    destroy: Some(tait_destroy),
    pressure: Some(tait_pressure),
    ..PluginDescriptor::EMPTY
};

sphwave_plugin_api::export_plugin!(DESCRIPTOR);
