//! Which plots a run folder gets, from the probe files it holds (recognised by their header, so
//! no scenario is needed): for each force probe `probes/<name>.force.png` and
//! `probes/<name>.impulse.png`; for each velocity probe `probes/<name>.velocity.png`; for each
//! surge-front probe `probes/<name>.front.png`.

use std::path::{Path, PathBuf};

use super::figure::{Figure, Line, EXPERIMENT, LIGHT, SIMULATION};
use super::{PlotError, Table};
use crate::validation::experiment::{Experiment, Series};
use sphwave_core::math::Real;
use sphwave_core::signal::impulse;

const FORCE_HEADER: &[&str] = &["t", "fx", "fy", "fz"];
const VELOCITY_HEADER: &[&str] = &["t", "u", "v", "w", "kernel_sum"];
const FRONT_HEADER: &[&str] = &["t", "x_front"];
/// Suffixes of the files derived from a raw probe file (`<name>.<suffix>.csv`).
const DERIVED: [&str; 2] = ["filtered", "impulse"];
const TIME: &str = "time t [s]";

/// What [`plot_run`] drew, and the probes it could not draw (why, one line each).
#[derive(Debug, Default)]
pub struct PlotReport {
    pub written: Vec<PathBuf>,
    pub warnings: Vec<String>,
}

/// Draw every plot of the run folder `run_dir` from its `probes/*.csv`, with `experiment` on
/// the same axes where it has the quantity. A probe that cannot be drawn is a warning in the
/// report; only a folder without `probes/` is an error.
pub fn plot_run(run_dir: &Path, experiment: Option<&Experiment>) -> Result<PlotReport, PlotError> {
    let dir = run_dir.join("probes");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(PlotError::io(&dir))?
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().to_str().and_then(|n| n.strip_suffix(".csv")).map(str::to_string))
        .filter(|stem| !DERIVED.iter().any(|d| stem.ends_with(&format!(".{d}"))))
        .collect();
    names.sort();
    let mut report = PlotReport::default();
    for name in names {
        match plot_probe(&dir, &name, experiment) {
            Ok(files) => report.written.extend(files),
            Err(e) => report.warnings.push(format!("probe `{name}`: {e}")),
        }
    }
    Ok(report)
}

fn plot_probe(dir: &Path, name: &str, experiment: Option<&Experiment>) -> Result<Vec<PathBuf>, PlotError> {
    let raw = Table::read(&dir.join(format!("{name}.csv")))?;
    if raw.has_header(FORCE_HEADER) {
        force_plots(dir, name, &raw, experiment)
    } else if raw.has_header(VELOCITY_HEADER) {
        velocity_plot(dir, name, &raw, experiment.and_then(|e| e.velocity.as_ref())).map(|p| vec![p])
    } else if raw.has_header(FRONT_HEADER) {
        let png = dir.join(format!("{name}.front.png"));
        let line = Line {
            label: "simulation, x of the front".into(),
            t: col(&raw, "t"),
            v: col(&raw, "x_front"),
            color: SIMULATION,
            width: 2,
        };
        let title = format!("{name}: surge front");
        Figure { title, x_label: TIME, y_label: "front position x [m]", lines: vec![line] }.draw(&png)?;
        Ok(vec![png])
    } else {
        Ok(Vec::new()) // pressure and surface-height probes have no plot yet
    }
}

fn force_plots(
    dir: &Path,
    name: &str,
    raw: &Table,
    experiment: Option<&Experiment>,
) -> Result<Vec<PathBuf>, PlotError> {
    let t = col(raw, "t");
    let fx = col(raw, "fx");
    let filtered_path = dir.join(format!("{name}.filtered.csv"));
    let impulse_path = dir.join(format!("{name}.impulse.csv"));
    let filtered = if filtered_path.is_file() { Some(Table::read(&filtered_path)?) } else { None };
    // The derived files when the run wrote them; otherwise the impulse is taken here, the same way.
    let sim_impulse = match (&filtered, impulse_path.is_file()) {
        (Some(f), _) => Series { t: col(f, "t").to_vec(), v: col(f, "impulse").to_vec() },
        (None, true) => {
            let i = Table::read(&impulse_path)?;
            Series { t: col(&i, "t").to_vec(), v: col(&i, "impulse").to_vec() }
        }
        (None, false) => {
            let magnitude: Vec<Real> = (0..raw.len())
                .map(|k| (fx[k].powi(2) + col(raw, "fy")[k].powi(2) + col(raw, "fz")[k].powi(2)).sqrt())
                .collect();
            Series { t: t.to_vec(), v: impulse::cumulative(t, &magnitude) }
        }
    };
    let exp_force = experiment.and_then(Experiment::filtered_force);
    let exp_impulse = experiment.and_then(Experiment::impulse);

    let mut lines = vec![Line { label: "simulation, raw F_x".into(), t, v: fx, color: LIGHT, width: 1 }];
    if let Some(f) = &filtered {
        let label = "simulation, filtered F_x (13 ms triangular)".into();
        lines.push(Line { label, t: col(f, "t"), v: col(f, "fx_filtered"), color: SIMULATION, width: 3 });
    }
    if let Some(e) = &exp_force {
        let label = "experiment F_x (5 ms bins, 13 ms triangular)".into();
        lines.push(Line { label, t: &e.t, v: &e.v, color: EXPERIMENT, width: 2 });
    }
    let force_png = dir.join(format!("{name}.force.png"));
    Figure { title: format!("{name}: horizontal force on the body"), x_label: TIME, y_label: "force F_x [N]", lines }
        .draw(&force_png)?;

    let mut lines = vec![Line {
        label: "simulation, ∫|F| dt".into(),
        t: &sim_impulse.t,
        v: &sim_impulse.v,
        color: SIMULATION,
        width: 3,
    }];
    if let Some(e) = &exp_impulse {
        lines.push(Line {
            label: "experiment, ∫|F_x| dt (5 ms bins)".into(),
            t: &e.t,
            v: &e.v,
            color: EXPERIMENT,
            width: 2,
        });
    }
    let impulse_png = dir.join(format!("{name}.impulse.png"));
    Figure { title: format!("{name}: cumulative impulse"), x_label: TIME, y_label: "impulse [N s]", lines }
        .draw(&impulse_png)?;
    Ok(vec![force_png, impulse_png])
}

fn velocity_plot(dir: &Path, name: &str, raw: &Table, measured: Option<&Series>) -> Result<PathBuf, PlotError> {
    let mut lines =
        vec![Line { label: "simulation, u".into(), t: col(raw, "t"), v: col(raw, "u"), color: SIMULATION, width: 2 }];
    if let Some(m) = measured {
        // The digitised record starts at the bore's arrival, not at the gate opening; it is
        // drawn as it is, and the legend says so.
        let label = "experiment u (own time origin: bore arrival, not shifted)".into();
        lines.push(Line { label, t: &m.t, v: &m.v, color: EXPERIMENT, width: 2 });
    }
    let png = dir.join(format!("{name}.velocity.png"));
    Figure { title: format!("{name}: horizontal velocity"), x_label: TIME, y_label: "velocity u [m/s]", lines }
        .draw(&png)?;
    Ok(png)
}

/// A column the header check has already guaranteed, or an empty one for a derived file that
/// lacks it.
fn col<'a>(table: &'a Table, name: &str) -> &'a [Real] {
    table.column(name).unwrap_or(&[])
}
