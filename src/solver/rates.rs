//! The rates of change at the predicted state: continuity (eq. 3) and momentum (eq. 5) for every
//! fluid particle, with the viscous term (eq. 6) between fluid pairs and against the walls, the
//! wall model's terms, gravity, and the reaction of every wall term summed per body.
//!
//! Each fluid particle gathers from its neighbours (pairs are visited from both sides), so the
//! loop is parallel over chunks without atomics; chunk results are reduced in chunk order, so
//! the sums are the same whatever the number of threads.

use super::models::{WallModel, WallTraits};
use super::physics::Physics;
use super::state::{BoundaryState, FluidState};
use crate::math::{Real, Vec3};
use crate::neighbors::CellGrid;
use rayon::prelude::*;

/// Fluid particles per parallel work item; also the batch unit of the wall plugin.
const CHUNK: usize = 512;

/// What one evaluation of the rates reports besides the rates themselves.
#[derive(Debug, Clone)]
pub struct RateSummary {
    /// Net force [N] of the fluid on each body.
    pub body_forces: Vec<Vec3>,
    /// Largest |Dv/Dt| of a fluid particle.
    pub max_acceleration: Real,
    /// Neighbour interactions counted from both sides (fluid–fluid and fluid–boundary).
    pub interactions: u64,
}

/// Fluid–boundary pairs in a chunk that the wall plugin must see.
#[derive(Default)]
struct WallBatch {
    perpendicular: Vec<Real>,
    tangential: Vec<Real>,
    /// (index in chunk, boundary index) of each pair.
    pairs: Vec<(u32, u32)>,
    /// Direction of the push on the fluid particle (the wall normal on a face).
    push: Vec<Vec3>,
    accel: Vec<Real>,
}

struct ChunkOut {
    body_forces: Vec<Vec3>,
    max_acceleration: Real,
    interactions: u64,
}

/// Everything the fluid rates read.
pub struct RateInputs<'a> {
    pub physics: &'a Physics,
    pub fluid_grid: &'a CellGrid,
    pub boundary: &'a BoundaryState,
    pub boundary_grid: &'a CellGrid,
    pub wall: &'a dyn WallModel,
    pub wall_traits: WallTraits,
    pub body_count: usize,
}

/// Fill `fluid.acc` and `fluid.drho` from the predicted state.
pub fn fluid_rates(fluid: &mut FluidState, inputs: &RateInputs) -> Result<RateSummary, String> {
    let (pos, vel, rho, p) = (&fluid.pos_pred, &fluid.vel_pred, &fluid.rho_pred, &fluid.pressure);
    let outs: Vec<Result<ChunkOut, String>> = fluid
        .acc
        .par_chunks_mut(CHUNK)
        .zip(fluid.drho.par_chunks_mut(CHUNK))
        .enumerate()
        .map(|(c, (acc, drho))| chunk_rates(c * CHUNK, acc, drho, pos, vel, rho, p, inputs))
        .collect();
    let mut summary =
        RateSummary { body_forces: vec![Vec3::zeros(); inputs.body_count], max_acceleration: 0.0, interactions: 0 };
    for out in outs {
        let out = out?;
        for (total, f) in summary.body_forces.iter_mut().zip(&out.body_forces) {
            *total += f;
        }
        summary.max_acceleration = summary.max_acceleration.max(out.max_acceleration);
        summary.interactions += out.interactions;
    }
    Ok(summary)
}

#[allow(clippy::too_many_arguments)]
fn chunk_rates(
    start: usize,
    acc: &mut [Vec3],
    drho: &mut [Real],
    pos: &[Vec3],
    vel: &[Vec3],
    rho: &[Real],
    p: &[Real],
    inputs: &RateInputs,
) -> Result<ChunkOut, String> {
    let ph = inputs.physics;
    let kernel = &ph.kernel;
    let radius2 = kernel.radius() * kernel.radius();
    let m = ph.mass;
    let b = inputs.boundary;
    let traits = inputs.wall_traits;
    let wall_reach = traits.force_range * kernel.h();
    let mut out =
        ChunkOut { body_forces: vec![Vec3::zeros(); inputs.body_count], max_acceleration: 0.0, interactions: 0 };
    let mut batch = WallBatch::default();

    for (local, (acc_a, drho_a)) in acc.iter_mut().zip(drho.iter_mut()).enumerate() {
        let a = start + local;
        let (ra, va, rho_a) = (pos[a], vel[a], rho[a]);
        let p_over_rho2_a = p[a] / (rho_a * rho_a);
        let mut f = Vec3::zeros();
        let mut d = 0.0;
        let mut count = 0u64;

        // Fluid neighbours: eq. (3) and the first sum of eq. (5) with Π_ab of eq. (6).
        inputs.fluid_grid.neighbour_ranges(&ra, |range| {
            for j in range {
                let rab = ra - pos[j];
                let r2 = rab.norm_squared();
                if r2 >= radius2 || j == a {
                    continue;
                }
                count += 1;
                let g = kernel.grad_over_r(r2.sqrt());
                let vab = va - vel[j];
                let v_dot_r = vab.dot(&rab);
                d += m * v_dot_r * g;
                let rho_b = rho[j];
                // Π_ab ≥ 0 for approaching particles (v·r < 0), so the term dissipates.
                let pi = -ph.viscous_coefficient * v_dot_r / (rho_a * rho_b * (r2 + ph.eta2));
                f -= rab * (m * (p_over_rho2_a + p[j] / (rho_b * rho_b) + pi) * g);
            }
        });

        // Boundary neighbours: the viscous wall term of eq. (5), and the model's own terms.
        inputs.boundary_grid.neighbour_ranges(&ra, |range| {
            for k in range {
                let rak = ra - b.pos[k];
                let r2 = rak.norm_squared();
                if r2 >= radius2 {
                    continue;
                }
                count += 1;
                let g = kernel.grad_over_r(r2.sqrt());
                let vak = va - b.vel[k];
                let v_dot_r = vak.dot(&rak);
                let rho_k = b.rho_pred[k];
                let pi = -ph.viscous_coefficient * v_dot_r / (rho_a * rho_k * (r2 + ph.eta2));
                let mut coef = pi;
                if traits.joins_sums {
                    d += m * v_dot_r * g;
                    coef += p_over_rho2_a + b.pressure[k] / (rho_k * rho_k);
                }
                let fa = rak * (-m * coef * g);
                f += fa;
                out.body_forces[b.body[k] as usize] -= fa * m;
                if traits.pair_forces {
                    if let Some((perpendicular, tangential, push)) = b.site[k].wall_distances(&rak, &b.normal[k]) {
                        if perpendicular < wall_reach && tangential < ph.spacing {
                            batch.perpendicular.push(perpendicular);
                            batch.tangential.push(tangential);
                            batch.pairs.push((local as u32, k as u32));
                            batch.push.push(push);
                        }
                    }
                }
            }
        });
        *acc_a = f + ph.gravity;
        *drho_a = d;
        out.interactions += count;
    }

    if !batch.pairs.is_empty() {
        batch.accel.resize(batch.pairs.len(), 0.0);
        inputs.wall.wall_acceleration(&batch.perpendicular, &batch.tangential, &mut batch.accel)?;
        for ((&(local, k), &mag), push) in batch.pairs.iter().zip(&batch.accel).zip(&batch.push) {
            // Eq. (8): along the wall normal; its reaction acts on the wall's body.
            let fa = push * mag;
            acc[local as usize] += fa;
            out.body_forces[b.body[k as usize] as usize] -= fa * m;
        }
    }
    out.max_acceleration = acc.iter().map(|a| a.norm()).fold(0.0, Real::max);
    Ok(out)
}

/// Continuity (eq. 3) for boundary particles that join the sums: their density follows the
/// fluid around them.
pub fn boundary_density_rates(boundary: &mut BoundaryState, fluid: &FluidState, fluid_grid: &CellGrid, ph: &Physics) {
    let kernel = &ph.kernel;
    let radius = kernel.radius();
    let m = ph.mass;
    let (pos, vel) = (&boundary.pos, &boundary.vel);
    boundary.drho.par_iter_mut().enumerate().for_each(|(k, dk)| {
        let mut d = 0.0;
        fluid_grid.for_each_within(&fluid.pos_pred, &pos[k], radius, |j, r2| {
            let rkb = pos[k] - fluid.pos_pred[j];
            let g = kernel.grad_over_r(r2.sqrt());
            d += m * (vel[k] - fluid.vel_pred[j]).dot(&rkb) * g;
        });
        *dk = d;
    });
}
