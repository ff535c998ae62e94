//! A stiffened Tait equation of state: P = B [(ρ/ρ0)^γ − 1] + P_b, with B = ρ0 c_s² / γ (so the
//! sound speed at ρ0 is c_s) and a constant background pressure P_b, which keeps pressures
//! positive in weak tension (cf. seed eq. 7, which is the case P_b = 0).
//!
//! Settings: `gamma` (default 7, > 1) and `background` [Pa] (default 0, finite).
//!
//! The plugin is plain Rust: the state implements `EquationOfState`, and one `eos_plugin!` call
//! writes the exported functions (each under the API's panic guard) and the descriptor.

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

/// Immutable state made once by `create`; the host may call `pressure` from many threads.
struct Stiffened {
    density: f64,
    gamma: f64,
    scale: f64,
    background: f64,
}

impl EquationOfState for Stiffened {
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

// The name scenarios use (`eos = stiffened`) matches the file name `sphwave_eos_stiffened`; any
// setting key not in `keys` is refused with that list.
sphwave_plugin_api::eos_plugin!(
    Stiffened,
    name = "stiffened",
    keys = ["gamma", "background"],
    description = "Tait equation of state with a background pressure",
);
