//! The predictor–corrector of eqs. (11) and (12). Arithmetic in `Real`; the predicted state and
//! velocities are stored as `Stored`, positions and densities at the start of the step as `Real`.

use super::state::{BoundaryState, FluidState};
use crate::math::{narrow, widen, Real, Stored};
use rayon::prelude::*;

/// Eq. (11): the predicted state from the start-of-step state and the last rates (f⁰, D⁰).
pub fn predict(fluid: &mut FluidState, dt: Real) {
    let (pos, vel, rho, acc, drho) = (&fluid.pos, &fluid.vel, &fluid.rho, &fluid.acc, &fluid.drho);
    fluid
        .pos_pred
        .par_iter_mut()
        .zip(fluid.vel_pred.par_iter_mut())
        .zip(fluid.rho_pred.par_iter_mut())
        .enumerate()
        .for_each(|(i, ((x, v), r))| {
            let v0 = widen(&vel[i]);
            *x = narrow(&(pos[i] + v0 * dt));
            *v = narrow(&(v0 + widen(&acc[i]) * dt));
            *r = (rho[i] + drho[i] as Real * dt) as Stored;
        });
}

/// Eq. (12): the end-of-step state from the start-of-step state and the rates at the predicted
/// state (f¹, D¹). Position uses the new velocity.
pub fn correct(fluid: &mut FluidState, dt: Real) {
    let (acc, drho) = (&fluid.acc, &fluid.drho);
    fluid.vel.par_iter_mut().zip(fluid.pos.par_iter_mut()).zip(fluid.rho.par_iter_mut()).enumerate().for_each(
        |(i, ((v, x), r))| {
            let v1 = widen(v) + widen(&acc[i]) * dt;
            *v = narrow(&v1);
            *x += v1 * dt;
            *r += drho[i] as Real * dt;
        },
    );
}

/// The same two steps for the densities of boundary particles that join the sums.
pub fn predict_boundary(boundary: &mut BoundaryState, dt: Real) {
    let (rho, drho) = (&boundary.rho, &boundary.drho);
    boundary.rho_pred.par_iter_mut().enumerate().for_each(|(i, r)| *r = (rho[i] + drho[i] as Real * dt) as Stored);
}

pub fn correct_boundary(boundary: &mut BoundaryState, dt: Real) {
    let drho = &boundary.drho;
    boundary.rho.par_iter_mut().enumerate().for_each(|(i, r)| *r += drho[i] as Real * dt);
}
