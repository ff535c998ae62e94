//! A study: the scenario's variants (the seed's cases), or the points of a
//! `--grid` at each `--case` (`plan.rs`), each run by a child `sphwave run` into `<out>/<name>/`, up to
//! `--jobs` at a time; a run whose folder holds a completed run of the same scenario bytes and
//! changes is kept, not run again (so a study interrupted or extended resumes). Then every
//! completed run is scored against the experiment and its cost set against its accuracy
//! (`report.rs`).

pub mod convergence;
pub mod cost_accuracy;
pub mod fronts;
pub mod report;

use std::path::{Path, PathBuf};

use crate::output::hash::fnv1a64_hex;
use crate::runs::plan::{case_runs, variant_runs, Case, GridAxis, PlannedRun};
use crate::runs::runner::{load_base, Runner, RunsRequest};
use crate::study::report::{write_report, ReportRequest, VariantRun};
use crate::validation::experiment::Experiment;
use crate::validation::reference_scores::ReferenceScore;
use crate::{LabError, Log};
use sphwave_frontend::Loaded;

/// A study as asked.
pub struct StudyRequest {
    pub runs: RunsRequest,
    /// Declared variants to run (empty: all of them).
    pub only: Vec<String>,
    /// `NAME=V1,V2,...` axes of a grid, instead of the variants.
    pub grid: Vec<String>,
    /// `NAME: A=V1 B=V2` named sets of values, each run at every grid point.
    pub cases: Vec<String>,
    /// Scores of other codes to set beside ours (a CSV).
    pub reference: Option<PathBuf>,
    /// Earlier studies whose same runs are taken over instead of made again.
    pub reuse: Vec<PathBuf>,
    /// Only report on the runs already made.
    pub no_run: bool,
    /// The measured data (default: the scenario's `output.experiment`).
    pub experiment: Option<PathBuf>,
}

/// What a study made: its report (also written into its folder) and the runs that failed.
pub struct StudyOutcome {
    pub report: String,
    pub failed: Vec<String>,
}

pub fn study(args: &StudyRequest, log: Log) -> Result<StudyOutcome, LabError> {
    let r = &args.runs;
    let loaded = load_base(&r.file, &r.set, log)?;
    let planned = plan(args, &loaded).map_err(LabError::Request)?;
    let out = &r.out;
    let runner = Runner {
        runs: r,
        hash: fnv1a64_hex(&loaded.bytes),
        reuse: &args.reuse,
        extra: Vec::new(),
        failures_are_results: false,
        label: "study",
        log,
    };
    let parameters = runner.prepare(&planned)?;
    let failed = if args.no_run { Vec::new() } else { runner.run(&planned, &parameters) };

    let dir = args.experiment.clone().or_else(|| {
        let scenario_dir = r.file.parent().unwrap_or(Path::new(""));
        loaded.scene.output.experiment.as_ref().map(|p| scenario_dir.join(p))
    });
    let experiment = match dir.as_deref().map(Experiment::load) {
        Some(Ok(e)) => Some(e),
        Some(Err(e)) => {
            log(&format!("warning: the experiment cannot be read ({e}): runs are reported unscored"));
            None
        }
        None => None,
    };
    let force_probe =
        loaded.scene.probes.iter().find(|p| matches!(p.kind, sphwave_frontend::scene::ProbeKind::Force { .. }));
    let runs: Vec<VariantRun> =
        planned.iter().map(|r| VariantRun::read(r, &out.join(&r.name), force_probe.map(|p| p.name.as_str()))).collect();
    let references = args
        .reference
        .as_deref()
        .map(ReferenceScore::read_all)
        .transpose()
        .map_err(|e| LabError::Request(e.to_string()))?
        .unwrap_or_default();
    let report = ReportRequest { scenario: &r.file, experiment: experiment.as_ref(), references: &references };
    let text = write_report(out, &runs, &report, r.report.as_deref()).map_err(|e| LabError::Files(e.to_string()))?;
    Ok(StudyOutcome { report: text, failed })
}

/// The declared variants (all, or `--only`), or the `--grid` points at each `--case`.
fn plan(args: &StudyRequest, loaded: &Loaded) -> Result<Vec<PlannedRun>, String> {
    let file = args.runs.file.display();
    if !args.grid.is_empty() || !args.cases.is_empty() {
        if !args.only.is_empty() {
            return Err(
                "`--only` picks declared variants; a `--grid` or `--case` study runs its own points instead".into()
            );
        }
        let axes = args.grid.iter().map(|g| GridAxis::parse(g)).collect::<Result<Vec<_>, _>>()?;
        let cases = args.cases.iter().map(|c| Case::parse(c)).collect::<Result<Vec<_>, _>>()?;
        return case_runs(&cases, &axes, &args.runs.set);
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
    Ok(variant_runs(&chosen, &args.runs.set))
}
