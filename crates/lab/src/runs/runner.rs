//! Running a study's planned runs, each a child `sphwave run` into `<out>/<name>/`, up to
//! `jobs` at a time: what `study` and `stability` share. A run whose folder holds a finished
//! run of the same request (`<name>.request`: scenario hash, variant, sets, extra arguments) is
//! kept; with `reuse`, the same finished run of another study is taken over (`reuse.rs`).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::output::{log_file, param_record, write_atomically, Manifest, ParamRecord, RunStatus};
use crate::runs::plan::PlannedRun;
use crate::runs::reuse::{copy_run, find_same_run};
use crate::{LabError, Log};
use sphwave_frontend::{load_scenario, Changes, Loaded, Paths};

/// The scenario a study or a sweep varies, with the changes made to every run (its warnings
/// logged once here, not for each run).
pub fn load_base(file: &Path, set: &[String], log: Log) -> Result<Loaded, LabError> {
    let changes = Changes { set: set.to_vec(), variant: None, no_step_limit: false };
    let loaded = load_scenario(file, &changes, Paths::BesideFile).map_err(LabError::Scenario)?;
    loaded.warnings.iter().for_each(|w| log(w.trim_end()));
    Ok(loaded)
}

/// Where the runs of `file` go unless told: `runs/<file stem>-<suffix>`.
pub fn default_out(file: &Path, suffix: &str) -> PathBuf {
    let stem = file.file_stem().map_or("scenario".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from("runs").join(format!("{stem}-{suffix}"))
}

/// What every study or sweep of runs is asked: which executable makes the runs of which
/// scenario with which changes, into which folder, how many at a time, whether finished runs are
/// made again, and where the report is also written.
#[derive(Debug, Clone)]
pub struct RunsRequest {
    /// The `sphwave` executable that makes each run.
    pub exe: PathBuf,
    pub file: PathBuf,
    /// Changes made to every run.
    pub set: Vec<String>,
    pub out: PathBuf,
    pub jobs: u64,
    pub rerun: bool,
    /// Also write the report here.
    pub report: Option<PathBuf>,
}

pub struct Runner<'a> {
    pub runs: &'a RunsRequest,
    /// FNV-1a of the scenario's bytes.
    pub hash: String,
    pub reuse: &'a [PathBuf],
    /// More arguments for every `sphwave run` (`--until 0.6s`), part of the request.
    pub extra: Vec<String>,
    /// Whether a run the health monitor stopped is a result to keep (a stability study), not a
    /// run to make again (a validation study).
    pub failures_are_results: bool,
    /// What the log lines start with (`study`, `stability`).
    pub label: &'static str,
    pub log: Log<'a>,
}

impl Runner<'_> {
    /// Check every planned run as a scene before anything runs (a bad grid value stops the
    /// study now, not hours later), then create the study's folder; the parameters in force of
    /// each run.
    pub fn prepare(&self, planned: &[PlannedRun]) -> Result<Vec<Vec<ParamRecord>>, LabError> {
        let parameters = self.check_all(planned)?;
        crate::output::csv::create_dir(&self.runs.out)
            .map_err(|e| LabError::Files(format!("cannot create {}: {e}", self.runs.out.display())))?;
        Ok(parameters)
    }

    fn check_all(&self, planned: &[PlannedRun]) -> Result<Vec<Vec<ParamRecord>>, LabError> {
        planned
            .iter()
            .map(|run| {
                let changes = Changes { set: run.sets.clone(), variant: run.variant.clone(), no_step_limit: false };
                match load_scenario(&self.runs.file, &changes, Paths::BesideFile) {
                    Ok(l) => Ok(l.scene.params.iter().map(param_record).collect()),
                    Err(error) => Err(LabError::PlannedRun { name: run.name.clone(), error }),
                }
            })
            .collect()
    }

    /// Run what is not finished yet; the names of the runs that failed to finish.
    pub fn run(&self, planned: &[PlannedRun], parameters: &[Vec<ParamRecord>]) -> Vec<String> {
        let (label, log) = (self.label, self.log);
        let mut pending: Vec<usize> =
            (0..planned.len()).filter(|&i| self.runs.rerun || !self.finished(&planned[i])).collect();
        for kept in (0..planned.len()).filter(|i| !pending.contains(i)) {
            let name = &planned[kept].name;
            log(&format!("{label:<9} {name}: finished before, kept ({})", self.runs.out.join(name).display()));
        }
        if !self.runs.rerun && !self.reuse.is_empty() {
            pending.retain(|&i| match self.take_over(&planned[i], &parameters[i]) {
                Ok(Some(from)) => {
                    log(&format!(
                        "{label:<9} {}: the same run was made in {}, taken over",
                        planned[i].name,
                        from.display()
                    ));
                    false
                }
                Ok(None) => true,
                Err(e) => {
                    log(&format!("{label:<9} {}: cannot take over an earlier run ({e}); running it", planned[i].name));
                    true
                }
            });
        }
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let jobs = (self.runs.jobs as usize).clamp(1, pending.len().max(1));
        let threads = (cores / jobs).max(1);
        let mut failed = Vec::new();
        for batch in pending.chunks(jobs) {
            let children: Vec<_> = batch
                .iter()
                .map(|&i| {
                    let r = &planned[i];
                    let asked = write_atomically(&self.request_file(r), self.request(r).as_bytes());
                    (r.name.as_str(), asked.map_err(|e| e.to_string()).and_then(|()| self.start(r, threads)))
                })
                .collect();
            for (name, child) in children {
                match child.and_then(|mut c| c.wait().map_err(|e| e.to_string())) {
                    Ok(status) if status.success() => {
                        log(&format!("{label:<9} {name}: completed ({})", self.runs.out.join(name).display()))
                    }
                    Ok(status) => {
                        log(&format!("{label:<9} {name}: failed ({status}); see {name}.log"));
                        failed.push(name.to_string());
                    }
                    Err(e) => {
                        log(&format!("{label:<9} {name}: cannot run: {e}"));
                        failed.push(name.to_string());
                    }
                }
            }
        }
        failed
    }

    fn request_file(&self, run: &PlannedRun) -> PathBuf {
        self.runs.out.join(format!("{}.request", run.name))
    }

    /// What a run was asked for: the scenario bytes (by hash), the variant (`-` for a grid
    /// point), the sets, and any extra arguments. A finished run counts only for the same request.
    fn request(&self, run: &PlannedRun) -> String {
        let mut text = format!(
            "scenario fnv1a64 {}\nvariant {}\nset {}\n",
            self.hash,
            run.variant.as_deref().unwrap_or("-"),
            run.sets.join(" ")
        );
        if !self.extra.is_empty() {
            text.push_str(&format!("args {}\n", self.extra.join(" ")));
        }
        text
    }

    /// Whether `out/<name>/` holds a finished run of exactly this request.
    fn finished(&self, run: &PlannedRun) -> bool {
        let asked = std::fs::read_to_string(self.request_file(run));
        let Ok(text) = std::fs::read_to_string(self.runs.out.join(&run.name).join("manifest.json")) else {
            return false;
        };
        let Ok(m) = Manifest::from_json(&text) else { return false };
        let done = match m.run.status {
            RunStatus::Completed => true,
            RunStatus::Failed(_) => self.failures_are_results,
            RunStatus::Running | RunStatus::Interrupted => false,
        };
        asked.is_ok_and(|a| a == self.request(run)) && done
    }

    /// Copy the same run from one of the `reuse` folders into `out/<name>/` and record its
    /// request and origin; the folder it came from, or `None` if there is no such run.
    fn take_over(&self, run: &PlannedRun, parameters: &[ParamRecord]) -> Result<Option<PathBuf>, String> {
        if !self.extra.is_empty() {
            // A run cut short (`--until`) is not the whole run another study made.
            return Ok(None);
        }
        let Some(source) = find_same_run(self.reuse, &self.hash, parameters) else { return Ok(None) };
        let target = self.runs.out.join(&run.name);
        let same = |a: &Path, b: &Path| matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y);
        if same(&source, &target) {
            return Ok(None);
        }
        if target.exists() {
            // Not a finished run of this request (that one would have been kept): it would be
            // replaced by the run just the same.
            std::fs::remove_dir_all(&target).map_err(|e| format!("cannot clear {}: {e}", target.display()))?;
        }
        copy_run(&source, &target).map_err(|e| format!("cannot copy {}: {e}", source.display()))?;
        let reused = self.runs.out.join(format!("{}.reused", run.name));
        write_atomically(&reused, format!("{}\n", source.display()).as_bytes())
            .and_then(|()| write_atomically(&self.request_file(run), self.request(run).as_bytes()))
            .map_err(|e| e.to_string())?;
        Ok(Some(source))
    }

    fn start(&self, run: &PlannedRun, threads: usize) -> Result<std::process::Child, String> {
        let name = run.name.as_str();
        let folder = self.runs.out.join(name);
        // A run of this very request that was cut short left a checkpoint: go on from it.
        let resume = !self.runs.rerun
            && folder.join(sphwave_core::checkpoint::FILE_NAME).is_file()
            && std::fs::read_to_string(self.request_file(run)).is_ok_and(|r| r == self.request(run));
        // The child's output goes to a file, not a pipe: a pipe nobody reads while another
        // child is waited for would fill and stall it. A resumed run's log goes on after the old.
        let log_path = self.runs.out.join(format!("{name}.log"));
        let log = if resume {
            std::fs::OpenOptions::new().append(true).create(true).open(&log_path)
        } else {
            log_file(&log_path)
        };
        let log = log.map_err(|e| e.to_string())?;
        let log_err = log.try_clone().map_err(|e| e.to_string())?;
        let how = if resume { "resuming from its checkpoint" } else { "running" };
        (self.log)(&format!("{:<9} {name}: {how} on {threads} thread(s), log in {name}.log ...", self.label));
        let mut command = Command::new(&self.runs.exe);
        if resume {
            command.arg("run").arg("--resume").arg(&folder);
        } else {
            command.arg("run").arg(&self.runs.file);
            if let Some(v) = &run.variant {
                command.args(["--variant", v]);
            }
            for s in &run.sets {
                command.args(["--set", s]);
            }
            command.arg("--out").arg(&folder).arg("--force");
        }
        command
            .args(["--threads", &threads.to_string()])
            .args(&self.extra)
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(log_err)
            .spawn()
            .map_err(|e| e.to_string())
    }
}
