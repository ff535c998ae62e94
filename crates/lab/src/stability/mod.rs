//! A stability sweep (`sphwave stability FILE --sweep "A=1,2 B=x,y" ...`): short runs over the settings
//! that break methods, each classed by how it ended (`report.rs`), with maps of the
//! classes. Each sweep is a grid (every combination of its axes, the last fastest); runs go
//! through the study runner, so a sweep stopped half-way resumes, and a run the health monitor
//! stopped is a result, kept like a finished one.

pub mod report;

use crate::output::hash::fnv1a64_hex;
use crate::runs::plan::{grid_runs, GridAxis, PlannedRun};
use crate::runs::runner::{load_base, Runner, RunsRequest};
use crate::stability::report::{write_report, StabilityRun, Sweep};
use crate::{LabError, Log};

/// A stability sweep as asked.
pub struct StabilityRequest {
    pub runs: RunsRequest,
    /// Each a grid: `"cfl=0.2,0.4 sound_factor=5,10"`.
    pub sweep: Vec<String>,
    /// Stop each run at this time (`0.6s`) instead of the scenario's end.
    pub until: Option<String>,
}

/// The sweep's report (also written into its folder).
pub fn stability(args: &StabilityRequest, log: Log) -> Result<String, LabError> {
    let r = &args.runs;
    let loaded = load_base(&r.file, &r.set, log)?;
    let mut sweeps: Vec<Vec<GridAxis>> = Vec::new();
    for text in &args.sweep {
        match text.split_whitespace().map(GridAxis::parse).collect::<Result<Vec<_>, _>>() {
            Ok(axes) if !axes.is_empty() => sweeps.push(axes),
            Ok(_) => {
                return Err(LabError::Request(format!(
                    "`--sweep \"{text}\"` names no settings: write `--sweep \"cfl=0.2,0.4 sound_factor=5,10\"`"
                )));
            }
            Err(e) => return Err(LabError::Request(format!("in `--sweep \"{text}\"`: {e}"))),
        }
    }
    // Every sweep's runs, each once (two sweeps may share a point).
    let mut planned: Vec<PlannedRun> = Vec::new();
    let mut per_sweep: Vec<Vec<usize>> = Vec::new();
    for axes in &sweeps {
        let runs = grid_runs(axes, &r.set).map_err(LabError::Request)?;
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
    let out = &r.out;
    let extra = args.until.as_ref().map_or(Vec::new(), |t| vec!["--until".to_string(), t.clone()]);
    let runner = Runner {
        runs: r,
        hash: fnv1a64_hex(&loaded.bytes),
        reuse: &[],
        extra,
        failures_are_results: true,
        label: "stability",
        log,
    };
    let parameters = runner.prepare(&planned)?;
    // A run the monitor stops exits non-zero: that is this sweep's finding, not its failure.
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
    write_report(out, &r.file, &sweeps, r.report.as_deref()).map_err(|e| LabError::Files(e.to_string()))
}
