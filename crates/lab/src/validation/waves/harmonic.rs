//! One gauge's record over a window: its component at the wave's frequency (a least-squares fit
//! of mean, drift and one harmonic) and its zero-up-crossing wave heights.

use nalgebra::{Complex, Matrix4, Vector4};

/// A record's fit over whole periods: y(t) = mean + drift (t - t_mid) + Re(amplitude e^{i w t}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// The complex amplitude Z = a - i b of a cos wt + b sin wt [m]; |Z| is half the height of the
    /// first harmonic, arg Z its phase.
    pub amplitude: Complex<f64>,
    /// Mean level over the window [m].
    pub mean: f64,
    /// Its drift [m/s].
    pub drift: f64,
    /// The window actually fitted: the whole periods from the window's start.
    pub from: f64,
    pub to: f64,
}

/// The samples of (t, y) with from <= t < to (half open, so that a window of whole periods
/// takes each phase once).
fn within<'a>(t: &'a [f64], y: &'a [f64], from: f64, to: f64) -> impl Iterator<Item = (f64, f64)> + 'a {
    t.iter().zip(y).filter(move |(&ti, _)| ti >= from && ti < to).map(|(&ti, &yi)| (ti, yi))
}

/// Fit over as many whole periods as fit in [from, to] (so the mean and the harmonic do not leak
/// into each other); `None` when less than one period or fewer than 8 samples lie there.
pub fn fit_harmonic(t: &[f64], y: &[f64], period: f64, from: f64, to: f64) -> Option<Harmonic> {
    // (A window of exactly n periods, up to rounding, is n periods.)
    let periods = ((to - from) / period + 1e-9).floor();
    if periods < 1.0 {
        return None;
    }
    let to = from + periods * period;
    let mid = 0.5 * (from + to);
    let w = 2.0 * std::f64::consts::PI / period;
    let mut normal = Matrix4::<f64>::zeros();
    let mut rhs = Vector4::<f64>::zeros();
    let mut n = 0;
    // A sample a rounding error short of the end is the next period's first: left out.
    for (ti, yi) in within(t, y, from, to - 1e-9 * period) {
        let (s, c) = (w * ti).sin_cos();
        let basis = Vector4::new(1.0, ti - mid, c, s);
        normal += basis * basis.transpose();
        rhs += basis * yi;
        n += 1;
    }
    if n < 8 {
        return None;
    }
    let x = normal.lu().solve(&rhs)?;
    Some(Harmonic { amplitude: Complex::new(x[2], -x[3]), mean: x[0], drift: x[1], from, to })
}

/// The heights (crest minus trough) of the waves between successive zero-up-crossings of
/// y - mean in [from, to], the crossing times found by linear interpolation; a wave cut by the
/// window's ends is left out.
pub fn zero_up_crossing_heights(t: &[f64], y: &[f64], mean: f64, from: f64, to: f64) -> Vec<f64> {
    let samples: Vec<(f64, f64)> = within(t, y, from, to).map(|(ti, yi)| (ti, yi - mean)).collect();
    let mut heights = Vec::new();
    let mut wave: Option<(f64, f64)> = None; // (crest, trough) since the last up-crossing
    for pair in samples.windows(2) {
        let ((_, a), (_, b)) = (pair[0], pair[1]);
        if let Some((crest, trough)) = &mut wave {
            *crest = crest.max(a);
            *trough = trough.min(a);
        }
        if a < 0.0 && b >= 0.0 {
            if let Some((crest, trough)) = wave {
                heights.push(crest - trough);
            }
            wave = Some((b, b));
        }
    }
    heights
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn record(f: impl Fn(f64) -> f64, dt: f64, end: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..=(end / dt).round() as usize).map(|i| i as f64 * dt).collect();
        let y = t.iter().map(|&ti| f(ti)).collect();
        (t, y)
    }

    #[test]
    fn the_fit_recovers_amplitude_phase_mean_and_drift() {
        let (period, a, phase) = (1.2, 0.02, 0.7);
        let w = 2.0 * PI / period;
        let (t, y) = record(|t| 0.5 + 1e-4 * (t - 6.0) + a * (w * t + phase).cos(), 0.01, 12.0);
        let h = fit_harmonic(&t, &y, period, 0.3, 11.9).unwrap();
        assert!((h.amplitude.norm() - a).abs() < 1e-9, "{}", h.amplitude.norm());
        assert!((h.amplitude.arg() - phase).abs() < 1e-7, "{}", h.amplitude.arg());
        assert!((h.drift - 1e-4).abs() < 1e-9);
        assert!((h.mean - (0.5 + 1e-4 * (0.5 * (h.from + h.to) - 6.0))).abs() < 1e-9);
        assert!((h.to - h.from - 9.0 * period).abs() < 1e-12);
    }

    #[test]
    fn a_second_harmonic_leaves_the_first_harmonic_alone() {
        let w = 2.0 * PI / 1.2;
        let (t, y) = record(|t| 0.02 * (w * t).cos() + 0.004 * (2.0 * w * t).cos(), 0.005, 12.0);
        let h = fit_harmonic(&t, &y, 1.2, 0.0, 12.0).unwrap();
        // (The drift's regressor t - t_mid is odd about the window's middle only up to one sample,
        // so it takes a few 1e-9 m of the harmonics.)
        assert!((h.amplitude.norm() - 0.02).abs() < 1e-8 && h.drift.abs() < 1e-6, "{h:?}");
        let heights = zero_up_crossing_heights(&t, &y, 0.0, 0.0, 12.0);
        assert_eq!(heights.len(), 9); // ten periods, the cut first and last waves left out
        for hi in heights {
            // crest 0.024 at wt = 0, trough -0.016 at wt = pi (by hand): the crossing height is the
            // whole profile's, 0.040, where the first harmonic's is 2 x 0.02 as well.
            assert!((hi - 0.04).abs() < 1e-6, "{hi}");
        }
    }

    #[test]
    fn zero_crossing_heights_of_a_sine_are_its_height() {
        let (t, y) = record(|t| 0.015 * (2.0 * PI * t / 0.8).sin(), 0.002, 8.0);
        let heights = zero_up_crossing_heights(&t, &y, 0.0, 0.1, 7.9);
        // Up-crossings at 0.8, 1.6, ..., 7.2 s inside the window: eight whole waves.
        assert_eq!(heights.len(), 8);
        assert!(heights.iter().all(|h| (h - 0.03).abs() < 1e-5), "{heights:?}");
    }

    #[test]
    fn too_short_a_window_has_no_fit() {
        let (t, y) = record(|t| t.sin(), 0.01, 2.0);
        assert!(fit_harmonic(&t, &y, 1.2, 0.0, 1.0).is_none());
    }
}
