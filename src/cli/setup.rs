//! The steps `run` and `bench` share between a checked scene and a simulation that can step.

use super::Exit;
use crate::particles::FilledParticles;
use crate::plugin::{plugin_env, BoundaryPlugin, EosPlugin, PluginSearch};
use crate::scene::Scene;
use crate::solver::Simulation;

/// Size rayon's global pool for the particle loops; `None` keeps one thread per core.
pub fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        if rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().is_err() {
            eprintln!("warning: the thread pool was already set up; --threads ignored");
        }
    }
}

/// The scene's EOS and wall plugins, found and created; a failure is printed (exit 4).
pub fn load_plugins(scene: &Scene) -> Result<(EosPlugin, BoundaryPlugin), Exit> {
    let search = PluginSearch::from_env();
    let env = plugin_env(scene);
    EosPlugin::load(&search, &scene.fluid.eos, &env)
        .and_then(|eos| BoundaryPlugin::load(&search, &scene.solver.boundary, &env).map(|wall| (eos, wall)))
        .map_err(|e| {
            eprintln!("error: {e}");
            Exit::RunFailed
        })
}

/// The simulation at t = 0 (first evaluation and time step done); a failure is printed (exit 4).
pub fn start_simulation(
    scene: &Scene,
    particles: FilledParticles,
    (eos, wall): (EosPlugin, BoundaryPlugin),
) -> Result<Simulation, Exit> {
    Simulation::new(scene, particles, Box::new(eos), Box::new(wall)).map_err(|e| {
        eprintln!("error: the simulation could not start: {e}");
        Exit::RunFailed
    })
}
