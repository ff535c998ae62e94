//! The high-frequency noise of a force history: the RMS of its part above a cut-off frequency,
//! from Welch's estimate of the power spectral density (Welch 1967). The raw column force of the
//! seed's scheme carries a sawtooth of about ±10 N near 50 Hz that the 13 ms filter only halves;
//! this is the figure that says by how much a scheme removes it, in newtons.
//!
//! The history (sampled every solver step, so unevenly) is interpolated linearly onto an even
//! grid over the window; each segment (half overlapping) loses its least-squares line
//! (detrended, so the slow rise and fall of the impact leaks nothing into the high band), is
//! weighted by a Hann window and transformed; the one-sided density, normalised so that it
//! integrates to the segment's variance, is averaged over segments and summed above the cut-off.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// Where and how the noise is measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseWindow {
    /// The time window [s].
    pub from: f64,
    pub to: f64,
    /// Frequencies above this count as noise [Hz].
    pub cutoff_hz: f64,
    /// The even sampling interval the history is interpolated to [s].
    pub sample_interval: f64,
    /// Length of one Welch segment [s]; the frequency resolution is its inverse.
    pub segment: f64,
}

impl NoiseWindow {
    /// Issue 17's measure for SPHERIC Test 1: 0.5-1.5 s (the plateau and its end, after the
    /// first impact), above 30 Hz, sampled at 2 kHz (the step is 0.2-0.5 ms), segments of
    /// 0.2 s (5 Hz resolution, 9 segments).
    pub const TEST1: NoiseWindow =
        NoiseWindow { from: 0.5, to: 1.5, cutoff_hz: 30.0, sample_interval: 5e-4, segment: 0.2 };
}

/// The RMS of `v(t)` above the window's cut-off, in `v`'s unit; `None` when the history does
/// not cover the window.
pub fn rms_above_cutoff(t: &[f64], v: &[f64], window: &NoiseWindow) -> Option<f64> {
    rms_by_band(t, v, window, &[window.cutoff_hz]).map(|bands| bands[0])
}

/// The bands `rms_by_band` splits Test 1's noise into [Hz]: the acoustic modes of a water body
/// of 0.1-0.3 m at a sound speed of 24 m/s (c0 / 4h is 20-60 Hz) fall in the first two; a
/// particle-scale rattle would sit in the last.
pub const TEST1_BANDS_HZ: [f64; 4] = [30.0, 60.0, 120.0, 250.0];

/// The RMS of `v(t)` in each band between successive `edges` [Hz], the last band up to the
/// Nyquist frequency; the bands' squares add up to the RMS above `edges[0]` squared.
pub fn rms_by_band(t: &[f64], v: &[f64], window: &NoiseWindow, edges: &[f64]) -> Option<Vec<f64>> {
    let (density, df) = welch_density(t, v, window)?;
    let band_of = |f: f64| edges.iter().rposition(|&e| f > e);
    let mut power = vec![0.0; edges.len()];
    for (k, d) in density.iter().enumerate() {
        if let Some(band) = band_of(k as f64 * df) {
            power[band] += d * df;
        }
    }
    Some(power.into_iter().map(f64::sqrt).collect())
}

/// Welch's one-sided power spectral density of `v(t)` over the window, averaged over its
/// segments, and its bin width [Hz].
fn welch_density(t: &[f64], v: &[f64], window: &NoiseWindow) -> Option<(Vec<f64>, f64)> {
    let n = t.len().min(v.len());
    if n < 2 || t[0] > window.from || t[n - 1] < window.to {
        return None;
    }
    let dt = window.sample_interval;
    let samples = ((window.to - window.from) / dt).floor() as usize + 1;
    let even = resample(&t[..n], &v[..n], window.from, dt, samples);
    let segment = ((window.segment / dt).round() as usize).max(8);
    if segment > even.len() {
        return None;
    }
    let step = segment / 2;
    let hann: Vec<f64> =
        (0..segment).map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / segment as f64).cos()).collect();
    let window_power: f64 = hann.iter().map(|w| w * w).sum();
    let fft = FftPlanner::<f64>::new().plan_fft_forward(segment);
    let bins = segment / 2 + 1;
    let mut density = vec![0.0; bins];
    let mut segments = 0;
    let mut start = 0;
    while start + segment <= even.len() {
        let part = detrended(&even[start..start + segment]);
        let mut buffer: Vec<Complex<f64>> = part.iter().zip(&hann).map(|(x, w)| Complex::new(x * w, 0.0)).collect();
        fft.process(&mut buffer);
        for (k, d) in density.iter_mut().enumerate() {
            // One-sided: every bin but 0 and Nyquist stands for its negative twin too.
            let twice = if k == 0 || 2 * k == segment { 1.0 } else { 2.0 };
            *d += twice * buffer[k].norm_sqr() * dt / window_power;
        }
        segments += 1;
        start += step;
    }
    density.iter_mut().for_each(|d| *d /= segments as f64);
    Some((density, 1.0 / (segment as f64 * dt)))
}

/// `samples` values of the piecewise-linear v(t) from `from`, every `dt`.
fn resample(t: &[f64], v: &[f64], from: f64, dt: f64, samples: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(samples);
    let mut j = 0;
    for i in 0..samples {
        let at = from + i as f64 * dt;
        while j + 2 < t.len() && t[j + 1] < at {
            j += 1;
        }
        let (t0, t1) = (t[j], t[j + 1]);
        let s = if t1 > t0 { ((at - t0) / (t1 - t0)).clamp(0.0, 1.0) } else { 0.0 };
        out.push(v[j] + s * (v[j + 1] - v[j]));
    }
    out
}

/// `x` less its least-squares line.
fn detrended(x: &[f64]) -> Vec<f64> {
    let n = x.len() as f64;
    let mean_i = (n - 1.0) / 2.0;
    let mean_x = x.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, &xi) in x.iter().enumerate() {
        let di = i as f64 - mean_i;
        sxy += di * (xi - mean_x);
        sxx += di * di;
    }
    let slope = sxy / sxx;
    x.iter().enumerate().map(|(i, &xi)| xi - mean_x - slope * (i as f64 - mean_i)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 5 N at 10 Hz, a ramp of 20 N/s and 2 N at 50 Hz, sampled unevenly (as a solver does):
    /// above 30 Hz only the 50 Hz tone counts, RMS 2/√2 N.
    #[test]
    fn the_rms_above_the_cutoff_is_that_of_the_tones_above_it() {
        let mut t = vec![0.0];
        while *t.last().unwrap() < 2.0 {
            let k = t.len() as f64;
            t.push(t.last().unwrap() + 3e-4 * (1.0 + 0.3 * (0.37 * k).sin()));
        }
        let tone = |a: f64, f: f64, x: f64| a * (2.0 * std::f64::consts::PI * f * x).sin();
        let v: Vec<f64> = t.iter().map(|&x| 20.0 * x + tone(5.0, 10.0, x) + tone(2.0, 50.0, x)).collect();
        let rms = rms_above_cutoff(&t, &v, &NoiseWindow::TEST1).expect("covered");
        assert!((rms / (2.0 / 2f64.sqrt()) - 1.0).abs() < 0.03, "{rms}");
        let quiet: Vec<f64> = t.iter().map(|&x| 20.0 * x + tone(5.0, 10.0, x)).collect();
        let rms = rms_above_cutoff(&t, &quiet, &NoiseWindow::TEST1).expect("covered");
        assert!(rms < 0.05, "leakage of the 10 Hz tone and the ramp: {rms}");
        assert_eq!(rms_above_cutoff(&t[..100], &v[..100], &NoiseWindow::TEST1), None);
    }

    /// 2 N at 50 Hz and 1 N at 180 Hz: each in its own band, none in the others.
    #[test]
    fn each_tone_is_found_in_its_band() {
        let t: Vec<f64> = (0..8000).map(|i| i as f64 * 2.5e-4).collect();
        let tone = |a: f64, f: f64, x: f64| a * (2.0 * std::f64::consts::PI * f * x).sin();
        let v: Vec<f64> = t.iter().map(|&x| tone(2.0, 50.0, x) + tone(1.0, 180.0, x)).collect();
        let bands = rms_by_band(&t, &v, &NoiseWindow::TEST1, &TEST1_BANDS_HZ).expect("covered");
        let expected = [2.0 / 2f64.sqrt(), 0.0, 1.0 / 2f64.sqrt(), 0.0];
        for (band, (got, want)) in bands.iter().zip(expected).enumerate() {
            assert!((got - want).abs() < 0.03, "band {band}: {got} against {want}");
        }
        let total = rms_above_cutoff(&t, &v, &NoiseWindow::TEST1).unwrap();
        assert!((bands.iter().map(|b| b * b).sum::<f64>().sqrt() - total).abs() < 1e-12);
    }
}
