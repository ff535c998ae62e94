//! Quick numbers a user wants before a run: the expected time step and what limits it.

use super::model::Scene;
use crate::math::Real;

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

/// The expected time step [s] and its limiting term, times the CFL factor.
pub fn expected_time_step(scene: &Scene) -> (Real, StepLimit) {
    let h = scene.solver.smoothing_length;
    let f = &scene.fluid;
    let acoustic = h / (f.sound_speed + f.max_speed);
    let viscous = if f.viscosity > 0.0 { f.density * h * h / (8.0 * f.viscosity) } else { Real::INFINITY };
    let g = scene.solver.gravity.norm();
    let body = if g > 0.0 { (h / g).sqrt() } else { Real::INFINITY };
    let (dt, limit) = [(acoustic, StepLimit::Acoustic), (viscous, StepLimit::Viscous), (body, StepLimit::BodyForce)]
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((acoustic, StepLimit::Acoustic));
    (scene.solver.cfl * dt, limit)
}

/// Bytes of solver state per fluid and per boundary particle, for the memory estimate: the
/// planned structure of arrays in f64 (position, velocity, density and their predictor copies,
/// acceleration, density rate, pressure, cell index) and, for boundary particles, position,
/// normal, body and layer.
pub const BYTES_PER_FLUID_PARTICLE: usize = 19 * 8 + 8;
pub const BYTES_PER_BOUNDARY_PARTICLE: usize = 6 * 8 + 8 + 8;
