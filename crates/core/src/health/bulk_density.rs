//! The density error of the bulk of the fluid: the 99.9th percentile of |ρ/ρ_h − 1| over the
//! fluid particles, ρ_h the density at rest at each particle's depth (`hydrostatic.rs`). The
//! largest |ρ/ρ0 − 1| of any particle (the census's) is set by the impact itself: a jet hitting a
//! wall at speed v compresses the water by about v/c (the water-hammer relation), which is the
//! weakly compressible physics working, not failing, and by the hydrostatic compression of the
//! deepest water. The percentile ignores the few particles of the impact (one in a thousand) and
//! the water's own weight, so it says whether the fluid as a whole stayed weakly compressible.
//! Measured only when the scene logs its health (`health { log = true }`): one more pass over the
//! fluid and a selection, never a sort.

use super::hydrostatic::WaterColumns;
use crate::math::Real;
use crate::solver::{is_own, FluidState};

/// Of every thousand particles, this many of the largest errors are left above the percentile
/// (1: the 99.9th percentile). Whole numbers, so the rank is exact for any particle count.
const LEFT_ABOVE_PER_THOUSAND: usize = 1;

/// The 99.9th percentile of |ρ/ρ_h − 1| over `fluid`'s own particles with finite values (0 when
/// there is none). `surface` is the columns' free surface as [`WaterColumns::surface`] made it;
/// empty when gravity does not point down, and then ρ_h = ρ0. `errors` is scratch space, kept
/// by the caller so that a step allocates nothing.
pub fn bulk_density_error(
    fluid: &FluidState,
    columns: &WaterColumns,
    surface: &[Real],
    rho0: Real,
    errors: &mut Vec<Real>,
) -> Real {
    errors.clear();
    for (k, (p, &rho)) in fluid.pos.iter().zip(&fluid.rho).enumerate() {
        if !is_own(&fluid.halo, k) || !rho.is_finite() || !p.iter().all(|x| x.is_finite()) {
            continue;
        }
        let rest = if surface.is_empty() { 1.0 } else { columns.rest_density_factor(surface, p) };
        errors.push((rho / (rho0 * rest) - 1.0).abs());
    }
    upper_percentile(errors)
}

/// The value with `n / 1000` values above it (nearest rank: the 99.9th percentile when n is a
/// multiple of 1000, the largest value below 1000 values); 0 for no values. Reorders `values`.
pub fn upper_percentile(values: &mut [Real]) -> Real {
    let n = values.len();
    if n == 0 {
        return 0.0;
    }
    let rank = n - 1 - n * LEFT_ABOVE_PER_THOUSAND / 1000;
    *values.select_nth_unstable_by(rank, Real::total_cmp).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_compressed_particle_in_ten_thousand_is_left_above_the_percentile() {
        let mut errors = vec![0.001; 10_000];
        errors[1234] = 0.2;
        assert_eq!(upper_percentile(&mut errors), 0.001);
        // Eleven are more than a thousandth: the percentile is theirs.
        let mut errors = vec![0.001; 10_000];
        for e in errors.iter_mut().take(11) {
            *e = 0.2;
        }
        assert_eq!(upper_percentile(&mut errors), 0.2);
    }

    #[test]
    fn below_a_thousand_particles_the_percentile_is_the_largest() {
        let mut errors: Vec<Real> = (0..999).map(|i| i as Real).collect();
        assert_eq!(upper_percentile(&mut errors), 998.0);
        assert_eq!(upper_percentile(&mut []), 0.0);
    }

    #[test]
    fn the_rank_is_the_same_in_any_order() {
        let sorted: Vec<Real> = (0..5000).map(|i| i as Real).collect();
        let mut reversed: Vec<Real> = sorted.iter().rev().copied().collect();
        // 5 values above: 4999 .. 4995; the percentile is 4994.
        assert_eq!(upper_percentile(&mut sorted.clone()), 4994.0);
        assert_eq!(upper_percentile(&mut reversed), 4994.0);
    }
}
