//! The predictor–corrector of eqs. (11) and (12).

use super::state::{BoundaryState, FluidState};
use crate::math::Real;
use rayon::prelude::*;

/// Eq. (11): the predicted state from the start-of-step state and the last rates (f⁰, D⁰).
pub fn predict(fluid: &mut FluidState, dt: Real) {
    let (pos, vel, rho, acc, drho) = (&fluid.pos, &fluid.vel, &fluid.rho, &fluid.acc, &fluid.drho);
    fluid.pos_pred.par_iter_mut().enumerate().for_each(|(i, x)| *x = pos[i] + vel[i] * dt);
    fluid.vel_pred.par_iter_mut().enumerate().for_each(|(i, v)| *v = vel[i] + acc[i] * dt);
    fluid.rho_pred.par_iter_mut().enumerate().for_each(|(i, r)| *r = rho[i] + drho[i] * dt);
}

/// Eq. (12): the end-of-step state from the start-of-step state and the rates at the predicted
/// state (f¹, D¹). Position uses the new velocity.
pub fn correct(fluid: &mut FluidState, dt: Real) {
    let (acc, drho) = (&fluid.acc, &fluid.drho);
    fluid.vel.par_iter_mut().zip(fluid.pos.par_iter_mut()).enumerate().for_each(|(i, (v, x))| {
        *v += acc[i] * dt;
        *x += *v * dt;
    });
    fluid.rho.par_iter_mut().enumerate().for_each(|(i, r)| *r += drho[i] * dt);
}

/// The same two steps for the densities of boundary particles that join the sums.
pub fn predict_boundary(boundary: &mut BoundaryState, dt: Real) {
    let (rho, drho) = (&boundary.rho, &boundary.drho);
    boundary.rho_pred.par_iter_mut().enumerate().for_each(|(i, r)| *r = rho[i] + drho[i] * dt);
}

pub fn correct_boundary(boundary: &mut BoundaryState, dt: Real) {
    let drho = &boundary.drho;
    boundary.rho.par_iter_mut().enumerate().for_each(|(i, r)| *r += drho[i] * dt);
}
