//! `sphwave stability FILE --sweep "A=1,2 B=x,y" [--sweep ...]`: short runs over the settings
//! that break methods, each classed by how it ended (`report.rs`), with maps of the
//! classes. Each sweep is a grid (every combination of its axes, the last fastest); runs go
//! through the study runner, so a sweep stopped half-way resumes, and a run the health monitor
//! stopped is a result, kept like a finished one.

pub(super) mod report;

use crate::cli::args::{ScenarioArgs, ScenarioChanges, StabilityArgs};
use crate::cli::load::load;
use crate::cli::stability::report::{write_report, StabilityRun, Sweep};
use crate::cli::study::plan::{grid_runs, GridAxis, PlannedRun};
use crate::cli::study::runner::{default_out, Runner};
use crate::cli::Exit;
use crate::output::hash::fnv1a64_hex;

pub fn stability(args: &StabilityArgs) -> Exit {
    let changes = ScenarioChanges { set: args.set.clone(), variant: None, no_step_limit: false };
    let loaded = match load(&ScenarioArgs { file: args.file.clone(), changes }) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    let mut sweeps: Vec<Vec<GridAxis>> = Vec::new();
    for text in &args.sweep {
        match text.split_whitespace().map(GridAxis::parse).collect::<Result<Vec<_>, _>>() {
            Ok(axes) if !axes.is_empty() => sweeps.push(axes),
            Ok(_) => {
                eprintln!(
                    "error: `--sweep \"{text}\"` names no settings: write `--sweep \"cfl=0.2,0.4 sound_factor=5,10\"`"
                );
                return Exit::Usage;
            }
            Err(e) => {
                eprintln!("error: in `--sweep \"{text}\"`: {e}");
                return Exit::Usage;
            }
        }
    }
    // Every sweep's runs, each once (two sweeps may share a point).
    let mut planned: Vec<PlannedRun> = Vec::new();
    let mut per_sweep: Vec<Vec<usize>> = Vec::new();
    for axes in &sweeps {
        let runs = match grid_runs(axes, &args.set) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("error: {e}");
                return Exit::Usage;
            }
        };
        let mut indices = Vec::new();
        for run in runs {
            let at = planned.iter().position(|p| p.name == run.name).unwrap_or_else(|| {
                planned.push(run);
                planned.len() - 1
            });
            indices.push(at);
        }
        per_sweep.push(indices);
    }
    let out = args.out.clone().unwrap_or_else(|| default_out(&args.file, "stability"));
    let extra = args.until.as_ref().map_or(Vec::new(), |t| vec!["--until".to_string(), t.clone()]);
    let runner = Runner {
        file: &args.file,
        out: &out,
        hash: fnv1a64_hex(&loaded.bytes),
        jobs: args.jobs,
        rerun: args.rerun,
        reuse: &[],
        extra,
        failures_are_results: true,
        label: "stability",
    };
    let parameters = match runner.prepare(&planned) {
        Ok(p) => p,
        Err(exit) => return exit,
    };
    // A run the monitor stops exits non-zero: that is this command's finding, not its failure.
    let _ = runner.run(&planned, &parameters);
    let read: Vec<StabilityRun> = planned.iter().map(|r| StabilityRun::read(r, &out.join(&r.name))).collect();
    let sweeps: Vec<Sweep> = sweeps
        .iter()
        .zip(&per_sweep)
        .map(|(axes, indices)| Sweep {
            axes: axes.iter().map(|a| (a.name.clone(), a.values.clone())).collect(),
            runs: indices.iter().map(|&i| read[i].clone()).collect(),
        })
        .collect();
    match write_report(&out, &args.file, &sweeps, args.report.as_deref()) {
        Ok(text) => {
            print!("{text}");
            Exit::Success
        }
        Err(e) => {
            eprintln!("error: {e}");
            Exit::RunFailed
        }
    }
}
