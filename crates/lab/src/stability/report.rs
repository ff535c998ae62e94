//! What a stability sweep found: each run classed by how it ended (stable, stable with the
//! bulk density error past 1 %, warned of particles through walls or out of the domain, warned
//! of energy growth, stopped by a health monitor, or broken otherwise), its bulk and largest
//! density errors and energy drift from its `health.csv`; maps of the classes over the last two
//! swept settings, one map per value of the others; the first failing value along each map's
//! rows; the settings whose bulk density error passed 1 %. Written as `stability.md` and
//! `stability.json`; a report kept in the docs holds a part written by hand under its title.
//!
//! The bulk density error is the 99.9th percentile of |ρ/ρ_h − 1| over the fluid (health.csv's
//! `density_error_p999`, `core/health/bulk_density.rs`), at its largest over the run: an impact
//! compresses the few particles it hits by about v/c, which is weakly compressible physics
//! working, so the largest single particle's error is no test of the scheme; the bulk's is.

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
    /// Stable, but the bulk density error passed 1 % (the seed's assumption) at some step.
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
            Class::Compressed => "stable, p99.9 density error > 1 %".into(),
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
    (RGBColor(170, 215, 120), "stable, p99.9 density error > 1 %"),
    (RGBColor(240, 210, 80), "energy growth warned"),
    (RGBColor(245, 150, 50), "particles through walls / out (warned)"),
    (RGBColor(210, 60, 50), "stopped by the monitor"),
    (RGBColor(120, 120, 120), "broken"),
];

/// The bulk density error a run may reach and still be weakly compressible: the seed's 1 %.
const BULK_LIMIT: f64 = 0.01;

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
    /// Largest over the run, from `health.csv` (NaN without it): the largest |ρ/ρ0 − 1| of a
    /// particle, and the 99.9th percentile of |ρ/ρ_h − 1| (the bulk's).
    pub max_density_error: f64,
    pub max_bulk_density_error: f64,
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
            max_bulk_density_error: largest("density_error_p999"),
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
        // A log from before the bulk figure existed: its single-particle warning stands in.
        let compressed = if run.max_bulk_density_error.is_nan() {
            warned("density error")
        } else {
            run.max_bulk_density_error > BULK_LIMIT
        };
        run.class = match (&m.run.status, &failure) {
            (RunStatus::Failed(_), Some(f)) => {
                run.failed_at_s = f["time_s"].as_f64();
                Class::Failed(f["monitor"].as_str().unwrap_or("?").replace('_', " "))
            }
            (RunStatus::Failed(why), None) => Class::Broken(why.chars().take(60).collect()),
            (RunStatus::Completed, _) if warned("wall crossing") || warned("out of the domain") => Class::Leaked,
            (RunStatus::Completed, _) if warned("energy growth") => Class::EnergyWarned,
            (RunStatus::Completed, _) if compressed => Class::Compressed,
            (RunStatus::Completed, _) => Class::Stable,
            (status, _) => Class::Broken(String::from(status.clone())),
        };
        run
    }

    fn value(&self, axis: &str) -> Option<&str> {
        self.grid.iter().find(|(n, _)| n == axis).map(|(_, v)| v.as_str())
    }

    /// The text in a map's cell: the bulk and the largest density error, or what stopped it.
    fn cell_text(&self) -> String {
        let density = match (self.max_bulk_density_error.is_finite(), self.max_density_error.is_finite()) {
            (true, true) => {
                format!("{:.1} / {:.0} %", 100.0 * self.max_bulk_density_error, 100.0 * self.max_density_error)
            }
            (false, true) => format!("{:.1} %", 100.0 * self.max_density_error),
            _ => "-".into(),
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

/// Where the part of a kept report written by hand ends (it starts at the study's
/// `HAND_WRITTEN` marker): the findings read from the maps come first, the maps after them.
pub const HAND_WRITTEN_END: &str =
    "<!-- End of the part written by hand: `sphwave stability` writes the sweeps below. -->";

/// Write `stability.md`, `stability.json` and the maps into `out`, and the same report to
/// `report` (figures beside it) keeping what was written by hand between the markers, under
/// the title (a report of the older layout, hand-written at its end, gives its end).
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
        let generated = report_text(dir, &format!("{stem}."), scenario, sweeps)?;
        let kept = std::fs::read_to_string(path).ok().and_then(|old| hand_written(&old));
        let text = with_hand_written(&generated, kept.as_deref());
        write_atomically(path, text.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(md)
}

/// The part of `old` written by hand, markers included; `None` if it has none.
fn hand_written(old: &str) -> Option<String> {
    let start = old.find(crate::study::report::HAND_WRITTEN)?;
    let end = old[start..].find(HAND_WRITTEN_END).map_or(old.len(), |at| start + at + HAND_WRITTEN_END.len());
    let mut part = old[start..end].trim_end().to_string();
    if !part.ends_with(HAND_WRITTEN_END) {
        part.push_str(&format!("\n\n{HAND_WRITTEN_END}"));
    }
    Some(part)
}

/// `generated` with the hand-written part (or empty markers) after its first paragraph block,
/// the title and the legend, before the first sweep.
fn with_hand_written(generated: &str, kept: Option<&str>) -> String {
    let empty = format!("{}\n\n{HAND_WRITTEN_END}", crate::study::report::HAND_WRITTEN);
    let part = kept.unwrap_or(&empty);
    let at = generated.find("\n## ").map_or(generated.len(), |i| i + 1);
    format!("{}{part}\n\n{}", &generated[..at], &generated[at..])
}

fn report_text(dir: &Path, prefix: &str, scenario: &Path, sweeps: &[Sweep]) -> Result<String, String> {
    let mut md = format!(
        "# Stability of `{}`\n\nWritten by `sphwave stability`. Each run is classed by how it ended: stopped by a \
         health monitor (red, with the monitor and the time), warned of particles through walls or out of the \
         domain (orange), warned of energy growth (yellow), stable with the bulk density error past 1 % at some \
         step (light green), stable (green). The bulk density error is the 99.9th percentile over the fluid of \
         |ρ/ρ_h − 1|, ρ_h the density at rest at the particle's depth below its column's free surface (health.csv's \
         `density_error_p999`): the impact compresses the few particles it hits by about v/c, which is weakly \
         compressible physics, so the largest single particle's |ρ/ρ0 − 1| is kept beside it but classes nothing. \
         A cell shows the run's largest bulk and largest single-particle density error over the run, in per cent \
         (`bulk / largest %`).\n",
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

/// A map's name: the values of the axes that differ between the sweep's maps (those swept at one
/// value are the same for all, named in the sweep's heading).
fn key_title(sweep: &Sweep, key: &[(String, String)]) -> String {
    let varied = |name: &str| sweep.axes.iter().any(|(n, values)| n == name && values.len() > 1);
    let parts: Vec<String> = key.iter().filter(|(n, _)| varied(n)).map(|(n, v)| format!("{n} = {v}")).collect();
    if parts.is_empty() {
        "all runs".into()
    } else {
        parts.join(", ")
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
                title: key_title(sweep, key),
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
            let mut row = vec![key_title(sweep, key)];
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

/// For each map and row: the column values at which the bulk density error passed 1 %.
fn compressed(sweep: &Sweep) -> String {
    let n = sweep.axes.len();
    let (row_axis, column_axis) = (&sweep.axes[n - 2], &sweep.axes[n - 1]);
    let mut md = format!(
        "Where the bulk (99.9th percentile) density error passed 1 % (runs that finished or were stopped), `{}` values, for each `{}`:\n\n",
        column_axis.0, row_axis.0
    );
    let mut columns = vec![("map", Align::Left)];
    columns.extend(row_axis.1.iter().map(|r| (r.as_str(), Align::Right)));
    let rows: Vec<Vec<String>> = map_keys(sweep)
        .iter()
        .map(|key| {
            let mut row = vec![key_title(sweep, key)];
            row.extend(row_axis.1.iter().map(|value| {
                let over: Vec<&str> = column_axis
                    .1
                    .iter()
                    .filter(|column| {
                        in_map(sweep, key).any(|r| {
                            r.value(&row_axis.0) == Some(value)
                                && r.value(&column_axis.0) == Some(column.as_str())
                                && r.max_bulk_density_error > BULK_LIMIT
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
        ("max p99.9 density error", Align::Right),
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
                percent(r.max_bulk_density_error).trim_start_matches('+').to_string(),
                percent(r.max_density_error).trim_start_matches('+').to_string(),
                percent(r.max_energy_drift),
                if r.max_crossed.is_finite() { format!("{:.0}", r.max_crossed) } else { "-".into() },
            ]
        })
        .collect();
    table(&columns, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::report::HAND_WRITTEN;

    const GENERATED: &str = "# Stability\n\nLegend.\n\n## Sweep 1: cfl\n\nmaps\n";

    #[test]
    fn the_hand_written_part_stands_under_the_title_before_the_sweeps() {
        let old = format!("# Old\n\n{HAND_WRITTEN}\n\nFindings.\n\n{HAND_WRITTEN_END}\n\n## Sweep 1: old maps\n");
        let text = with_hand_written(GENERATED, hand_written(&old).as_deref());
        assert_eq!(
            text,
            format!("# Stability\n\nLegend.\n\n{HAND_WRITTEN}\n\nFindings.\n\n{HAND_WRITTEN_END}\n\n## Sweep 1: cfl\n\nmaps\n")
        );
        // Written again from itself: the same.
        assert_eq!(with_hand_written(GENERATED, hand_written(&text).as_deref()), text);
    }

    #[test]
    fn a_report_of_the_older_layout_gives_its_end_as_the_hand_written_part() {
        let old = format!("# Old\n\n## Sweep 1\n\n{HAND_WRITTEN}\n\n## What the maps say\n\nFindings.\n");
        let text = with_hand_written(GENERATED, hand_written(&old).as_deref());
        assert!(
            text.starts_with(&format!("# Stability\n\nLegend.\n\n{HAND_WRITTEN}\n\n## What the maps say")),
            "{text}"
        );
        assert!(text.contains(&format!("Findings.\n\n{HAND_WRITTEN_END}\n\n## Sweep 1: cfl")), "{text}");
        let fresh = with_hand_written(GENERATED, hand_written("no markers").as_deref());
        assert!(fresh.contains(&format!("{HAND_WRITTEN}\n\n{HAND_WRITTEN_END}\n\n## Sweep 1")), "{fresh}");
    }
}
