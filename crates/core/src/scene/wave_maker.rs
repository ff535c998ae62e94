//! A wave maker driven by the wave it is to make: linear (first-order) wavemaker theory. For a
//! regular wave of height H and period T in still water of depth d, the paddle's stroke S (twice
//! its amplitude at the still-water level) follows from Biesel's transfer functions (Dean &
//! Dalrymple, "Water wave mechanics for engineers and scientists", 1991, section 6.3): a piston,
//! H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd); a flap hinged on the bed,
//! H / S = 4 (sinh kd / kd) (kd sinh kd - cosh kd + 1) / (sinh 2kd + 2kd); k the wave number of
//! the linear dispersion relation w^2 = g k tanh(kd). First-order generation is accurate for gentle waves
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

    /// H / S of a flap hinged on the bed (Biesel), S its stroke at the still-water level: kd / 2
    /// in shallow water (half the piston's: the flap barely moves the water near the bed), 2 in
    /// deep water (where the piston's and the flap's motions near the surface agree).
    pub fn flap_height_to_stroke(&self) -> Real {
        let kd = self.wave_number() * self.depth;
        4.0 * (kd.sinh() / kd) * (kd * kd.sinh() - kd.cosh() + 1.0) / ((2.0 * kd).sinh() + 2.0 * kd)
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

/// The kind of paddle a wave maker is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paddle {
    /// Translated: every depth moves alike.
    Piston,
    /// Turned about a hinge on the bed: the motion grows linearly from the bed to the surface.
    Flap,
}

/// A paddle making `target`: a sine at the wave's period, ramped up over `ramp` seconds, of
/// amplitude S / 2 [m] for a piston, or for a flap the angle θ0 [rad] at which its face crosses
/// the still-water level S / 2 from the hinge line, d tan θ0 = S / 2. The stroke is solved once,
/// here, not at every step the paddle moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveMaker {
    pub target: TargetWave,
    pub ramp: Real,
    pub paddle: Paddle,
    amplitude: Real,
}

impl WaveMaker {
    pub fn piston(target: TargetWave, ramp: Real) -> Self {
        WaveMaker { target, ramp, paddle: Paddle::Piston, amplitude: 0.5 * target.piston_stroke() }
    }

    pub fn flap(target: TargetWave, ramp: Real) -> Self {
        let half_stroke = 0.5 * target.height / target.flap_height_to_stroke();
        WaveMaker { target, ramp, paddle: Paddle::Flap, amplitude: (half_stroke / target.depth).atan() }
    }

    /// The sine's amplitude: S / 2 [m] for a piston, θ0 [rad] for a flap.
    pub fn amplitude(&self) -> Real {
        self.amplitude
    }

    /// The stroke S [m] at the still-water level.
    pub fn stroke(&self) -> Real {
        match self.paddle {
            Paddle::Piston => 2.0 * self.amplitude,
            Paddle::Flap => 2.0 * self.target.depth * self.amplitude.tan(),
        }
    }

    /// The displacement law it is: the sine of its amplitude, phase 0, with its ramp.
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
        let p = WaveMaker::piston(w, 2.4);
        assert!((p.amplitude() - 0.5 * 0.03 / w.piston_height_to_stroke()).abs() < 1e-15);
        assert!((p.stroke() - 0.03 / 1.4167).abs() < 1e-5);
    }

    #[test]
    fn biesel_flap_ratio_is_half_kd_in_shallow_water_and_two_in_deep_water() {
        let shallow = wave(60.0, 0.1);
        let kd = shallow.wave_number() * 0.1;
        assert!((shallow.flap_height_to_stroke() / (0.5 * kd) - 1.0).abs() < 1e-4);
        // Deep: 2 (kd - 1) / kd to leading order, so 2 within 1/kd.
        let deep = wave(0.5, 5.0);
        let kd = deep.wave_number() * 5.0;
        assert!((deep.flap_height_to_stroke() - 2.0 * (kd - 1.0) / kd).abs() < 1e-9);
    }

    #[test]
    fn a_flap_for_a_flume_wave_of_1_2_s_in_half_a_metre() {
        // kd = 1.5337 (above): sinh kd = 2.2099, cosh kd = 2.4256, sinh 2kd = 10.7205, so
        // H / S = 4 (2.2099 / 1.5337)(1.5337 · 2.2099 − 2.4256 + 1)/(10.7205 + 3.0675) = 0.8208.
        let w = TargetWave { height: 0.03, period: 1.2, depth: 0.5, gravity: 9.81 };
        assert!((w.flap_height_to_stroke() - 0.8208).abs() < 1e-4, "{}", w.flap_height_to_stroke());
        let flap = WaveMaker::flap(w, 2.4);
        // The face crosses the still-water level S / 2 from the hinge's vertical.
        assert!((w.depth * flap.amplitude().tan() - 0.5 * 0.03 / w.flap_height_to_stroke()).abs() < 1e-15);
        assert!((flap.stroke() * w.flap_height_to_stroke() - 0.03).abs() < 1e-15);
    }
}
