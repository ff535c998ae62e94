//! Particle state as structures of arrays. Fluid arrays are kept in cell order (re-sorted every
//! step); boundary arrays in their own cell order (re-sorted when a gate moves).

use crate::math::{Real, Vec3};

/// Fluid particles: the state at the start of the step (`pos`, `vel`, `rho`), the predicted
/// state the rates are evaluated at (`*_pred`, `pressure`), and the rates (`acc`, `drho`).
#[derive(Debug, Clone, Default)]
pub struct FluidState {
    /// Stable identity of each particle (its index in the initial fill).
    pub id: Vec<u32>,
    pub pos: Vec<Vec3>,
    pub vel: Vec<Vec3>,
    pub rho: Vec<Real>,
    pub pos_pred: Vec<Vec3>,
    pub vel_pred: Vec<Vec3>,
    pub rho_pred: Vec<Real>,
    /// Pressure at the predicted density.
    pub pressure: Vec<Real>,
    /// P / ρ² at the predicted state, the per-particle factor of the pressure term of eq. (5).
    pub pressure_term: Vec<Real>,
    /// Dv/Dt (eq. 5) at the predicted state.
    pub acc: Vec<Vec3>,
    /// Dρ/Dt (eq. 3) at the predicted state.
    pub drho: Vec<Real>,
}

impl FluidState {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Reorder every array by `order` (see `CellGrid::sort`).
    pub fn permute(&mut self, order: &[u32]) {
        use crate::neighbors::permute;
        permute(&mut self.id, order);
        permute(&mut self.pos, order);
        permute(&mut self.vel, order);
        permute(&mut self.rho, order);
        permute(&mut self.pos_pred, order);
        permute(&mut self.vel_pred, order);
        permute(&mut self.rho_pred, order);
        permute(&mut self.acc, order);
        permute(&mut self.drho, order);
        // Pressure (and its term) is recomputed from the predicted density after every sort.
        self.pressure.resize(self.pos.len(), 0.0);
        self.pressure_term.resize(self.pos.len(), 0.0);
    }
}

/// Boundary particles. Densities, pressures and rates are used only by models whose boundary
/// particles join the sums (the dynamic boundary); for the others they stay at ρ0 and 0.
#[derive(Debug, Clone, Default)]
pub struct BoundaryState {
    /// Position at t = 0; a gate particle's position is this plus its lift.
    pub pos0: Vec<Vec3>,
    pub pos: Vec<Vec3>,
    pub vel: Vec<Vec3>,
    /// Unit normal from the wall into the fluid.
    pub normal: Vec<Vec3>,
    /// Index of the body (`BodyId.0`).
    pub body: Vec<u32>,
    /// Where on its wall the particle sits, for distances to the wall (see [`WallSite`]).
    pub site: Vec<WallSite>,
    pub rho: Vec<Real>,
    pub rho_pred: Vec<Real>,
    pub pressure: Vec<Real>,
    pub drho: Vec<Real>,
}

impl BoundaryState {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    pub fn permute(&mut self, order: &[u32]) {
        use crate::neighbors::permute;
        permute(&mut self.pos0, order);
        permute(&mut self.pos, order);
        permute(&mut self.vel, order);
        permute(&mut self.normal, order);
        permute(&mut self.body, order);
        permute(&mut self.site, order);
        permute(&mut self.rho, order);
        permute(&mut self.rho_pred, order);
        permute(&mut self.pressure, order);
        permute(&mut self.drho, order);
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
    pub fn from_normal(n: &Vec3) -> Self {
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
    pub fn wall_distances(self, r: &Vec3, n: &Vec3) -> Option<(Real, Real, Vec3)> {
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
