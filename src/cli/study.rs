//! `sphwave study FILE`: the scenario's variants (the seed's cases), each run by a child
//! `sphwave run --variant V` into `<out>/<V>/`, up to `--jobs` at a time; a variant whose run
//! folder holds a completed run of the same scenario bytes and changes is kept, not run again
//! (so a study interrupted or extended resumes). Then every completed run is scored against the
//! experiment (`study_report`).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use super::args::{ScenarioArgs, ScenarioChanges, StudyArgs};
use super::load::load;
use super::study_report::{write_report, VariantRun};
use super::Exit;
use crate::output::hash::fnv1a64_hex;
use crate::output::plots::Experiment;
use crate::output::{csv, log_file, write_atomically, Manifest, RunStatus};

pub fn study(args: &StudyArgs) -> Exit {
    let changes = ScenarioChanges { set: args.set.clone(), variant: None };
    let loaded = match load(&ScenarioArgs { file: args.file.clone(), changes }) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    let declared: Vec<String> = loaded.scene.variants.iter().map(|v| v.name.clone()).collect();
    if declared.is_empty() {
        eprintln!("error: {} declares no variants (`variant NAME {{ ... }}`): a study runs them", args.file.display());
        return Exit::Usage;
    }
    let chosen: Vec<String> = if args.only.is_empty() { declared.clone() } else { args.only.clone() };
    if let Some(unknown) = chosen.iter().find(|v| !declared.contains(v)) {
        eprintln!("error: no variant `{unknown}` in {}; it declares {}", args.file.display(), declared.join(", "));
        return Exit::Usage;
    }
    let stem = args.file.file_stem().map_or("scenario".into(), |s| s.to_string_lossy().into_owned());
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("runs").join(format!("{stem}-study")));
    if let Err(e) = csv::create_dir(&out) {
        eprintln!("error: cannot create {}: {e}", out.display());
        return Exit::Usage;
    }
    let hash = fnv1a64_hex(&loaded.bytes);
    let pending: Vec<&String> =
        chosen.iter().filter(|v| args.rerun || !completed(&out, v, &request(&hash, v, &args.set))).collect();
    for kept in chosen.iter().filter(|v| !pending.contains(v)) {
        eprintln!("study     {kept}: completed before, kept ({})", out.join(kept.as_str()).display());
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = (args.jobs as usize).clamp(1, pending.len().max(1));
    let threads = (cores / jobs).max(1);
    let mut failed = Vec::new();
    for batch in pending.chunks(jobs) {
        let children: Vec<_> = batch
            .iter()
            .map(|v| {
                let asked =
                    write_atomically(&out.join(format!("{v}.request")), request(&hash, v, &args.set).as_bytes());
                (v.as_str(), asked.map_err(|e| e.to_string()).and_then(|()| start_run(args, v, &out, threads)))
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
    let runs: Vec<VariantRun> = chosen
        .iter()
        .map(|v| VariantRun::read(v, &out.join(v.as_str()), force_probe.map(|p| p.name.as_str())))
        .collect();
    match write_report(&out, &args.file, &runs, experiment.as_ref(), args.report.as_deref()) {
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

/// What a variant's run was asked for: the scenario bytes (by hash), the variant, the sets.
/// Written beside its folder when it starts; a completed run counts only for the same request.
fn request(hash: &str, variant: &str, sets: &[String]) -> String {
    format!("scenario fnv1a64 {hash}\nvariant {variant}\nset {}\n", sets.join(" "))
}

/// Whether `out/<variant>/` holds a completed run of exactly this request.
fn completed(out: &Path, variant: &str, request: &str) -> bool {
    let asked = std::fs::read_to_string(out.join(format!("{variant}.request")));
    let Ok(text) = std::fs::read_to_string(out.join(variant).join("manifest.json")) else { return false };
    let Ok(m) = Manifest::from_json(&text) else { return false };
    asked.is_ok_and(|a| a == request) && m.run.status == RunStatus::Completed
}

fn start_run(args: &StudyArgs, variant: &str, out: &Path, threads: usize) -> Result<std::process::Child, String> {
    let exe = super::this_executable::this_executable().map_err(|e| e.to_string())?;
    // The child's output goes to a file, not a pipe: a pipe nobody reads while another child is
    // waited for would fill and stall it.
    let log = log_file(&out.join(format!("{variant}.log"))).map_err(|e| e.to_string())?;
    let log_err = log.try_clone().map_err(|e| e.to_string())?;
    eprintln!("study     {variant}: running on {threads} thread(s), log in {variant}.log ...");
    let mut command = Command::new(exe);
    command.arg("run").arg(&args.file).args(["--variant", variant]);
    for s in &args.set {
        command.args(["--set", s]);
    }
    command
        .arg("--out")
        .arg(out.join(variant))
        .arg("--force")
        .args(["--threads", &threads.to_string()])
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(log_err)
        .spawn()
        .map_err(|e| e.to_string())
}
