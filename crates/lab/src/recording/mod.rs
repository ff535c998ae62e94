//! A recorded run: a simulation stepping into its run folder. Opening it fresh from a scenario or
//! from a checkpoint (`open`), stepping it through the one run loop with what a run records
//! around each step: VTK frames, probes, the health log, warnings, checkpoints (`record`), and
//! the checkpoint's parts in their one order (`checkpoint`). Nothing here prints: the command
//! line watches the progress through [`Watch`] and turns the outcome into text and exit codes.

mod checkpoint;
mod open;
mod record;

pub use open::{fresh, resumed, FreshRun, OpenError, RecordedRun, ResumePoint};
pub use record::{record, AfterRunPlots, Recorded, Recording, Watch};

use std::path::{Path, PathBuf};

use crate::validation::experiment::Experiment;
use sphwave_frontend::scene::Scene;

/// The experiment a run of `scenario_file` compares with: the command line's folder, else the
/// scenario's `output.experiment` (relative to the scenario file), else the repository's copy
/// of the SPHERIC Test 1 data for a scenario named `spheric_test1*`.
pub fn experiment_for(command_line: Option<&Path>, scene: &Scene, scenario_file: &Path) -> Option<PathBuf> {
    let scenario_dir = scenario_file.parent().unwrap_or(Path::new(""));
    let name = scenario_file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    command_line
        .map(Path::to_path_buf)
        .or_else(|| scene.output.experiment.as_ref().map(|p| scenario_dir.join(p)))
        .or_else(|| Experiment::default_dir(&name))
}
