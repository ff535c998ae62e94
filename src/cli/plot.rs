//! `sphwave plot RUN_DIR`: redraw a run folder's plots from its probe CSV files; and the same
//! drawing at the end of `sphwave run`, where a failure is only a warning.

use std::path::{Path, PathBuf};

use super::args::PlotArgs;
use super::Exit;
use crate::output::plots::{plot_run, Experiment, PlotReport, SCENARIO_PREFIX};
use crate::scene::Scene;

pub fn plot(args: &PlotArgs) -> Exit {
    let dir = args.experiment.clone().or_else(|| default_experiment_for_run(&args.run_dir));
    let experiment = match dir.as_deref().map(Experiment::load).transpose() {
        Ok(e) => e,
        Err(e) => {
            eprintln!("error: --experiment: {e}");
            return Exit::Usage;
        }
    };
    match plot_run(&args.run_dir, experiment.as_ref()) {
        Ok(report) => {
            print_report(&report, experiment.as_ref());
            Exit::Success
        }
        Err(e) => {
            eprintln!("error: {e}");
            Exit::Usage
        }
    }
}

/// The experiment a run of `scenario_file` compares with: the command line's folder, else the
/// scenario's `output.experiment` (relative to the scenario file), else the repository's copy
/// of the SPHERIC Test 1 data for a scenario named `spheric_test1*`.
pub(super) fn experiment_for(command_line: Option<&Path>, scene: &Scene, scenario_file: &Path) -> Option<PathBuf> {
    let scenario_dir = scenario_file.parent().unwrap_or(Path::new(""));
    let name = scenario_file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    command_line
        .map(Path::to_path_buf)
        .or_else(|| scene.output.experiment.as_ref().map(|p| scenario_dir.join(p)))
        .or_else(|| Experiment::default_dir(&name))
}

/// Draw the plots of a run that has just ended, beside the experiment in `dir` if any. Nothing
/// here fails the run: every problem is printed as a warning.
pub(super) fn plot_after_run(run_dir: &Path, dir: Option<&Path>) {
    let experiment = match dir.map(Experiment::load).transpose() {
        Ok(e) => e,
        Err(e) => {
            eprintln!("warning: plots drawn without the experiment: {e}");
            None
        }
    };
    match plot_run(run_dir, experiment.as_ref()) {
        Ok(report) => print_report(&report, experiment.as_ref()),
        Err(e) => eprintln!("warning: no plots: {e}"),
    }
}

/// A run folder holds a copy of its scenario: one called `spheric_test1*.wave` gets the
/// repository's SPHERIC Test 1 data, when the working directory has it.
fn default_experiment_for_run(run_dir: &Path) -> Option<PathBuf> {
    std::fs::read_dir(run_dir).ok()?.filter_map(|e| e.ok()).find_map(|e| {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with(SCENARIO_PREFIX) && name.ends_with(".wave") {
            Experiment::default_dir(&name)
        } else {
            None
        }
    })
}

fn print_report(report: &PlotReport, experiment: Option<&Experiment>) {
    if let Some(e) = experiment {
        println!("experiment {}", e.dir.display());
    }
    for path in &report.written {
        println!("plot      {}", path.display());
    }
    for w in &report.warnings {
        eprintln!("warning: no plot for {w}");
    }
}
