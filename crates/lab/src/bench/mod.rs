//! Timing the solver on one scene: warm-up steps, then a fixed number of timed steps with no
//! probes or output, and where the time went stage by stage (`report`); and what each part the
//! scene declares costs beside the solver alone (`cost_share`).

pub mod cost_share;
pub mod report;

pub use report::{peak_rss_from_status, BenchReport};

use std::time::Instant;

use crate::LabError;
use sphwave_core::health::{failure_text, HealthMonitor};
use sphwave_core::particles::fill;
use sphwave_core::session::{drive, load_plugins, start_simulation, Bare, End, RunEnd};
use sphwave_core::solver::Simulation;
use sphwave_frontend::Loaded;

/// How many steps to take, and how many before the clocks start.
#[derive(Debug, Clone, Copy)]
pub struct BenchSteps {
    pub steps: u64,
    /// Taken first, untimed (caches, thread pool, first-touch memory).
    pub warmup: u64,
}

/// Fill the scene, start it, take the warm-up steps, then time `steps` steps (with the health
/// monitor, as `run` has it, timed as its own row).
pub fn measure(loaded: &Loaded, steps: BenchSteps) -> Result<BenchReport, LabError> {
    let scene = &loaded.scene;
    let particles = fill(scene, &loaded.layout);
    let plugins = load_plugins(scene).map_err(|e| LabError::Run(e.to_string()))?;
    let mut sim = start_simulation(scene, particles, plugins).map_err(|e| LabError::Run(e.to_string()))?;
    let mut health = HealthMonitor::new(scene, &loaded.layout, &sim);
    take_steps(&mut sim, &mut health, steps.warmup)?;
    sim.reset_stage_times();
    let health_before = health.time_spent();
    let started = Instant::now();
    take_steps(&mut sim, &mut health, steps.steps)?;
    let wall_s = started.elapsed().as_secs_f64();
    let health_s = (health.time_spent() - health_before).as_secs_f64();
    let peak = std::fs::read_to_string("/proc/self/status").ok().and_then(|s| peak_rss_from_status(&s));
    Ok(BenchReport::new(
        loaded.source.name.clone(),
        rayon::current_num_threads(),
        (sim.fluid.len(), sim.boundary.len()),
        (steps.steps, steps.warmup),
        wall_s,
        (sim.stage_times(), health_s),
        peak,
    ))
}

/// `n` steps past the scenario's end time if need be: a bench times the solver, not the story.
fn take_steps(sim: &mut Simulation, health: &mut HealthMonitor, n: u64) -> Result<(), LabError> {
    match drive(End::Steps(n), &mut Bare { sim, health: Some(health) }) {
        RunEnd::Completed | RunEnd::Interrupted => Ok(()),
        RunEnd::Failed(e) => Err(LabError::Run(format!("the run failed: {e}"))),
        RunEnd::Unstable(f) => Err(LabError::Unstable(failure_text(&f))),
    }
}
