//! The steps `run` and `bench` share between a checked scene and a simulation that can step:
//! the thread pool, and the session's start with its failures printed (exit 4).

use super::Exit;
use crate::particles::FilledParticles;
use crate::scene::Scene;
use crate::session::{self, ScenePlugins};
use crate::solver::Simulation;

/// Size rayon's global pool for the particle loops; `None` keeps one thread per core.
pub fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        if rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().is_err() {
            eprintln!("warning: the thread pool was already set up; --threads ignored");
        }
    }
}

/// The scene's plugins, found and created; a failure is printed (exit 4).
pub fn load_plugins(scene: &Scene) -> Result<ScenePlugins, Exit> {
    session::load_plugins(scene).map_err(|e| {
        eprintln!("error: {e}");
        Exit::RunFailed
    })
}

/// The simulation at t = 0 (first evaluation and time step done); a failure is printed (exit 4).
pub fn start_simulation(scene: &Scene, particles: FilledParticles, plugins: ScenePlugins) -> Result<Simulation, Exit> {
    session::start_simulation(scene, particles, plugins).map_err(|e| {
        eprintln!("error: {e}");
        Exit::RunFailed
    })
}
