//! What each part a scene declares costs (`sphwave bench --share`). The same steps are taken five
//! times, each from a fresh start: the solver alone, then with the scene's probes, with its VTK
//! output, with the health monitor, and with all of them, as `run` does them. A part's cost is
//! its run's time over the solver's alone; with all parts on, each part is also timed where it
//! runs, so the table shows both the difference of two runs and the part's own clock, and
//! whether the parts add up (nothing is paid for twice, nothing hidden elsewhere).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::markdown::{table, Align};
use crate::output::vtk::VtkWriter;
use crate::LabError;
use sphwave_core::health::HealthMonitor;
use sphwave_core::particles::fill;
use sphwave_core::probes::ProbeSet;
use sphwave_core::session::{drive, Bare, End, RunEnd, RunHooks};
use sphwave_core::session::{load_plugins, start_simulation};
use sphwave_core::solver::Simulation;
use sphwave_frontend::Loaded;

/// Which of the scene's own parts a timed run includes.
#[derive(Debug, Clone, Copy)]
struct Parts {
    probes: bool,
    vtk: bool,
    health: bool,
}

const RUNS: [(&str, Parts); 5] = [
    ("solver alone", Parts { probes: false, vtk: false, health: false }),
    ("+ probes", Parts { probes: true, vtk: false, health: false }),
    ("+ VTK output", Parts { probes: false, vtk: true, health: false }),
    ("+ health monitor", Parts { probes: false, vtk: false, health: true }),
    ("all three", Parts { probes: true, vtk: true, health: true }),
];

/// One timed run: its wall time and the time inside each part.
#[derive(Debug, Default)]
struct Timed {
    wall: Duration,
    probes: Duration,
    vtk: Duration,
    health: Duration,
    frames: u64,
}

/// The steps each timed run takes and how many rounds go through the five runs.
#[derive(Debug, Clone, Copy)]
pub struct ShareRequest {
    pub steps: u64,
    pub warmup: u64,
    /// Each run keeps its fastest round.
    pub rounds: u64,
}

/// The table of what each part costs.
pub fn cost_share(args: &ShareRequest, loaded: &Loaded) -> Result<String, LabError> {
    let scratch = std::env::temp_dir().join(format!("sphwave-cost-share-{}", std::process::id()));
    // Rounds take turns through the five runs, so a slow spell of the machine falls on all of
    // them; each run keeps its fastest round.
    let mut results: Vec<(&str, Parts, Option<Timed>)> = RUNS.iter().map(|&(n, p)| (n, p, None)).collect();
    for _ in 0..args.rounds.max(1) {
        for (name, parts, best) in results.iter_mut() {
            let folder = scratch.join(name.replace([' ', '+'], ""));
            let _ = std::fs::remove_dir_all(&folder);
            match timed_run(args, loaded, *parts, &folder) {
                Ok(t) if best.as_ref().is_none_or(|b| t.wall < b.wall) => *best = Some(t),
                Ok(_) => {}
                Err(message) => {
                    let _ = std::fs::remove_dir_all(&scratch);
                    return Err(LabError::Run(format!("{name}: {message}")));
                }
            }
        }
    }
    let results: Vec<(&str, Parts, Timed)> =
        results.into_iter().map(|(n, p, t)| (n, p, t.unwrap_or_default())).collect();
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(report(loaded, args, &results))
}

/// `args.steps` steps (after `args.warmup` bare ones) of a fresh simulation with `parts` on,
/// writing into `folder`.
fn timed_run(args: &ShareRequest, loaded: &Loaded, parts: Parts, folder: &Path) -> Result<Timed, String> {
    let scene = &loaded.scene;
    std::fs::create_dir_all(folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    let particles = fill(scene, &loaded.layout);
    let plugins = load_plugins(scene).map_err(|e| e.to_string())?;
    let mut sim = start_simulation(scene, particles, plugins).map_err(|e| e.to_string())?;
    let mut probes = match parts.probes {
        true => Some(ProbeSet::new(scene, folder).map_err(|e| e.to_string())?),
        false => None,
    };
    let mut vtk = match parts.vtk {
        true => Some(VtkWriter::new(scene, folder).map_err(|e| e.to_string())?),
        false => None,
    };
    let mut health = parts.health.then(|| HealthMonitor::new(scene, &loaded.layout, &sim));
    outcome(drive(End::Steps(args.warmup), &mut Bare { sim: &mut sim, health: None }))?;
    let mut hooks = TimedParts {
        sim: &mut sim,
        health: health.as_mut(),
        vtk: vtk.as_mut(),
        probes: probes.as_mut(),
        vtk_time: Duration::ZERO,
        probes_time: Duration::ZERO,
    };
    let started = Instant::now();
    outcome(drive(End::Steps(args.steps), &mut hooks))?;
    let mut t = Timed { vtk: hooks.vtk_time, probes: hooks.probes_time, ..Timed::default() };
    // The warm-up ran without the monitor, so all its time is these steps'.
    t.health = health.as_ref().map_or(Duration::ZERO, HealthMonitor::time_spent);
    if let Some(probes) = probes.as_mut() {
        probes.flush().map_err(|e| e.to_string())?;
    }
    t.wall = started.elapsed();
    // Counted once, after the clock: the frames on disk are the ones these steps wrote.
    t.frames = vtk_frames(folder);
    Ok(t)
}

/// The parts a timed run includes, each timed where it runs: a VTK frame before each step, the
/// probes after it (the health monitor keeps its own clock).
struct TimedParts<'a> {
    sim: &'a mut Simulation,
    health: Option<&'a mut HealthMonitor>,
    vtk: Option<&'a mut VtkWriter>,
    probes: Option<&'a mut ProbeSet>,
    vtk_time: Duration,
    probes_time: Duration,
}

impl RunHooks for TimedParts<'_> {
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>) {
        (self.sim, self.health.as_deref_mut())
    }

    fn before_step(&mut self) -> Result<(), String> {
        if let Some(vtk) = self.vtk.as_mut() {
            let at = Instant::now();
            vtk.write_frame(self.sim).map_err(|e| e.to_string())?;
            self.vtk_time += at.elapsed();
        }
        Ok(())
    }

    fn after_step(&mut self) -> Result<(), String> {
        if let Some(probes) = self.probes.as_mut() {
            let at = Instant::now();
            probes.sample(&self.sim.view()).map_err(|e| e.to_string())?;
            self.probes_time += at.elapsed();
        }
        Ok(())
    }
}

/// A loop's end as this command reports it: a failure or an unstable run is an error.
fn outcome(end: RunEnd) -> Result<(), String> {
    match end {
        RunEnd::Completed | RunEnd::Interrupted => Ok(()),
        RunEnd::Failed(e) => Err(e),
        RunEnd::Unstable(f) => Err(f.message),
    }
}

/// Frames written into `folder/vtk`.
fn vtk_frames(folder: &Path) -> u64 {
    let dir: PathBuf = folder.join("vtk");
    std::fs::read_dir(dir).map_or(0, |d| {
        d.filter_map(Result::ok).filter(|e| e.path().extension().is_some_and(|x| x == "vtu")).count() as u64
    })
}

fn report(loaded: &Loaded, args: &ShareRequest, results: &[(&str, Parts, Timed)]) -> String {
    let scene = &loaded.scene;
    let base = results[0].2.wall.as_secs_f64();
    let per_step = |d: Duration| 1e3 * d.as_secs_f64() / args.steps.max(1) as f64;
    let share = |d: f64| format!("{:+.1} %", 100.0 * d / base);
    let all = &results[4].2;
    let own = [all.probes, all.vtk, all.health];
    let mut rows = Vec::new();
    for (i, (name, _, t)) in results.iter().enumerate() {
        let extra = t.wall.as_secs_f64() - base;
        let clock = match i {
            1 => share(all.probes.as_secs_f64()),
            2 => share(all.vtk.as_secs_f64()),
            3 => share(all.health.as_secs_f64()),
            4 => share(own.iter().map(Duration::as_secs_f64).sum()),
            _ => String::new(),
        };
        rows.push(vec![
            name.to_string(),
            format!("{:.3}", per_step(t.wall)),
            if i == 0 { String::new() } else { share(extra) },
            clock,
            if t.frames > 0 { t.frames.to_string() } else { String::new() },
        ]);
    }
    let mut out = format!(
        "cost share: {} ({} probes, VTK {}, health monitor {}), {} steps after {} warm-up, fastest of {} rounds, {} thread(s)\n\n",
        loaded.source.name,
        scene.probes.len(),
        if scene.output.vtk.is_some() { "declared" } else { "not declared" },
        if scene.solver.health.enabled { "on" } else { "off" },
        args.steps,
        args.warmup,
        args.rounds.max(1),
        rayon::current_num_threads()
    );
    let header = [
        ("run", Align::Left),
        ("ms per step", Align::Right),
        ("over the solver alone", Align::Right),
        ("the part's own clock (all three on)", Align::Right),
        ("VTK frames", Align::Right),
    ];
    out.push_str(&table(&header, &rows));
    out
}
