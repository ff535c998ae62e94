//! `sphwave study FILE`: the scenario's variants (the seed's cases), or the points of a
//! `--grid` (`plan.rs`), each run by a child `sphwave run` into `<out>/<name>/`, up to
//! `--jobs` at a time; a run whose folder holds a completed run of the same scenario bytes and
//! changes is kept, not run again (so a study interrupted or extended resumes). Then every
//! completed run is scored against the experiment and its cost set against its accuracy
//! (`report.rs`).

pub(super) mod cost_accuracy;
pub(super) mod plan;
pub(super) mod report;
pub(super) mod reuse;
pub(super) mod runner;

use std::path::Path;

use crate::cli::args::{ScenarioArgs, ScenarioChanges, StudyArgs};
use crate::cli::load::{load, Loaded};
use crate::cli::study::plan::{grid_runs, variant_runs, GridAxis, PlannedRun};
use crate::cli::study::report::{write_report, ReportRequest, VariantRun};
use crate::cli::study::runner::{default_out, Runner};
use crate::cli::Exit;
use crate::output::hash::fnv1a64_hex;
use crate::output::plots::Experiment;
use crate::validation::reference_scores::ReferenceScore;

pub fn study(args: &StudyArgs) -> Exit {
    let changes = ScenarioChanges { set: args.set.clone(), variant: None, no_step_limit: false };
    let loaded = match load(&ScenarioArgs { file: args.file.clone(), changes }) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    let planned = match plan(args, &loaded) {
        Ok(p) => p,
        Err(message) => {
            eprintln!("error: {message}");
            return Exit::Usage;
        }
    };
    let out = args.out.clone().unwrap_or_else(|| default_out(&args.file, "study"));
    let runner = Runner {
        file: &args.file,
        out: &out,
        hash: fnv1a64_hex(&loaded.bytes),
        jobs: args.jobs,
        rerun: args.rerun,
        reuse: &args.reuse,
        extra: Vec::new(),
        failures_are_results: false,
        label: "study",
    };
    let parameters = match runner.prepare(&planned) {
        Ok(p) => p,
        Err(exit) => return exit,
    };
    let failed = if args.no_run { Vec::new() } else { runner.run(&planned, &parameters) };

    let dir = args.experiment.clone().or_else(|| {
        let scenario_dir = args.file.parent().unwrap_or(Path::new(""));
        loaded.scene.output.experiment.as_ref().map(|p| scenario_dir.join(p))
    });
    let experiment = match dir.as_deref().map(Experiment::load) {
        Some(Ok(e)) => Some(e),
        Some(Err(e)) => {
            eprintln!("warning: the experiment cannot be read ({e}): runs are reported unscored");
            None
        }
        None => None,
    };
    let force_probe = loaded.scene.probes.iter().find(|p| matches!(p.kind, crate::scene::ProbeKind::Force { .. }));
    let runs: Vec<VariantRun> =
        planned.iter().map(|r| VariantRun::read(r, &out.join(&r.name), force_probe.map(|p| p.name.as_str()))).collect();
    let references = match args.reference.as_deref().map(ReferenceScore::read_all).transpose() {
        Ok(r) => r.unwrap_or_default(),
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };
    let report = ReportRequest { scenario: &args.file, experiment: experiment.as_ref(), references: &references };
    match write_report(&out, &runs, &report, args.report.as_deref()) {
        Ok(text) => print!("{text}"),
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::RunFailed;
        }
    }
    if failed.is_empty() {
        Exit::Success
    } else {
        eprintln!("error: {} variant(s) failed: {}", failed.len(), failed.join(", "));
        Exit::RunFailed
    }
}

/// The declared variants (all, or `--only`), or the `--grid` points.
fn plan(args: &StudyArgs, loaded: &Loaded) -> Result<Vec<PlannedRun>, String> {
    let file = args.file.display();
    if !args.grid.is_empty() {
        if !args.only.is_empty() {
            return Err("`--only` picks declared variants; a `--grid` study runs its grid points instead".into());
        }
        let axes = args.grid.iter().map(|g| GridAxis::parse(g)).collect::<Result<Vec<_>, _>>()?;
        return grid_runs(&axes, &args.set);
    }
    let declared: Vec<String> = loaded.scene.variants.iter().map(|v| v.name.clone()).collect();
    if declared.is_empty() {
        return Err(format!(
            "{file} declares no variants (`variant NAME {{ ... }}`): a study runs them, or the points of `--grid`"
        ));
    }
    let chosen: Vec<String> = if args.only.is_empty() { declared.clone() } else { args.only.clone() };
    if let Some(unknown) = chosen.iter().find(|v| !declared.contains(v)) {
        return Err(format!("no variant `{unknown}` in {file}; it declares {}", declared.join(", ")));
    }
    Ok(variant_runs(&chosen, &args.set))
}
