//! `sphwave study FILE`: the scenario's variants (the seed's cases), or the points of a
//! `--grid` (`study_plan`), each run by a child `sphwave run` into `<out>/<name>/`, up to
//! `--jobs` at a time; a run whose folder holds a completed run of the same scenario bytes and
//! changes is kept, not run again (so a study interrupted or extended resumes). Then every
//! completed run is scored against the experiment and its cost set against its accuracy
//! (`study_report`).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use super::args::{ScenarioArgs, ScenarioChanges, StudyArgs};
use super::load::{load, load_showing, Loaded};
use super::study_plan::{grid_runs, variant_runs, GridAxis, PlannedRun};
use super::study_report::{write_report, ReportRequest, VariantRun};
use super::study_reuse::{copy_run, find_same_run};
use super::Exit;
use crate::output::hash::fnv1a64_hex;
use crate::output::plots::Experiment;
use crate::output::{csv, log_file, param_record, write_atomically, Manifest, RunStatus};
use crate::validation::reference_scores::ReferenceScore;

pub fn study(args: &StudyArgs) -> Exit {
    let changes = ScenarioChanges { set: args.set.clone(), variant: None };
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
    // Every run is checked before anything runs: a grid value out of range stops the study
    // now, not after hours of the runs before it. What each run's parameters are is kept, to
    // find the same run in another study (`--reuse`).
    let mut parameters = Vec::new();
    for run in &planned {
        let changes = ScenarioChanges { set: run.sets.clone(), variant: run.variant.clone() };
        match load_showing(&ScenarioArgs { file: args.file.clone(), changes }, false) {
            Ok(l) => parameters.push(l.scene.params.iter().map(param_record).collect::<Vec<_>>()),
            Err(exit) => {
                eprintln!("error: {} is not a valid scene", run.name);
                return exit;
            }
        }
    }
    let stem = args.file.file_stem().map_or("scenario".into(), |s| s.to_string_lossy().into_owned());
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("runs").join(format!("{stem}-study")));
    if let Err(e) = csv::create_dir(&out) {
        eprintln!("error: cannot create {}: {e}", out.display());
        return Exit::Usage;
    }
    let hash = fnv1a64_hex(&loaded.bytes);
    let mut pending: Vec<&PlannedRun> =
        planned.iter().filter(|r| args.rerun || !completed(&out, &r.name, &request(&hash, r))).collect();
    for kept in planned.iter().filter(|r| !pending.contains(r)) {
        eprintln!("study     {}: completed before, kept ({})", kept.name, out.join(&kept.name).display());
    }
    if !args.rerun && !args.reuse.is_empty() {
        let mut still = Vec::new();
        for run in pending {
            let index = planned.iter().position(|p| p == run).unwrap_or(0);
            match take_over(&out, run, &hash, &parameters[index], &args.reuse) {
                Ok(Some(from)) => {
                    eprintln!("study     {}: the same run was made in {}, taken over", run.name, from.display())
                }
                Ok(None) => still.push(run),
                Err(e) => {
                    eprintln!("study     {}: cannot take over an earlier run ({e}); running it", run.name);
                    still.push(run);
                }
            }
        }
        pending = still;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = (args.jobs as usize).clamp(1, pending.len().max(1));
    let threads = (cores / jobs).max(1);
    let mut failed = Vec::new();
    for batch in pending.chunks(jobs) {
        let children: Vec<_> = batch
            .iter()
            .map(|r| {
                let asked = write_atomically(&out.join(format!("{}.request", r.name)), request(&hash, r).as_bytes());
                (r.name.as_str(), asked.map_err(|e| e.to_string()).and_then(|()| start_run(args, r, &out, threads)))
            })
            .collect();
        for (variant, child) in children {
            match child.and_then(|mut c| c.wait().map_err(|e| e.to_string())) {
                Ok(status) => {
                    if status.success() {
                        eprintln!("study     {variant}: completed ({})", out.join(variant).display());
                    } else {
                        eprintln!("study     {variant}: failed ({status}); see {variant}.log");
                        failed.push(variant.to_string());
                    }
                }
                Err(e) => {
                    eprintln!("study     {variant}: cannot run: {e}");
                    failed.push(variant.to_string());
                }
            }
        }
    }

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

/// What a run was asked for: the scenario bytes (by hash), the variant (`-` for a grid point),
/// the sets. Written beside its folder when it starts; a completed run counts only for the same
/// request.
fn request(hash: &str, run: &PlannedRun) -> String {
    format!("scenario fnv1a64 {hash}\nvariant {}\nset {}\n", run.variant.as_deref().unwrap_or("-"), run.sets.join(" "))
}

/// Copy the same run from one of the `--reuse` folders into `out/<name>/` and record its request
/// and origin; the folder it came from, or `None` if there is no such run.
fn take_over(
    out: &Path,
    run: &PlannedRun,
    hash: &str,
    parameters: &[crate::output::ParamRecord],
    from: &[PathBuf],
) -> Result<Option<PathBuf>, String> {
    let Some(source) = find_same_run(from, hash, parameters) else { return Ok(None) };
    let target = out.join(&run.name);
    let same_folder = |a: &Path, b: &Path| matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y);
    if same_folder(&source, &target) {
        return Ok(None);
    }
    if target.exists() {
        // Not a completed run of this request (that one would have been kept): it would be
        // replaced by the run just the same.
        std::fs::remove_dir_all(&target).map_err(|e| format!("cannot clear {}: {e}", target.display()))?;
    }
    copy_run(&source, &target).map_err(|e| format!("cannot copy {}: {e}", source.display()))?;
    write_atomically(&out.join(format!("{}.reused", run.name)), format!("{}\n", source.display()).as_bytes())
        .and_then(|()| write_atomically(&out.join(format!("{}.request", run.name)), request(hash, run).as_bytes()))
        .map_err(|e| e.to_string())?;
    Ok(Some(source))
}

/// Whether `out/<variant>/` holds a completed run of exactly this request.
fn completed(out: &Path, variant: &str, request: &str) -> bool {
    let asked = std::fs::read_to_string(out.join(format!("{variant}.request")));
    let Ok(text) = std::fs::read_to_string(out.join(variant).join("manifest.json")) else { return false };
    let Ok(m) = Manifest::from_json(&text) else { return false };
    asked.is_ok_and(|a| a == request) && m.run.status == RunStatus::Completed
}

fn start_run(args: &StudyArgs, run: &PlannedRun, out: &Path, threads: usize) -> Result<std::process::Child, String> {
    let name = run.name.as_str();
    let exe = super::this_executable::this_executable().map_err(|e| e.to_string())?;
    // The child's output goes to a file, not a pipe: a pipe nobody reads while another child is
    // waited for would fill and stall it.
    let log = log_file(&out.join(format!("{name}.log"))).map_err(|e| e.to_string())?;
    let log_err = log.try_clone().map_err(|e| e.to_string())?;
    eprintln!("study     {name}: running on {threads} thread(s), log in {name}.log ...");
    let mut command = Command::new(exe);
    command.arg("run").arg(&args.file);
    if let Some(v) = &run.variant {
        command.args(["--variant", v]);
    }
    for s in &run.sets {
        command.args(["--set", s]);
    }
    command
        .arg("--out")
        .arg(out.join(name))
        .arg("--force")
        .args(["--threads", &threads.to_string()])
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(log_err)
        .spawn()
        .map_err(|e| e.to_string())
}
