//! A validation report, not a test: the wall pressures of `scenarios/lobovsky_2014.wave` runs
//! against Lobovsky et al. (2014)'s record, written by `scripts/lobovsky_report.sh`:
//!     cargo run --release --example lobovsky_report -- --data DIR --out PAGE RUN_DIR...
//! Each run's sensor probes are averaged over 5 ms (a centred moving average, as the
//! experiment's sensors integrate over their area and the paper filters), and sensor 1's peak
//! and its time are set against the record's; the page holds one figure per sensor.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use sphwave::lab::markdown::{signed_percent, table, Align};
use sphwave::lab::output::plots::{Figure, Line, Table, EXPERIMENT, RUNS};
use sphwave::lab::output::{Manifest, RecordedValue};
use sphwave::lab::study::report::HAND_WRITTEN;

const USAGE: &str = "usage: lobovsky_report --data DIR --out PAGE RUN_DIR...";
/// The case's water depth H [m], density [kg/m³] and gravity [m/s²] of the record's scaling.
const DEPTH: f64 = 0.3;
const RHO: f64 = 1000.0;
const G: f64 = 9.81;
/// The averaging window of the pressures [s].
const WINDOW: f64 = 5e-3;
const SENSORS: [(&str, &str); 3] = [("sensor1", "z = 3 mm"), ("sensor3", "z = 30 mm"), ("sensor4", "z = 80 mm")];

/// One run: its label and each sensor's (t, p averaged) in s and Pa.
struct Run {
    label: String,
    sensors: Vec<Option<(Vec<f64>, Vec<f64>)>>,
    wall_s: f64,
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let (mut data, mut out, mut runs) = (None, None, Vec::new());
    while let Some(a) = args.next() {
        match a.as_str() {
            "--data" => data = args.next().map(PathBuf::from),
            "--out" => out = args.next().map(PathBuf::from),
            _ => runs.push(PathBuf::from(a)),
        }
    }
    let (Some(data), Some(out)) = (data, out) else {
        eprintln!("error: --data and --out are needed\n{USAGE}");
        return ExitCode::from(2);
    };
    match write_report(&data, &out, &runs) {
        Ok(()) => {
            println!("wrote     {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The record of one sensor in s and Pa: its columns are T = t sqrt(g/H) and p/(ρ g H).
fn record(data: &Path, sensor: &str) -> Result<(Vec<f64>, Vec<f64>), String> {
    let path = data.join(format!("{sensor}.txt"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (mut t, mut p) = (Vec::new(), Vec::new());
    for line in text.lines().filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty()) {
        let mut cols = line.split_whitespace().map(str::parse::<f64>);
        match (cols.next(), cols.next()) {
            (Some(Ok(x)), Some(Ok(y))) => {
                t.push(x / (G / DEPTH).sqrt());
                p.push(y * RHO * G * DEPTH);
            }
            _ => return Err(format!("{}: cannot read `{line}`", path.display())),
        }
    }
    Ok((t, p))
}

/// The centred moving average of p(t) over `WINDOW` (the samples are even in time).
fn averaged(t: &[f64], p: &[f64]) -> Vec<f64> {
    let dt = if t.len() > 1 { (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64 } else { 1.0 };
    let half = ((WINDOW / dt / 2.0).round() as usize).max(1);
    (0..p.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(half), (i + half).min(p.len() - 1));
            p[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64
        })
        .collect()
}

fn read_run(dir: &Path) -> Result<Run, String> {
    let manifest = std::fs::read_to_string(dir.join("manifest.json")).map_err(|e| format!("{}: {e}", dir.display()))?;
    let m = Manifest::from_json(&manifest).map_err(|e| format!("{}: {e}", dir.display()))?;
    let word = |name: &str| {
        m.parameters.iter().find(|p| p.name == name).map(|p| match &p.value {
            RecordedValue::Word(w) => w.clone(),
            RecordedValue::Number(x) => format!("{}", (x * 1e3).round()),
        })
    };
    let label = format!(
        "{} {} mm ({})",
        word("scheme").unwrap_or_else(|| "seed".into()),
        word("dp").unwrap_or_default(),
        word("boundary").unwrap_or_default()
    );
    let sensors = SENSORS
        .iter()
        .map(|(name, _)| {
            let t = Table::read(&dir.join("probes").join(format!("{name}.csv"))).ok()?;
            let (time, p) = (t.column("t")?.to_vec(), t.column("p")?.to_vec());
            let p = averaged(&time, &p);
            Some((time, p))
        })
        .collect();
    Ok(Run { label, sensors, wall_s: m.run.wall_time_s })
}

/// The first time p(t) passes `level`: when the front reaches the sensor.
fn rise(t: &[f64], p: &[f64], level: f64) -> Option<f64> {
    t.iter().zip(p).find(|(_, &p)| p > level).map(|(&t, _)| t)
}

/// (peak, its time) of p(t).
fn peak(t: &[f64], p: &[f64]) -> (f64, f64) {
    t.iter().zip(p).fold((f64::NEG_INFINITY, 0.0), |(best, at), (&t, &p)| if p > best { (p, t) } else { (best, at) })
}

fn write_report(data: &Path, out: &Path, dirs: &[PathBuf]) -> Result<(), String> {
    let runs: Vec<Run> = dirs.iter().map(|d| read_run(d)).collect::<Result<_, _>>()?;
    let folder = out.parent().unwrap_or(Path::new("."));
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("lobovsky");
    let (rt, rp) = record(data, "sensor1")?;
    let (record_peak, record_t) = peak(&rt, &rp);
    // The front's arrival: the pressure past a tenth of the record's peak.
    let level = 0.1 * record_peak;
    let record_rise = rise(&rt, &rp, level);
    let mut md = String::from(
        "# Lobovsky et al. (2014): dam-break pressures on the downstream wall\n\n\
         Written by `scripts/lobovsky_report.sh` (`examples/lobovsky_report.rs`) from the runs of \
         `scenarios/lobovsky_2014.wave` (H = 300 mm, the water released at t = 0). The probes read the \
         Shepard-interpolated fluid pressure half a 10 mm spacing in front of the wall, averaged over 5 ms; \
         the record is one digitised repetition of an experiment whose peaks spread widely between \
         repetitions (`data/lobovsky-2014/README.md`: compare a peak with a band of about ±25 %).\n\n",
    );
    let columns = [
        ("run", Align::Left),
        ("sensor 1 peak [kPa]", Align::Right),
        ("against the record", Align::Right),
        ("at [s]", Align::Right),
        ("later by [ms]", Align::Right),
        ("rises at [s]", Align::Right),
        ("wall time [s]", Align::Right),
    ];
    let mut rows = vec![vec![
        "record".to_string(),
        format!("{:.2}", record_peak / 1e3),
        String::new(),
        format!("{record_t:.3}"),
        String::new(),
        record_rise.map_or("-".into(), |r| format!("{r:.3}")),
        String::new(),
    ]];
    for run in &runs {
        let row = match &run.sensors[0] {
            Some((t, p)) => {
                let (pk, at) = peak(t, p);
                vec![
                    run.label.clone(),
                    format!("{:.2}", pk / 1e3),
                    signed_percent(pk / record_peak - 1.0),
                    format!("{at:.3}"),
                    format!("{:+.1}", (at - record_t) * 1e3),
                    rise(t, p, level).map_or("never".into(), |r| format!("{r:.3}")),
                    format!("{:.0}", run.wall_s),
                ]
            }
            None => vec![
                run.label.clone(),
                "no probe".into(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
            ],
        };
        rows.push(row);
    }
    md.push_str(&table(&columns, &rows));
    md.push_str(&format!(
        "\n\"rises at\": the first time the averaged pressure passes a tenth of the record's peak ({:.2} kPa), \
         when the front reaches the sensor; the peak of a run may be a later splash.\n\n",
        level / 1e3
    ));
    for (k, (sensor, height)) in SENSORS.iter().enumerate() {
        let (t, p) = record(data, sensor)?;
        let mut lines = vec![Line { label: "Lobovsky et al. 2014".into(), t: &t, v: &p, color: EXPERIMENT, width: 3 }];
        for (i, run) in runs.iter().enumerate() {
            if let Some((t, p)) = &run.sensors[k] {
                lines.push(Line { label: run.label.clone(), t, v: p, color: RUNS[i % RUNS.len()], width: 2 });
            }
        }
        let file = format!("{stem}.{sensor}.png");
        let figure = Figure {
            title: format!("{sensor} ({height}), pressure averaged over 5 ms"),
            x_label: "t [s]",
            y_label: "p [Pa]",
            lines,
        };
        figure.draw(&folder.join(&file)).map_err(|e| e.to_string())?;
        md.push_str(&format!("![{sensor}, {height}]({file})\n\n"));
    }
    // What is written by hand below the marker stays, as `sphwave study --report` keeps it.
    let kept = std::fs::read_to_string(out).ok().and_then(|old| old.find(HAND_WRITTEN).map(|at| old[at..].to_string()));
    md.push_str(&kept.unwrap_or_else(|| format!("{HAND_WRITTEN}\n")));
    std::fs::write(out, md).map_err(|e| format!("{}: {e}", out.display()))
}
