//! Prescribed rigid motions of bodies: an obstacle's `motion = sine { .. }` or `table { .. }`,
//! a translation along a fixed direction. The box a scenario writes is the body's pose at
//! t = 0; a motion is the displacement from it.

use std::f64::consts::PI;

use crate::math::{Aabb, Real, Vec3};

use super::wave_maker::PistonWave;

/// A body translated along `direction` (a unit vector) by `law`'s displacement.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyMotion {
    pub direction: Vec3,
    pub law: DisplacementLaw,
}

/// Displacement [m] along a direction against time.
#[derive(Debug, Clone, PartialEq)]
pub enum DisplacementLaw {
    /// a r(t) sin(2π t / period + phase), less its value at t = 0; r rises from 0 to 1 over
    /// `ramp` as a half cosine (so the velocity starts from zero and has no kink at the ramp's
    /// end), or is 1 throughout when `ramp` is 0.
    Sine { amplitude: Real, period: Real, phase: Real, ramp: Real },
    /// (time [s], displacement [m]) rows, linear in between, held before the first row and
    /// after the last; less the displacement at t = 0.
    Table(Vec<(Real, Real)>),
    /// A piston paddle making a target wave: the sine of amplitude S / 2 that Biesel's transfer
    /// function gives (phase 0), ramped as `Sine`'s.
    Wave(PistonWave),
}

impl DisplacementLaw {
    /// (displacement from the pose at t = 0 [m], its rate [m/s]) at `t`.
    pub fn at(&self, t: Real) -> (Real, Real) {
        let (s, v) = self.raw(t);
        (s - self.raw(0.0).0, v)
    }

    fn raw(&self, t: Real) -> (Real, Real) {
        match self {
            DisplacementLaw::Sine { amplitude, period, phase, ramp } => {
                let omega = 2.0 * PI / period;
                let (r, dr) = ramp_at(t, *ramp);
                let (sin, cos) = (omega * t + phase).sin_cos();
                (amplitude * r * sin, amplitude * (dr * sin + r * omega * cos))
            }
            DisplacementLaw::Table(rows) => table_at(rows, t),
            DisplacementLaw::Wave(w) => w.sine().raw(t),
        }
    }

    /// The least and greatest displacement the law ever reaches (bounds for a sine).
    pub fn extent(&self) -> (Real, Real) {
        let s0 = self.raw(0.0).0;
        match self {
            DisplacementLaw::Sine { amplitude, .. } => (-amplitude.abs() - s0, amplitude.abs() - s0),
            DisplacementLaw::Wave(w) => w.sine().extent(),
            DisplacementLaw::Table(rows) => rows
                .iter()
                .fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), &(_, s)| (lo.min(s - s0), hi.max(s - s0))),
        }
    }

    /// The fastest the body moves [m/s] (a bound for a sine with a ramp).
    pub fn top_speed(&self) -> Real {
        match self {
            DisplacementLaw::Sine { amplitude, period, ramp, .. } => {
                let ramp_rate = if *ramp > 0.0 { PI / (2.0 * ramp) } else { 0.0 };
                amplitude.abs() * (2.0 * PI / period + ramp_rate)
            }
            DisplacementLaw::Table(rows) => table_top_speed(rows),
            DisplacementLaw::Wave(w) => w.sine().top_speed(),
        }
    }
}

impl BodyMotion {
    /// (displacement, velocity) of the body at `t`.
    pub fn at(&self, t: Real) -> (Vec3, Vec3) {
        let (s, v) = self.law.at(t);
        (self.direction * s, self.direction * v)
    }

    /// Every place `shape` takes over the motion, as one box.
    pub fn swept(&self, shape: &Aabb) -> Aabb {
        let (lo, hi) = self.law.extent();
        let (a, b) = (self.direction * lo, self.direction * hi);
        Aabb { min: shape.min + a.inf(&b), max: shape.max + a.sup(&b) }
    }
}

/// The ramp factor and its rate at `t`.
fn ramp_at(t: Real, ramp: Real) -> (Real, Real) {
    if ramp <= 0.0 || t >= ramp {
        (1.0, 0.0)
    } else if t <= 0.0 {
        (0.0, 0.0)
    } else {
        let x = PI * t / ramp;
        (0.5 * (1.0 - x.cos()), 0.5 * PI / ramp * x.sin())
    }
}

/// Linear interpolation in a (time, value) table and its slope: before the first row the first
/// value, after the last row the last value, at rest. Shared with the gates' lift tables.
pub fn table_at(rows: &[(Real, Real)], t: Real) -> (Real, Real) {
    let Some(&(t0, h0)) = rows.first() else { return (0.0, 0.0) };
    if t <= t0 {
        return (h0, 0.0);
    }
    for w in rows.windows(2) {
        let ((ta, ha), (tb, hb)) = (w[0], w[1]);
        if t <= tb {
            let v = (hb - ha) / (tb - ta);
            return (ha + v * (t - ta), v);
        }
    }
    (rows[rows.len() - 1].1, 0.0)
}

/// The steepest slope of a (time, value) table.
pub fn table_top_speed(rows: &[(Real, Real)]) -> Real {
    rows.windows(2)
        .filter(|w| w[1].0 > w[0].0)
        .map(|w| ((w[1].1 - w[0].1) / (w[1].0 - w[0].0)).abs())
        .fold(0.0, Real::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(phase: Real, ramp: Real) -> DisplacementLaw {
        DisplacementLaw::Sine { amplitude: 0.01, period: 2.0, phase, ramp }
    }

    #[test]
    fn a_sine_starts_from_the_written_pose_and_its_rate_is_its_derivative() {
        for law in [sine(0.0, 0.0), sine(1.0, 0.0), sine(0.3, 1.5)] {
            assert_eq!(law.at(0.0).0, 0.0);
            for t in [0.1, 0.7, 1.2, 1.49, 1.51, 3.3] {
                let h = 1e-6;
                let numeric = (law.at(t + h).0 - law.at(t - h).0) / (2.0 * h);
                assert!((numeric - law.at(t).1).abs() < 1e-8, "{law:?} at {t}: {numeric} vs {}", law.at(t).1);
                assert!(law.at(t).1.abs() <= law.top_speed() + 1e-12);
                let (lo, hi) = law.extent();
                assert!(law.at(t).0 >= lo - 1e-12 && law.at(t).0 <= hi + 1e-12);
            }
        }
    }

    #[test]
    fn a_ramped_sine_starts_at_rest_and_reaches_its_amplitude() {
        let law = sine(0.0, 1.0);
        assert_eq!(law.at(0.0), (0.0, 0.0));
        // After the ramp, a quarter period after a zero crossing: the full amplitude.
        assert!((law.at(2.5).0 - 0.01).abs() < 1e-12);
    }

    #[test]
    fn a_wave_maker_moves_as_the_sine_of_half_its_biesel_stroke() {
        let target = crate::scene::TargetWave { height: 0.03, period: 1.2, depth: 0.5, gravity: 9.81 };
        let wave = DisplacementLaw::Wave(PistonWave::new(target, 2.4));
        let same =
            DisplacementLaw::Sine { amplitude: 0.5 * target.piston_stroke(), period: 1.2, phase: 0.0, ramp: 2.4 };
        for t in [0.0, 0.3, 1.7, 2.4, 5.05] {
            assert_eq!(wave.at(t), same.at(t));
        }
        assert_eq!(wave.extent(), same.extent());
        assert_eq!(wave.top_speed(), same.top_speed());
    }

    #[test]
    fn a_table_interpolates_from_its_value_at_zero() {
        let law = DisplacementLaw::Table(vec![(0.0, 0.1), (1.0, 0.3), (2.0, 0.2)]);
        assert_eq!(law.at(0.0), (0.0, 0.0));
        let (s, v) = law.at(0.5);
        assert!((s - 0.1).abs() < 1e-12 && (v - 0.2).abs() < 1e-12);
        let (lo, hi) = law.extent();
        assert!(lo == 0.0 && (hi - 0.2).abs() < 1e-12);
        assert!((law.top_speed() - 0.2).abs() < 1e-12);
    }

    #[test]
    fn the_swept_box_covers_both_ends_of_the_stroke() {
        let m = BodyMotion { direction: Vec3::new(-1.0, 0.0, 0.0), law: sine(0.0, 0.0) };
        let b = Aabb { min: Vec3::new(0.1, 0.0, 0.0), max: Vec3::new(0.2, 1.0, 1.0) };
        let s = m.swept(&b);
        assert!((s.min.x - 0.09).abs() < 1e-12 && (s.max.x - 0.21).abs() < 1e-12);
        assert_eq!((s.min.y, s.max.z), (0.0, 1.0));
    }
}
