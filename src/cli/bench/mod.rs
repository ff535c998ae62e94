//! `sphwave bench [FILE]`: load and fill as `run` does, take warm-up steps, then time a fixed
//! number of steps with no probes or output and report where the time went, stage by stage.

mod cost_share;
mod report;

pub(super) use report::BenchReport;

use crate::cli::args::BenchArgs;
use crate::cli::load::load;
use crate::cli::setup::{load_plugins, set_threads, start_simulation};
use crate::cli::Exit;
use crate::health::{failure_text, HealthMonitor};
use crate::particles::fill;
use crate::session::{drive, Bare, End, RunEnd};
use crate::solver::Simulation;
use report::peak_rss_from_status;
use std::time::Instant;

pub fn bench(args: &BenchArgs) -> Exit {
    set_threads(args.threads);
    let scenario = args.scenario();
    let loaded = match load(&scenario) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    if args.share {
        return cost_share::cost_share(args, &loaded);
    }
    let scene = &loaded.scene;
    let particles = fill(scene, &loaded.layout);
    let mut sim = match load_plugins(scene).and_then(|p| start_simulation(scene, particles, p)) {
        Ok(s) => s,
        Err(exit) => return exit,
    };
    // The monitor runs as in `run` (on unless the scene turns it off); its time is its own row.
    let mut health = HealthMonitor::new(scene, &loaded.layout, &sim);
    if let Err(exit) = take_steps(&mut sim, &mut health, args.warmup) {
        return exit;
    }
    sim.reset_stage_times();
    let health_before = health.time_spent();
    let started = Instant::now();
    if let Err(exit) = take_steps(&mut sim, &mut health, args.steps) {
        return exit;
    }
    let wall_s = started.elapsed().as_secs_f64();
    let health_s = (health.time_spent() - health_before).as_secs_f64();
    let peak = std::fs::read_to_string("/proc/self/status").ok().and_then(|s| peak_rss_from_status(&s));
    let report = BenchReport::new(
        args.file.display().to_string(),
        rayon::current_num_threads(),
        (sim.fluid.len(), sim.boundary.len()),
        (args.steps, args.warmup),
        wall_s,
        (sim.stage_times(), health_s),
        peak,
    );
    if args.json {
        match serde_json::to_string_pretty(&report) {
            Ok(text) => println!("{text}"),
            Err(e) => {
                eprintln!("error: cannot encode the report: {e}");
                return Exit::Internal;
            }
        }
    } else {
        print!("{}", report.table());
    }
    Exit::Success
}

/// `n` steps past the scenario's end time if need be: a bench times the solver, not the story.
fn take_steps(sim: &mut Simulation, health: &mut HealthMonitor, n: u64) -> Result<(), Exit> {
    match drive(End::Steps(n), &mut Bare { sim, health: Some(health) }) {
        RunEnd::Completed | RunEnd::Interrupted => Ok(()),
        RunEnd::Failed(e) => {
            eprintln!("error: the run failed: {e}");
            Err(Exit::RunFailed)
        }
        RunEnd::Unstable(f) => {
            eprint!("{}", failure_text(&f));
            Err(Exit::Unstable)
        }
    }
}
