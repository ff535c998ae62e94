//! The time step: the Courant condition modified for viscosity (Cleary 1998) and for the
//! largest acceleration, each term scaled by the CFL factor; the smallest one wins and is logged.

use super::physics::Physics;
use crate::math::Real;
pub use crate::scene::StepLimit;

/// dt = CFL · min( h / (c_s + |v|max), h² / (8 ν), sqrt(h / |a|max) ).
pub fn time_step(ph: &Physics, cfl: Real, max_speed: Real, max_acceleration: Real) -> (Real, StepLimit) {
    let h = ph.kernel.h();
    let acoustic = h / (ph.sound_speed + max_speed);
    let viscous = if ph.viscosity > 0.0 { ph.rho0 * h * h / (8.0 * ph.viscosity) } else { Real::INFINITY };
    let force = if max_acceleration > 0.0 { (h / max_acceleration).sqrt() } else { Real::INFINITY };
    let mut best = (acoustic, StepLimit::Acoustic);
    for candidate in [(viscous, StepLimit::Viscous), (force, StepLimit::BodyForce)] {
        if candidate.0 < best.0 {
            best = candidate;
        }
    }
    (cfl * best.0, best.1)
}
