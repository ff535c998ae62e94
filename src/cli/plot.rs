//! `sphwave plot RUN_DIR`: redraw a run folder's plots from its probe CSV files; and how drawn
//! plots are reported (here and at the end of `sphwave run`).

use std::path::{Path, PathBuf};

use super::args::PlotArgs;
use super::Exit;
use crate::output::plots::{plot_run, PlotReport};
use crate::validation::experiment::{Experiment, SCENARIO_PREFIX};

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

pub(super) fn print_report(report: &PlotReport, experiment: Option<&Experiment>) {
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
