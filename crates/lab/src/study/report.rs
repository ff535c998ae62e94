//! What a study found: for every variant its settings (from its run's manifest), its cost, and
//! its force scored against the experiment with the arrivals lined up and as simulated
//! (`validation::force_score`). Written as `study.md` and `study.json` in the study's folder.

use std::path::Path;

use serde::Serialize;

use crate::markdown::{count, signed_percent, table, Align};
use crate::output::plots::{Figure, Line, Table, EXPERIMENT, RUNS};
use crate::output::{write_atomically, Manifest, RecordedValue};
use crate::runs::plan::PlannedRun;
use crate::study::{convergence, cost_accuracy};
use crate::validation::experiment::Experiment;
use crate::validation::force_score::FILTER_WIDTH;
use crate::validation::force_score::{score, ForceScore, Samples, Shift};
use crate::validation::noise::{rms_above_cutoff, NoiseWindow};
use crate::validation::reference_scores::ReferenceScore;
use sphwave_core::signal::{filter, impulse};

/// One variant (or grid point) as its run folder holds it.
#[derive(Debug, Clone, Serialize)]
pub struct VariantRun {
    /// The variant's name or the grid point (`dp=12mm,boundary=dynamic`).
    pub variant: String,
    /// The grid point as (parameter, value); empty for a declared variant.
    pub grid: Vec<(String, String)>,
    /// `completed`, `failed: ...`, or `not run`.
    pub status: String,
    /// (name, value with unit) of every parameter in force.
    pub parameters: Vec<(String, String)>,
    pub particles: usize,
    /// The run's particle spacing [m] (0 when not run).
    pub spacing_m: f64,
    pub wall_time_s: f64,
    pub steps: u64,
    #[serde(skip)]
    force: Option<(Vec<f64>, Vec<f64>)>,
    pub aligned: Option<ForceScore>,
    pub unshifted: Option<ForceScore>,
    /// RMS of the raw F_x above 30 Hz over 0.5-1.5 s [N] (`validation::noise`).
    pub noise_n: Option<f64>,
}

impl VariantRun {
    /// Read `folder`'s manifest and the raw F_x of the force probe `probe`.
    pub fn read(planned: &PlannedRun, folder: &Path, probe: Option<&str>) -> VariantRun {
        let (variant, grid) = (planned.name.as_str(), planned.grid.clone());
        let manifest =
            std::fs::read_to_string(folder.join("manifest.json")).ok().and_then(|t| Manifest::from_json(&t).ok());
        let force = probe
            .and_then(|p| Table::read(&folder.join("probes").join(format!("{p}.csv"))).ok())
            .and_then(|t| Some((t.column("t")?.to_vec(), t.column("fx")?.to_vec())));
        let Some(m) = manifest else {
            return VariantRun {
                variant: variant.into(),
                grid,
                status: "not run".into(),
                parameters: Vec::new(),
                particles: 0,
                spacing_m: 0.0,
                wall_time_s: 0.0,
                steps: 0,
                force: None,
                aligned: None,
                unshifted: None,
                noise_n: None,
            };
        };
        let parameters = m
            .parameters
            .iter()
            .map(|p| {
                let value = match &p.value {
                    RecordedValue::Number(x) => {
                        format!("{x}{}", p.unit.as_deref().map_or(String::new(), |u| format!(" {u}")))
                    }
                    RecordedValue::Word(w) => w.clone(),
                };
                (p.name.clone(), value)
            })
            .collect();
        VariantRun {
            variant: variant.into(),
            grid,
            status: String::from(m.run.status.clone()),
            parameters,
            particles: m.particles.fluid + m.particles.boundary.iter().map(|b| b.count).sum::<usize>(),
            spacing_m: m.spacing_m,
            wall_time_s: m.run.wall_time_s,
            steps: m.run.steps,
            force,
            aligned: None,
            unshifted: None,
            noise_n: None,
        }
    }

    /// The series a grid run belongs to, the settings of every grid axis but the last
    /// (`boundary=dynamic, sound_factor=20`), and its place along the last (`12mm`); `None`
    /// for a declared variant.
    pub fn series_and_point(&self) -> Option<(String, String)> {
        let (last, others) = self.grid.split_last()?;
        Some((others.iter().map(|(n, v)| format!("{n}={v}")).collect::<Vec<_>>().join(", "), last.1.clone()))
    }

    fn scored(mut self, experiment: Option<&Experiment>) -> VariantRun {
        let measured = experiment.and_then(|e| e.force.as_ref());
        if let (Some((t, fx)), Some(m), true) = (&self.force, measured, self.status == "completed") {
            let (sim, exp) = (Samples { t, v: fx }, Samples { t: &m.t, v: &m.v });
            self.aligned = Some(score(sim, exp, Shift::AlignArrivals));
            self.unshifted = Some(score(sim, exp, Shift::Seconds(0.0)));
            self.noise_n = rms_above_cutoff(t, fx, &NoiseWindow::TEST1);
        }
        self
    }
}

/// The line after which a committed report is written by hand and kept when regenerated.
pub const HAND_WRITTEN: &str = "<!-- Written by hand from here on: `sphwave study --report` keeps it. -->";

/// What a report is about besides its runs.
pub struct ReportRequest<'a> {
    pub scenario: &'a Path,
    pub experiment: Option<&'a Experiment>,
    /// Another code's scores, set beside the runs' in the speed–accuracy table and chart.
    pub references: &'a [ReferenceScore],
}

/// Score every run, write `study.md` (figures `force.png`, `impulse.png`, `cost.png`) and
/// `study.json` into `out`, and the same report to `report` with its figures beside it; return
/// the markdown.
pub fn write_report(
    out: &Path,
    runs: &[VariantRun],
    request: &ReportRequest,
    report: Option<&Path>,
) -> Result<String, String> {
    let runs: Vec<VariantRun> = runs.iter().cloned().map(|r| r.scored(request.experiment)).collect();
    let json = serde_json::to_string_pretty(&runs).map_err(|e| e.to_string())?;
    write_atomically(&out.join("study.json"), json.as_bytes()).map_err(|e| e.to_string())?;
    let md = report_text(out, "", &runs, request)?;
    write_atomically(&out.join("study.md"), md.as_bytes()).map_err(|e| e.to_string())?;
    if let Some(path) = report {
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        crate::output::csv::create_dir(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let stem = path.file_stem().map_or("study".into(), |s| s.to_string_lossy().into_owned());
        let mut text = report_text(dir, &format!("{stem}."), &runs, request)?;
        // What people wrote below the marker in the last report (the reading of the numbers)
        // is kept; without the marker, it is added for them to write under.
        let kept =
            std::fs::read_to_string(path).ok().and_then(|old| old.find(HAND_WRITTEN).map(|at| old[at..].to_string()));
        text.push('\n');
        text.push_str(&kept.unwrap_or_else(|| format!("{HAND_WRITTEN}\n")));
        write_atomically(path, text.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(md)
}

/// The report's markdown, its figures drawn into `dir` with names starting with `prefix`.
fn report_text(dir: &Path, prefix: &str, runs: &[VariantRun], request: &ReportRequest) -> Result<String, String> {
    let (scenario, experiment) = (request.scenario, request.experiment);
    let mut md = format!(
        "# Study of `{}`\n\nWritten by `sphwave study`. Each variant ran into its own folder; the force is \
         scored as `shared/checks/test1_force.py` scores it{}.\n\n",
        scenario.display(),
        experiment.map_or(" (no experiment: unscored)".to_string(), |e| format!(", against {}", e.dir.display()))
    );
    md.push_str(&settings_table(runs));
    for (title, pick) in [
        ("Arrivals lined up", (|r: &VariantRun| r.aligned.as_ref()) as fn(&VariantRun) -> Option<&ForceScore>),
        ("As simulated (no shift)", |r: &VariantRun| r.unshifted.as_ref()),
    ] {
        md.push_str(&format!("\n## {title}\n\n"));
        md.push_str(&score_table(runs, pick));
    }
    if let Some(e) = experiment {
        // A grid's many runs would make the history plots unreadable: its chart is the
        // speed–accuracy one.
        if runs.iter().all(|r| r.grid.is_empty()) {
            md.push_str("\n## Against the experiment, arrivals lined up\n\n");
            for (file, what) in draw_comparisons(dir, prefix, runs, e)? {
                md.push_str(&format!("![{what}]({file})\n\n"));
            }
        }
        md.push_str(&cost_accuracy::section(dir, prefix, runs, request.references)?);
        md.push_str(&convergence::section(runs));
    }
    Ok(md)
}

fn settings_table(runs: &[VariantRun]) -> String {
    let names: Vec<String> = runs.first().map_or(vec![], |r| r.parameters.iter().map(|p| p.0.clone()).collect());
    let mut columns = vec![("variant", Align::Left), ("status", Align::Left)];
    columns.extend(names.iter().map(|n| (n.as_str(), Align::Right)));
    columns.extend([("particles", Align::Right), ("steps", Align::Right), ("wall [s]", Align::Right)]);
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            let mut row = vec![r.variant.clone(), r.status.clone()];
            row.extend(
                names.iter().map(|n| r.parameters.iter().find(|p| &p.0 == n).map_or(String::new(), |p| p.1.clone())),
            );
            row.extend([count(r.particles), r.steps.to_string(), format!("{:.0}", r.wall_time_s)]);
            row
        })
        .collect();
    table(&columns, &rows)
}

fn score_table(runs: &[VariantRun], pick: fn(&VariantRun) -> Option<&ForceScore>) -> String {
    let columns = [
        ("variant", Align::Left),
        ("shift [s]", Align::Right),
        ("arrival [s]", Align::Right),
        ("peak", Align::Right),
        ("plateau", Align::Right),
        ("impulse 0.6 s", Align::Right),
        ("impulse 1.2 s", Align::Right),
        ("impulse 2.0 s", Align::Right),
        ("nrmse", Align::Right),
        ("noise > 30 Hz [N]", Align::Right),
    ];
    let rows: Vec<Vec<String>> = runs
        .iter()
        .filter_map(|r| pick(r).map(|s| (r, s)))
        .map(|(r, s)| {
            vec![
                r.variant.clone(),
                format!("{:+.4}", s.shift_s),
                s.sim.arrival_s.map_or("never".into(), |a| format!("{a:.4}")),
                signed_percent(s.relative_error(|f| f.peak_n)),
                signed_percent(s.relative_error(|f| f.plateau_n)),
                signed_percent(s.relative_error(|f| f.impulse_ns[0])),
                signed_percent(s.relative_error(|f| f.impulse_ns[1])),
                signed_percent(s.relative_error(|f| f.impulse_ns[2])),
                format!("{:.3}", s.nrmse),
                r.noise_n.map_or("n/a".into(), |n| format!("{n:.2}")),
            ]
        })
        .collect();
    if rows.is_empty() {
        return "No completed run with a force probe to score.\n".into();
    }
    table(&columns, &rows)
}

/// One run's curves for the comparison figures: shifted times, filtered force, impulse.
struct Curve {
    label: String,
    t: Vec<f64>,
    force: Vec<f64>,
    impulse: Vec<f64>,
}

/// `force.png` (13 ms filtered force) and `impulse.png` (cumulative impulse of |F_x|) of every
/// scored run, moved by its aligning shift, over the experiment; (file name, caption) of each.
fn draw_comparisons(
    out: &Path,
    prefix: &str,
    runs: &[VariantRun],
    e: &Experiment,
) -> Result<Vec<(String, String)>, String> {
    let (Some(measured), Some(measured_impulse)) = (e.filtered_force(), e.impulse()) else { return Ok(Vec::new()) };
    let curves: Vec<Curve> = runs
        .iter()
        .filter_map(|r| Some((r, r.force.as_ref()?, r.aligned.as_ref()?)))
        .map(|(r, (t, fx), s)| {
            let magnitude: Vec<f64> = fx.iter().map(|f| f.abs()).collect();
            Curve {
                label: r.variant.clone(),
                t: t.iter().map(|t| t + s.shift_s).collect(),
                force: filter::triangular(t, fx, FILTER_WIDTH),
                impulse: impulse::cumulative(t, &magnitude),
            }
        })
        .collect();
    let force =
        comparison(&curves, "Force on the column, 13 ms filter", "F_x [N]", |c| &c.force, (&measured.t, &measured.v));
    let impulse = comparison(
        &curves,
        "Impulse of |F_x|",
        "impulse [N s]",
        |c| &c.impulse,
        (&measured_impulse.t, &measured_impulse.v),
    );
    let mut written = Vec::new();
    for (name, fig, caption) in
        [("force.png", force, "filtered force of every variant"), ("impulse.png", impulse, "impulse of every variant")]
    {
        let name = format!("{prefix}{name}");
        fig.draw(&out.join(&name)).map_err(|e| e.to_string())?;
        written.push((name, caption.to_string()));
    }
    Ok(written)
}

/// A figure of one quantity of every curve, and the experiment's.
fn comparison<'a>(
    curves: &'a [Curve],
    title: &str,
    y_label: &'static str,
    pick: fn(&Curve) -> &[f64],
    (t, v): (&'a [f64], &'a [f64]),
) -> Figure<'a> {
    let mut lines: Vec<Line> = curves
        .iter()
        .zip(RUNS.iter().cycle())
        .map(|(c, &color)| Line { label: c.label.clone(), t: &c.t, v: pick(c), color, width: 2 })
        .collect();
    lines.push(Line { label: "experiment".into(), t, v, color: EXPERIMENT, width: 3 });
    Figure { title: title.into(), x_label: "t [s]", y_label, lines }
}
