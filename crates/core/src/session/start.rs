//! From a checked, filled scene to a simulation at t = 0: its two plugins (equation of state,
//! wall model) found and created, then the first evaluation. Symmetry planes need no plugin:
//! their images are the solver's own geometry.
//! Failures are values; the command line turns them into messages and exit codes.

use std::fmt;

use crate::particles::FilledParticles;
use crate::plugin::{plugin_env, BoundaryPlugin, EosPlugin, PluginError, PluginSearch};
use crate::scene::Scene;
use crate::solver::Simulation;

/// The plugins a scene uses, loaded and created.
pub struct ScenePlugins {
    pub eos: EosPlugin,
    pub wall: BoundaryPlugin,
}

/// Why a simulation could not start.
#[derive(Debug, Clone, PartialEq)]
pub enum StartError {
    /// A plugin could not be found, loaded or created.
    Plugin(PluginError),
    /// The first evaluation failed (a plugin call, a non-finite value).
    Simulation(String),
}

impl fmt::Display for StartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StartError::Plugin(e) => write!(f, "{e}"),
            StartError::Simulation(why) => write!(f, "the simulation could not start: {why}"),
        }
    }
}

impl std::error::Error for StartError {}

/// The scene's plugins, found in `SPHWAVE_PLUGIN_PATH` and beside the executable, and created
/// with the scene's settings.
pub fn load_plugins(scene: &Scene) -> Result<ScenePlugins, StartError> {
    let search = PluginSearch::from_env();
    let env = plugin_env(scene);
    let eos = EosPlugin::load(&search, &scene.fluid.eos, &env).map_err(StartError::Plugin)?;
    let wall = BoundaryPlugin::load(&search, &scene.solver.boundary, &env).map_err(StartError::Plugin)?;
    Ok(ScenePlugins { eos, wall })
}

/// The simulation at t = 0 (first evaluation and time step done).
pub fn start_simulation(
    scene: &Scene,
    particles: FilledParticles,
    ScenePlugins { eos, wall }: ScenePlugins,
) -> Result<Simulation, StartError> {
    Simulation::new(scene, particles, Box::new(eos), Box::new(wall)).map_err(|e| StartError::Simulation(e.to_string()))
}
