//! `sphwave run FILE`: check, fill, load the plugins, step to the end time, and write the run
//! folder (scenario copy, manifest, probe CSVs, VTK frames, probe plots); `sphwave run --resume
//! RUN_DIR` goes on from the run's checkpoint (`session.rs`). Checkpoints are written every
//! `--checkpoint-every` of wall time and on Ctrl-C (`checkpoint.rs`). Ctrl-C and failures stop
//! cleanly and keep everything written so far.

mod checkpoint;
mod session;
mod summary;

use crate::cli::args::RunArgs;
use crate::cli::plot::{experiment_for, plot_after_run};
use crate::cli::progress::Progress;
use crate::cli::setup::set_threads;
use crate::cli::Exit;
use crate::health::{failure_text, Failure, HealthMonitor, Warning};
use crate::output::{write_atomically, RunStatus};
use crate::session::{End, RunEnd, RunHooks};
use crate::solver::Simulation;
use crate::units::{parse_unit, Dim};
use checkpoint::{remove_checkpoint, write_checkpoint};
use session::{fresh, resumed, Session};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use summary::{summary_of_run, RunReport};

pub fn run(args: &RunArgs) -> Exit {
    set_threads(args.threads);
    let until = match args.until.as_deref().map(parse_time) {
        Some(Err(e)) => {
            eprintln!("error: --until {e}");
            return Exit::Usage;
        }
        Some(Ok(t)) => Some(t),
        None => None,
    };
    let every = match args.checkpoint_every.trim() {
        "off" => None,
        text => match parse_time(text) {
            Ok(t) if t > 0.0 => Some(Duration::from_secs_f64(t)),
            Ok(_) => {
                eprintln!("error: --checkpoint-every must be a positive time, or `off`");
                return Exit::Usage;
            }
            Err(e) => {
                eprintln!("error: --checkpoint-every {e}");
                return Exit::Usage;
            }
        },
    };
    let session = match (&args.resume, &args.file) {
        (Some(dir), _) => {
            if !args.changes.set.is_empty() || args.changes.variant.is_some() {
                eprintln!("error: a resumed run keeps its scenario and changes: drop --set and --variant");
                return Exit::Usage;
            }
            resumed(dir)
        }
        (None, Some(file)) => fresh(args, file),
        (None, None) => {
            eprintln!("error: name a scenario file, or --resume RUN_DIR");
            return Exit::Usage;
        }
    };
    match session {
        Ok(mut s) => drive(&mut s, args, until, every),
        Err(exit) => exit,
    }
}

/// Step the session to its end (or `until`), checkpointing, then write what the run leaves.
fn drive(s: &mut Session, args: &RunArgs, until: Option<f64>, every: Option<Duration>) -> Exit {
    let mut failure: Option<Box<Failure>> = None;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    // Without a handler (e.g. one already installed in this process) Ctrl-C simply kills.
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));

    // A resumed run stops where the run it goes on with was to stop, unless told otherwise.
    let end = until.or(s.resumed_end).unwrap_or(s.scene.solver.end_time).min(s.scene.solver.end_time);
    let particle_count = s.sim.fluid.len() + s.sim.boundary.len();
    let mut progress = Progress::new(end, particle_count);
    let started = Instant::now();
    let mut recorder = Recorder {
        s: &mut *s,
        progress: &mut progress,
        stop: &stop,
        every,
        last_checkpoint: Instant::now(),
        started,
        end,
    };
    let status = match crate::session::drive(End::Time(end), &mut recorder) {
        RunEnd::Completed => RunStatus::Completed,
        RunEnd::Interrupted => RunStatus::Interrupted,
        RunEnd::Failed(why) => RunStatus::Failed(why),
        RunEnd::Unstable(f) => {
            let status = RunStatus::Failed(format!(
                "{}: {} (step {}, t = {:.6} s)",
                f.monitor.name(),
                f.message,
                f.step,
                f.time_s
            ));
            failure = Some(f);
            status
        }
    };
    progress.finish();
    let wall = s.wall_before + started.elapsed().as_secs_f64();
    // Stopped by Ctrl-C: a checkpoint of where it stood, so `--resume` goes on from here.
    let checkpointed = match status {
        RunStatus::Interrupted => Some(write_checkpoint(s, wall, end)),
        _ => None,
    };
    // A stopped or failed run ends with a frame of the state it stopped in.
    let last_frame = match status {
        RunStatus::Completed => Ok(()),
        _ => s.vtk.write_last_frame(&s.sim),
    };
    let failure_report = failure.as_deref().map(|f| write_failure(s.folder.root(), f));
    if let Some(Err(e)) = s.health_log.as_mut().map(|log| log.flush()) {
        eprintln!("error: writing health.csv: {e}");
    }
    let summaries = s.probes.finish();
    if let Ok(p) = &summaries {
        s.manifest.probes = p.clone();
    }
    s.manifest.finish(status.clone(), wall, s.sim.steps, s.sim.time);
    let manifest_written = s.folder.write_manifest(&s.manifest);
    if status == RunStatus::Completed {
        remove_checkpoint(s.folder.root());
    }

    // Drawn from the CSV files just written, whatever the status: a stopped run is worth a look too.
    if summaries.is_ok() && s.scene.output.probe_csv && !s.scene.probes.is_empty() {
        // The folder the manifest recorded when the run started (kept by a resumed run).
        let experiment = args
            .experiment
            .clone()
            .or_else(|| s.manifest.experiment.as_ref().map(PathBuf::from))
            .or_else(|| experiment_for(None, &s.scene, &s.scenario_path));
        plot_after_run(s.folder.root(), experiment.as_deref());
    }
    let mut outputs = vec![("run folder", s.folder.root().to_path_buf()), ("manifest", s.folder.manifest_path())];
    outputs.extend(s.probes.files().into_iter().map(|p| ("probe", p)));
    outputs.extend(s.vtk.collection_path().map(|p| ("paraview", p.to_path_buf())));
    let report = RunReport {
        status: status.clone(),
        wall_s: wall,
        steps: s.sim.steps,
        time: s.sim.time,
        end,
        particles: particle_count,
        interactions: s.sim.interactions,
        outputs,
    };
    print!("{}", summary_of_run(&report));
    if let Err(e) = last_frame {
        eprintln!("error: writing the last VTK frame: {e}");
    }
    match checkpointed {
        Some(Ok(())) => {
            eprintln!("checkpoint written: go on with `sphwave run --resume {}`", s.folder.root().display())
        }
        Some(Err(e)) => eprintln!("error: writing the checkpoint: {e}"),
        None => {}
    }
    if let Err(e) = summaries {
        eprintln!("error: writing the probe files: {e}");
        return Exit::RunFailed;
    }
    if let Err(e) = manifest_written {
        eprintln!("error: {e}");
        return Exit::RunFailed;
    }
    if let (Some(f), Some(written)) = (failure.as_deref(), failure_report) {
        eprint!("{}", failure_text(f));
        match written {
            Ok(path) => eprintln!("       the report is in {}", path.display()),
            Err(e) => eprintln!("error: writing the failure report: {e}"),
        }
        eprintln!(
            "       everything written until then is in {}, with a last VTK frame of this state",
            s.folder.root().display()
        );
        return Exit::Unstable;
    }
    match status {
        RunStatus::Completed => Exit::Success,
        RunStatus::Interrupted => Exit::Interrupted,
        RunStatus::Failed(why) => {
            eprintln!("error: the run failed: {why}");
            eprintln!("       everything written until then is in {}", s.folder.root().display());
            Exit::RunFailed
        }
        RunStatus::Running => Exit::Internal,
    }
}

/// What a run records around each step: a VTK frame before it (at the output times), the
/// probes and the health log after it (the failing state too), the monitor's warnings, a
/// checkpoint every `every` of wall time, the progress line.
struct Recorder<'a> {
    s: &'a mut Session,
    progress: &'a mut Progress,
    stop: &'a AtomicBool,
    every: Option<Duration>,
    last_checkpoint: Instant,
    started: Instant,
    end: f64,
}

impl RunHooks for Recorder<'_> {
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>) {
        (&mut self.s.sim, Some(&mut self.s.health))
    }

    fn before_step(&mut self) -> Result<(), String> {
        self.s.vtk.write_frame(&self.s.sim).map_err(|e| format!("writing VTK output: {e}"))
    }

    fn stop_requested(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    fn after_step(&mut self) -> Result<(), String> {
        self.s.probes.sample(&self.s.sim.view()).map_err(|e| format!("writing probes: {e}"))?;
        if let (Some(log), Some(r)) = (self.s.health_log.as_mut(), self.s.health.last_record()) {
            let row =
                [r.time_s, r.step as f64, r.dt_s, r.density_error, r.energy_drift, r.crossed as f64, r.outside as f64];
            log.row(&row).map_err(|e| format!("writing health.csv: {e}"))?;
        }
        Ok(())
    }

    fn warned(&mut self, warnings: Vec<Warning>) {
        for w in warnings {
            let line = format!("t = {:.6} s: {}: {}", w.time_s, w.monitor.name(), w.message);
            self.progress.note(&format!("warning: {line}"));
            self.s.manifest.run.warnings.push(line);
        }
    }

    fn continuing(&mut self) -> Result<(), String> {
        if self.every.is_some_and(|e| self.last_checkpoint.elapsed() >= e) {
            let wall = self.s.wall_before + self.started.elapsed().as_secs_f64();
            write_checkpoint(self.s, wall, self.end).map_err(|e| format!("writing the checkpoint: {e}"))?;
            self.last_checkpoint = Instant::now();
        }
        let sim = &self.s.sim;
        self.progress.update(sim.time, sim.steps, sim.dt, sim.dt_limit);
        Ok(())
    }
}

/// `failure.txt` (as printed) and `failure.json` in the run folder; the text file's path.
fn write_failure(root: &std::path::Path, f: &Failure) -> Result<std::path::PathBuf, String> {
    let text = root.join("failure.txt");
    write_atomically(&text, failure_text(f).as_bytes()).map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(f).map_err(|e| e.to_string())?;
    write_atomically(&root.join("failure.json"), json.as_bytes()).map_err(|e| e.to_string())?;
    Ok(text)
}

fn parse_time(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let split = t.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(t.len());
    let value: f64 = t[..split].trim().parse().map_err(|_| format!("`{text}` is not a time such as `0.5s`"))?;
    let unit = t[split..].trim();
    if unit.is_empty() {
        return Err(format!("`{text}` needs a unit, e.g. `{text}s`"));
    }
    match parse_unit(unit) {
        Ok((f, d)) if d == Dim::TIME => Ok(value * f),
        _ => Err(format!("`{text}` is not a time such as `0.5s` or `300ms`")),
    }
}
