//! From a checked, filled scene to a simulation at t = 0: its plugins (equation of state, wall
//! model, one image model per symmetry plane) found and created, then the first evaluation.
//! Failures are values; the command line turns them into messages and exit codes.

use std::fmt;

use crate::particles::FilledParticles;
use crate::plugin::{plugin_env, BoundaryPlugin, EosPlugin, ImagePlugin, PluginError, PluginSearch};
use crate::scene::Scene;
use crate::solver::{ImageModel, Simulation};

/// The plugins a scene uses: its equation of state, its wall model, one image model per
/// symmetry plane.
pub type ScenePlugins = (EosPlugin, BoundaryPlugin, Vec<ImagePlugin>);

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
    let images = scene
        .symmetry
        .iter()
        .map(|p| ImagePlugin::load(&search, &p.model, &env))
        .collect::<Result<Vec<_>, _>>()
        .map_err(StartError::Plugin)?;
    Ok((eos, wall, images))
}

/// The simulation at t = 0 (first evaluation and time step done).
pub fn start_simulation(
    scene: &Scene,
    particles: FilledParticles,
    (eos, wall, images): ScenePlugins,
) -> Result<Simulation, StartError> {
    let images = images.into_iter().map(|i| Box::new(i) as Box<dyn ImageModel>).collect();
    Simulation::new(scene, particles, Box::new(eos), Box::new(wall), images)
        .map_err(|e| StartError::Simulation(e.to_string()))
}
