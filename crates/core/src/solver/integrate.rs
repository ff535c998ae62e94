//! The two integrators, each one evaluation of the rates per step: the seed's predictor–corrector
//! of eqs. (11) and (12) (`predict`, `correct`), and kick–drift–kick (`kick_drift`, `kick`).
//! Arithmetic in `Real`; the predicted state and velocities are stored as `Stored`, positions and
//! densities of the state as `Real`.

use super::state::{BoundaryState, FluidState};
use crate::math::{narrow, widen, Real, Stored};
use crate::scene::Integrator;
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

/// Kick–drift–kick, its first half: the half kick v_½ = v⁰ + dt/2 f⁰, ρ_½ = ρ⁰ + dt/2 D⁰ and the
/// drift r¹ = r⁰ + dt v_½ become the state (`pos`, `vel`, `rho`), and the rates are evaluated at
/// r¹ (`pos_pred`), with the velocity and density extrapolated to the step's end, v⁰ + dt f⁰ and
/// ρ⁰ + dt D⁰ (the viscous and pressure terms need them there; the forces of position alone, for
/// which the scheme is symplectic, do not).
pub fn kick_drift(fluid: &mut FluidState, dt: Real) {
    let (acc, drho) = (&fluid.acc, &fluid.drho);
    fluid
        .pos
        .par_iter_mut()
        .zip(fluid.vel.par_iter_mut())
        .zip(fluid.rho.par_iter_mut())
        .zip(fluid.pos_pred.par_iter_mut())
        .zip(fluid.vel_pred.par_iter_mut())
        .zip(fluid.rho_pred.par_iter_mut())
        .enumerate()
        .for_each(|(i, (((((x, v), r), x_pred), v_pred), r_pred))| {
            let (v0, a0, d0) = (widen(v), widen(&acc[i]), drho[i] as Real);
            let v_half = v0 + a0 * (0.5 * dt);
            *x += v_half * dt;
            *x_pred = narrow(x);
            *v_pred = narrow(&(v0 + a0 * dt));
            *r_pred = (*r + d0 * dt) as Stored;
            *v = narrow(&v_half);
            *r += d0 * (0.5 * dt);
        });
}

/// Kick–drift–kick, its second half kick with the rates at r¹: v¹ = v_½ + dt/2 f¹,
/// ρ¹ = ρ_½ + dt/2 D¹; the positions stay where the drift put them.
pub fn kick(fluid: &mut FluidState, dt: Real) {
    let (acc, drho) = (&fluid.acc, &fluid.drho);
    fluid.vel.par_iter_mut().zip(fluid.rho.par_iter_mut()).enumerate().for_each(|(i, (v, r))| {
        *v = narrow(&(widen(v) + widen(&acc[i]) * (0.5 * dt)));
        *r += drho[i] as Real * (0.5 * dt);
    });
}

/// The same two halves for the densities of boundary particles that join the sums.
pub fn kick_drift_boundary(boundary: &mut BoundaryState, dt: Real) {
    let drho = &boundary.drho;
    boundary.rho.par_iter_mut().zip(boundary.rho_pred.par_iter_mut()).enumerate().for_each(|(i, (r, r_pred))| {
        let d0 = drho[i] as Real;
        *r_pred = (*r + d0 * dt) as Stored;
        *r += d0 * (0.5 * dt);
    });
}

pub fn kick_boundary(boundary: &mut BoundaryState, dt: Real) {
    let drho = &boundary.drho;
    boundary.rho.par_iter_mut().enumerate().for_each(|(i, r)| *r += drho[i] as Real * (0.5 * dt));
}

/// One half of an integrator's step: what it does to the fluid, and to the walls that join the sums.
#[derive(Clone, Copy)]
pub(super) struct Half {
    pub fluid: fn(&mut FluidState, Real),
    pub boundary: fn(&mut BoundaryState, Real),
}

/// The half of `integrator`'s step before the rates are evaluated, and the half after.
pub(super) fn halves(integrator: Integrator) -> (Half, Half) {
    match integrator {
        Integrator::PredictorCorrector => {
            (Half { fluid: predict, boundary: predict_boundary }, Half { fluid: correct, boundary: correct_boundary })
        }
        Integrator::Symplectic => {
            (Half { fluid: kick_drift, boundary: kick_drift_boundary }, Half { fluid: kick, boundary: kick_boundary })
        }
    }
}
