//! Symmetry planes: the fluid near a plane sees the images of the fluid across it (the plane's
//! reflection, `ImagePlane::reflect_point`: geometry, not a model), as if the other half of the
//! symmetric scene were there. Nothing is stored for the images: a particle a near the plane finds the real particles
//! b near its own image a' (the map is a reflection, so |a − b'| = |a' − b|) and takes the terms
//! of continuity (eq. 3) and momentum (eq. 5, with Π of eq. 6) from each b', the same formulas
//! as between fluid particles, one-sided. Walls that join the sums get the images' continuity
//! terms the same way. A particle that crossed a plane during a step is put back as its image.
//!
//! Work items are fixed chunks of the particles near a plane, reduced in chunk order: the sums do
//! not depend on the number of threads.

use super::pair_terms::{DiffusionTerm, LaminarTerm, PairTerms, SceneDiffusion, SceneLaminar};
use super::physics::Physics;
use super::state::{BoundaryState, FluidState};
use crate::math::{narrow, widen, Real, Stored, StoredVec3, Vec3};
use crate::neighbors::CellGrid;
use crate::scene::SymmetryPlane;
use rayon::prelude::*;

const CHUNK: usize = 256;

/// One symmetry plane, as a point of it and its unit normal into the fluid (found once).
pub struct ImagePlane {
    point: Vec3,
    normal: Vec3,
}

impl ImagePlane {
    pub fn new(plane: &SymmetryPlane) -> Self {
        let (point, normal) = plane.point_and_normal();
        ImagePlane { point, normal }
    }

    pub(super) fn distance(&self, p: &Vec3) -> Real {
        (p - self.point).dot(&self.normal)
    }

    /// The mirror image of the point `r`: r − 2 ((r − p)·n) n. A reflection, its own inverse,
    /// as the neighbour search of the images needs (|a − b'| = |a' − b|).
    pub(super) fn reflect_point(&self, r: &Vec3) -> Vec3 {
        let (p, n) = (&self.point, &self.normal);
        let along = (0..3).map(|i| (r[i] - p[i]) * n[i]).sum::<Real>();
        Vec3::new(r[0] - 2.0 * along * n[0], r[1] - 2.0 * along * n[1], r[2] - 2.0 * along * n[2])
    }

    /// The mirror image of the vector `v` (a velocity): v − 2 (v·n) n.
    pub(super) fn reflect_vector(&self, v: &Vec3) -> Vec3 {
        let n = &self.normal;
        let along = (0..3).map(|i| v[i] * n[i]).sum::<Real>();
        Vec3::new(v[0] - 2.0 * along * n[0], v[1] - 2.0 * along * n[1], v[2] - 2.0 * along * n[2])
    }

    /// The images of `points` and `velocities` across the plane.
    fn images(&self, points: &[Vec3], velocities: &[Vec3]) -> (Vec<Vec3>, Vec<Vec3>) {
        let p = points.iter().map(|r| self.reflect_point(r)).collect();
        let v = velocities.iter().map(|u| self.reflect_vector(u)).collect();
        (p, v)
    }
}

/// What the image terms of one chunk add to its particles.
struct ChunkTerms {
    adds: Vec<(usize, Vec3, Real)>,
    pairs: u64,
}

/// Add every plane's image terms to the fluid rates (`acc`, `drho`) at the predicted state;
/// returns the number of particle–image interactions.
pub fn add_fluid_image_terms(fluid: &mut FluidState, grid: &CellGrid, ph: &Physics, planes: &[ImagePlane]) -> u64 {
    let radius = ph.kernel.radius();
    let mut interactions = 0;
    for plane in planes {
        let near: Vec<usize> =
            (0..fluid.len()).filter(|&a| plane.distance(&widen(&fluid.pos_pred[a])) < radius).collect();
        let f = &*fluid;
        let chunks: Vec<ChunkTerms> =
            near.par_chunks(CHUNK).map(|chunk| fluid_chunk_terms(chunk, f, grid, ph, plane)).collect();
        for terms in chunks {
            interactions += terms.pairs;
            for (a, dv, drho) in terms.adds {
                fluid.acc[a] = narrow(&(widen(&fluid.acc[a]) + dv));
                fluid.drho[a] = (fluid.drho[a] as Real + drho) as Stored;
            }
        }
    }
    interactions
}

/// The (a, b) pairs of a chunk: real particles b near the image of each a.
fn image_neighbours(
    centres: &[Vec3],
    positions: &[StoredVec3],
    grid: &CellGrid,
    radius: Real,
    plane: &ImagePlane,
) -> Vec<(usize, usize)> {
    let mut pairs = Vec::new();
    for (local, centre) in centres.iter().enumerate() {
        let at = plane.reflect_point(centre);
        grid.for_each_within(positions, &at, radius, |b, _| pairs.push((local, b)));
    }
    pairs
}

fn fluid_chunk_terms(chunk: &[usize], f: &FluidState, grid: &CellGrid, ph: &Physics, plane: &ImagePlane) -> ChunkTerms {
    let kernel = &ph.kernel;
    let radius = kernel.radius();
    let terms = PairTerms::<Real>::new(ph);
    let diffusion = SceneDiffusion::<Real>::new(ph);
    let laminar = SceneLaminar::<Real>::new(ph);
    let centres: Vec<Vec3> = chunk.iter().map(|&a| widen(&f.pos_pred[a])).collect();
    let pairs = image_neighbours(&centres, &f.pos_pred, grid, radius, plane);
    let bs: Vec<Vec3> = pairs.iter().map(|&(_, b)| widen(&f.pos_pred[b])).collect();
    let vs: Vec<Vec3> = pairs.iter().map(|&(_, b)| widen(&f.vel_pred[b])).collect();
    let (image_pos, image_vel) = plane.images(&bs, &vs);
    let mut adds: Vec<(usize, Vec3, Real)> = chunk.iter().map(|&a| (a, Vec3::zeros(), 0.0)).collect();
    for (n, &(local, b)) in pairs.iter().enumerate() {
        let a = chunk[local];
        let rab = centres[local] - image_pos[n];
        let r2 = rab.norm_squared();
        let g = kernel.grad_over_r(r2.sqrt());
        let vab = widen(&f.vel_pred[a]) - image_vel[n];
        let v_dot_r = vab.dot(&rab);
        let (rho_a, rho_b) = (f.rho_pred[a] as Real, f.rho_pred[b] as Real);
        let pi = diffusion.viscosity(laminar.along_r(v_dot_r, rho_a, rho_b, r2), v_dot_r, rho_a, rho_b, r2);
        let coef = f.pressure_term[a] as Real + f.pressure_term[b] as Real + pi;
        adds[local].1 -= rab * terms.momentum(coef, g);
        if let Some(along_v) = laminar.along_v(&vab, rho_a, rho_b, r2, g) {
            adds[local].1 -= along_v;
        }
        // One-sided: the image's own share (`_to_image`) belongs to no particle here.
        let (mut d, mut _to_image) = (terms.continuity(v_dot_r, g), 0.0);
        diffusion.add(rho_a, rho_b, &rab, g, &mut d, &mut _to_image);
        adds[local].2 += d;
    }
    ChunkTerms { adds, pairs: pairs.len() as u64 }
}

/// Continuity terms of the images for the walls that join the sums (dynamic walls): a wall
/// particle near a plane, on either side, sees the images of the fluid as it sees the fluid.
pub fn add_boundary_image_terms(
    boundary: &mut BoundaryState,
    fluid: &FluidState,
    grid: &CellGrid,
    ph: &Physics,
    planes: &[ImagePlane],
) {
    let radius = ph.kernel.radius();
    let terms = PairTerms::<Real>::new(ph);
    for plane in planes {
        let near: Vec<usize> =
            (0..boundary.len()).filter(|&k| plane.distance(&widen(&boundary.pos[k])).abs() < radius).collect();
        let b = &*boundary;
        let chunks: Vec<Vec<(usize, Real)>> = near
            .par_chunks(CHUNK)
            .map(|chunk| {
                let centres: Vec<Vec3> = chunk.iter().map(|&k| widen(&b.pos[k])).collect();
                let pairs = image_neighbours(&centres, &fluid.pos_pred, grid, radius, plane);
                let js: Vec<Vec3> = pairs.iter().map(|&(_, j)| widen(&fluid.pos_pred[j])).collect();
                let vs: Vec<Vec3> = pairs.iter().map(|&(_, j)| widen(&fluid.vel_pred[j])).collect();
                let (image_pos, image_vel) = plane.images(&js, &vs);
                let mut adds: Vec<(usize, Real)> = chunk.iter().map(|&k| (k, 0.0)).collect();
                for (n, &(local, _)) in pairs.iter().enumerate() {
                    let k = chunk[local];
                    let rkb = centres[local] - image_pos[n];
                    let g = ph.kernel.grad_over_r(rkb.norm());
                    adds[local].1 += terms.continuity((widen(&b.velocity(k)) - image_vel[n]).dot(&rkb), g);
                }
                adds
            })
            .collect();
        for adds in chunks {
            for (k, d) in adds {
                boundary.drho[k] = (boundary.drho[k] as Real + d) as Stored;
            }
        }
    }
}

/// Put every fluid particle that ended a step beyond a plane back as its image (position and
/// velocity): the mirror of a particle that crossed is where its twin in the whole scene is.
pub fn return_crossed(fluid: &mut FluidState, planes: &[ImagePlane]) -> usize {
    let mut returned = 0;
    for plane in planes {
        let crossed: Vec<usize> = (0..fluid.len()).filter(|&a| plane.distance(&fluid.pos[a]) < 0.0).collect();
        if crossed.is_empty() {
            continue;
        }
        let points: Vec<Vec3> = crossed.iter().map(|&a| fluid.pos[a]).collect();
        let velocities: Vec<Vec3> = crossed.iter().map(|&a| widen(&fluid.vel[a])).collect();
        let (p, v) = plane.images(&points, &velocities);
        for (n, &a) in crossed.iter().enumerate() {
            fluid.pos[a] = p[n];
            fluid.vel[a] = narrow(&v[n]);
        }
        returned += crossed.len();
    }
    returned
}
