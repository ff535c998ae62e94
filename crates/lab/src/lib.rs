//! sphwave-lab: runs and what is made of them, for people. Bottom to top: `output` (the run
//! folder, manifest, VTK for ParaView, PNG plots), `recording` (a run stepping into its folder,
//! fresh or from a checkpoint), `validation` (scores against the experiment), then the
//! laboratory proper: studies of a scenario's variants or a grid (`study`, on `runs`), stability
//! sweeps (`stability`), cost against size (`scaling`), timing one scene and the cost of its
//! parts (`bench`), and the performance page. Each entry takes a plain request, logs its progress
//! through a callback and returns its report or a typed error ([`LabError`],
//! `recording::OpenError`); the command line alone turns those into text and exit codes.

pub mod bench;
pub mod markdown;
pub mod output;
pub mod performance_page;
pub mod recording;
pub mod runs;
pub mod scaling;
pub mod stability;
pub mod study;
pub mod validation;

use std::fmt;

use sphwave_frontend::LoadError;

/// Where a lab job writes its progress lines (`study     A: completed (...)`).
pub type Log<'a> = &'a dyn Fn(&str);

/// Why a lab job stopped or did not start.
#[derive(Debug)]
pub enum LabError {
    /// The scenario itself gives no scene.
    Scenario(LoadError),
    /// One planned run (a variant or a grid point) gives no scene; nothing was run.
    PlannedRun { name: String, error: LoadError },
    /// The request cannot be carried out as asked (a bad grid, an unknown variant).
    Request(String),
    /// A folder or file the job needs cannot be made, or a report cannot be written.
    Files(String),
    /// A simulation the job runs in this process failed or went unstable (the text says how).
    Run(String),
    /// A simulation the job runs in this process went unstable: the health monitor's report.
    Unstable(String),
    /// A child `sphwave bench` gave no report.
    Bench { what: String, error: scaling::ChildError },
}

impl fmt::Display for LabError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LabError::Scenario(e) => write!(f, "{}", e.report(false).trim_end()),
            LabError::PlannedRun { name, error } => {
                write!(f, "{}\nerror: {name} is not a valid scene", error.report(false).trim_end())
            }
            LabError::Request(m) | LabError::Files(m) | LabError::Run(m) => write!(f, "{m}"),
            LabError::Unstable(report) => write!(f, "{}", report.trim_end()),
            LabError::Bench { what, error } => write!(f, "the bench at {what} failed: {error}"),
        }
    }
}

impl std::error::Error for LabError {}
