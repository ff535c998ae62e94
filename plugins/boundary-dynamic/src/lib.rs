//! Dynamic boundary particles, the seed's "press./cont." model: two or more layers of boundary
//! particles that take part in the continuity (eq. 3) and pressure (eq. 5) sums and have their
//! density evolved like the fluid's, so the wall force comes from the pressure gradient. There is
//! no separate pair force.
//!
//! Settings: `layers` (default 2, a whole number from 1 to 8; the seed: "two or more layers
//! (depending on the kernel)").

use sphwave_plugin_api::{BoundaryLayoutC, BoundaryModel, Environment, Failure, Settings};

/// The dynamic boundary's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dynamic {
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
}

/// No pair force: `wall_acceleration` is not exported.
impl BoundaryModel for Dynamic {
    /// From the settings (the environment is not needed).
    fn new(settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
        Ok(Dynamic { layers: settings.whole_number("layers", 2, 1..=8)? })
    }

    fn layout(&self) -> BoundaryLayoutC {
        BoundaryLayoutC { layers: self.layers, first_layer_depth: 0.5, joins_sums: 1, ..BoundaryLayoutC::EMPTY }
    }
}

sphwave_plugin_api::boundary_plugin!(
    Dynamic,
    name = "dynamic",
    keys = ["layers"],
    description = "Dynamic boundary particles in the continuity and pressure sums (the seed's press./cont.)",
);
