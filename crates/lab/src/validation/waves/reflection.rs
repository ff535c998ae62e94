//! Incident and reflected waves from two gauges (Goda & Suzuki, 1976, "Estimation of incident
//! and reflected waves in random wave experiments", Proc. 15th ICCE): at one frequency the record
//! at x is Re[(I e^{-ikx} + R e^{ikx}) e^{iwt}], so the complex amplitudes Z_1, Z_2 at two
//! stations a distance D apart give I and R by a 2 x 2 solve, well posed while sin kD is not
//! near 0 (Goda and Suzuki keep 0.05 < D / L < 0.45).

use nalgebra::Complex;

/// The wave travelling in +x (incident) and in -x (reflected), as complex amplitudes at x = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separated {
    pub incident: Complex<f64>,
    pub reflected: Complex<f64>,
}

impl Separated {
    /// K_r = |R| / |I|.
    pub fn coefficient(&self) -> f64 {
        self.reflected.norm() / self.incident.norm()
    }
}

/// Why two gauges cannot separate the waves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IllPosed {
    /// D / L of the pair.
    pub spacing_in_wavelengths: f64,
}

/// I and R from the amplitudes `z1`, `z2` at `x1`, `x2`, for wave number `k`; refused when the
/// gauges' spacing D / L lies within 0.05 of a multiple of one half.
pub fn separate(z1: Complex<f64>, x1: f64, z2: Complex<f64>, x2: f64, k: f64) -> Result<Separated, IllPosed> {
    let spacing = ((x2 - x1) * k / (2.0 * std::f64::consts::PI)).abs();
    let off_half = (2.0 * spacing - (2.0 * spacing).round()).abs() / 2.0;
    if off_half < 0.05 {
        return Err(IllPosed { spacing_in_wavelengths: spacing });
    }
    let e = |x: f64| Complex::from_polar(1.0, k * x);
    // Z_j = I e^{-ik x_j} + R e^{ik x_j}; Cramer's rule with det = e^{ik(x2-x1)} - e^{-ik(x2-x1)}.
    let det = e(x2 - x1) - e(x1 - x2);
    let incident = (z1 * e(x2) - z2 * e(x1)) / det;
    let reflected = (z2 * e(-x1) - z1 * e(-x2)) / det;
    Ok(Separated { incident, reflected })
}

/// The wave number a travelling wave's phase lag between two stations gives: arg(Z_1 / Z_2) is
/// k D less a whole number of turns, the number taken nearest to `expected_k` D.
pub fn wave_number_from_lag(z1: Complex<f64>, x1: f64, z2: Complex<f64>, x2: f64, expected_k: f64) -> f64 {
    let d = x2 - x1;
    let lag = (z1 / z2).arg(); // in (-pi, pi]
    let turn = 2.0 * std::f64::consts::PI;
    let turns = ((expected_k * d - lag) / turn).round();
    (lag + turns * turn) / d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(i: Complex<f64>, r: Complex<f64>, k: f64, x: f64) -> Complex<f64> {
        i * Complex::from_polar(1.0, -k * x) + r * Complex::from_polar(1.0, k * x)
    }

    #[test]
    fn a_known_pair_of_waves_is_separated() {
        let k = 3.0675;
        let (i, r) = (Complex::from_polar(0.02, 0.3), Complex::from_polar(0.0016, -2.1));
        for (x1, x2) in [(2.0, 2.5), (3.1, 3.4), (1.0, 0.7)] {
            let s = separate(record(i, r, k, x1), x1, record(i, r, k, x2), x2, k).unwrap();
            assert!((s.incident - i).norm() < 1e-12 && (s.reflected - r).norm() < 1e-12);
            assert!((s.coefficient() - 0.08).abs() < 1e-10);
        }
    }

    #[test]
    fn gauges_half_a_wavelength_apart_are_refused() {
        let k = 2.0 * std::f64::consts::PI / 2.0; // L = 2 m
        let z = Complex::new(0.01, 0.0);
        assert!(separate(z, 1.0, z, 2.02, k).is_err());
        assert!(separate(z, 1.0, z, 3.0, k).is_err());
        assert!(separate(z, 1.0, z, 1.05, k).is_err());
        assert!(separate(z, 1.0, z, 1.5, k).is_ok());
    }

    #[test]
    fn the_phase_lag_of_a_travelling_wave_gives_its_wave_number() {
        let k = 3.0675;
        let i = Complex::from_polar(0.02, 1.0);
        let none = Complex::new(0.0, 0.0);
        // Two gauges 2.7 m apart: more than one wavelength, so the whole turns come from the guess.
        let (z1, z2) = (record(i, none, k, 0.5), record(i, none, k, 3.2));
        let found = wave_number_from_lag(z1, 0.5, z2, 3.2, 0.9 * k);
        assert!((found - k).abs() < 1e-12, "{found}");
    }
}
