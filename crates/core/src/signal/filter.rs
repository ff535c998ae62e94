//! The seed paper's triangular-weighted, double-sided moving time average (Silvester & Cleary,
//! §3: 13 ms, about 100 samples), on irregularly spaced samples:
//!
//! F̄(t_i) = Σ_j w_ij F(t_j) / Σ_j w_ij,  w_ij = 1 − |t_j − t_i| / (width / 2),
//!
//! over the samples with |t_j − t_i| ≤ width / 2 (those at exactly half the width weigh 0).
//! This is the definition of `triangular` in `shared/checks/test1_force.py`, sample for sample.

use std::ops::{Add, Mul};

use crate::math::Real;

/// The filtered series at every sample time. `times` must be non-decreasing. Cost
/// O(N · samples per window): the window slides, it is never searched from the start.
pub fn triangular<T>(times: &[Real], values: &[T], width: Real) -> Vec<T>
where
    T: Copy + Add<Output = T> + Mul<Real, Output = T>,
{
    assert_eq!(times.len(), values.len(), "one value per sample time");
    let half = 0.5 * width;
    let mut out = Vec::with_capacity(values.len());
    let mut lo = 0;
    for (i, &t) in times.iter().enumerate() {
        while times[lo] < t - half {
            lo += 1;
        }
        // The sample itself weighs 1, so the denominator is never 0.
        let mut num = values[i] * 0.0;
        let mut den = 0.0;
        for (&tj, &vj) in times[lo..].iter().zip(&values[lo..]) {
            if tj > t + half {
                break;
            }
            let w = 1.0 - (tj - t).abs() / half;
            if w > 0.0 {
                num = num + vj * w;
                den += w;
            }
        }
        out.push(num * (1.0 / den));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition applied literally: every sample weighs in, O(N²).
    fn reference(times: &[Real], values: &[Real], width: Real) -> Vec<Real> {
        let half = width / 2.0;
        times
            .iter()
            .map(|&t| {
                let (mut num, mut den) = (0.0, 0.0);
                for (&tj, &vj) in times.iter().zip(values) {
                    let w = 1.0 - (tj - t).abs() / half;
                    if w > 0.0 {
                        num += w * vj;
                        den += w;
                    }
                }
                num / den
            })
            .collect()
    }

    fn regular(n: usize, dt: Real) -> Vec<Real> {
        (0..n).map(|i| i as Real * dt).collect()
    }

    #[test]
    fn a_constant_series_stays_constant() {
        let t = regular(500, 1e-4);
        let f = vec![42.5; t.len()];
        for g in triangular(&t, &f, 0.013) {
            assert!((g - 42.5).abs() < 1e-12);
        }
    }

    #[test]
    fn a_linear_series_stays_linear_away_from_the_ends() {
        let (dt, width) = (1e-4, 0.013);
        let t = regular(1000, dt);
        let f: Vec<Real> = t.iter().map(|&t| 3.0 + 250.0 * t).collect();
        let g = triangular(&t, &f, width);
        let margin = (0.5 * width / dt).ceil() as usize + 1;
        for i in margin..t.len() - margin {
            assert!((g[i] - f[i]).abs() < 1e-9, "at {}: {} vs {}", t[i], g[i], f[i]);
        }
    }

    #[test]
    fn a_unit_spike_spreads_to_a_triangle_of_the_full_width() {
        // Binary fractions: sample times and their differences are exact, so the weight at
        // exactly half the width is exactly 0.
        let dt = 1.0 / 1024.0;
        let width = 20.0 * dt;
        let t = regular(101, dt);
        let mut f = vec![0.0; t.len()];
        f[50] = 1.0;
        let g = triangular(&t, &f, width);
        // Regular samples: every window holds the same weights, summing to half / dt.
        let den: Real = (-9..=9).map(|k: i32| 1.0 - (k.abs() as Real * dt) / (width / 2.0)).sum();
        for (i, &gi) in g.iter().enumerate() {
            let tri = (1.0 - (t[i] - t[50]).abs() / (width / 2.0)).max(0.0);
            assert!((gi - tri / den).abs() < 1e-12, "at {i}: {gi}");
        }
        // Non-zero exactly on the open interval of full width `width` around the spike.
        let support: Vec<usize> = (0..t.len()).filter(|&i| g[i] > 0.0).collect();
        assert_eq!((support[0], *support.last().unwrap()), (41, 59));
    }

    #[test]
    fn equals_the_quadratic_reference_on_irregular_samples() {
        let mut rng = 2024u64;
        let mut next = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng % 1_000_000) as Real / 1_000_000.0
        };
        let mut t = Vec::new();
        let mut now = 0.0;
        for _ in 0..2000 {
            now += 1e-5 + 4e-4 * next();
            t.push(now);
        }
        let f: Vec<Real> = (0..t.len()).map(|_| 200.0 * next() - 50.0).collect();
        let fast = triangular(&t, &f, 0.013);
        let slow = reference(&t, &f, 0.013);
        for (a, b) in fast.iter().zip(&slow) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }
}
