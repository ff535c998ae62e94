//! A run folder's flume: its scene rebuilt from the scenario copy with the parameters the run
//! was started with (the manifest's), and its surface gauges' records.

use std::path::{Path, PathBuf};

use super::flume::{score_flume, Flume, FlumeScore, GaugeRecord};
use crate::output::plots::Table;
use crate::output::Manifest;
use crate::output::RecordedValue;
use sphwave_frontend::{load_scenario, Changes, Paths};

/// Why a run folder's flume cannot be scored; each says what to do.
#[derive(Debug, Clone, PartialEq)]
pub enum FlumeError {
    NotARunFolder {
        dir: PathBuf,
        why: String,
    },
    /// The run folder's scenario copy no longer builds (its rendered diagnostics).
    Scenario(String),
    /// The scene is not a flume `waves` can score (no wave maker, no gauge, ...).
    NotAFlume(String),
    Gauge {
        name: String,
        csv: PathBuf,
        why: String,
    },
}

impl std::fmt::Display for FlumeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlumeError::NotARunFolder { dir, why } => {
                write!(f, "{} is not a run folder ({why}): give the folder `sphwave run` wrote", dir.display())
            }
            FlumeError::Scenario(report) => write!(f, "the run's scenario copy does not build:\n{report}"),
            FlumeError::NotAFlume(why) => write!(f, "{why}"),
            FlumeError::Gauge { name, csv, why } => write!(f, "cannot read gauge `{name}` ({}): {why}", csv.display()),
        }
    }
}

impl std::error::Error for FlumeError {}

/// A scored flume run.
#[derive(Debug, Clone)]
pub struct FlumeRun {
    pub flume: Flume,
    pub score: FlumeScore,
    /// The last time the gauges recorded [s].
    pub recorded_to: f64,
}

/// Score the flume of the run in `dir`; the error says what is missing.
pub fn score_flume_run(dir: &Path) -> Result<FlumeRun, FlumeError> {
    let manifest = Manifest::read_from(dir).map_err(|why| FlumeError::NotARunFolder { dir: dir.to_path_buf(), why })?;
    let copy: PathBuf = dir.join(&manifest.scenario.file);
    // The parameters the command line set, written back as `--set` would have them.
    let set = manifest
        .parameters
        .iter()
        .filter(|p| p.source == "command line")
        .map(|p| match &p.value {
            RecordedValue::Number(x) => {
                format!("{}={x} {}", p.name, p.unit.as_deref().unwrap_or("")).trim().to_string()
            }
            RecordedValue::Word(w) => format!("{}={w}", p.name),
        })
        .collect();
    let changes = Changes { set, variant: manifest.variant.clone(), no_step_limit: true };
    let loaded =
        load_scenario(&copy, &changes, Paths::NotLookedUp).map_err(|e| FlumeError::Scenario(e.report(false)))?;
    let flume = Flume::of(&loaded.scene).map_err(FlumeError::NotAFlume)?;
    let mut records = Vec::new();
    for (name, _) in &flume.gauges {
        let csv = dir.join("probes").join(format!("{name}.csv"));
        let unreadable = |why: String| FlumeError::Gauge { name: name.clone(), csv: csv.clone(), why };
        let table = Table::read(&csv).map_err(|e| unreadable(e.to_string()))?;
        let (Some(t), Some(h)) = (table.column("t"), table.column("height")) else {
            return Err(unreadable("no `t` and `height` columns".into()));
        };
        records.push(GaugeRecord { t: t.to_vec(), height: h.to_vec() });
    }
    let recorded_to = records.iter().filter_map(|r| r.t.last().copied()).fold(f64::INFINITY, f64::min);
    let score = score_flume(&flume, &records);
    Ok(FlumeRun { flume, score, recorded_to })
}
