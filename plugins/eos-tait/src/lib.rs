//! Tait equation of state, seed eq. (7): P = P0 [(ρ/ρ0)^γ − 1], with P0 = ρ0 c_s² / γ so that the
//! sound speed at ρ0 is c_s (Monaghan 1994; Silvester & Cleary, eq. 7, γ = 7).
//!
//! Settings: `gamma` (default 7, must be > 1).

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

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

impl EquationOfState for Tait {
    /// From the settings and the host's environment.
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let gamma = settings.number("gamma", 7.0)?;
        if gamma <= 1.0 {
            return Err(settings.error(format!("`gamma` must be greater than 1, got {gamma}")));
        }
        check_environment(env)?;
        Ok(Tait { density: env.density, gamma, p0: env.density * env.sound_speed * env.sound_speed / gamma })
    }

    /// Seed eq. (7).
    fn pressure(&self, density: f64) -> f64 {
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

sphwave_plugin_api::eos_plugin!(
    Tait,
    name = "tait",
    keys = ["gamma"],
    description = "Tait equation of state, P = P0 [(rho/rho0)^gamma - 1] (seed eq. 7)",
);
