//! The steps `run` and `bench` share between a checked scene and a simulation that can step.

use super::Exit;
use crate::particles::FilledParticles;
use crate::plugin::{plugin_env, BoundaryPlugin, EosPlugin, ImagePlugin, PluginSearch};
use crate::scene::Scene;
use crate::solver::{ImageModel, Simulation};

/// Size rayon's global pool for the particle loops; `None` keeps one thread per core.
pub fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        if rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().is_err() {
            eprintln!("warning: the thread pool was already set up; --threads ignored");
        }
    }
}

/// The plugins a scene uses: its equation of state, its wall model, one image model per
/// symmetry plane.
pub type ScenePlugins = (EosPlugin, BoundaryPlugin, Vec<ImagePlugin>);

/// The scene's plugins, found and created; a failure is printed (exit 4).
pub fn load_plugins(scene: &Scene) -> Result<ScenePlugins, Exit> {
    let search = PluginSearch::from_env();
    let env = plugin_env(scene);
    let loaded = EosPlugin::load(&search, &scene.fluid.eos, &env).and_then(|eos| {
        let wall = BoundaryPlugin::load(&search, &scene.solver.boundary, &env)?;
        let images: Result<Vec<ImagePlugin>, _> =
            scene.symmetry.iter().map(|p| ImagePlugin::load(&search, &p.model, &env)).collect();
        Ok((eos, wall, images?))
    });
    loaded.map_err(|e| {
        eprintln!("error: {e}");
        Exit::RunFailed
    })
}

/// The simulation at t = 0 (first evaluation and time step done); a failure is printed (exit 4).
pub fn start_simulation(
    scene: &Scene,
    particles: FilledParticles,
    (eos, wall, images): ScenePlugins,
) -> Result<Simulation, Exit> {
    let images = images.into_iter().map(|i| Box::new(i) as Box<dyn ImageModel>).collect();
    Simulation::new(scene, particles, Box::new(eos), Box::new(wall), images).map_err(|e| {
        eprintln!("error: the simulation could not start: {e}");
        Exit::RunFailed
    })
}
