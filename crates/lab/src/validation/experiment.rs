//! The SPHERIC Test 1 measurements (`data/spheric-test1/`), prepared the way
//! `shared/checks/test1_force.py` scores against them: the two digitised force files merged,
//! averaged in 5 ms bins, then the seed's 13 ms triangular filter; the impulse of |F_x| over the
//! binned series (trapezoid rule). The velocity file is plotted as digitised.

use std::path::{Path, PathBuf};

use crate::output::plots::PlotError;
use sphwave_core::math::Real;
use sphwave_core::signal::{filter, impulse};

/// Where the repository keeps its copy of the data, relative to the working directory.
pub const DEFAULT_DIR: &str = "data/spheric-test1";
/// Scenario files whose name starts with this get [`DEFAULT_DIR`] by default.
pub const SCENARIO_PREFIX: &str = "spheric_test1";
/// The two independent digitisations of the same force curve, merged.
const FORCE_FILES: [&str; 2] = ["force_anuga.txt", "force_pysph.txt"];
const VELOCITY_FILE: &str = "velocity_pysph.txt";
/// Bin width for the digitised scatter [s] (the checker's `BIN`).
const BIN: Real = 0.005;
/// Full width of the triangular filter [s] (the seed paper's, the checker's `WINDOW`).
const FILTER_WIDTH: Real = 0.013;

/// A time series, times non-decreasing.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    pub t: Vec<Real>,
    pub v: Vec<Real>,
}

/// What a data folder holds; each part is absent when its files are.
#[derive(Debug, Clone)]
pub struct Experiment {
    pub dir: PathBuf,
    /// F_x [N], binned (not yet filtered).
    pub force: Option<Series>,
    /// u [m/s] at the velocity probe, as digitised (its own time origin).
    pub velocity: Option<Series>,
}

impl Experiment {
    /// Read the data files in `dir`. A missing folder is an error; a missing file is not.
    pub fn load(dir: &Path) -> Result<Experiment, PlotError> {
        if !dir.is_dir() {
            let source = std::io::Error::new(std::io::ErrorKind::NotFound, "no such data folder");
            return Err(PlotError::Io { path: dir.to_path_buf(), source });
        }
        let mut points = Vec::new();
        let mut any_force = false;
        for name in FORCE_FILES {
            let path = dir.join(name);
            if path.is_file() {
                points.extend(read_scatter(&path)?);
                any_force = true;
            }
        }
        let force = any_force.then(|| binned(points, BIN));
        let path = dir.join(VELOCITY_FILE);
        let velocity = if path.is_file() {
            let mut pts = read_scatter(&path)?;
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            Some(Series { t: pts.iter().map(|p| p.0).collect(), v: pts.iter().map(|p| p.1).collect() })
        } else {
            None
        };
        Ok(Experiment { dir: dir.to_path_buf(), force, velocity })
    }

    /// The data folder a run of `scenario_file_name` compares with when none is named: the
    /// repository's copy for the SPHERIC Test 1 scenarios, if the working directory has it.
    pub fn default_dir(scenario_file_name: &str) -> Option<PathBuf> {
        let dir = Path::new(DEFAULT_DIR);
        (scenario_file_name.starts_with(SCENARIO_PREFIX) && dir.is_dir()).then(|| dir.to_path_buf())
    }

    /// The binned force after the 13 ms triangular filter.
    pub fn filtered_force(&self) -> Option<Series> {
        self.force.as_ref().map(|f| Series { t: f.t.clone(), v: filter::triangular(&f.t, &f.v, FILTER_WIDTH) })
    }

    /// Cumulative impulse of |F_x| over the binned force [N s].
    pub fn impulse(&self) -> Option<Series> {
        self.force.as_ref().map(|f| {
            let magnitude: Vec<Real> = f.v.iter().map(|v| v.abs()).collect();
            Series { t: f.t.clone(), v: impulse::cumulative(&f.t, &magnitude) }
        })
    }
}

/// `t value` pairs, whitespace separated, `#` lines skipped.
fn read_scatter(path: &Path) -> Result<Vec<(Real, Real)>, PlotError> {
    let text = std::fs::read_to_string(path).map_err(PlotError::io(path))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut fields = line.split_whitespace().map(str::parse::<Real>);
        match (fields.next(), fields.next()) {
            (Some(Ok(t)), Some(Ok(v))) => out.push((t, v)),
            _ => {
                let message = format!("expected two numbers `t value`, found `{line}`");
                return Err(PlotError::Format { path: path.to_path_buf(), line: i + 1, message });
            }
        }
    }
    Ok(out)
}

/// The mean of the scatter in fixed bins [k·width, (k+1)·width), placed at the bin centres.
fn binned(mut points: Vec<(Real, Real)>, width: Real) -> Series {
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = Series::default();
    let mut current: Option<(i64, Real, usize)> = None;
    for (t, v) in points {
        let k = (t / width).floor() as i64;
        match &mut current {
            Some((bin, sum, n)) if *bin == k => {
                *sum += v;
                *n += 1;
            }
            _ => {
                if let Some((bin, sum, n)) = current {
                    out.t.push((bin as Real + 0.5) * width);
                    out.v.push(sum / n as Real);
                }
                current = Some((k, v, 1));
            }
        }
    }
    if let Some((bin, sum, n)) = current {
        out.t.push((bin as Real + 0.5) * width);
        out.v.push(sum / n as Real);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binning_averages_within_a_bin_and_centres_it() {
        let s = binned(vec![(0.006, 2.0), (0.001, 1.0), (0.004, 3.0), (-0.002, 5.0)], 0.005);
        assert_eq!(s.t, vec![-0.0025, 0.0025, 0.0075]);
        assert_eq!(s.v, vec![5.0, 2.0, 2.0]);
    }

    #[test]
    fn the_shipped_data_gives_the_readme_peak_of_about_33_newtons() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(DEFAULT_DIR);
        let exp = Experiment::load(&dir).unwrap();
        let f = exp.filtered_force().unwrap();
        let (i, peak) = f.v.iter().enumerate().fold((0, Real::MIN), |m, (i, &v)| if v > m.1 { (i, v) } else { m });
        assert!((28.0..38.0).contains(&peak), "peak {peak} N");
        assert!((0.38..0.43).contains(&f.t[i]), "at {} s", f.t[i]);
        assert!(exp.velocity.unwrap().t.len() > 100);
    }
}
