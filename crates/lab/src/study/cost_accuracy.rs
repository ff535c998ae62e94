//! The speed–accuracy part of a study's report: each scored run's wall time against its error
//! (impulse at 1.2 s, nrmse, peak; arrivals lined up), as a table and as one PNG of three
//! log-log charts, with another code's scores (`--reference`) beside them.
//!
//! A grid study's runs are joined into series along its last `--grid` parameter (the spacing,
//! refined step by step), one series per combination of the others; a study of declared
//! variants draws each variant as a labelled point.

use std::path::Path;

use crate::markdown::{count, signed_percent, table, Align};
use crate::output::plots::{draw_log_log_panels, LabelledPoint, LogLogPanel, PointSeries};
use crate::study::fronts::{self, FrontPoint};
use crate::study::report::VariantRun;
use crate::validation::force_score::ForceScore;
use crate::validation::reference_scores::ReferenceScore;

/// One point of the chart and row of the table: a run of sphwave or of the reference code.
struct Cost {
    /// The series it belongs to (`boundary=dynamic, sound_factor=20`, `variants`, `reference`).
    series: String,
    /// Written beside its point (`12mm`, `A`).
    point: String,
    /// The table's first column.
    name: String,
    particles: Option<usize>,
    steps: Option<u64>,
    wall_time_s: f64,
    /// Relative errors, aligned: impulse at 1.2 and 2.0 s, peak; and nrmse.
    impulse_1_2: f64,
    impulse_2_0: f64,
    peak: f64,
    nrmse: f64,
    reference: bool,
}

impl Cost {
    fn of_run(r: &VariantRun, s: &ForceScore) -> Cost {
        let (series, point) = r.series_and_point().unwrap_or_else(|| ("variants".to_string(), r.variant.clone()));
        Cost {
            series: if series.is_empty() { "sphwave".into() } else { series },
            point,
            name: r.variant.clone(),
            particles: Some(r.particles),
            steps: Some(r.steps),
            wall_time_s: r.wall_time_s,
            impulse_1_2: s.relative_error(|f| f.impulse_ns[1]),
            impulse_2_0: s.relative_error(|f| f.impulse_ns[2]),
            peak: s.relative_error(|f| f.peak_n),
            nrmse: s.nrmse,
            reference: false,
        }
    }

    fn of_reference(r: &ReferenceScore) -> Cost {
        Cost {
            series: "reference".into(),
            point: r.label.clone(),
            name: r.label.clone(),
            particles: None,
            steps: None,
            wall_time_s: r.wall_time_s,
            impulse_1_2: r.impulse[1],
            impulse_2_0: r.impulse[2],
            peak: r.peak,
            nrmse: r.nrmse,
            reference: true,
        }
    }
}

/// The report's section: chart `<prefix>cost.png` drawn into `dir`, then the table.
pub fn section(dir: &Path, prefix: &str, runs: &[VariantRun], references: &[ReferenceScore]) -> Result<String, String> {
    let costs: Vec<Cost> = runs
        .iter()
        .filter_map(|r| r.aligned.as_ref().map(|s| Cost::of_run(r, s)))
        .chain(references.iter().map(Cost::of_reference))
        .collect();
    if costs.iter().all(|c| c.reference) {
        return Ok(String::new());
    }
    let file = format!("{prefix}cost.png");
    draw(&dir.join(&file), &costs).map_err(|e| e.to_string())?;
    let mut md = String::from(
        "\n## Cost against accuracy\n\nWall time of each run (all its steps, probes and output, on the \
         threads it was given) against its errors with the arrivals lined up; log scales. Errors are \
         drawn as their size (|error|).\n\n",
    );
    md.push_str(&format!("![wall time against impulse, nrmse and peak errors]({file})\n\n"));
    md.push_str(&cost_table(&costs));
    let points: Vec<FrontPoint> = costs
        .iter()
        .filter(|c| !c.reference && c.series != "variants")
        .map(|c| FrontPoint {
            series: c.series.clone(),
            point: c.point.clone(),
            wall_time_s: c.wall_time_s,
            errors: [c.impulse_1_2.abs(), c.impulse_2_0.abs(), c.nrmse, c.peak.abs()],
        })
        .collect();
    md.push_str(&fronts::section(&points));
    Ok(md)
}

fn cost_table(costs: &[Cost]) -> String {
    let columns = [
        ("run", Align::Left),
        ("particles", Align::Right),
        ("steps", Align::Right),
        ("wall [s]", Align::Right),
        ("impulse 1.2 s", Align::Right),
        ("impulse 2.0 s", Align::Right),
        ("peak", Align::Right),
        ("nrmse", Align::Right),
    ];
    let rows: Vec<Vec<String>> = costs
        .iter()
        .map(|c| {
            vec![
                c.name.clone(),
                c.particles.map_or("-".into(), count),
                c.steps.map_or("-".into(), |s| s.to_string()),
                format!("{:.0}", c.wall_time_s),
                signed_percent(c.impulse_1_2),
                signed_percent(c.impulse_2_0),
                signed_percent(c.peak),
                if c.nrmse.is_finite() { format!("{:.3}", c.nrmse) } else { "n/a".into() },
            ]
        })
        .collect();
    table(&columns, &rows)
}

/// Series in order of first appearance; a grid's series are joined, variants and references not.
fn series(costs: &[Cost], error: fn(&Cost) -> f64) -> Vec<PointSeries> {
    let mut out: Vec<PointSeries> = Vec::new();
    for c in costs {
        let point = LabelledPoint { x: c.wall_time_s, y: error(c).abs(), label: c.point.clone() };
        match out.iter_mut().find(|s| s.label == c.series) {
            Some(s) => s.points.push(point),
            None => out.push(PointSeries {
                label: c.series.clone(),
                points: vec![point],
                joined: !c.reference && c.series != "variants",
                reference: c.reference,
            }),
        }
    }
    out
}

fn draw(path: &Path, costs: &[Cost]) -> Result<(), crate::output::plots::PlotError> {
    let panels = [
        LogLogPanel {
            title: "Impulse error at 1.2 s".into(),
            y_label: "|error| (fraction)",
            series: series(costs, |c| c.impulse_1_2),
        },
        LogLogPanel {
            title: "nrmse of the filtered force".into(),
            y_label: "nrmse",
            series: series(costs, |c| c.nrmse),
        },
        LogLogPanel {
            title: "Peak force error".into(),
            y_label: "|error| (fraction)",
            series: series(costs, |c| c.peak),
        },
    ];
    draw_log_log_panels(path, "wall time [s]", &panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cost(series: &str, point: &str, reference: bool) -> Cost {
        Cost {
            series: series.into(),
            point: point.into(),
            name: point.into(),
            particles: None,
            steps: None,
            wall_time_s: 10.0,
            impulse_1_2: -0.2,
            impulse_2_0: 0.1,
            peak: 0.5,
            nrmse: 0.1,
            reference,
        }
    }

    #[test]
    fn grid_points_join_into_one_series_per_other_setting_and_errors_are_drawn_as_sizes() {
        let costs = [
            cost("boundary=repulsive", "20mm", false),
            cost("boundary=dynamic", "20mm", false),
            cost("boundary=repulsive", "12mm", false),
            cost("reference", "other 12 mm", true),
        ];
        let s = series(&costs, |c| c.impulse_1_2);
        assert_eq!(s.len(), 3);
        assert_eq!(s[0].points.iter().map(|p| p.label.as_str()).collect::<Vec<_>>(), ["20mm", "12mm"]);
        assert!(s[0].joined && !s[2].joined && s[2].reference);
        assert_eq!(s[0].points[0].y, 0.2);
    }

    #[test]
    fn the_table_marks_what_a_reference_did_not_report() {
        let mut c = cost("reference", "other", true);
        c.impulse_2_0 = f64::NAN;
        let t = cost_table(&[c]);
        assert!(t.contains("| other ") && t.contains("n/a") && t.contains("-20.0 %"));
    }
}
