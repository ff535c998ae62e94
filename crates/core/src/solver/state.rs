//! Particle state as structures of arrays. Fluid arrays are kept in cell order (re-sorted every
//! step); boundary arrays in their own cell order (re-sorted when a gate moves). Accumulated
//! quantities (start-of-step positions and densities) are `Real`, everything else `Stored`
//! (see `math::Stored`).

use crate::math::{Real, Stored, StoredVec3, Vec3};

/// Fluid particles: the state at the start of the step (`pos`, `vel`, `rho`), the predicted
/// state the rates are evaluated at (`*_pred`, `pressure`), and the rates (`acc`, `drho`).
#[derive(Debug, Clone, Default)]
pub struct FluidState {
    /// Stable identity of each particle (its index in the initial fill).
    pub id: Vec<u32>,
    pub pos: Vec<Vec3>,
    pub vel: Vec<StoredVec3>,
    pub rho: Vec<Real>,
    pub pos_pred: Vec<StoredVec3>,
    pub vel_pred: Vec<StoredVec3>,
    pub rho_pred: Vec<Stored>,
    /// Pressure at the predicted density.
    pub pressure: Vec<Stored>,
    /// P / ρ² at the predicted state, the per-particle factor of the pressure term of eq. (5).
    pub pressure_term: Vec<Stored>,
    /// Dv/Dt (eq. 5) at the predicted state.
    pub acc: Vec<StoredVec3>,
    /// Dρ/Dt (eq. 3) at the predicted state.
    pub drho: Vec<Stored>,
    /// `true` for a halo particle: a read-only copy of a particle another subdomain owns, a
    /// neighbour in the sums and nothing else (see `solver/halo.rs`). Empty when there is no
    /// halo, which is always the case in one process.
    pub halo: Vec<bool>,
}

/// Whether particle `a` is its simulation's own, `halo` being `FluidState::halo` (empty: all are).
#[inline(always)]
pub fn is_own(halo: &[bool], a: usize) -> bool {
    halo.get(a).is_none_or(|h| !h)
}

/// Bytes a vector's elements take.
fn bytes_of<T>(v: &[T]) -> usize {
    std::mem::size_of_val(v)
}

impl FluidState {
    /// Bytes of one particle's state in these arrays as the solver allocates them;
    /// `keeps_pressure`: whether `pressure` is stored (`Scene::reads_fluid_pressure`).
    pub fn bytes_per_particle(keeps_pressure: bool) -> usize {
        use std::mem::size_of;
        let vectors = size_of::<Vec3>() + 4 * size_of::<StoredVec3>(); // pos; vel, pos_pred, vel_pred, acc
        let scalars = size_of::<Real>() + 3 * size_of::<Stored>(); // rho; rho_pred, pressure_term, drho
        size_of::<u32>() + vectors + scalars + if keeps_pressure { size_of::<Stored>() } else { 0 }
    }

    /// Bytes the arrays hold now (their lengths, not their capacities).
    pub fn heap_bytes(&self) -> usize {
        bytes_of(&self.id)
            + bytes_of(&self.pos)
            + bytes_of(&self.vel)
            + bytes_of(&self.rho)
            + bytes_of(&self.pos_pred)
            + bytes_of(&self.vel_pred)
            + bytes_of(&self.rho_pred)
            + bytes_of(&self.pressure)
            + bytes_of(&self.pressure_term)
            + bytes_of(&self.acc)
            + bytes_of(&self.drho)
            + bytes_of(&self.halo)
    }

    /// Whether particle `a` is this simulation's own (not a halo copy).
    pub fn owns(&self, a: usize) -> bool {
        is_own(&self.halo, a)
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Reorder the state by `order` (see `CellGrid::sort`), between the predictor and the
    /// evaluation of the rates.
    pub fn permute(&mut self, order: &[u32]) {
        use crate::neighbors::permute;
        // Each array is reordered on its own, so the arrays go in parallel.
        rayon::scope(|s| {
            s.spawn(|_| permute(&mut self.id, order));
            s.spawn(|_| permute(&mut self.pos, order));
            s.spawn(|_| permute(&mut self.vel, order));
            s.spawn(|_| permute(&mut self.rho, order));
            s.spawn(|_| permute(&mut self.pos_pred, order));
            s.spawn(|_| permute(&mut self.vel_pred, order));
            s.spawn(|_| permute(&mut self.rho_pred, order));
            if !self.halo.is_empty() {
                s.spawn(|_| permute(&mut self.halo, order));
            }
        });
        // The rates (acc, drho) were used up by the predictor and are overwritten by the next
        // evaluation; pressure and its term are recomputed from the predicted density after
        // every sort. None of them needs moving.
    }

    /// Take the particles at `doomed` (indices, any order) out of the state, the others kept in
    /// their order, every array compacted alike (the rates too: a symplectic step's first kick
    /// reads them). Between steps only, where there is no halo.
    pub fn remove(&mut self, doomed: &[usize]) {
        if doomed.is_empty() {
            return;
        }
        let mut keep = vec![true; self.len()];
        doomed.iter().for_each(|&i| keep[i] = false);
        compact(&mut self.id, &keep);
        compact(&mut self.pos, &keep);
        compact(&mut self.vel, &keep);
        compact(&mut self.rho, &keep);
        compact(&mut self.pos_pred, &keep);
        compact(&mut self.vel_pred, &keep);
        compact(&mut self.rho_pred, &keep);
        compact(&mut self.pressure, &keep);
        compact(&mut self.pressure_term, &keep);
        compact(&mut self.acc, &keep);
        compact(&mut self.drho, &keep);
        compact(&mut self.halo, &keep);
    }
}

/// Keep the elements whose `keep` is set, in order; an empty array (a field not in use) stays
/// empty.
fn compact<T: Copy>(values: &mut Vec<T>, keep: &[bool]) {
    if values.is_empty() {
        return;
    }
    let mut next = 0;
    for i in 0..values.len() {
        if keep[i] {
            values[next] = values[i];
            next += 1;
        }
    }
    values.truncate(next);
}

/// Boundary particles. Densities, pressures and their rates exist only for models whose boundary
/// particles join the sums (the dynamic boundary); for the others those arrays are empty and a
/// boundary particle has density ρ0 (see [`BoundaryState::density`]).
#[derive(Debug, Clone, Default)]
pub struct BoundaryState {
    pub pos: Vec<StoredVec3>,
    /// Position at t = 0 of every particle, kept only when a body moves (a gate or an obstacle
    /// with a motion): a moving body's particle stands at its rest position plus its body's
    /// displacement, computed from the rest pose every step, so no rounding accumulates.
    pub rest: Vec<StoredVec3>,
    /// Velocity of each body (`BodyId.0`): walls are rigid, so a particle moves with its body
    /// (a turned body's particles each move at their own, `particle_vel`).
    pub body_vel: Vec<StoredVec3>,
    /// Only when a body turns about a hinge (`Scene::bodies_turn`), else empty: every particle's
    /// velocity, ω × (x − hinge) on a turned body, its body's elsewhere.
    pub particle_vel: Vec<StoredVec3>,
    /// Only when a body turns, else empty: every particle's normal at t = 0, which a turned
    /// body's normals are turned from (one rotation from the rest pose, nothing accumulated).
    pub rest_normal: Vec<StoredVec3>,
    /// Only when a body turns and ghost offsets are kept: the offsets at t = 0, likewise.
    pub rest_ghost_offset: Vec<StoredVec3>,
    /// Unit normal from the wall into the fluid.
    pub normal: Vec<StoredVec3>,
    /// Index of the body (`BodyId.0`).
    pub body: Vec<u32>,
    /// Where on its wall the particle sits, for distances to the wall (see [`WallSite`]).
    pub site: Vec<WallSite>,
    /// Density at the start of the step: accumulated, so `Real` like the fluid's.
    pub rho: Vec<Real>,
    pub rho_pred: Vec<Stored>,
    pub pressure: Vec<Stored>,
    pub drho: Vec<Stored>,
    /// From each particle to its ghost node, x_g − x_k (see `solver/ghost_nodes.rs`): only for a
    /// wall-state model (mDBC) or Morris's viscous term, else empty.
    pub ghost_offset: Vec<StoredVec3>,
    /// ρ0, the density of every boundary particle whose density is not evolved.
    pub rest_density: Real,
    /// The velocity each particle has in its pairs with the fluid, where that is not its body's
    /// (an mDBC wall with an approach mirror, set every evaluation by `solver/ghost_nodes.rs`);
    /// else empty.
    pub pair_velocity: Vec<StoredVec3>,
}

impl BoundaryState {
    /// Bytes of one particle's state in these arrays as the solver allocates them:
    /// `joins_sums` for a model that joins the sums (density, pressure and rate arrays),
    /// `walls_move` when a body moves (rest positions kept).
    pub fn bytes_per_particle(joins_sums: bool, walls_move: bool) -> usize {
        use std::mem::size_of;
        let always = 2 * size_of::<StoredVec3>() + size_of::<u32>() + size_of::<WallSite>(); // pos, normal, body, site
        let density = size_of::<Real>() + 3 * size_of::<Stored>(); // rho; rho_pred, pressure, drho
        always + if joins_sums { density } else { 0 } + if walls_move { size_of::<StoredVec3>() } else { 0 }
    }

    /// Bytes the per-particle arrays hold now (the per-body velocities left out).
    pub fn heap_bytes(&self) -> usize {
        bytes_of(&self.pos)
            + bytes_of(&self.rest)
            + bytes_of(&self.normal)
            + bytes_of(&self.body)
            + bytes_of(&self.site)
            + bytes_of(&self.rho)
            + bytes_of(&self.rho_pred)
            + bytes_of(&self.pressure)
            + bytes_of(&self.drho)
            + bytes_of(&self.ghost_offset)
            + bytes_of(&self.pair_velocity)
            + bytes_of(&self.particle_vel)
            + bytes_of(&self.rest_normal)
            + bytes_of(&self.rest_ghost_offset)
    }

    /// The velocity of particle k: its own where a body turns, else its body's.
    #[inline(always)]
    pub fn velocity(&self, k: usize) -> StoredVec3 {
        self.particle_vel.get(k).copied().unwrap_or_else(|| self.body_vel[self.body[k] as usize])
    }

    /// The velocity of particle k in its pairs with fluid particles: `pair_velocity`'s where the
    /// model sets one, else its body's.
    #[inline(always)]
    pub fn pair_velocity(&self, k: usize) -> StoredVec3 {
        self.pair_velocity.get(k).copied().unwrap_or_else(|| self.velocity(k))
    }

    /// The predicted density of particle k.
    #[inline(always)]
    pub fn density(&self, k: usize) -> Real {
        self.rho_pred.get(k).map_or(self.rest_density, |&r| r as Real)
    }

    /// The pressure of particle k (0 where densities are not evolved).
    #[inline(always)]
    pub fn pressure_of(&self, k: usize) -> Real {
        self.pressure.get(k).map_or(0.0, |&p| p as Real)
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    pub fn permute(&mut self, order: &[u32]) {
        use crate::neighbors::permute;
        permute(&mut self.pos, order);
        permute(&mut self.rest, order);
        permute(&mut self.normal, order);
        permute(&mut self.body, order);
        permute(&mut self.site, order);
        permute(&mut self.rho, order);
        permute(&mut self.rho_pred, order);
        permute(&mut self.pressure, order);
        permute(&mut self.drho, order);
        permute(&mut self.ghost_offset, order);
        permute(&mut self.pair_velocity, order);
        permute(&mut self.particle_vel, order);
        permute(&mut self.rest_normal, order);
        permute(&mut self.rest_ghost_offset, order);
    }
}

/// Where a boundary particle sits on its (box) wall: on a face, on an edge where two faces meet,
/// or on a vertex where three do. A fluid particle's distance to the wall there is its distance
/// to the face's plane, to the edge's line, or to the vertex: along a diagonal edge normal the
/// plane distance would be far too small for particles that only pass the edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WallSite {
    Face,
    /// An edge running along this axis (0, 1, 2).
    Edge(u8),
    Vertex,
}

impl WallSite {
    /// Read the site from the normal: a face normal has one non-zero component, an edge normal
    /// two, a vertex normal three.
    pub fn from_normal(n: &StoredVec3) -> Self {
        let nonzero: Vec<usize> = (0..3).filter(|&i| n[i].abs() > 1e-6).collect();
        match nonzero.len() {
            2 => WallSite::Edge((0..3).find(|i| !nonzero.contains(i)).unwrap_or(0) as u8),
            3 => WallSite::Vertex,
            _ => WallSite::Face,
        }
    }

    /// (distance to the wall, distance along it, unit direction of the push) for a fluid
    /// particle at `r` from the boundary particle with normal `n`; `None` when the fluid particle
    /// is not in front of the wall there.
    #[inline]
    pub fn wall_distances(self, r: &Vec3, n: &StoredVec3) -> Option<(Real, Real, Vec3)> {
        let n = &crate::math::widen(n);
        let along = r.dot(n);
        if along <= 0.0 {
            return None;
        }
        match self {
            WallSite::Face => Some((along, (r - n * along).norm(), *n)),
            WallSite::Edge(axis) => {
                let a = axis as usize;
                let mut across = *r;
                across[a] = 0.0;
                let d = across.norm();
                (d > 0.0).then(|| (d, r[a].abs(), across / d))
            }
            WallSite::Vertex => {
                let d = r.norm();
                (d > 0.0).then(|| (d, 0.0, r / d))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn removing_particles_compacts_every_array_alike() {
        let n = 6;
        let mut f = FluidState {
            id: (0..n as u32).collect(),
            pos: (0..n).map(|i| Vec3::repeat(i as Real)).collect(),
            vel: (0..n).map(|i| StoredVec3::repeat(i as Stored)).collect(),
            rho: (0..n).map(|i| 1000.0 + i as Real).collect(),
            acc: (0..n).map(|i| StoredVec3::repeat(-(i as Stored))).collect(),
            drho: (0..n).map(|i| i as Stored).collect(),
            ..Default::default()
        };
        f.remove(&[4, 1]);
        assert_eq!(f.id, vec![0, 2, 3, 5]);
        for (k, &id) in f.id.iter().enumerate() {
            let i = id as Real;
            assert_eq!((f.pos[k].x, f.vel[k].x as Real, f.rho[k], f.acc[k].x as Real), (i, i, 1000.0 + i, -i));
            assert_eq!(f.drho[k] as Real, i);
        }
        assert!(f.pos_pred.is_empty() && f.halo.is_empty(), "unused arrays stay empty");
    }
}
