//! The rates of change at the predicted state: continuity (eq. 3) and momentum (eq. 5) for every
//! fluid particle, with the viscous term (eq. 6) between fluid pairs and against the walls, the
//! wall model's terms, gravity, and the reaction of every wall term summed per body.
//!
//! Two passes: the fluid–fluid sums, each pair once (`fluid_pairs`), then the walls, where each
//! fluid particle gathers from its boundary neighbours, parallel over chunks without atomics.
//! Chunk results are reduced in chunk order, so the sums are the same whatever the number of
//! threads. A wall whose particles evolve a density (one that joins the sums) gets its
//! continuity terms from the same pass: each fluid–wall pair's term is the same for both sides,
//! so the wall pass lists it once and `boundary_continuity` adds the lists up, instead of every
//! wall particle searching the fluid grid for the pairs the fluid side has just found.

use super::fluid_pairs::{fluid_pair_sums, PairInputs};
use super::models::{WallModel, WallTraits};
use super::pair_terms::{ArtificialViscosity, LaminarTerm, PairTerms, SceneLaminar};
use super::physics::Physics;
use super::state::{is_own, BoundaryState, FluidState};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::math::{narrow, widen, Real, Stored, StoredVec3, Vec3};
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
    /// Neighbour interactions: fluid–fluid pairs counted from both sides, plus fluid–boundary
    /// pairs.
    pub interactions: u64,
    /// Wall time of the fluid–fluid pass, for the stage profile.
    pub fluid_pairs_time: std::time::Duration,
}

/// The continuity terms m (v_a − v_k)·r_ak ∇W/r of one chunk's fluid–wall pairs, in the order
/// the pairs were found (fluid particles ascending): wall particle `wall[n]` gets `term[n]`.
/// Two columns rather than one of pairs, 12 bytes a pair instead of 16. Empty unless the wall
/// joins the sums.
#[derive(Debug, Clone, Default)]
pub struct WallContinuity {
    wall: Vec<u32>,
    term: Vec<Real>,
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
    /// The artificial viscosity of the pairs of fluid and each body's wall particles, by body
    /// (zero in the seed's scheme: `pi` is then untouched).
    pub wall_friction: &'a [ArtificialViscosity<Real>],
}

/// Fill `fluid.acc` and `fluid.drho` from the predicted state, and `wall_continuity` (one list
/// per chunk, in chunk order) for `boundary_continuity`. The lists are the caller's, kept from
/// one evaluation to the next, so they do not grow anew every step.
pub fn fluid_rates(
    fluid: &mut FluidState,
    inputs: &RateInputs,
    wall_continuity: &mut Vec<WallContinuity>,
) -> Result<RateSummary, String> {
    let pair_inputs = PairInputs {
        pos: &fluid.pos_pred,
        vel: &fluid.vel_pred,
        rho: &fluid.rho_pred,
        pressure_term: &fluid.pressure_term,
        grid: inputs.fluid_grid,
        physics: inputs.physics,
    };
    let started = std::time::Instant::now();
    let pairs = fluid_pair_sums(&pair_inputs, &mut fluid.acc, &mut fluid.drho);
    let fluid_pairs_time = started.elapsed();
    let fields = PredictedFluid {
        pos: &fluid.pos_pred,
        vel: &fluid.vel_pred,
        rho: &fluid.rho_pred,
        pressure_term: &fluid.pressure_term,
        halo: &fluid.halo,
    };
    wall_continuity.resize_with(fluid.acc.len().div_ceil(CHUNK), WallContinuity::default);
    let (acc, drho) = (&mut fluid.acc, &mut fluid.drho);
    // The wall pass compiled once per kernel, chosen here, once.
    let outs = match inputs.physics.kernel {
        Kernel::CubicSpline(k) => wall_pass(k, acc, drho, wall_continuity, fields, inputs),
        Kernel::WendlandC2(k) => wall_pass(k, acc, drho, wall_continuity, fields, inputs),
    };
    let mut summary = RateSummary {
        body_forces: vec![Vec3::zeros(); inputs.body_count],
        max_acceleration: 0.0,
        interactions: 2 * pairs,
        fluid_pairs_time,
    };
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

/// Every chunk's wall terms, in parallel, with the kernel `kernel`.
fn wall_pass<K: SmoothingKernel>(
    kernel: K,
    acc: &mut [StoredVec3],
    drho: &mut [Stored],
    wall_continuity: &mut [WallContinuity],
    fields: PredictedFluid,
    inputs: &RateInputs,
) -> Vec<Result<ChunkOut, String>> {
    acc.par_chunks_mut(CHUNK)
        .zip(drho.par_chunks_mut(CHUNK))
        .zip(wall_continuity.par_iter_mut())
        .enumerate()
        .map(|(c, ((acc, drho), continuity))| {
            chunk_wall_rates(&kernel, c * CHUNK, acc, drho, continuity, fields, inputs)
        })
        .collect()
}

/// The predicted fluid state the wall pass reads, by name (four slices of two types could be
/// swapped silently in a tuple).
#[derive(Clone, Copy)]
struct PredictedFluid<'a> {
    pos: &'a [StoredVec3],
    vel: &'a [StoredVec3],
    rho: &'a [Stored],
    /// P/ρ² of each particle.
    pressure_term: &'a [Stored],
    /// Which particles are halo copies (empty: none): their wall terms are not reactions on
    /// this simulation's bodies, nor their accelerations its largest (their owner counts them).
    halo: &'a [bool],
}

/// Add the wall terms and gravity to the fluid–fluid sums of one chunk of fluid particles, and
/// list the chunk's wall continuity terms in `continuity`.
fn chunk_wall_rates<K: SmoothingKernel>(
    kernel: &K,
    start: usize,
    acc: &mut [StoredVec3],
    drho: &mut [Stored],
    continuity: &mut WallContinuity,
    PredictedFluid { pos, vel, rho, pressure_term, halo }: PredictedFluid,
    inputs: &RateInputs,
) -> Result<ChunkOut, String> {
    let ph = inputs.physics;
    let radius = kernel.radius();
    let radius2 = radius * radius;
    let m = ph.mass;
    let terms = PairTerms::<Real>::new(ph);
    let laminar = SceneLaminar::<Real>::new(ph);
    let b = inputs.boundary;
    let traits = inputs.wall_traits;
    let wall_reach = traits.force_range * kernel.h();
    // A fluid particle past the wall surface (between it and the particles behind it) gets the
    // force it would at the surface, not more: eq. (9) grows without bound as |r⊥| → 0 (to
    // 10²⁴ at the plugin's cap for s = 8), and such a particle has come over a rim or through a
    // corner, where a kick of that size throws it out at hundreds of m/s. At the surface the
    // force already stops a particle of about 10 m/s within the layer's range.
    let surface = traits.first_layer_depth * ph.spacing;
    let mut out =
        ChunkOut { body_forces: vec![Vec3::zeros(); inputs.body_count], max_acceleration: 0.0, interactions: 0 };
    continuity.wall.clear();
    continuity.term.clear();
    let mut batch = WallBatch::default();

    for (local, (acc_a, drho_a)) in acc.iter_mut().zip(drho.iter_mut()).enumerate() {
        let a = start + local;
        let (ra, va, rho_a, pterm_a) = (widen(&pos[a]), widen(&vel[a]), rho[a] as Real, pressure_term[a] as Real);
        let owned = is_own(halo, a);
        let mut f = Vec3::zeros();
        let mut d = 0.0;
        let mut count = 0u64;

        // Boundary neighbours: the viscous wall term of eq. (5), and the model's own terms.
        inputs.boundary_grid.neighbour_ranges(&ra, radius, |range| {
            for k in range {
                let rak = ra - widen(&b.pos[k]);
                let r2 = rak.norm_squared();
                if r2 >= radius2 {
                    continue;
                }
                count += 1;
                let g = kernel.grad_over_r(r2.sqrt());
                let vak = va - widen(&b.pair_velocity(k));
                let v_dot_r = vak.dot(&rak);
                let rho_k = b.density(k);
                let friction = &inputs.wall_friction[b.body[k] as usize];
                let pi = friction.add(laminar.along_r(v_dot_r, rho_a, rho_k, r2), v_dot_r, rho_a, rho_k, r2);
                let mut coef = pi;
                if traits.joins_sums {
                    let term = terms.continuity(v_dot_r, g);
                    d += term;
                    if !traits.ghost_state {
                        continuity.wall.push(k as u32);
                        continuity.term.push(term);
                    }
                    coef += pterm_a + b.pressure_of(k) / (rho_k * rho_k);
                }
                let mut fa = rak * -terms.momentum(coef, g);
                if laminar.is_along_v() {
                    let no_slip = vak * no_slip_factor(&widen(&b.ghost_offset[k]), &rak, ph.spacing);
                    if let Some(along_v) = laminar.along_v(&no_slip, rho_a, rho_k, r2, g) {
                        fa -= along_v;
                    }
                }
                f += fa;
                if owned {
                    out.body_forces[b.body[k] as usize] -= fa * m;
                }
                if traits.pair_forces {
                    if let Some((perpendicular, tangential, push)) = b.site[k].wall_distances(&rak, &b.normal[k]) {
                        if perpendicular < wall_reach && tangential < ph.spacing {
                            batch.perpendicular.push(perpendicular.max(surface));
                            batch.tangential.push(tangential);
                            batch.pairs.push((local as u32, k as u32));
                            batch.push.push(push);
                        }
                    }
                }
            }
        });
        *acc_a = narrow(&(widen(acc_a) + f + ph.gravity));
        *drho_a = (*drho_a as Real + d) as Stored;
        out.interactions += count;
    }

    if !batch.pairs.is_empty() {
        batch.accel.resize(batch.pairs.len(), 0.0);
        inputs.wall.wall_acceleration(&batch.perpendicular, &batch.tangential, &mut batch.accel)?;
        for ((&(local, k), &mag), push) in batch.pairs.iter().zip(&batch.accel).zip(&batch.push) {
            // Eq. (8): along the wall normal; its reaction acts on the wall's body.
            let fa = push * mag;
            let a = &mut acc[local as usize];
            *a = narrow(&(widen(a) + fa));
            if is_own(halo, start + local as usize) {
                out.body_forces[b.body[k as usize] as usize] -= fa * m;
            }
        }
    }
    out.max_acceleration = if halo.is_empty() {
        acc.iter().map(|a| widen(a).norm()).fold(0.0, Real::max)
    } else {
        acc.iter().zip(&halo[start..]).filter(|(_, h)| !**h).map(|(a, _)| widen(a).norm()).fold(0.0, Real::max)
    };
    Ok(out)
}

/// Continuity (eq. 3) for boundary particles that join the sums: their density follows the
/// fluid around them. The terms are the wall pass's (the lists `fluid_rates` fills): a pair's
/// term m (v_k − v_a)·r_ka ∇W/r is the fluid side's, both differences negated. They are added
/// chunk by chunk in order, so each wall particle sums its fluid neighbours in ascending order,
/// the order a search of the fluid grid from the wall particle visits them in: the same sums,
/// to the last bit, without the search.
pub fn boundary_continuity(boundary: &mut BoundaryState, wall_continuity: &[WallContinuity]) {
    let mut sums = vec![0.0 as Real; boundary.drho.len()];
    for chunk in wall_continuity {
        for (&k, &term) in chunk.wall.iter().zip(&chunk.term) {
            sums[k as usize] += term;
        }
    }
    for (drho, sum) in boundary.drho.iter_mut().zip(sums) {
        *drho = sum as Stored;
    }
}

/// Morris et al.'s (1997) no-slip wall for their viscous term: the wall particle k, d_k behind
/// the surface, takes the velocity that extrapolates fluid particle a's linearly to zero at the
/// surface, v_k = −(d_k/d_a) v_a (relative to the wall), so the pair's relative velocity is
/// β (v_a − v_wall) with β = 1 + d_k/d_a. d_k is half the ghost offset x_g − x_k;
/// d_a = (x_a − x_k)·n − d_k, taken at least Δp/2, where the first row stands (a particle at the
/// surface, d_a → 0, would otherwise take an unbounded β). Morris et al. cap β at 1.5 instead,
/// which for a first row at Δp/2 already cuts the extrapolation of every layer: plane
/// Poiseuille flow then slips by 0.26 / 0.40 mm/s of 12.5 at 5 mm (cubic / Wendland), with the
/// floor by −0.11 / −0.14, and with the wall particles' own velocity (β = 1) by 0.88 / 1.14
/// (`tests/poiseuille.rs`).
fn no_slip_factor(ghost_offset: &Vec3, rak: &Vec3, spacing: Real) -> Real {
    let depth = 0.5 * ghost_offset.norm();
    if depth == 0.0 {
        return 1.0;
    }
    let fluid_depth = rak.dot(ghost_offset) / (2.0 * depth) - depth;
    1.0 + depth / fluid_depth.max(0.5 * spacing)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_no_slip_factor_extrapolates_the_fluid_velocity_to_zero_at_the_wall_surface() {
        // A floor at z = 0: a wall particle 1.5 Δp under it (ghost 3 Δp up), a fluid particle
        // 0.5 Δp over it, 2 Δp over the wall particle.
        let dp = 0.01;
        let offset = Vec3::new(0.0, 0.0, 3.0 * dp);
        let (za, zk) = (0.5 * dp, -1.5 * dp);
        let beta = no_slip_factor(&offset, &Vec3::new(0.3 * dp, 0.0, za - zk), dp);
        // v_k = −(d_k/d_a) v_a: the line through (z_a, v_a) and (z_k, v_k) crosses zero at z = 0.
        let v_k = 1.0 - beta;
        assert!((beta - 4.0).abs() < 1e-12, "{beta}");
        assert!((za * v_k - zk * 1.0).abs() / (za - zk) < 1e-12, "the line's zero is at the surface");
        // Nearer than half a spacing the fluid particle is taken at half a spacing.
        let near = no_slip_factor(&offset, &Vec3::new(0.0, 0.0, 0.1 * dp - zk), dp);
        assert!((near - 4.0).abs() < 1e-12, "{near}");
        // A wall particle on the surface (no depth) keeps its own velocity.
        assert_eq!(no_slip_factor(&Vec3::zeros(), &Vec3::new(0.0, 0.0, dp), dp), 1.0);
    }
}
