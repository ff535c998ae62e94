//! What each boundary model asks of the particle filling, and the plugin names a scene may use.
//!
//! Until the runtime plugins land (issue 3) these facts live here, for the two boundary models of
//! the seed paper; afterwards the host asks the loaded plugin's descriptor instead.

use super::model::{BoundaryLayout, PluginChoice};

/// Boundary models the host can provide.
pub const BOUNDARY_MODELS: [&str; 2] = ["repulsive", "dynamic"];
/// Equations of state the host can provide.
pub const EQUATIONS_OF_STATE: [&str; 2] = ["tait", "linear"];

/// The particle layout that `choice` needs, or why its settings are unusable.
pub fn boundary_layout(choice: &PluginChoice) -> Result<BoundaryLayout, String> {
    match choice.name.as_str() {
        // Monaghan's repulsive force (seed eq. 8-10) acts from one line of particles.
        "repulsive" => Ok(BoundaryLayout { layers: 1, first_layer_depth: 0.5 }),
        // The seed's press./cont.: "two or more layers (depending on the kernel)".
        "dynamic" => {
            let layers = choice.number("layers").unwrap_or(2.0);
            if layers.fract() != 0.0 || !(1.0..=8.0).contains(&layers) {
                return Err(format!(
                    "`layers` of the dynamic boundary must be a whole number from 1 to 8, got {layers}"
                ));
            }
            Ok(BoundaryLayout { layers: layers as usize, first_layer_depth: 0.5 })
        }
        other => Err(format!("no boundary model called `{other}`")),
    }
}
