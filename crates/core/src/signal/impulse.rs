//! Cumulative impulse of a force history, the seed's I = Σ_k |F|(t_k) δt (Silvester & Cleary,
//! §3), taken with the trapezoid rule over the actual sample times so that irregular sampling
//! does not bias it.

use crate::math::{Real, Vec3};

/// I(t_i) = Σ_{k < i} ½ (g_k + g_{k+1}) (t_{k+1} − t_k), starting from I(t_0) = 0.
pub fn cumulative(times: &[Real], integrand: &[Real]) -> Vec<Real> {
    assert_eq!(times.len(), integrand.len(), "one value per sample time");
    let mut total = 0.0;
    let mut out = Vec::with_capacity(times.len());
    for i in 0..times.len() {
        if i > 0 {
            total += 0.5 * (integrand[i - 1] + integrand[i]) * (times[i] - times[i - 1]);
        }
        out.push(total);
    }
    out
}

/// The impulse of the force magnitude |F| (the seed's definition).
pub fn of_magnitude(times: &[Real], forces: &[Vec3]) -> Vec<Real> {
    let magnitude: Vec<Real> = forces.iter().map(|f| f.norm()).collect();
    cumulative(times, &magnitude)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_force_over_a_time_gives_force_times_time() {
        // Irregular steps: the trapezoid rule is exact for a constant whatever the spacing.
        let t = [0.0, 0.25, 0.5, 1.0, 1.75, 2.0];
        let f = [Vec3::new(0.0, -3.0, 4.0); 6];
        let i = of_magnitude(&t, &f);
        assert_eq!(i[0], 0.0);
        assert_eq!(*i.last().unwrap(), 5.0 * 2.0);
    }

    #[test]
    fn the_magnitude_of_a_vector_series_is_integrated_not_its_components() {
        // Fx changes sign: a component integral would cancel, the magnitude's does not.
        let t = [0.0, 1.0, 2.0];
        let f = [Vec3::new(3.0, 4.0, 0.0), Vec3::new(-3.0, 4.0, 0.0), Vec3::new(0.0, 0.0, -12.0)];
        let i = of_magnitude(&t, &f);
        assert_eq!(i, vec![0.0, 5.0, 5.0 + 0.5 * (5.0 + 12.0)]);
    }
}
