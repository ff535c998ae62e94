//! The scene layer's view of the installed plugins (`scene::PluginCatalog`), and the adapters
//! that let the solver call loaded plugins through its own traits.

use super::{available, check_settings, BoundaryPlugin, EosPlugin, PluginEnv, PluginSearch, Role};
use crate::scene::{BoundaryLayout, PluginCatalog, PluginRole, PluginSetting, Scene, SettingsVerdict};
use crate::solver::{EquationOfState, GhostSamples, WallModel, WallTraits};

/// Plugins found through a [`PluginSearch`].
pub struct HostCatalog {
    pub search: PluginSearch,
}

impl HostCatalog {
    pub fn from_env() -> Self {
        HostCatalog { search: PluginSearch::from_env() }
    }
}

/// The environment a scene hands its plugins.
pub fn plugin_env(scene: &Scene) -> PluginEnv {
    PluginEnv {
        density: scene.fluid.density,
        sound_speed: scene.fluid.sound_speed,
        spacing: scene.solver.spacing,
        smoothing_length: scene.solver.smoothing_length,
        viscosity: scene.fluid.viscosity,
        dimension: scene.dimension.count(),
        gravity: [scene.solver.gravity.x, scene.solver.gravity.y, scene.solver.gravity.z],
    }
}

impl PluginCatalog for HostCatalog {
    fn names(&self, role: PluginRole) -> Vec<String> {
        available(&self.search, role_of(role))
    }

    fn boundary_layout(&self, scene: &Scene) -> Result<BoundaryLayout, String> {
        let plugin = BoundaryPlugin::load(&self.search, &scene.solver.boundary, &plugin_env(scene))
            .map_err(|e| e.to_string())?;
        Ok(plugin.layout())
    }

    fn check_eos(&self, scene: &Scene) -> Result<(), String> {
        EosPlugin::load(&self.search, &scene.fluid.eos, &plugin_env(scene)).map(|_| ()).map_err(|e| e.to_string())
    }

    fn check_settings(
        &self,
        role: PluginRole,
        name: &str,
        settings: &[PluginSetting],
        scene: &Scene,
    ) -> SettingsVerdict {
        check_settings(&self.search, role_of(role), name, settings, &plugin_env(scene))
    }
}

fn role_of(role: PluginRole) -> Role {
    match role {
        PluginRole::Boundary => Role::Boundary,
        PluginRole::Eos => Role::Eos,
    }
}

impl EquationOfState for EosPlugin {
    fn name(&self) -> &str {
        EosPlugin::name(self)
    }

    fn pressure(&self, density: &[f64], pressure: &mut [f64]) -> Result<(), String> {
        EosPlugin::pressure(self, density, pressure).map_err(|e| e.to_string())
    }
}

impl WallModel for BoundaryPlugin {
    fn name(&self) -> &str {
        BoundaryPlugin::name(self)
    }

    fn traits(&self) -> WallTraits {
        let t = BoundaryPlugin::traits(self);
        WallTraits {
            joins_sums: t.joins_sums,
            pair_forces: t.pair_forces,
            force_range: t.force_range,
            first_layer_depth: self.layout().first_layer_depth,
            ghost_state: t.ghost_state,
            approach_mirror: t.approach_mirror,
        }
    }

    fn wall_acceleration(&self, perpendicular: &[f64], tangential: &[f64], accel: &mut [f64]) -> Result<(), String> {
        BoundaryPlugin::wall_acceleration(self, perpendicular, tangential, accel).map_err(|e| e.to_string())
    }

    fn wall_density(&self, ghosts: &GhostSamples, density: &mut [f64]) -> Result<(), String> {
        BoundaryPlugin::wall_density(self, ghosts, density).map_err(|e| e.to_string())
    }
}
