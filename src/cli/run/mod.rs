//! `sphwave run FILE`: check, then record the run (`crate::recording`: fill, load the plugins,
//! step to the end time, write the run folder: scenario copy, manifest, probe CSVs, VTK frames,
//! probe plots); `sphwave run --resume RUN_DIR` goes on from the run's checkpoint. Here: the
//! flags, Ctrl-C, the progress bar, and what is printed at the end with its exit code.

mod summary;

use crate::cli::args::RunArgs;
use crate::cli::load::{exit_for, load};
use crate::cli::plot::print_report;
use crate::cli::progress::Progress;
use crate::cli::setup::set_threads;
use crate::cli::summary::print_summary;
use crate::cli::Exit;
use crate::health::failure_text;
use crate::output::RunStatus;
use crate::recording::{self, record, FreshRun, OpenError, RecordedRun, Recording, Watch};
use crate::solver::StepLimit;
use crate::units::{parse_unit, Dim};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;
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
    let opened = match (&args.resume, &args.file) {
        (Some(dir), _) => {
            if !args.changes.set.is_empty() || args.changes.variant.is_some() {
                eprintln!("error: a resumed run keeps its scenario and changes: drop --set and --variant");
                return Exit::Usage;
            }
            open_resumed(dir)
        }
        (None, Some(file)) => open_fresh(args, file),
        (None, None) => {
            eprintln!("error: name a scenario file, or --resume RUN_DIR");
            return Exit::Usage;
        }
    };
    match opened {
        Ok(mut r) => finish(&mut r, args, until, every),
        Err(exit) => exit,
    }
}

/// The scenario checked (its diagnostics and summary printed), then its run folder and
/// simulation.
fn open_fresh(args: &RunArgs, file: &Path) -> Result<RecordedRun, Exit> {
    let scenario = crate::cli::args::ScenarioArgs { file: file.to_path_buf(), changes: args.changes.clone() };
    let loaded = load(&scenario)?;
    print_summary(&loaded.scene, &loaded.layout, &loaded.source.name);
    let changes = args.changes.to_changes();
    let request = FreshRun {
        file,
        changes: &changes,
        out: args.out.clone(),
        force: args.force,
        experiment: args.experiment.as_deref(),
    };
    recording::fresh(&request, loaded).map_err(opening_failed)
}

fn open_resumed(dir: &Path) -> Result<RecordedRun, Exit> {
    let run = recording::resumed(dir).map_err(opening_failed)?;
    if let Some(r) = &run.resumed {
        r.warnings.iter().for_each(|w| eprint!("{w}"));
        eprintln!(
            "resume    {} from t = {:.6} s (step {}), checkpoint written after {:.1} s of wall time",
            dir.display(),
            r.time_s,
            r.steps,
            r.wall_s
        );
    }
    Ok(run)
}

/// A run that did not start: its reason printed, and its exit status (a plugin or the first
/// evaluation failing is a failed run, exit 4; the rest is the user's to fix, exit 1 or 2).
fn opening_failed(e: OpenError) -> Exit {
    match &e {
        OpenError::Scenario(load) => {
            eprint!("{}", load.report(true));
            return exit_for(load);
        }
        _ => eprintln!("error: {e}"),
    }
    match e {
        OpenError::Start(_) => Exit::RunFailed,
        _ => Exit::Usage,
    }
}

impl Watch for Progress {
    fn note(&mut self, line: &str) {
        Progress::note(self, line);
    }

    fn update(&mut self, time: f64, steps: u64, dt: f64, limit: StepLimit) {
        Progress::update(self, time, steps, dt, limit);
    }
}

/// Record the run to its end (or `until`), with Ctrl-C stopping it cleanly, then report what
/// it left and how it ended.
fn finish(r: &mut RecordedRun, args: &RunArgs, until: Option<f64>, every: Option<Duration>) -> Exit {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    // Without a handler (e.g. one already installed in this process) Ctrl-C simply kills.
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    let mut progress = Progress::new(r.end(until), r.particle_count());
    let how = Recording { until, every, stop: &stop, experiment: args.experiment.clone() };
    let done = record(r, &how, &mut progress);
    progress.finish();
    if let Err(e) = &done.health_log {
        eprintln!("error: writing health.csv: {e}");
    }
    if let Some(plots) = &done.plots {
        if let Some(e) = &plots.experiment_error {
            eprintln!("warning: plots drawn without the experiment: {e}");
        }
        match &plots.drawn {
            Ok(report) => print_report(report, plots.experiment.as_ref()),
            Err(e) => eprintln!("warning: no plots: {e}"),
        }
    }
    let report = RunReport {
        status: done.status.clone(),
        wall_s: done.wall_s,
        steps: r.sim.steps,
        time: r.sim.time,
        end: done.end,
        particles: done.particles,
        interactions: r.sim.interactions,
        outputs: done.outputs.clone(),
    };
    print!("{}", summary_of_run(&report));
    if let Err(e) = &done.last_frame {
        eprintln!("error: writing the last VTK frame: {e}");
    }
    match &done.checkpoint {
        Some(Ok(())) => {
            eprintln!("checkpoint written: go on with `sphwave run --resume {}`", r.folder.root().display())
        }
        Some(Err(e)) => eprintln!("error: writing the checkpoint: {e}"),
        None => {}
    }
    if let Err(e) = &done.probes {
        eprintln!("error: writing the probe files: {e}");
        return Exit::RunFailed;
    }
    if let Err(e) = &done.manifest {
        eprintln!("error: {e}");
        return Exit::RunFailed;
    }
    if let (Some(f), Some(written)) = (done.failure.as_deref(), &done.failure_report) {
        eprint!("{}", failure_text(f));
        match written {
            Ok(path) => eprintln!("       the report is in {}", path.display()),
            Err(e) => eprintln!("error: writing the failure report: {e}"),
        }
        eprintln!(
            "       everything written until then is in {}, with a last VTK frame of this state",
            r.folder.root().display()
        );
        return Exit::Unstable;
    }
    match done.status {
        RunStatus::Completed => Exit::Success,
        RunStatus::Interrupted => Exit::Interrupted,
        RunStatus::Failed(why) => {
            eprintln!("error: the run failed: {why}");
            eprintln!("       everything written until then is in {}", r.folder.root().display());
            Exit::RunFailed
        }
        RunStatus::Running => Exit::Internal,
    }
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
