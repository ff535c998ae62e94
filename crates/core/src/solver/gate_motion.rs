//! Prescribed gate kinematics: lift height and speed against time.

use crate::math::Real;
use crate::scene::{table_at, GateMotion};

/// (lift height [m], vertical speed [m/s]) at time `t`, never above `max_lift` (once the gate
/// has cleared the tank it stops, so its particles do not fly off through the grid).
pub fn lift_at(motion: &GateMotion, t: Real, max_lift: Real) -> (Real, Real) {
    let (h, v) = match motion {
        GateMotion::Instant => (0.0, 0.0),
        GateMotion::Lift { speed, start } => {
            if t <= *start {
                (0.0, 0.0)
            } else {
                (speed * (t - start), *speed)
            }
        }
        GateMotion::Table(rows) => table_at(rows, t),
    };
    if h >= max_lift {
        (max_lift, 0.0)
    } else {
        (h, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lift_is_linear_from_start_and_stops_at_the_cap() {
        let m = GateMotion::Lift { speed: 3.0, start: 0.01 };
        assert_eq!(lift_at(&m, 0.0, 1.0), (0.0, 0.0));
        let (h, v) = lift_at(&m, 0.11, 1.0);
        assert!((h - 0.3).abs() < 1e-12 && v == 3.0);
        assert_eq!(lift_at(&m, 10.0, 1.0), (1.0, 0.0));
    }

    #[test]
    fn table_interpolates_between_rows() {
        let m = GateMotion::Table(vec![(0.0, 0.0), (0.1, 0.2), (0.2, 0.3)]);
        let (h, v) = lift_at(&m, 0.05, 1.0);
        assert!((h - 0.1).abs() < 1e-12 && (v - 2.0).abs() < 1e-12);
        let (h, v) = lift_at(&m, 0.15, 1.0);
        assert!((h - 0.25).abs() < 1e-12 && (v - 1.0).abs() < 1e-12);
        assert_eq!(lift_at(&m, 0.5, 1.0), (0.3, 0.0));
    }
}
