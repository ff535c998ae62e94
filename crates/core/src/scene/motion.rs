//! Prescribed rigid motions of bodies: an obstacle's `motion = sine { .. }`, `table { .. }` or
//! `wave { .. }`, a translation along a fixed direction or a rotation about a fixed hinge line.
//! The shape a scenario writes is the body's pose at t = 0; a motion is the displacement (or
//! the turn) from it.

use std::f64::consts::PI;

use nalgebra::{Rotation3, Unit};

use crate::math::{Aabb, Real, Vec3};

use super::wave_maker::WaveMaker;

/// A body moved along its `path` by `law`'s value: metres along a direction, or radians about
/// a hinge.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyMotion {
    pub path: MotionPath,
    pub law: DisplacementLaw,
}

/// How a body moves with its law's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionPath {
    /// Translated along this unit vector by the value [m].
    Along(Vec3),
    /// Turned by the value [rad] about the line through `hinge` along the unit vector `axis`,
    /// by the right-hand rule (a flap hinged on the floor with `axis` = +y tips its top
    /// towards +x for a positive angle).
    About { hinge: Vec3, axis: Vec3 },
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
    /// A paddle making a target wave: the sine that Biesel's transfer function gives for a
    /// piston (amplitude S / 2 [m]) or a flap (its angle [rad]), phase 0, ramped as `Sine`'s.
    Wave(WaveMaker),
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
    /// Where the body stands at `t`, and how fast it moves.
    pub fn at(&self, t: Real) -> BodyPose {
        let (s, rate) = self.law.at(t);
        match self.path {
            MotionPath::Along(direction) => BodyPose::Shifted { offset: direction * s, velocity: direction * rate },
            MotionPath::About { hinge, axis } => BodyPose::Turned(Turn::new(hinge, axis, s, rate)),
        }
    }

    /// Whether the body turns about a hinge (rather than being translated).
    pub fn turns(&self) -> bool {
        matches!(self.path, MotionPath::About { .. })
    }

    /// The pose at rest, as the scenario writes the body.
    pub fn rest(&self) -> BodyPose {
        match self.path {
            MotionPath::Along(_) => BodyPose::Shifted { offset: Vec3::zeros(), velocity: Vec3::zeros() },
            MotionPath::About { hinge, axis } => BodyPose::Turned(Turn::new(hinge, axis, 0.0, 0.0)),
        }
    }

    /// The direction a positive value of the law pushes the water: the translation's, or for a
    /// rotation that of a point above the hinge, axis × z (a flap hinged on the floor).
    pub fn push_direction(&self) -> Vec3 {
        match self.path {
            MotionPath::Along(direction) => direction,
            MotionPath::About { axis, .. } => axis.cross(&Vec3::z()),
        }
    }

    /// Every place the box `shape` takes over the motion, as one box. A turned box's corners
    /// sweep arcs: their bounds are taken at 64 angles over the law's range, widened by the
    /// most an arc can bulge between two of them (r (1 − cos(Δθ/2)), r the farthest corner's
    /// distance from the hinge).
    pub fn swept(&self, shape: &Aabb) -> Aabb {
        let (lo, hi) = self.law.extent();
        match self.path {
            MotionPath::Along(direction) => {
                let (a, b) = (direction * lo, direction * hi);
                Aabb { min: shape.min + a.inf(&b), max: shape.max + a.sup(&b) }
            }
            MotionPath::About { hinge, axis } => {
                const STEPS: usize = 64;
                let corners = shape.corners();
                let reach = corners.iter().map(|c| (c - hinge).norm()).fold(0.0, Real::max);
                let bulge = reach * (1.0 - (0.5 * (hi - lo) / STEPS as Real).cos());
                let mut out = Aabb { min: Vec3::repeat(Real::INFINITY), max: Vec3::repeat(Real::NEG_INFINITY) };
                for step in 0..=STEPS {
                    let turn = Turn::new(hinge, axis, lo + (hi - lo) * step as Real / STEPS as Real, 0.0);
                    for c in &corners {
                        let p = turn.place(c);
                        (out.min, out.max) = (out.min.inf(&p), out.max.sup(&p));
                    }
                }
                Aabb { min: out.min - Vec3::repeat(bulge), max: out.max + Vec3::repeat(bulge) }
            }
        }
    }
}

/// A moving body's pose at one time: how its rest pose maps to where it stands, and its
/// velocity field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyPose {
    /// Moved by `offset` [m] from the rest pose, every point at `velocity` [m/s].
    Shifted { offset: Vec3, velocity: Vec3 },
    /// Turned about a hinge line.
    Turned(Turn),
}

impl BodyPose {
    /// Where the point `rest` of the body at rest now stands.
    pub fn place(&self, rest: &Vec3) -> Vec3 {
        match self {
            BodyPose::Shifted { offset, .. } => rest + offset,
            BodyPose::Turned(turn) => turn.place(rest),
        }
    }

    /// Where the point `p` of the body stood at rest: the inverse of [`BodyPose::place`].
    pub fn unplace(&self, p: &Vec3) -> Vec3 {
        match self {
            BodyPose::Shifted { offset, .. } => p - offset,
            BodyPose::Turned(turn) => turn.hinge + turn.rotation.inverse() * (p - turn.hinge),
        }
    }

    /// The velocity of the body's point that stands at `p`.
    pub fn velocity_at(&self, p: &Vec3) -> Vec3 {
        match self {
            BodyPose::Shifted { velocity, .. } => *velocity,
            BodyPose::Turned(turn) => turn.velocity_at(p),
        }
    }
}

/// A body turned by `angle` [rad] about the line through `hinge` along the unit `axis`, turning
/// at `rate` [rad/s]. Every point is placed from its rest position by one rotation, computed in
/// `Real` (f64) from the angle, so nothing accumulates over the steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turn {
    pub hinge: Vec3,
    pub axis: Vec3,
    pub angle: Real,
    pub rate: Real,
    pub rotation: Rotation3<Real>,
}

impl Turn {
    pub fn new(hinge: Vec3, axis: Vec3, angle: Real, rate: Real) -> Self {
        let rotation = Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle);
        Turn { hinge, axis, angle, rate, rotation }
    }

    /// hinge + R (rest − hinge).
    pub fn place(&self, rest: &Vec3) -> Vec3 {
        self.hinge + self.rotation * (rest - self.hinge)
    }

    /// A direction of the body at rest (a normal, an offset) as the body now points it: R v.
    pub fn turn(&self, v: &Vec3) -> Vec3 {
        self.rotation * v
    }

    /// ω × (p − hinge), ω = rate · axis.
    pub fn velocity_at(&self, p: &Vec3) -> Vec3 {
        (self.axis * self.rate).cross(&(p - self.hinge))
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
        let wave = DisplacementLaw::Wave(WaveMaker::piston(target, 2.4));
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
        let m = BodyMotion { path: MotionPath::Along(Vec3::new(-1.0, 0.0, 0.0)), law: sine(0.0, 0.0) };
        let b = Aabb { min: Vec3::new(0.1, 0.0, 0.0), max: Vec3::new(0.2, 1.0, 1.0) };
        let s = m.swept(&b);
        assert!((s.min.x - 0.09).abs() < 1e-12 && (s.max.x - 0.21).abs() < 1e-12);
        assert_eq!((s.min.y, s.max.z), (0.0, 1.0));
    }

    #[test]
    fn a_turn_about_the_y_axis_tips_a_point_above_the_hinge_towards_x_and_back() {
        let hinge = Vec3::new(0.4, 0.0, 0.1);
        let m = BodyMotion {
            path: MotionPath::About { hinge, axis: Vec3::y() },
            law: DisplacementLaw::Sine { amplitude: 0.1, period: 2.0, phase: 0.0, ramp: 0.0 },
        };
        let pose = m.at(0.5); // a quarter period: the full angle, 0.1 rad, at rest
        let top = Vec3::new(0.4, 0.2, 1.1);
        let p = pose.place(&top);
        assert!((p - Vec3::new(0.4 + 0.1f64.sin(), 0.2, 0.1 + 0.1f64.cos())).norm() < 1e-15, "{p}");
        assert!((pose.unplace(&p) - top).norm() < 1e-15);
        assert!(pose.velocity_at(&p).norm() < 1e-15, "at the turning point the flap stands still");
        assert!((m.push_direction() - Vec3::x()).norm() < 1e-15);
        // At t = 0 the rate is 2π/T · 0.1 rad/s; a point 1 m above the hinge moves at that along x.
        let v = m.at(0.0).velocity_at(&top);
        assert!((v - Vec3::new(0.1 * PI, 0.0, 0.0)).norm() < 1e-12, "{v}");
        assert_eq!(m.rest().place(&top), hinge + (top - hinge));
    }

    #[test]
    fn the_swept_box_of_a_flap_holds_every_pose_of_its_corners() {
        let m = BodyMotion {
            path: MotionPath::About { hinge: Vec3::new(0.45, 0.0, 0.0), axis: Vec3::y() },
            law: DisplacementLaw::Sine { amplitude: 0.3, period: 2.0, phase: 0.0, ramp: 0.0 },
        };
        let flap = Aabb { min: Vec3::new(0.25, 0.0, 0.0), max: Vec3::new(0.45, 0.0, 0.8) };
        let swept = m.swept(&flap);
        for k in 0..=1000 {
            let pose = m.at(2.0 * k as Real / 1000.0);
            for c in [flap.min, flap.max, Vec3::new(0.25, 0.0, 0.8), Vec3::new(0.45, 0.0, 0.0)] {
                let p = pose.place(&c);
                assert!(swept.contains_box(&Aabb { min: p, max: p }, 0.0), "{p} outside {swept:?}");
            }
        }
        // The top of the face swings 0.8 sin 0.3 to either side; the box is not much larger.
        assert!((swept.max.x - (0.45 + 0.8 * 0.3f64.sin())).abs() < 1e-3, "{swept:?}");
    }
}
