//! The seam for running one scene as several subdomains (ranks, later). A subdomain is a
//! `Simulation` of the fluid particles it owns, beside read-only halo copies of the particles
//! other subdomains own within reach of its own: neighbours in its sums and nothing else (no
//! reaction on its bodies, not in its largest speed or acceleration; their owner counts them).
//! A step is then the predictor half (`Simulation::predict_half`), the halo exchanged at the
//! predicted state (`border` → `set_halo`), the rest of the step (`finish_step`), and the
//! per-step reductions of every subdomain combined into the whole's (`StepReductions::combine`,
//! `agree`): the time step is the smallest, the body forces add up. Halo particles are carried
//! through the integrator with the rest and replaced by the next exchange.
//!
//! Particles stay with the subdomain that started with them (no migration yet), and a dynamic
//! wall's density reads only the fluid within its reach, so the halo must cover the walls' reach
//! too: what issue 20 (MPI ranks) builds on.

use super::timestep::StepLimit;
use super::{Simulation, SolverError};
use crate::math::{widen, Aabb, Real, Stored, StoredVec3, Vec3};

/// Copies of particles another subdomain owns, at their predicted state: stable ids, positions,
/// velocities and densities, what a neighbour contributes to the sums.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Halo {
    pub id: Vec<u32>,
    pub pos: Vec<StoredVec3>,
    pub vel: Vec<StoredVec3>,
    pub rho: Vec<Stored>,
}

impl Halo {
    pub fn len(&self) -> usize {
        self.id.len()
    }

    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }
}

/// What one subdomain's step found that the whole's step is made of: its next time step (with
/// what limited it) and the forces of its own fluid on each body.
#[derive(Debug, Clone, PartialEq)]
pub struct StepReductions {
    pub dt: Real,
    pub dt_limit: StepLimit,
    pub body_forces: Vec<Vec3>,
}

impl StepReductions {
    /// Two subdomains' reductions as one: the smaller time step and its limit, the forces added.
    pub fn combine(&self, other: &StepReductions) -> StepReductions {
        let (dt, dt_limit) = if other.dt < self.dt { (other.dt, other.dt_limit) } else { (self.dt, self.dt_limit) };
        let body_forces = self.body_forces.iter().zip(&other.body_forces).map(|(a, b)| a + b).collect();
        StepReductions { dt, dt_limit, body_forces }
    }
}

impl Simulation {
    /// Where this subdomain's sums read: the box of its own particles' predicted positions,
    /// grown by the kernel's reach.
    pub fn reach(&self) -> Aabb {
        let f = &self.fluid;
        let mut own = (0..f.len()).filter(|&a| f.owns(a)).map(|a| widen(&f.pos_pred[a]));
        let first = own.next().unwrap_or_else(Vec3::zeros);
        let bounds = own.fold(Aabb::new(first, first), |b, p| Aabb::new(b.min.inf(&p), b.max.sup(&p)));
        bounds.expanded(self.physics.kernel.radius())
    }

    /// Copies of the own particles whose predicted position lies in `region` (another
    /// subdomain's `reach`), for that subdomain's `set_halo`.
    pub fn border(&self, region: &Aabb) -> Halo {
        let f = &self.fluid;
        let mut halo = Halo::default();
        for a in (0..f.len()).filter(|&a| f.owns(a) && region.contains_closed(&widen(&f.pos_pred[a]), 0.0)) {
            halo.id.push(f.id[a]);
            halo.pos.push(f.pos_pred[a]);
            halo.vel.push(f.vel_pred[a]);
            halo.rho.push(f.rho_pred[a]);
        }
        halo
    }

    /// Replace the halo copies by `halo` (at the predicted state: between `predict_half` and
    /// `finish_step`, or before `refresh` at the start).
    pub fn set_halo(&mut self, halo: Halo) {
        let f = &mut self.fluid;
        if !f.halo.is_empty() {
            let keep: Vec<bool> = f.halo.iter().map(|h| !h).collect();
            retain(&mut f.id, &keep);
            retain(&mut f.pos, &keep);
            retain(&mut f.vel, &keep);
            retain(&mut f.rho, &keep);
            retain(&mut f.pos_pred, &keep);
            retain(&mut f.vel_pred, &keep);
            retain(&mut f.rho_pred, &keep);
            if !f.pressure.is_empty() {
                retain(&mut f.pressure, &keep);
            }
            retain(&mut f.pressure_term, &keep);
            retain(&mut f.acc, &keep);
            retain(&mut f.drho, &keep);
            f.halo.clear();
        }
        if halo.is_empty() {
            return;
        }
        let (own, all) = (f.len(), f.len() + halo.len());
        f.halo = (0..all).map(|a| a >= own).collect();
        f.id.extend(&halo.id);
        f.pos.extend(halo.pos.iter().map(widen));
        f.vel.extend(&halo.vel);
        f.rho.extend(halo.rho.iter().map(|&r| r as Real));
        f.pos_pred.extend(&halo.pos);
        f.vel_pred.extend(&halo.vel);
        f.rho_pred.extend(&halo.rho);
        if !f.pressure.is_empty() {
            f.pressure.resize(all, 0.0);
        }
        f.pressure_term.resize(all, 0.0);
        f.acc.resize(all, StoredVec3::zeros());
        f.drho.resize(all, 0.0);
    }

    /// The rates at the current predicted state again, and the time step they give: at the
    /// start, once the first halo is in (a simulation evaluates itself once when made).
    pub fn refresh(&mut self) -> Result<(), SolverError> {
        self.evaluate()?;
        self.choose_dt();
        Ok(())
    }

    /// This subdomain's part of the whole's step.
    pub fn reductions(&self) -> StepReductions {
        StepReductions { dt: self.dt, dt_limit: self.dt_limit, body_forces: self.body_forces.clone() }
    }

    /// Take the whole's reductions: the next step is the whole's, the body forces its.
    pub fn agree(&mut self, whole: &StepReductions) {
        self.dt = whole.dt;
        self.dt_limit = whole.dt_limit;
        self.body_forces.clone_from(&whole.body_forces);
    }
}

/// Keep the entries of `v` where `keep` is true.
fn retain<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut i = 0;
    v.retain(|_| {
        i += 1;
        keep[i - 1]
    });
}
