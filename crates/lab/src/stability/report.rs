//! What a stability sweep found: each run classed by how it ended (stable, stable with the
//! density error past 1 %, warned of particles through walls or out of the domain, warned of
//! energy growth, stopped by a health monitor, or broken otherwise), its largest density error
//! and energy drift from its `health.csv`; maps of the classes over the last two swept settings,
//! one map per value of the others; the first failing value along each map's rows; the settings
//! whose density error passed 1 %. Written as `stability.md` and `stability.json`.

use std::path::Path;

use plotters::style::RGBColor;
use serde::Serialize;

use crate::markdown::{table, Align};
use crate::output::plots::{draw_class_maps, Cell, ClassMap, Table};
use crate::output::{write_atomically, Manifest, RunStatus};
use crate::runs::plan::PlannedRun;

/// How a run ended, worst last.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Class {
    Stable,
    /// Stable, but some particle's density error passed 1 % (the seed's assumption).
    Compressed,
    /// Warned of energy growth.
    EnergyWarned,
    /// Warned of particles through a wall or out of the domain.
    Leaked,
    /// Stopped by the health monitor named.
    Failed(String),
    /// Failed otherwise (a plugin fault, an output error) or never finished.
    Broken(String),
    NotRun,
}

impl Class {
    fn colour(&self) -> RGBColor {
        match self {
            Class::Stable => RGBColor(60, 160, 80),
            Class::Compressed => RGBColor(170, 215, 120),
            Class::EnergyWarned => RGBColor(240, 210, 80),
            Class::Leaked => RGBColor(245, 150, 50),
            Class::Failed(_) => RGBColor(210, 60, 50),
            Class::Broken(_) => RGBColor(120, 120, 120),
            Class::NotRun => RGBColor(235, 235, 235),
        }
    }

    fn word(&self) -> String {
        match self {
            Class::Stable => "stable".into(),
            Class::Compressed => "stable, density error > 1 %".into(),
            Class::EnergyWarned => "energy growth warned".into(),
            Class::Leaked => "leaked (warned)".into(),
            Class::Failed(m) => format!("failed: {m}"),
            Class::Broken(why) => format!("broken: {why}"),
            Class::NotRun => "not run".into(),
        }
    }
}

const LEGEND: [(RGBColor, &str); 6] = [
    (RGBColor(60, 160, 80), "stable"),
    (RGBColor(170, 215, 120), "stable, density error > 1 %"),
    (RGBColor(240, 210, 80), "energy growth warned"),
    (RGBColor(245, 150, 50), "particles through walls / out (warned)"),
    (RGBColor(210, 60, 50), "stopped by the monitor"),
    (RGBColor(120, 120, 120), "broken"),
];

/// One run as its folder holds it.
#[derive(Debug, Clone, Serialize)]
pub struct StabilityRun {
    pub name: String,
    pub grid: Vec<(String, String)>,
    pub class: Class,
    /// When the monitor stopped it [s].
    pub failed_at_s: Option<f64>,
    pub simulated_s: f64,
    pub steps: u64,
    pub wall_time_s: f64,
    /// Largest over the run, from `health.csv` (NaN without it).
    pub max_density_error: f64,
    pub max_energy_drift: f64,
    pub max_crossed: f64,
    pub warnings: Vec<String>,
}

impl StabilityRun {
    pub fn read(planned: &PlannedRun, folder: &Path) -> StabilityRun {
        let manifest =
            std::fs::read_to_string(folder.join("manifest.json")).ok().and_then(|t| Manifest::from_json(&t).ok());
        let failure: Option<serde_json::Value> =
            std::fs::read_to_string(folder.join("failure.json")).ok().and_then(|t| serde_json::from_str(&t).ok());
        let health = Table::read(&folder.join("health.csv")).ok();
        let largest = |column: &str| {
            health
                .as_ref()
                .and_then(|t| t.column(column))
                .map_or(f64::NAN, |v| v.iter().copied().fold(f64::NAN, f64::max))
        };
        let mut run = StabilityRun {
            name: planned.name.clone(),
            grid: planned.grid.clone(),
            class: Class::NotRun,
            failed_at_s: None,
            simulated_s: 0.0,
            steps: 0,
            wall_time_s: 0.0,
            max_density_error: largest("density_error"),
            max_energy_drift: largest("energy_drift"),
            max_crossed: largest("crossed"),
            warnings: Vec::new(),
        };
        let Some(m) = manifest else { return run };
        run.simulated_s = m.run.simulated_time_s;
        run.steps = m.run.steps;
        run.wall_time_s = m.run.wall_time_s;
        run.warnings = m.run.warnings.clone();
        let warned = |word: &str| m.run.warnings.iter().any(|w| w.contains(word));
        run.class = match (&m.run.status, &failure) {
            (RunStatus::Failed(_), Some(f)) => {
                run.failed_at_s = f["time_s"].as_f64();
                Class::Failed(f["monitor"].as_str().unwrap_or("?").replace('_', " "))
            }
            (RunStatus::Failed(why), None) => Class::Broken(why.chars().take(60).collect()),
            (RunStatus::Completed, _) if warned("wall crossing") || warned("out of the domain") => Class::Leaked,
            (RunStatus::Completed, _) if warned("energy growth") => Class::EnergyWarned,
            (RunStatus::Completed, _) if warned("density error") => Class::Compressed,
            (RunStatus::Completed, _) => Class::Stable,
            (status, _) => Class::Broken(String::from(status.clone())),
        };
        run
    }

    fn value(&self, axis: &str) -> Option<&str> {
        self.grid.iter().find(|(n, _)| n == axis).map(|(_, v)| v.as_str())
    }

    /// The text in a map's cell: the largest density error, and what stopped it.
    fn cell_text(&self) -> String {
        let density = if self.max_density_error.is_finite() {
            format!("{:.1} %", 100.0 * self.max_density_error)
        } else {
            "-".into()
        };
        match &self.class {
            Class::Failed(m) => format!("{} {:.2}s", short(m), self.failed_at_s.unwrap_or(f64::NAN)),
            Class::NotRun => "not run".into(),
            Class::Broken(_) => "broken".into(),
            _ => density,
        }
    }
}

/// A monitor's name in a few letters, for a map's cell.
fn short(monitor: &str) -> &str {
    match monitor {
        "density" => "ρ",
        "wall crossing" => "wall",
        "left domain" => "out",
        "time step collapse" => "dt",
        "energy growth" => "E",
        "non finite" => "NaN",
        other => other,
    }
}

/// One `--sweep`: its axes (names and values in order) and its runs.
pub struct Sweep {
    pub axes: Vec<(String, Vec<String>)>,
    pub runs: Vec<StabilityRun>,
}

/// Write `stability.md`, `stability.json` and the maps into `out`, and the same report to
/// `report` (figures beside it) keeping what was written by hand below the marker.
pub fn write_report(out: &Path, scenario: &Path, sweeps: &[Sweep], report: Option<&Path>) -> Result<String, String> {
    let all: Vec<&StabilityRun> = sweeps.iter().flat_map(|s| &s.runs).collect();
    let json = serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?;
    write_atomically(&out.join("stability.json"), json.as_bytes()).map_err(|e| e.to_string())?;
    let md = report_text(out, "", scenario, sweeps)?;
    write_atomically(&out.join("stability.md"), md.as_bytes()).map_err(|e| e.to_string())?;
    if let Some(path) = report {
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        crate::output::csv::create_dir(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let stem = path.file_stem().map_or("stability".into(), |s| s.to_string_lossy().into_owned());
        let mut text = report_text(dir, &format!("{stem}."), scenario, sweeps)?;
        let marker = crate::study::report::HAND_WRITTEN;
        let kept = std::fs::read_to_string(path).ok().and_then(|old| old.find(marker).map(|at| old[at..].to_string()));
        text.push('\n');
        text.push_str(&kept.unwrap_or_else(|| format!("{marker}\n")));
        write_atomically(path, text.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(md)
}

fn report_text(dir: &Path, prefix: &str, scenario: &Path, sweeps: &[Sweep]) -> Result<String, String> {
    let mut md = format!(
        "# Stability of `{}`\n\nWritten by `sphwave stability`. Each run is classed by how it ended: stopped by a \
         health monitor (red, with the monitor and the time), warned of particles through walls or out of the \
         domain (orange), warned of energy growth (yellow), stable with some particle's density error past 1 % \
         (light green), stable (green). A cell shows the run's largest density error |ρ/ρ0 − 1|.\n",
        scenario.display()
    );
    for (k, sweep) in sweeps.iter().enumerate() {
        let names: Vec<String> = sweep.axes.iter().map(|(n, v)| format!("{n} = {}", v.join(", "))).collect();
        md.push_str(&format!("\n## Sweep {}: {}\n\n", k + 1, names.join("; ")));
        if sweep.axes.len() >= 2 {
            let file = format!("{prefix}sweep-{}.png", k + 1);
            draw_class_maps(&dir.join(&file), &maps(sweep), &LEGEND).map_err(|e| e.to_string())?;
            md.push_str(&format!("![stability maps of sweep {}]({file})\n\n", k + 1));
            md.push_str(&first_failures(sweep));
            md.push_str(&compressed(sweep));
        }
        md.push_str(&run_table(sweep));
    }
    Ok(md)
}

/// The values of every axis but the last two, one combination per map.
fn map_keys(sweep: &Sweep) -> Vec<Vec<(String, String)>> {
    let fixed = &sweep.axes[..sweep.axes.len() - 2];
    let mut keys: Vec<Vec<(String, String)>> = vec![Vec::new()];
    for (name, values) in fixed {
        keys = keys
            .into_iter()
            .flat_map(|k| {
                values.iter().map(move |v| {
                    let mut k = k.clone();
                    k.push((name.clone(), v.clone()));
                    k
                })
            })
            .collect();
    }
    keys
}

fn in_map<'a>(sweep: &'a Sweep, key: &'a [(String, String)]) -> impl Iterator<Item = &'a StabilityRun> {
    sweep.runs.iter().filter(move |r| key.iter().all(|(n, v)| r.value(n) == Some(v)))
}

fn key_title(key: &[(String, String)]) -> String {
    if key.is_empty() {
        "all runs".into()
    } else {
        key.iter().map(|(n, v)| format!("{n} = {v}")).collect::<Vec<_>>().join(", ")
    }
}

fn maps(sweep: &Sweep) -> Vec<ClassMap> {
    let n = sweep.axes.len();
    let (row_axis, column_axis) = (&sweep.axes[n - 2], &sweep.axes[n - 1]);
    map_keys(sweep)
        .iter()
        .map(|key| {
            let cells = row_axis
                .1
                .iter()
                .map(|row| {
                    column_axis
                        .1
                        .iter()
                        .map(|column| {
                            let run = in_map(sweep, key)
                                .find(|r| r.value(&row_axis.0) == Some(row) && r.value(&column_axis.0) == Some(column));
                            match run {
                                Some(r) => Cell { fill: r.class.colour(), text: r.cell_text() },
                                None => Cell { fill: Class::NotRun.colour(), text: "-".into() },
                            }
                        })
                        .collect()
                })
                .collect();
            ClassMap {
                title: key_title(key),
                row_label: row_axis.0.clone(),
                column_label: column_axis.0.clone(),
                rows: row_axis.1.clone(),
                columns: column_axis.1.clone(),
                cells,
            }
        })
        .collect()
}

/// For each map and column: the first row value (in sweep order) whose run the monitor stopped.
fn first_failures(sweep: &Sweep) -> String {
    let n = sweep.axes.len();
    let (row_axis, column_axis) = (&sweep.axes[n - 2], &sweep.axes[n - 1]);
    let mut md = format!("First run stopped along `{}`, for each `{}`:\n\n", row_axis.0, column_axis.0);
    let mut columns = vec![("map", Align::Left)];
    columns.extend(column_axis.1.iter().map(|c| (c.as_str(), Align::Right)));
    let rows: Vec<Vec<String>> = map_keys(sweep)
        .iter()
        .map(|key| {
            let mut row = vec![key_title(key)];
            row.extend(column_axis.1.iter().map(|column| {
                row_axis
                    .1
                    .iter()
                    .find_map(|value| {
                        in_map(sweep, key)
                            .find(|r| r.value(&row_axis.0) == Some(value) && r.value(&column_axis.0) == Some(column))
                            .and_then(|r| match &r.class {
                                Class::Failed(m) => Some(format!("{value} ({m})")),
                                _ => None,
                            })
                    })
                    .unwrap_or_else(|| "none".into())
            }));
            row
        })
        .collect();
    md.push_str(&table(&columns, &rows));
    md.push('\n');
    md
}

/// For each map and row: the column values at which the largest density error passed 1 %.
fn compressed(sweep: &Sweep) -> String {
    let n = sweep.axes.len();
    let (row_axis, column_axis) = (&sweep.axes[n - 2], &sweep.axes[n - 1]);
    let mut md = format!(
        "Where the largest density error passed 1 % (runs that finished or were stopped), `{}` values, for each `{}`:\n\n",
        column_axis.0, row_axis.0
    );
    let mut columns = vec![("map", Align::Left)];
    columns.extend(row_axis.1.iter().map(|r| (r.as_str(), Align::Right)));
    let rows: Vec<Vec<String>> = map_keys(sweep)
        .iter()
        .map(|key| {
            let mut row = vec![key_title(key)];
            row.extend(row_axis.1.iter().map(|value| {
                let over: Vec<&str> = column_axis
                    .1
                    .iter()
                    .filter(|column| {
                        in_map(sweep, key).any(|r| {
                            r.value(&row_axis.0) == Some(value)
                                && r.value(&column_axis.0) == Some(column.as_str())
                                && r.max_density_error > 0.01
                        })
                    })
                    .map(String::as_str)
                    .collect();
                if over.is_empty() {
                    "none".into()
                } else {
                    over.join(", ")
                }
            }));
            row
        })
        .collect();
    md.push_str(&table(&columns, &rows));
    md.push('\n');
    md
}

fn run_table(sweep: &Sweep) -> String {
    let columns = [
        ("run", Align::Left),
        ("class", Align::Left),
        ("simulated [s]", Align::Right),
        ("steps", Align::Right),
        ("wall [s]", Align::Right),
        ("max density error", Align::Right),
        ("max energy drift", Align::Right),
        ("max through walls", Align::Right),
    ];
    let percent = |x: f64| if x.is_finite() { format!("{:+.2} %", 100.0 * x) } else { "-".into() };
    let rows: Vec<Vec<String>> = sweep
        .runs
        .iter()
        .map(|r| {
            vec![
                r.name.clone(),
                r.class.word(),
                format!("{:.3}", r.simulated_s),
                r.steps.to_string(),
                format!("{:.1}", r.wall_time_s),
                percent(r.max_density_error).trim_start_matches('+').to_string(),
                percent(r.max_energy_drift),
                if r.max_crossed.is_finite() { format!("{:.0}", r.max_crossed) } else { "-".into() },
            ]
        })
        .collect();
    table(&columns, &rows)
}
