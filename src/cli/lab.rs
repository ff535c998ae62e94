//! The laboratory's commands: `bench`, `scaling`, `study` and `stability` turned into the lab's
//! requests, their progress and reports printed, and their errors into exit codes.

use super::args::{BenchArgs, ScalingArgs, StabilityArgs, StudyArgs};
use super::load::{exit_for, load};
use super::setup::set_threads;
use super::Exit;
use crate::lab::bench::cost_share::{cost_share, ShareRequest};
use crate::lab::bench::{measure, BenchSteps};
use crate::lab::runs::runner::{default_out, RunsRequest};
use crate::lab::runs::this_executable::this_executable;
use crate::lab::scaling::{scaling as sweep_scaling, ChildError, ScalingRequest};
use crate::lab::stability::{stability as sweep_stability, StabilityRequest};
use crate::lab::study::{study as run_study, StudyRequest};
use crate::lab::LabError;
use std::path::Path;

/// Progress lines go to stderr, so stdout holds only the report.
fn log(line: &str) {
    eprintln!("{line}");
}

/// The error printed, and its exit status.
fn failed(e: LabError) -> Exit {
    let exit = match &e {
        LabError::Scenario(load) | LabError::PlannedRun { error: load, .. } => exit_for(load),
        LabError::Request(_) => Exit::Usage,
        LabError::Files(_) | LabError::Run(_) => Exit::RunFailed,
        LabError::Unstable(_) => Exit::Unstable,
        // A child that failed on the scenario or the command line is the same failure here.
        LabError::Bench { error, .. } => match error {
            ChildError::Failed { code: Some(1), .. } => Exit::ScenarioErrors,
            ChildError::Failed { code: Some(2), .. } => Exit::Usage,
            ChildError::Output(_) => Exit::Internal,
            _ => Exit::RunFailed,
        },
    };
    match e {
        // Its diagnostics are already whole messages.
        LabError::Scenario(load) => eprint!("{}", load.report(false)),
        LabError::Unstable(report) => eprint!("{report}"),
        other => eprintln!("error: {other}"),
    }
    exit
}

/// The running executable, for the lab's child runs.
fn executable() -> Result<std::path::PathBuf, Exit> {
    this_executable().map_err(|e| {
        eprintln!("error: cannot find this executable to start the runs: {e}");
        Exit::Internal
    })
}

pub fn bench(args: &BenchArgs) -> Exit {
    set_threads(args.threads);
    let loaded = match load(&args.scenario()) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    if args.share {
        let request = ShareRequest { steps: args.steps, warmup: args.warmup, rounds: args.rounds.into() };
        return match cost_share(&request, &loaded) {
            Ok(table) => {
                print!("{table}");
                Exit::Success
            }
            Err(e) => failed(e),
        };
    }
    let report = match measure(&loaded, BenchSteps { steps: args.steps, warmup: args.warmup }) {
        Ok(r) => r,
        Err(e) => return failed(e),
    };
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

pub fn scaling(args: &ScalingArgs) -> Exit {
    let exe = match executable() {
        Ok(e) => e,
        Err(exit) => return exit,
    };
    let request = ScalingRequest {
        exe,
        file: args.file.clone(),
        changes: args.changes.to_changes(),
        spacings: args.spacings.clone(),
        param: args.param.clone(),
        steps: args.steps,
        warmup: args.warmup,
        threads: args.threads,
        repeat: args.repeat,
        out: args.out.clone(),
    };
    let outcome = match sweep_scaling(&request, &log) {
        Ok(o) => o,
        Err(e) => return failed(e),
    };
    print!("{}", outcome.markdown);
    match outcome.files {
        Ok(files) => {
            files.iter().for_each(|f| println!("wrote     {}", f.display()));
            Exit::Success
        }
        Err(message) => {
            eprintln!("error: {message}");
            Exit::RunFailed
        }
    }
}

/// What a study and a sweep are both asked, from the flags both commands have; the folder
/// defaults to `runs/<stem>-<suffix>`.
fn runs_request(
    file: &Path,
    set: &[String],
    (out, suffix): (Option<&Path>, &str),
    (jobs, rerun): (u64, bool),
    report: Option<&Path>,
) -> Result<RunsRequest, Exit> {
    Ok(RunsRequest {
        exe: executable()?,
        file: file.to_path_buf(),
        set: set.to_vec(),
        out: out.map_or_else(|| default_out(file, suffix), Path::to_path_buf),
        jobs,
        rerun,
        report: report.map(Path::to_path_buf),
    })
}

pub fn study(args: &StudyArgs) -> Exit {
    let out = (args.out.as_deref(), "study");
    let runs = match runs_request(&args.file, &args.set, out, (args.jobs, args.rerun), args.report.as_deref()) {
        Ok(r) => r,
        Err(exit) => return exit,
    };
    let request = StudyRequest {
        runs,
        only: args.only.clone(),
        grid: args.grid.clone(),
        cases: args.cases.clone(),
        reference: args.reference.clone(),
        reuse: args.reuse.clone(),
        no_run: args.no_run,
        experiment: args.experiment.clone(),
    };
    match run_study(&request, &log) {
        Ok(outcome) => {
            print!("{}", outcome.report);
            if outcome.failed.is_empty() {
                Exit::Success
            } else {
                eprintln!("error: {} variant(s) failed: {}", outcome.failed.len(), outcome.failed.join(", "));
                Exit::RunFailed
            }
        }
        Err(e) => failed(e),
    }
}

pub fn stability(args: &StabilityArgs) -> Exit {
    let out = (args.out.as_deref(), "stability");
    let runs = match runs_request(&args.file, &args.set, out, (args.jobs, args.rerun), args.report.as_deref()) {
        Ok(r) => r,
        Err(exit) => return exit,
    };
    let request = StabilityRequest { runs, sweep: args.sweep.clone(), until: args.until.clone() };
    match sweep_stability(&request, &log) {
        Ok(report) => {
            print!("{report}");
            Exit::Success
        }
        Err(e) => failed(e),
    }
}
