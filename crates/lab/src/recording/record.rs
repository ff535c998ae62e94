//! Stepping a recorded run to its end through the one run loop (`session::drive`), with what a
//! run records around each step, then what it leaves when it ends however it ends: a checkpoint
//! when stopped, a last VTK frame of a stopped or failed state, the failure report, the probes'
//! derived files, the manifest with the status, and the probe plots. Every result comes back for
//! the caller to report; none is printed here.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use super::checkpoint::{remove_checkpoint, write_checkpoint};
use super::experiment_for;
use super::open::RecordedRun;
use crate::output::plots::{plot_run, PlotReport};
use crate::output::{write_atomically, RunStatus};
use crate::validation::experiment::Experiment;
use sphwave_core::health::{failure_text, Failure, HealthMonitor, Warning};
use sphwave_core::session::{drive, End, RunEnd, RunHooks};
use sphwave_core::solver::{Simulation, StepLimit};

/// Who watches a run step: a progress bar, a log, or nobody.
pub trait Watch {
    /// A line worth showing now (a health warning).
    fn note(&mut self, line: &str);
    /// After every step that goes on.
    fn update(&mut self, time: f64, steps: u64, dt: f64, limit: StepLimit);
}

/// How a run is recorded.
pub struct Recording<'a> {
    /// Stop at this time instead of the scenario's end [s].
    pub until: Option<f64>,
    /// Wall time between checkpoints; `None`: only when stopped.
    pub every: Option<Duration>,
    /// Set (by Ctrl-C) to stop the run cleanly after the current step.
    pub stop: &'a AtomicBool,
    /// The experiment to draw beside the probes, from the command line.
    pub experiment: Option<PathBuf>,
}

/// The plots drawn when a run ends, beside the experiment if it could be read.
pub struct AfterRunPlots {
    /// Why the experiment could not be read (the plots are drawn without it).
    pub experiment_error: Option<String>,
    pub experiment: Option<Experiment>,
    pub drawn: Result<PlotReport, String>,
}

/// What a recorded run came to, with the result of each thing written at its end.
pub struct Recorded {
    pub status: RunStatus,
    /// The health monitor's finding, when it stopped the run.
    pub failure: Option<Box<Failure>>,
    pub wall_s: f64,
    /// Where it was to stop [s].
    pub end: f64,
    pub particles: usize,
    /// A run stopped by Ctrl-C writes a checkpoint.
    pub checkpoint: Option<Result<(), String>>,
    /// A stopped or failed run writes a frame of its last state.
    pub last_frame: Result<(), String>,
    /// `failure.txt` and `failure.json`, when the monitor stopped it: the text file's path.
    pub failure_report: Option<Result<PathBuf, String>>,
    pub health_log: Result<(), String>,
    pub probes: Result<(), String>,
    pub manifest: Result<(), String>,
    /// Drawn when the scene writes probe CSVs.
    pub plots: Option<AfterRunPlots>,
    /// What the run wrote, by kind (`run folder`, `manifest`, `probe`, `paraview`).
    pub outputs: Vec<(&'static str, PathBuf)>,
}

/// Step `run` to its end (or `how.until`), checkpointing, then write what the run leaves.
pub fn record(run: &mut RecordedRun, how: &Recording, watch: &mut dyn Watch) -> Recorded {
    let mut failure: Option<Box<Failure>> = None;
    // A resumed run stops where the run it goes on with was to stop, unless told otherwise.
    let end = run.end(how.until);
    let particles = run.particle_count();
    let started = Instant::now();
    let mut recorder = Recorder {
        run: &mut *run,
        watch,
        stop: how.stop,
        every: how.every,
        last_checkpoint: Instant::now(),
        started,
        end,
    };
    let status = match drive(End::Time(end), &mut recorder) {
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
    let wall_s = run.wall_before + started.elapsed().as_secs_f64();
    // Stopped by Ctrl-C: a checkpoint of where it stood, so `--resume` goes on from here.
    let checkpoint = match status {
        RunStatus::Interrupted => Some(write_checkpoint(run, wall_s, end)),
        _ => None,
    };
    let last_frame = match status {
        RunStatus::Completed => Ok(()),
        _ => run.vtk.write_last_frame(&run.sim).map_err(|e| e.to_string()),
    };
    let failure_report = failure.as_deref().map(|f| write_failure(run.folder.root(), f));
    let health_log = run.health_log.as_mut().map_or(Ok(()), |log| log.flush().map_err(|e| e.to_string()));
    let summaries = run.probes.finish();
    if let Ok(p) = &summaries {
        run.manifest.probes = p.clone();
    }
    run.manifest.finish(status.clone(), wall_s, run.sim.steps, run.sim.time);
    let manifest = run.folder.write_manifest(&run.manifest).map_err(|e| e.to_string());
    if status == RunStatus::Completed {
        remove_checkpoint(run.folder.root());
    }
    // Drawn from the CSV files just written, whatever the status: a stopped run is worth a look too.
    let plots = (summaries.is_ok() && run.scene.output.probe_csv && !run.scene.probes.is_empty()).then(|| {
        // The folder the manifest recorded when the run started (kept by a resumed run).
        let experiment = how
            .experiment
            .clone()
            .or_else(|| run.manifest.experiment.as_ref().map(PathBuf::from))
            .or_else(|| experiment_for(None, &run.scene, &run.scenario_path));
        plots_after_run(run.folder.root(), experiment.as_deref())
    });
    let mut outputs = vec![("run folder", run.folder.root().to_path_buf()), ("manifest", run.folder.manifest_path())];
    outputs.extend(run.probes.files().into_iter().map(|p| ("probe", p)));
    outputs.extend(run.vtk.collection_path().map(|p| ("paraview", p.to_path_buf())));
    Recorded {
        status,
        failure,
        wall_s,
        end,
        particles,
        checkpoint,
        last_frame,
        failure_report,
        health_log,
        probes: summaries.map(|_| ()).map_err(|e| e.to_string()),
        manifest,
        plots,
        outputs,
    }
}

/// What a run records around each step: a VTK frame before it (at the output times), the
/// probes and the health log after it (the failing state too), the monitor's warnings, a
/// checkpoint every `every` of wall time, and the watcher's update.
struct Recorder<'a> {
    run: &'a mut RecordedRun,
    watch: &'a mut dyn Watch,
    stop: &'a AtomicBool,
    every: Option<Duration>,
    last_checkpoint: Instant,
    started: Instant,
    end: f64,
}

impl RunHooks for Recorder<'_> {
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>) {
        (&mut self.run.sim, Some(&mut self.run.health))
    }

    fn before_step(&mut self) -> Result<(), String> {
        self.run.vtk.write_frame(&self.run.sim).map_err(|e| format!("writing VTK output: {e}"))
    }

    fn stop_requested(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    fn after_step(&mut self) -> Result<(), String> {
        let run = &mut *self.run;
        run.probes.sample(&run.sim.view()).map_err(|e| format!("writing probes: {e}"))?;
        if let (Some(log), Some(r)) = (run.health_log.as_mut(), run.health.last_record()) {
            let bulk = run.health.bulk_density_error().unwrap_or(f64::NAN);
            let row = [
                r.time_s,
                r.step as f64,
                r.dt_s,
                r.density_error,
                bulk,
                r.energy_drift,
                r.crossed as f64,
                r.outside as f64,
            ];
            log.row(&row).map_err(|e| format!("writing health.csv: {e}"))?;
        }
        Ok(())
    }

    fn warned(&mut self, warnings: Vec<Warning>) {
        for w in warnings {
            let line = format!("t = {:.6} s: {}: {}", w.time_s, w.monitor.name(), w.message);
            self.watch.note(&format!("warning: {line}"));
            self.run.manifest.run.warnings.push(line);
        }
    }

    fn continuing(&mut self) -> Result<(), String> {
        if self.every.is_some_and(|e| self.last_checkpoint.elapsed() >= e) {
            let wall = self.run.wall_before + self.started.elapsed().as_secs_f64();
            write_checkpoint(self.run, wall, self.end).map_err(|e| format!("writing the checkpoint: {e}"))?;
            self.last_checkpoint = Instant::now();
        }
        let sim = &self.run.sim;
        self.watch.update(sim.time, sim.steps, sim.dt, sim.dt_limit);
        Ok(())
    }
}

/// `failure.txt` (as printed) and `failure.json` in the run folder; the text file's path.
fn write_failure(root: &Path, f: &Failure) -> Result<PathBuf, String> {
    let text = root.join("failure.txt");
    write_atomically(&text, failure_text(f).as_bytes()).map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(f).map_err(|e| e.to_string())?;
    write_atomically(&root.join("failure.json"), json.as_bytes()).map_err(|e| e.to_string())?;
    Ok(text)
}

/// The plots of a run that has just ended, beside the experiment in `dir` if it can be read.
fn plots_after_run(run_dir: &Path, dir: Option<&Path>) -> AfterRunPlots {
    let (experiment, experiment_error) = match dir.map(Experiment::load).transpose() {
        Ok(e) => (e, None),
        Err(e) => (None, Some(e.to_string())),
    };
    let drawn = plot_run(run_dir, experiment.as_ref()).map_err(|e| e.to_string());
    AfterRunPlots { experiment_error, experiment, drawn }
}
