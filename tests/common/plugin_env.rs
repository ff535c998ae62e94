//! The environment the plugin tests create plugins in: water at 10 mm spacing.

#![allow(dead_code)] // not every test binary uses every constant

use sphwave::plugin::PluginEnv;

pub const RHO0: f64 = 1000.0;
pub const CS: f64 = 24.26;
pub const DP: f64 = 0.01;
pub const H: f64 = 0.013;

/// ρ0, c_s, Δp and h above, water's viscosity, 3D, gravity down z.
pub fn env() -> PluginEnv {
    PluginEnv {
        density: RHO0,
        sound_speed: CS,
        spacing: DP,
        smoothing_length: H,
        viscosity: 1e-3,
        dimension: 3,
        gravity: [0.0, 0.0, -9.81],
    }
}
