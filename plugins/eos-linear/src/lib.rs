//! Linear equation of state: P = c_s² (ρ − ρ0), the small-compression limit of Tait's (seed
//! eq. 7) with the same sound speed. No settings.

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

/// The linear equation with its constants resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    /// Reference density ρ0 [kg/m³].
    pub density: f64,
    /// c_s² [m²/s²].
    pub sound_speed_squared: f64,
}

impl EquationOfState for Linear {
    /// From the host's environment (there are no settings).
    fn new(_settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        if !(env.density.is_finite() && env.sound_speed > 0.0 && env.sound_speed.is_finite()) {
            return Err(Failure::failed(format!(
                "needs a finite reference density and a positive sound speed, got ρ0 = {} and c_s = {}",
                env.density, env.sound_speed
            )));
        }
        Ok(Linear { density: env.density, sound_speed_squared: env.sound_speed * env.sound_speed })
    }

    /// P = c_s² (ρ − ρ0).
    fn pressure(&self, density: f64) -> f64 {
        self.sound_speed_squared * (density - self.density)
    }
}

sphwave_plugin_api::eos_plugin!(
    Linear,
    name = "linear",
    keys = [],
    description = "Linear equation of state, P = c^2 (rho - rho0)",
);
