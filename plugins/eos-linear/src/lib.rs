//! Linear equation of state: P = c_s² (ρ − ρ0), the small-compression limit of Tait's (seed
//! eq. 7) with the same sound speed. No settings.

use std::ffi::c_void;

use sphwave_plugin_api::{
    create, destroy_handle, guard, handle_ref, input, output, Environment, ErrorBuf, Failure, PluginDescriptor,
    Setting, Settings, StrRef, ROLE_EOS,
};

const NAME: &str = "linear";
const KEYS: &[&str] = &[];

/// The linear equation with its constants resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    /// Reference density ρ0 [kg/m³].
    pub density: f64,
    /// c_s² [m²/s²].
    pub sound_speed_squared: f64,
}

impl Linear {
    /// From the host's environment (there are no settings).
    pub fn new(_settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        if !(env.density.is_finite() && env.sound_speed > 0.0 && env.sound_speed.is_finite()) {
            return Err(Failure::failed(format!(
                "needs a finite reference density and a positive sound speed, got ρ0 = {} and c_s = {}",
                env.density, env.sound_speed
            )));
        }
        Ok(Linear { density: env.density, sound_speed_squared: env.sound_speed * env.sound_speed })
    }

    /// P = c_s² (ρ − ρ0).
    pub fn pressure(&self, density: f64) -> f64 {
        self.sound_speed_squared * (density - self.density)
    }
}

unsafe extern "C" fn linear_create(
    settings: *const Setting,
    n_settings: usize,
    env: *const Environment,
    handle_out: *mut *mut c_void,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe { create(NAME, KEYS, settings, n_settings, env, handle_out, err, Linear::new) }
}

unsafe extern "C" fn linear_destroy(handle: *mut c_void) {
    unsafe { destroy_handle::<Linear>(handle) }
}

unsafe extern "C" fn linear_pressure(
    handle: *const c_void,
    density: *const f64,
    pressure_out: *mut f64,
    n: usize,
    err: *mut ErrorBuf,
) -> i32 {
    unsafe {
        guard(err, || {
            let eos = handle_ref::<Linear>(handle)?;
            for (p, &rho) in output(pressure_out, n)?.iter_mut().zip(input(density, n)?) {
                *p = eos.pressure(rho);
            }
            Ok(())
        })
    }
}

/// This plugin's descriptor.
pub static DESCRIPTOR: PluginDescriptor = PluginDescriptor {
    role: ROLE_EOS,
    name: StrRef::new(NAME),
    description: StrRef::new("Linear equation of state, P = c^2 (rho - rho0)"),
    create: Some(linear_create),
    destroy: Some(linear_destroy),
    pressure: Some(linear_pressure),
    ..PluginDescriptor::EMPTY
};

sphwave_plugin_api::export_plugin!(DESCRIPTOR);
