//! Cost against size: `bench` at each spacing of a list, on 1 thread and on all threads, each
//! run in a fresh child process; then the table (`scaling.md`), the numbers (`scaling.json`) and
//! the chart of cost per particle-step against particles (`scaling.png`).

pub mod child;
pub mod report;

use std::path::{Path, PathBuf};

use crate::markdown::count;
use crate::output::plots::{draw_log_x_panels, LogXPanel, PointLine};
use crate::output::{csv, write_atomically};
use crate::scaling::child::ChildRun;
use crate::scaling::report::{ScalingHead, ScalingReport, ScalingRow};
use crate::{LabError, Log};
use sphwave_core::units::{parse_unit, Dim};
use sphwave_frontend::Changes;

pub use child::ChildError;

/// A scaling sweep as asked.
pub struct ScalingRequest {
    /// The `sphwave` executable that runs each bench.
    pub exe: PathBuf,
    pub file: PathBuf,
    pub changes: Changes,
    pub spacings: Vec<String>,
    /// The parameter the spacings set (`dp`).
    pub param: String,
    pub steps: u64,
    pub warmup: u64,
    /// The larger thread count (default: one per core).
    pub threads: Option<usize>,
    pub repeat: u64,
    pub out: PathBuf,
}

/// The sweep's table, and the files written (or why they could not be).
pub struct ScalingOutcome {
    pub markdown: String,
    pub files: Result<Vec<PathBuf>, String>,
}

pub fn scaling(args: &ScalingRequest, log: Log) -> Result<ScalingOutcome, LabError> {
    let spacings = checked_spacings(args).map_err(LabError::Request)?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut thread_counts = vec![1, args.threads.unwrap_or(cores).max(1)];
    thread_counts.dedup();

    let mut rows = Vec::new();
    for (spacing, metres) in &spacings {
        let mut best: Vec<Option<ScalingRow>> = vec![None; thread_counts.len()];
        for _ in 0..args.repeat {
            for (slot, &threads) in best.iter_mut().zip(&thread_counts) {
                let run = ChildRun {
                    exe: &args.exe,
                    file: &args.file,
                    changes: &args.changes,
                    spacing_set: format!("{}={spacing}", args.param),
                    threads,
                    steps: args.steps,
                    warmup: args.warmup,
                };
                let what =
                    format!("{}={spacing} on {threads} thread{}", args.param, if threads == 1 { "" } else { "s" });
                log(&format!("scaling   {what} ..."));
                match run.run() {
                    Ok(report) => {
                        let row = ScalingRow::new(spacing.clone(), *metres, &report);
                        log(&format!(
                            "          {} particles, {:.3} s, {:.0} ns per particle-step",
                            count(row.particles),
                            row.wall_s,
                            row.ns_per_particle_step
                        ));
                        if slot.as_ref().is_none_or(|b| row.wall_s < b.wall_s) {
                            *slot = Some(row);
                        }
                    }
                    Err(error) => return Err(LabError::Bench { what, error }),
                }
            }
        }
        rows.extend(best.into_iter().flatten());
    }
    let head = ScalingHead {
        scenario: args.file.display().to_string(),
        param: args.param.clone(),
        steps: args.steps,
        warmup: args.warmup,
        repeat: args.repeat,
        cores,
        thread_counts,
    };
    let report = ScalingReport::new(head, rows);
    let markdown = report.markdown();
    let files = write_outputs(&args.out, &report, &markdown);
    Ok(ScalingOutcome { markdown, files })
}

/// The spacings with their values in metres; every one must be a length, and the scenario
/// changes must leave the swept parameter to the sweep.
fn checked_spacings(args: &ScalingRequest) -> Result<Vec<(String, f64)>, String> {
    if args.steps == 0 {
        return Err("--steps must be at least 1".into());
    }
    let prefix = format!("{}=", args.param);
    if let Some(s) = args.changes.set.iter().find(|s| s.replace(' ', "").starts_with(&prefix)) {
        return Err(format!("--set {s} conflicts with --spacings, which sets `{}` itself", args.param));
    }
    let spacings: Vec<String> = args.spacings.iter().map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    if spacings.is_empty() {
        return Err("--spacings is empty".into());
    }
    spacings
        .into_iter()
        .map(|s| length_in_metres(&s).map(|m| (s.clone(), m)).map_err(|e| format!("--spacings: `{s}`: {e}")))
        .collect()
}

/// `6.5mm` or `0.02 m` in metres.
fn length_in_metres(text: &str) -> Result<f64, String> {
    let unit_at = text.find(|c: char| c.is_ascii_alphabetic()).ok_or("a spacing needs a unit, as in `12mm`")?;
    let value: f64 = text[..unit_at].trim().parse().map_err(|_| "not a number followed by a unit".to_string())?;
    let (factor, dim) = parse_unit(text[unit_at..].trim()).map_err(|e| match e.hint {
        Some(hint) => format!("{} ({hint})", e.message),
        None => e.message,
    })?;
    if dim != Dim::LENGTH {
        return Err(format!("not a length (its unit is {})", dim.name()));
    }
    let metres = value * factor;
    if !(metres > 0.0 && metres.is_finite()) {
        return Err("a spacing must be positive".into());
    }
    Ok(metres)
}

fn write_outputs(dir: &Path, report: &ScalingReport, markdown: &str) -> Result<Vec<PathBuf>, String> {
    csv::create_dir(dir).map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(report).map_err(|e| format!("cannot encode the report: {e}"))?;
    let files = [("scaling.json", format!("{json}\n")), ("scaling.md", markdown.to_string())];
    let mut written = Vec::new();
    for (name, text) in files {
        let path = dir.join(name);
        write_atomically(&path, text.as_bytes()).map_err(|e| e.to_string())?;
        written.push(path);
    }
    let chart = dir.join("scaling.png");
    draw_log_x_panels(&chart, "particles (fluid + boundary)", &panels(report)).map_err(|e| e.to_string())?;
    written.push(chart);
    Ok(written)
}

/// Cost per particle-step and per neighbour interaction against particles, a line per thread count.
fn panels(report: &ScalingReport) -> [LogXPanel; 2] {
    let lines = |cost: fn(&ScalingRow) -> f64| -> Vec<PointLine> {
        report
            .thread_counts
            .iter()
            .map(|&t| {
                let mut points: Vec<(f64, f64)> =
                    report.rows.iter().filter(|r| r.threads == t).map(|r| (r.particles as f64, cost(r))).collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                PointLine { label: format!("{t} thread{}", if t == 1 { "" } else { "s" }), points }
            })
            .collect()
    };
    [
        LogXPanel {
            title: "Cost per particle-step".into(),
            y_label: "wall time per particle per step [ns]",
            lines: lines(|r| r.ns_per_particle_step),
        },
        LogXPanel {
            title: "Cost per neighbour interaction".into(),
            y_label: "wall time per interaction [ns]",
            lines: lines(|r| r.ns_per_interaction),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spacings_are_lengths_with_units() {
        assert!((length_in_metres("6.5mm").unwrap() - 0.0065).abs() < 1e-15);
        assert!((length_in_metres("0.02 m").unwrap() - 0.02).abs() < 1e-15);
        assert!(length_in_metres("12").unwrap_err().contains("needs a unit"));
        assert!(length_in_metres("12s").unwrap_err().contains("not a length"));
        assert!(length_in_metres("abc").is_err());
        assert!(length_in_metres("0mm").unwrap_err().contains("positive"));
    }
}
