//! The time step: the Courant condition modified for viscosity (Cleary 1998) and for the
//! largest acceleration, each term scaled by the CFL factor; the smallest one wins and is logged.
//! The same function gives the step a scene starts with (`check` prints it, the front end bounds
//! the step count with it, the health monitor's collapse check compares with it).

use super::physics::Physics;
use crate::math::Real;
use crate::scene::Scene;

/// Which term of the time-step condition is the smallest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepLimit {
    /// h / (c_s + v_max): the Courant condition on sound and flow speed.
    Acoustic,
    /// ρ0 h² / (8 μ): the viscous diffusion limit (Cleary 1998's modification).
    Viscous,
    /// sqrt(h / |a|max): no particle may cross its own support in one step under its
    /// acceleration (gravity alone before the run).
    BodyForce,
}

impl StepLimit {
    /// The term in words, with its formula.
    pub fn describe(self) -> &'static str {
        match self {
            StepLimit::Acoustic => "Courant: h / (c_s + v_max)",
            StepLimit::Viscous => "viscous: rho h^2 / (8 mu)",
            StepLimit::BodyForce => "body force: sqrt(h / g)",
        }
    }
}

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

/// The step a scene is expected to take: [`time_step`] at the scene's expected maximum speed,
/// with gravity as the only acceleration.
pub fn expected_time_step(scene: &Scene) -> (Real, StepLimit) {
    let ph = Physics::from_scene(scene, scene.dimension.count());
    time_step(&ph, scene.solver.cfl, scene.fluid.max_speed, scene.solver.gravity.norm())
}
