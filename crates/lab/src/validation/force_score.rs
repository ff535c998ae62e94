//! SPHERIC Test 1: a simulated column force scored against the measured one, figure for figure
//! as `shared/checks/test1_force.py` scores it (the independent checker the project is judged
//! with; `tests/force_score_agrees_with_checker.rs` holds the two together on a recorded run):
//!
//! - arrival: the first time the 13 ms triangular-filtered force exceeds 5 N;
//! - peak: the largest filtered force and its time;
//! - plateau: the mean filtered force over 0.5–0.8 s; trough: its minimum over 1.2–2.0 s;
//! - impulse: ∫ |F_x| dt of the raw simulated force (of the binned data) at 0.6, 1.2, 2.0 s;
//! - nrmse: the RMS difference of the filtered forces on a 5 ms grid over 0.3–2.0 s, over the
//!   measured peak.
//!
//! The simulated time is moved by a shift first: the one that lines up the arrivals, or a given
//! one (0: as simulated).

use sphwave_core::math::Real;
use sphwave_core::signal::filter;

/// Filtered force above which the bore has arrived [N].
pub const ARRIVAL_FORCE: Real = 5.0;
/// Full width of the seed's triangular filter [s].
pub const FILTER_WIDTH: Real = 0.013;
/// The times the impulse is read at [s].
pub const IMPULSE_TIMES: [Real; 3] = [0.6, 1.2, 2.0];
const PLATEAU: (Real, Real) = (0.5, 0.8);
const TROUGH: (Real, Real) = (1.2, 2.0);
const NRMSE_SPAN: (Real, Real) = (0.3, 2.0);
const NRMSE_STEP: Real = 0.005;

/// How the simulated time is moved before it is compared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shift {
    /// By the difference of the arrivals (0 if either never arrives).
    AlignArrivals,
    /// By this many seconds.
    Seconds(Real),
}

/// The figures of one force history.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ForceFigures {
    /// `None` when the filtered force never exceeds [`ARRIVAL_FORCE`].
    pub arrival_s: Option<Real>,
    pub peak_n: Real,
    pub peak_t_s: Real,
    /// NaN when no sample falls in the window.
    pub plateau_n: Real,
    pub trough_n: Real,
    /// At each of [`IMPULSE_TIMES`].
    pub impulse_ns: [Real; 3],
}

/// A simulation scored against the experiment.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ForceScore {
    /// Added to the simulated times [s].
    pub shift_s: Real,
    pub sim: ForceFigures,
    pub exp: ForceFigures,
    /// NaN when the simulation covers no point of the comparison grid.
    pub nrmse: Real,
    /// The first and last points of the comparison grid the shifted simulation covers [s].
    pub covered_s: Option<(Real, Real)>,
}

impl ForceScore {
    /// (simulated − measured) / |measured| of one figure.
    pub fn relative_error(&self, figure: impl Fn(&ForceFigures) -> Real) -> Real {
        let (s, e) = (figure(&self.sim), figure(&self.exp));
        if e != 0.0 {
            (s - e) / e.abs()
        } else {
            Real::NAN
        }
    }
}

/// A time series: sample times (non-decreasing) and values.
#[derive(Debug, Clone, Copy)]
pub struct Samples<'a> {
    pub t: &'a [Real],
    pub v: &'a [Real],
}

/// Score the raw simulated F_x (`sim`) against the measured force, binned but not filtered
/// (`exp`, as `Experiment::force` holds it).
pub fn score(sim: Samples, exp: Samples, shift: Shift) -> ForceScore {
    let exp_filtered = filter::triangular(exp.t, exp.v, FILTER_WIDTH);
    let sim_filtered = filter::triangular(sim.t, sim.v, FILTER_WIDTH);
    let shift_s = match shift {
        Shift::Seconds(s) => s,
        Shift::AlignArrivals => match (arrival(exp.t, &exp_filtered), arrival(sim.t, &sim_filtered)) {
            (Some(e), Some(s)) => e - s,
            _ => 0.0,
        },
    };
    let sim_t: Vec<Real> = sim.t.iter().map(|t| t + shift_s).collect();
    let sim_figures = figures(&sim_t, &sim_filtered, sim.v);
    let exp_figures = figures(exp.t, &exp_filtered, exp.v);
    let (nrmse, covered_s) = nrmse(&sim_t, &sim_filtered, exp.t, &exp_filtered, exp_figures.peak_n);
    ForceScore { shift_s, sim: sim_figures, exp: exp_figures, nrmse, covered_s }
}

/// The figures of a history from its filtered and raw values at times `t`.
fn figures(t: &[Real], filtered: &[Real], raw: &[Real]) -> ForceFigures {
    // The first of equal maxima, as Python's `max` picks it.
    let (mut peak_t_s, mut peak_n) = (Real::NAN, Real::NEG_INFINITY);
    for (&ti, &f) in t.iter().zip(filtered) {
        if f > peak_n {
            (peak_t_s, peak_n) = (ti, f);
        }
    }
    let window = |(a, b): (Real, Real)| t.iter().zip(filtered).filter(move |(&ti, _)| a <= ti && ti <= b).map(|p| *p.1);
    let count = window(PLATEAU).count();
    let plateau_n = if count > 0 { window(PLATEAU).sum::<Real>() / count as Real } else { Real::NAN };
    let trough_n = window(TROUGH).reduce(Real::min).unwrap_or(Real::NAN);
    ForceFigures {
        arrival_s: arrival(t, filtered),
        peak_n,
        peak_t_s,
        plateau_n,
        trough_n,
        impulse_ns: IMPULSE_TIMES.map(|end| impulse_until(t, raw, end)),
    }
}

fn arrival(t: &[Real], filtered: &[Real]) -> Option<Real> {
    t.iter().zip(filtered).find(|(_, &f)| f > ARRIVAL_FORCE).map(|(&ti, _)| ti)
}

/// ∫ |f| dt by the trapezoid rule up to `end`. The segment that straddles `end` is cut at it
/// with the trapezoid of its end values, as the checker cuts it.
fn impulse_until(t: &[Real], f: &[Real], end: Real) -> Real {
    let mut total = 0.0;
    for k in 1..t.len() {
        if t[k - 1] >= end {
            break;
        }
        total += 0.5 * (f[k - 1].abs() + f[k].abs()) * (t[k].min(end) - t[k - 1]);
    }
    total
}

/// Linear interpolation, held constant beyond the ends.
fn interpolate(t: &[Real], v: &[Real], at: Real) -> Real {
    let last = t.len() - 1;
    if at <= t[0] {
        return v[0];
    }
    if at >= t[last] {
        return v[last];
    }
    // The last sample at or before `at`.
    let hi = t.partition_point(|&x| x <= at).min(last);
    let lo = hi - 1;
    if t[hi] > t[lo] {
        v[lo] + (v[hi] - v[lo]) * (at - t[lo]) / (t[hi] - t[lo])
    } else {
        v[lo]
    }
}

/// The nrmse and the span of the grid it was taken over (NaN and `None` when nothing is covered).
fn nrmse(
    sim_t: &[Real],
    sim_f: &[Real],
    exp_t: &[Real],
    exp_f: &[Real],
    exp_peak: Real,
) -> (Real, Option<(Real, Real)>) {
    if sim_t.is_empty() || exp_t.is_empty() {
        return (Real::NAN, None);
    }
    let points = ((NRMSE_SPAN.1 - NRMSE_SPAN.0) / NRMSE_STEP) as usize + 1;
    let (first, last) = (sim_t[0], sim_t[sim_t.len() - 1]);
    let covered: Vec<Real> =
        (0..points).map(|k| NRMSE_SPAN.0 + NRMSE_STEP * k as Real).filter(|&t| first <= t && t <= last).collect();
    let (Some(&from), Some(&to)) = (covered.first(), covered.last()) else {
        return (Real::NAN, None);
    };
    let sum: Real =
        covered.iter().map(|&t| (interpolate(sim_t, sim_f, t) - interpolate(exp_t, exp_f, t)).powi(2)).sum();
    ((sum / covered.len() as Real).sqrt() / exp_peak, Some((from, to)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_impulse_of_a_constant_force_grows_linearly_and_is_cut_at_the_read_time() {
        let t: Vec<Real> = (0..=300).map(|k| k as Real * 0.01).collect();
        let f = vec![-2.0; t.len()];
        for end in IMPULSE_TIMES {
            assert!((impulse_until(&t, &f, end) - 2.0 * end).abs() < 1e-12);
        }
        // Cut mid-segment: 0.605 lies halfway through the segment from 0.60 to 0.61.
        assert!((impulse_until(&t, &f, 0.605) - 1.21).abs() < 1e-12);
    }

    #[test]
    fn a_history_scored_against_itself_shifted_is_lined_up_and_scores_zero_error() {
        // A smooth bump arriving at about 0.35 s, sampled every 1 ms; the "experiment" is the
        // same bump 0.05 s later, on a 5 ms grid.
        let bump = |t: Real| 30.0 * (-((t - 0.45) / 0.08).powi(2)).exp();
        let sim_t: Vec<Real> = (0..2100).map(|k| k as Real * 0.001).collect();
        let sim_v: Vec<Real> = sim_t.iter().map(|&t| bump(t)).collect();
        let exp_t: Vec<Real> = (0..400).map(|k| (k as Real + 0.5) * 0.005).collect();
        let exp_v: Vec<Real> = exp_t.iter().map(|&t| bump(t - 0.05)).collect();
        let s = score(Samples { t: &sim_t, v: &sim_v }, Samples { t: &exp_t, v: &exp_v }, Shift::AlignArrivals);
        // The measured arrival falls on its 5 ms grid: the shift is right to within one grid step.
        assert!((s.shift_s - 0.05).abs() <= 0.005, "shift {}", s.shift_s);
        assert!(s.relative_error(|f| f.peak_n).abs() < 0.01, "{s:?}");
        assert!(s.relative_error(|f| f.impulse_ns[2]).abs() < 0.01, "{s:?}");
        assert!(s.nrmse < 0.02, "{s:?}");
        let unshifted = score(Samples { t: &sim_t, v: &sim_v }, Samples { t: &exp_t, v: &exp_v }, Shift::Seconds(0.0));
        assert_eq!(unshifted.shift_s, 0.0);
        assert!(unshifted.nrmse > 10.0 * s.nrmse, "a 50 ms lag shows in the nrmse: {unshifted:?}");
    }
}
