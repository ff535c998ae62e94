//! A run folder's force probe scored against the experiment its run compared with
//! (`sphwave score RUN_DIR`): which probe, which data folder, the raw F_x read from its CSV.

use std::fmt;
use std::path::{Path, PathBuf};

use super::force_score::{score, ForceScore, Samples, Shift};
use super::noise::{rms_above_cutoff, rms_by_band, NoiseWindow, TEST1_BANDS_HZ};
use crate::output::plots::Table;
use crate::output::Manifest;
use crate::validation::experiment::Experiment;

/// What a run folder is scored with.
#[derive(Debug, Clone, Default)]
pub struct ScoreRequest<'a> {
    /// The force probe to score; `None`: the run's only force probe.
    pub probe: Option<&'a str>,
    /// The measured data; `None`: the folder the run's manifest names.
    pub experiment: Option<&'a Path>,
}

/// A scored run.
#[derive(Debug, Clone)]
pub struct RunScore {
    pub probe: String,
    pub csv: PathBuf,
    pub experiment: PathBuf,
    pub score: ForceScore,
    /// RMS of the raw F_x above 30 Hz over 0.5-1.5 s [N] (`NoiseWindow::TEST1`); `None` when
    /// the run does not cover the window.
    pub noise: Option<f64>,
    /// The same noise split into `noise::TEST1_BANDS_HZ` [N RMS each].
    pub noise_bands: Option<Vec<f64>>,
}

/// Why a run folder cannot be scored; each says what to do.
#[derive(Debug, Clone, PartialEq)]
pub enum ScoreError {
    NoManifest { dir: PathBuf, why: String },
    NoForceProbe { dir: PathBuf },
    ProbeNeeded { names: Vec<String> },
    UnknownProbe { name: String, names: Vec<String> },
    NoExperiment { dir: PathBuf },
    Experiment { why: String },
    NoMeasuredForce { dir: PathBuf },
    Csv { path: PathBuf, why: String },
}

impl fmt::Display for ScoreError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScoreError::NoManifest { dir, why } => {
                write!(f, "{} is not a run folder ({why}): give the folder `sphwave run` wrote", dir.display())
            }
            ScoreError::NoForceProbe { dir } => {
                write!(f, "the run in {} has no force probe: nothing to score", dir.display())
            }
            ScoreError::ProbeNeeded { names } => {
                write!(f, "the run has several force probes: choose one with --probe ({})", names.join(", "))
            }
            ScoreError::UnknownProbe { name, names } => {
                write!(f, "the run has no force probe `{name}`; its force probes: {}", names.join(", "))
            }
            ScoreError::NoExperiment { dir } => write!(
                f,
                "the run in {} names no experiment to compare with: give one with --experiment DIR \
                 (for SPHERIC Test 1: data/spheric-test1)",
                dir.display()
            ),
            ScoreError::Experiment { why } => write!(f, "the experiment cannot be read: {why}"),
            ScoreError::NoMeasuredForce { dir } => write!(
                f,
                "{} holds no measured force (force_anuga.txt or force_pysph.txt): give another with --experiment",
                dir.display()
            ),
            ScoreError::Csv { path, why } => write!(f, "cannot read the force history {}: {why}", path.display()),
        }
    }
}

impl std::error::Error for ScoreError {}

/// Score the force probe of the run in `dir` with `shift`.
pub fn score_run(dir: &Path, request: &ScoreRequest, shift: Shift) -> Result<RunScore, ScoreError> {
    let manifest = Manifest::read_from(dir).map_err(|why| ScoreError::NoManifest { dir: dir.to_path_buf(), why })?;
    let forces: Vec<String> = manifest.probes.iter().filter(|p| p.kind == "force").map(|p| p.name.clone()).collect();
    let probe = match request.probe {
        Some(name) if forces.iter().any(|n| n == name) => name.to_string(),
        Some(_) if forces.is_empty() => return Err(ScoreError::NoForceProbe { dir: dir.to_path_buf() }),
        Some(name) => return Err(ScoreError::UnknownProbe { name: name.into(), names: forces }),
        None => match forces.as_slice() {
            [] => return Err(ScoreError::NoForceProbe { dir: dir.to_path_buf() }),
            [one] => one.clone(),
            _ => return Err(ScoreError::ProbeNeeded { names: forces }),
        },
    };
    let experiment_dir = request
        .experiment
        .map(Path::to_path_buf)
        .or_else(|| manifest.experiment.as_ref().map(PathBuf::from).filter(|d| d.is_dir()))
        .or_else(|| Experiment::default_dir(&manifest.scenario.file))
        .ok_or_else(|| ScoreError::NoExperiment { dir: dir.to_path_buf() })?;
    let experiment = Experiment::load(&experiment_dir).map_err(|e| ScoreError::Experiment { why: e.to_string() })?;
    let measured = experiment.force.ok_or(ScoreError::NoMeasuredForce { dir: experiment_dir.clone() })?;
    let csv = dir.join("probes").join(format!("{probe}.csv"));
    let table = Table::read(&csv).map_err(|e| ScoreError::Csv { path: csv.clone(), why: e.to_string() })?;
    let (Some(t), Some(fx)) = (table.column("t"), table.column("fx")) else {
        return Err(ScoreError::Csv { path: csv, why: "no `t` and `fx` columns".into() });
    };
    if t.len() < 10 {
        return Err(ScoreError::Csv { path: csv, why: format!("{} samples; at least 10 are needed", t.len()) });
    }
    let noise = rms_above_cutoff(t, fx, &NoiseWindow::TEST1);
    let noise_bands = rms_by_band(t, fx, &NoiseWindow::TEST1, &TEST1_BANDS_HZ);
    let score = score(Samples { t, v: fx }, Samples { t: &measured.t, v: &measured.v }, shift);
    Ok(RunScore { probe, csv, experiment: experiment_dir, score, noise, noise_bands })
}
