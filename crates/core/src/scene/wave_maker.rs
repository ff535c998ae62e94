//! A piston wave maker driven by the wave it is to make: linear (first-order) wavemaker theory.
//! For a regular wave of height H and period T in still water of depth d, the paddle's stroke S
//! (twice its amplitude) follows from Biesel's transfer function of a piston,
//! H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) (Dean & Dalrymple, "Water wave mechanics for
//! engineers and scientists", 1991, section 6.3), with k the wave number of the linear
//! dispersion relation w^2 = g k tanh(kd). First-order generation is accurate for gentle waves
//! (H / L of a few per cent at most); steeper ones come with bound and free second harmonics.

use std::f64::consts::PI;

use super::motion::DisplacementLaw;
use crate::math::Real;

/// The regular wave a wave maker is to make.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetWave {
    /// Crest-to-trough height H [m].
    pub height: Real,
    /// Period T [s].
    pub period: Real,
    /// Still-water depth d in front of the paddle [m].
    pub depth: Real,
    /// |g| [m/s^2].
    pub gravity: Real,
}

impl TargetWave {
    pub fn angular_frequency(&self) -> Real {
        2.0 * PI / self.period
    }

    /// k [1/m] with w^2 = g k tanh(kd), by Newton's method from Eckart's approximation (within
    /// 5 % everywhere), to machine precision in a few steps.
    pub fn wave_number(&self) -> Real {
        let (w, g, d) = (self.angular_frequency(), self.gravity, self.depth);
        let deep = w * w / g;
        let mut k = deep / (deep * d).tanh().sqrt();
        for _ in 0..50 {
            let t = (k * d).tanh();
            let f = g * k * t - w * w;
            let df = g * t + g * k * d * (1.0 - t * t);
            let step = f / df;
            k -= step;
            if step.abs() <= 1e-15 * k {
                break;
            }
        }
        k
    }

    pub fn wavelength(&self) -> Real {
        2.0 * PI / self.wave_number()
    }

    /// Phase speed c = w / k [m/s].
    pub fn celerity(&self) -> Real {
        self.angular_frequency() / self.wave_number()
    }

    /// Group velocity c_g = c (1 + 2kd / sinh 2kd) / 2 [m/s]: the speed at which the wave train's
    /// front, and its energy, travel.
    pub fn group_velocity(&self) -> Real {
        let kd2 = 2.0 * self.wave_number() * self.depth;
        0.5 * self.celerity() * (1.0 + kd2 / kd2.sinh())
    }

    /// H / S of a piston paddle (Biesel): kd in shallow water, 2 in deep water.
    pub fn piston_height_to_stroke(&self) -> Real {
        let kd2 = 2.0 * self.wave_number() * self.depth;
        2.0 * (kd2.cosh() - 1.0) / (kd2.sinh() + kd2)
    }

    /// The piston's stroke S [m], twice the amplitude of its displacement.
    pub fn piston_stroke(&self) -> Real {
        self.height / self.piston_height_to_stroke()
    }

    /// Steepness H / L.
    pub fn steepness(&self) -> Real {
        self.height / self.wavelength()
    }

    /// The wave and what linear theory gives for it, in words: `sphwave check` and
    /// `sphwave waves` print it.
    pub fn describe(&self) -> String {
        format!(
            "H = {} m, T = {} s in d = {} m: L = {:.4} m (kd = {:.3}, H/L = {:.4}), c = {:.4} m/s, c_g = {:.4} m/s",
            self.height,
            self.period,
            self.depth,
            self.wavelength(),
            self.wave_number() * self.depth,
            self.steepness(),
            self.celerity(),
            self.group_velocity()
        )
    }
}

/// A piston paddle making `target`: a sine of amplitude S / 2 at the wave's period, ramped up
/// over `ramp` seconds. The stroke is solved once, here, not at every step the paddle moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PistonWave {
    pub target: TargetWave,
    pub ramp: Real,
    amplitude: Real,
}

impl PistonWave {
    pub fn new(target: TargetWave, ramp: Real) -> Self {
        PistonWave { target, ramp, amplitude: 0.5 * target.piston_stroke() }
    }

    /// S / 2 [m].
    pub fn amplitude(&self) -> Real {
        self.amplitude
    }

    /// The displacement law it is: the sine of amplitude S / 2, phase 0, with its ramp.
    pub fn sine(&self) -> DisplacementLaw {
        DisplacementLaw::Sine { amplitude: self.amplitude, period: self.target.period, phase: 0.0, ramp: self.ramp }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave(period: Real, depth: Real) -> TargetWave {
        TargetWave { height: 0.02, period, depth, gravity: 9.81 }
    }

    #[test]
    fn the_wave_number_solves_the_dispersion_relation() {
        for (t, d) in [(0.5, 2.0), (1.2, 0.5), (3.0, 0.5), (20.0, 0.2)] {
            let w = wave(t, d);
            let k = w.wave_number();
            let omega = w.angular_frequency();
            assert!((9.81 * k * (k * d).tanh() / (omega * omega) - 1.0).abs() < 1e-13, "T {t} d {d}");
        }
    }

    #[test]
    fn celerity_and_group_velocity_have_their_deep_and_shallow_limits() {
        let deep = wave(0.5, 5.0); // kd about 80
        let c0 = 9.81 * 0.5 / (2.0 * PI);
        assert!((deep.celerity() / c0 - 1.0).abs() < 1e-12);
        assert!((deep.group_velocity() / (0.5 * c0) - 1.0).abs() < 1e-12);
        let shallow = wave(60.0, 0.1); // kd about 0.01
        let c = (9.81 * 0.1 as Real).sqrt();
        assert!((shallow.celerity() / c - 1.0).abs() < 1e-4);
        assert!((shallow.group_velocity() / c - 1.0).abs() < 1e-4);
    }

    #[test]
    fn biesel_piston_ratio_is_kd_in_shallow_water_and_two_in_deep_water() {
        let shallow = wave(60.0, 0.1);
        let kd = shallow.wave_number() * 0.1;
        assert!((shallow.piston_height_to_stroke() / kd - 1.0).abs() < 1e-4);
        assert!((wave(0.5, 5.0).piston_height_to_stroke() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_flume_wave_of_1_2_s_in_half_a_metre() {
        // Bisection of the dispersion relation, by hand: k = 3.0675 /m, kd = 1.534, L = 2.0483 m,
        // H / S = 2 (cosh 3.0675 - 1) / (sinh 3.0675 + 3.0675) = 1.4167.
        let w = TargetWave { height: 0.03, period: 1.2, depth: 0.5, gravity: 9.81 };
        assert!((w.wavelength() - 2.0483).abs() < 1e-4, "{}", w.wavelength());
        assert!((w.piston_height_to_stroke() - 1.4167).abs() < 1e-4, "{}", w.piston_height_to_stroke());
        let p = PistonWave::new(w, 2.4);
        assert!((p.amplitude() - 0.5 * 0.03 / w.piston_height_to_stroke()).abs() < 1e-15);
    }
}
