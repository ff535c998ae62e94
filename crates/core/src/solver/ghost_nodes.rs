//! Ghost nodes of the wall-state models (the mDBC family, English et al. 2022): each boundary
//! particle's density is set, every evaluation, from what the fluid has at its ghost node, the
//! particle's position mirrored across the wall surface into the fluid, instead of being evolved
//! by continuity as the seed's dynamic wall does.
//!
//! The host samples, the plugin decides: at the ghost node x_g the host gathers the Shepard
//! density and the first-order kernel-corrected density and gradient (the Taylor expansion
//! ρ_j = ρ_g + ∇ρ_g·(x_j − x_g), tested against W and ∇W over the neighbours), then hands the
//! batch to the plugin's `wall_density`, which turns it into the wall particle's density (mDBC:
//! ρ_k = ρ_g + (x_k − x_g)·∇ρ_g). The wall pressure then comes from the EOS like the fluid's.
//!
//! Work items are fixed chunks of boundary particles, each written only by its own chunk: the
//! densities do not depend on the number of threads.

use nalgebra::{Matrix4, Vector4};
use rayon::prelude::*;

use super::images::ImagePlane;
use super::models::{GhostSamples, WallModel};
use super::physics::Physics;
use super::state::{BoundaryState, FluidState};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::math::{narrow, widen, Aabb, Real, Stored, StoredVec3, Vec3};
use crate::neighbors::CellGrid;
use crate::particles::BoundarySet;
use crate::scene::{BodyKind, Scene};

/// Boundary particles per parallel work item and per plugin call.
const CHUNK: usize = 512;

/// From a boundary particle to its ghost node, x_g − x_k, for a particle `layer` layers behind
/// the first, which lies `first_layer_depth` Δp behind the wall surface. On a face the ghost is
/// the particle mirrored across the face; on an edge or a corner of a box wall, across each face
/// the particle is on, which is where the normal (the normalised sum of the faces' normals)
/// points, 2 d along each face's axis: the offset is 2 d n̂ / max |n̂_i|.
pub fn ghost_offset(normal: &Vec3, layer: u8, first_layer_depth: Real, spacing: Real) -> Vec3 {
    let depth = (first_layer_depth + Real::from(layer)) * spacing;
    let largest = normal.iter().fold(0.0, |m: Real, c| m.max(c.abs()));
    if largest == 0.0 {
        return Vec3::zeros();
    }
    normal * (2.0 * depth / largest)
}

/// From a tank wall particle at `p` to its ghost node: `p` mirrored through the nearest point of
/// the tank's interior box `interior`, that is across every face it lies behind, by its own depth
/// behind each. A particle of a shell at an edge of the tank is behind both faces by different
/// depths (1.5 Δp behind the side wall and 0.5 Δp below the floor, say), and its shell's normal
/// names only one face: mirrored along the normal alone its ghost stays below the floor, inside
/// the wall, where no fluid is (measured: Test 1 at 12 mm leaked through the floor–wall edges of
/// the reservoir at 0.36 s with that ghost).
pub fn tank_ghost_offset(interior: &Aabb, p: &Vec3) -> Vec3 {
    let nearest = Vec3::from_fn(|i, _| p[i].clamp(interior.min[i], interior.max[i]));
    2.0 * (nearest - p)
}

/// What the wall-density pass reads besides the boundary itself.
pub struct GhostInputs<'a> {
    pub fluid: &'a FluidState,
    pub fluid_grid: &'a CellGrid,
    pub physics: &'a Physics,
    pub planes: &'a [ImagePlane],
    pub wall: &'a dyn WallModel,
    /// `WallTraits::approach_mirror`: with it above 0 the pass also sets each boundary
    /// particle's velocity in its pairs with the fluid.
    pub approach_mirror: Real,
}

/// Sets `boundary.rho_pred` of every boundary particle from its ghost node through the wall
/// model, at the predicted fluid state, and with an approach mirror `boundary.pair_velocity`.
pub fn set_wall_densities(boundary: &mut BoundaryState, inputs: &GhostInputs) -> Result<(), String> {
    match inputs.physics.kernel {
        Kernel::CubicSpline(k) => set_with(k, boundary, inputs),
        Kernel::WendlandC2(k) => set_with(k, boundary, inputs),
    }
}

/// What one chunk of the pass sets: the densities, and with an approach mirror the pair velocities.
struct ChunkState {
    density: Vec<Real>,
    pair_velocity: Vec<Vec3>,
}

fn set_with<K: SmoothingKernel>(kernel: K, boundary: &mut BoundaryState, inputs: &GhostInputs) -> Result<(), String> {
    let b = &*boundary;
    let chunks: Vec<Result<ChunkState, String>> = (0..b.len())
        .into_par_iter()
        .step_by(CHUNK)
        .map(|start| {
            let end = (start + CHUNK).min(b.len());
            let samples = ChunkSamples::gather(&kernel, b, start..end, inputs);
            let mut density = vec![0.0; end - start];
            inputs.wall.wall_density(&samples.view(), &mut density)?;
            Ok(ChunkState { density, pair_velocity: samples.pair_velocity })
        })
        .collect();
    if inputs.approach_mirror > 0.0 {
        boundary.pair_velocity.resize(b.len(), StoredVec3::zeros());
    }
    for (chunk, state) in chunks.into_iter().enumerate() {
        let start = chunk * CHUNK;
        let state = state?;
        for (k, rho) in state.density.into_iter().enumerate() {
            boundary.rho_pred[start + k] = rho as Stored;
        }
        for (k, v) in state.pair_velocity.into_iter().enumerate() {
            boundary.pair_velocity[start + k] = narrow(&v);
        }
    }
    Ok(())
}

/// The ghost samples of one chunk of boundary particles, as the columns [`GhostSamples`] views.
#[derive(Default)]
struct ChunkSamples {
    shepard_density: Vec<Real>,
    corrected_density: Vec<Real>,
    density_gradient: Vec<[Real; 3]>,
    kernel_sum: Vec<Real>,
    determinant: Vec<Real>,
    wall_offset: Vec<[Real; 3]>,
    ghost_position: Vec<[Real; 3]>,
    normal: Vec<[Real; 3]>,
    wall_velocity: Vec<[Real; 3]>,
    /// The boundary particles' velocities in their fluid pairs (with an approach mirror only).
    pair_velocity: Vec<Vec3>,
}

/// The velocity boundary particle k takes in its fluid pairs: its wall's, v_w, less the share
/// `mirror` of the fluid's approach at the ghost node, (u·n) n with u·n < 0, u = v_g − v_w the
/// Shepard velocity there relative to the wall and n the unit vector to the ghost. A fluid
/// particle closing in on the wall then sees the wall particles close in on it at the same
/// speed (a mirror image's), so the continuity term compresses it twice as fast as a wall at
/// rest would and its pressure stops it sooner. Receding fluid and the tangential motion see
/// the wall's own velocity, as with the dynamic boundary.
fn mirrored_approach(moments: &Moments, kernel_sum: Real, b: &BoundaryState, k: usize, mirror: Real) -> Vec3 {
    let wall = widen(&b.velocity(k));
    let offset = widen(&b.ghost_offset[k]);
    let depth = offset.norm();
    if kernel_sum <= 0.0 || depth == 0.0 {
        return wall;
    }
    let n = offset / depth;
    let approach = (moments.velocity / kernel_sum - wall).dot(&n).min(0.0);
    wall - n * (mirror * approach)
}

impl ChunkSamples {
    fn gather<K: SmoothingKernel>(
        kernel: &K,
        b: &BoundaryState,
        range: std::ops::Range<usize>,
        inputs: &GhostInputs,
    ) -> Self {
        let mut s = ChunkSamples::default();
        for k in range {
            let xk = widen(&b.pos[k]);
            let xg = xk + widen(&b.ghost_offset[k]);
            // A wall particle no fluid particle sees this evaluation has a density nothing reads:
            // give it a dry sample (ρ0 through the model) instead of the sums at its ghost. Most
            // of a dam break's walls are dry (measured: the ghost pass took 53 % of a 12 mm step
            // of Test 1 without this test).
            let moments = match seen_by_fluid(kernel.radius(), &xk, inputs) {
                true => Moments::at(kernel, &xg, inputs),
                false => Moments::dry(),
            };
            let (shepard, kernel_sum) = moments.shepard(inputs.physics.rho0);
            if inputs.approach_mirror > 0.0 {
                s.pair_velocity.push(mirrored_approach(&moments, kernel_sum, b, k, inputs.approach_mirror));
            }
            let (corrected, gradient, determinant) = moments.corrected(shepard, inputs.physics.dimension);
            s.shepard_density.push(shepard);
            s.corrected_density.push(corrected);
            s.density_gradient.push(gradient.into());
            s.kernel_sum.push(kernel_sum);
            s.determinant.push(determinant);
            s.wall_offset.push((xk - xg).into());
            s.ghost_position.push(xg.into());
            s.normal.push(widen(&b.normal[k]).into());
            s.wall_velocity.push(widen(&b.velocity(k)).into());
        }
        s
    }

    fn view(&self) -> GhostSamples<'_> {
        GhostSamples {
            shepard_density: &self.shepard_density,
            corrected_density: &self.corrected_density,
            density_gradient: &self.density_gradient,
            kernel_sum: &self.kernel_sum,
            determinant: &self.determinant,
            wall_offset: &self.wall_offset,
            ghost_position: &self.ghost_position,
            normal: &self.normal,
            wall_velocity: &self.wall_velocity,
        }
    }
}

/// The kernel moments of the fluid around a ghost node: the matrix
/// A = Σ_j V_j [[W, W x_jgᵀ], [∇W, ∇W ⊗ x_jg]] and b = Σ_j m_j [W, ∇W], x_jg = x_j − x_g and
/// ∇W = ∇_j W(|x_jg|), so that A [ρ_g, ∇ρ_g] = b for a density linear in space (A ≈
/// diag(1, −1, −1, −1) inside the fluid, ∇ being taken at x_j: |det A| ≈ 1, det A ≈ −1 in 3D).
struct Moments {
    a: Matrix4<Real>,
    b: Vector4<Real>,
    /// Σ_j V_j W v_j, the numerator of the Shepard velocity at the ghost (zero without an
    /// approach mirror, which alone reads it).
    velocity: Vec3,
}

/// Whether a fluid particle lies within `radius` of `x`, as the wall pass decides it (the same
/// predicted positions, widened, and the same strict comparison).
fn seen_by_fluid(radius: Real, x: &Vec3, inputs: &GhostInputs) -> bool {
    let radius2 = radius * radius;
    let pos = &inputs.fluid.pos_pred;
    let mut seen = false;
    inputs.fluid_grid.neighbour_ranges(x, radius, |range| {
        if !seen {
            seen = range.into_iter().any(|j| (widen(&pos[j]) - x).norm_squared() < radius2);
        }
    });
    seen
}

impl Moments {
    /// No fluid: a zero kernel sum, which every model reads as a dry ghost.
    fn dry() -> Self {
        Moments { a: Matrix4::zeros(), b: Vector4::zeros(), velocity: Vec3::zeros() }
    }

    /// Sums over the fluid near `ghost`, and over the images of the fluid across each symmetry
    /// plane near it (found as the fluid near the ghost's own image, the map being a reflection).
    fn at<K: SmoothingKernel>(kernel: &K, ghost: &Vec3, inputs: &GhostInputs) -> Self {
        let mut m = Moments::dry();
        m.add_around(kernel, ghost, inputs, None);
        for plane in inputs.planes {
            if plane.distance(ghost).abs() < kernel.radius() {
                m.add_around(kernel, &plane.reflect_point(ghost), inputs, Some(plane));
            }
        }
        m
    }

    /// Adds the fluid within the kernel's reach of `centre`; with `mirror`, `centre` is the
    /// ghost's image and each x_j − centre is reflected back to the ghost's side.
    fn add_around<K: SmoothingKernel>(
        &mut self,
        kernel: &K,
        centre: &Vec3,
        inputs: &GhostInputs,
        mirror: Option<&ImagePlane>,
    ) {
        let (radius, mass) = (kernel.radius(), inputs.physics.mass);
        let radius2 = radius * radius;
        let fluid = inputs.fluid;
        // The Shepard velocity is read by the approach mirror alone: without one its sum is
        // not taken (the mDBC scenes that do not ask for it pay nothing for it).
        let with_velocity = inputs.approach_mirror > 0.0;
        inputs.fluid_grid.neighbour_ranges(centre, radius, |range| {
            for j in range {
                let d = widen(&fluid.pos_pred[j]) - centre;
                let r2 = d.norm_squared();
                if r2 >= radius2 {
                    continue;
                }
                let x = mirror.map_or(d, |plane| plane.reflect_vector(&d));
                let r = r2.sqrt();
                let (w, grad) = (kernel.w(r), x * kernel.grad_over_r(r));
                let volume = mass / fluid.rho_pred[j] as Real;
                let row = Vector4::new(1.0, x.x, x.y, x.z);
                let weights = Vector4::new(w, grad.x, grad.y, grad.z);
                self.a += weights * row.transpose() * volume;
                self.b += weights * mass;
                if with_velocity {
                    let v = widen(&fluid.vel_pred[j]);
                    self.velocity += mirror.map_or(v, |plane| plane.reflect_vector(&v)) * (w * volume);
                }
            }
        });
    }

    /// (Shepard density Σ m W / Σ V W, kernel sum Σ V W); `rest` where no fluid is near.
    fn shepard(&self, rest: Real) -> (Real, Real) {
        let kernel_sum = self.a[(0, 0)];
        match kernel_sum > 0.0 {
            true => (self.b[0] / kernel_sum, kernel_sum),
            false => (rest, 0.0),
        }
    }

    /// (ρ_g, ∇ρ_g, det A) from A [ρ_g, ∇ρ_g] = b; the Shepard density and no gradient where A
    /// is singular. In 2D the y row and column are empty and stand as the identity.
    fn corrected(&self, shepard: Real, dimension: u32) -> (Real, Vec3, Real) {
        let mut a = self.a;
        if dimension == 2 {
            a[(2, 2)] = 1.0;
        }
        let determinant = a.determinant();
        match a.lu().solve(&self.b).filter(|x| x.iter().all(|v| v.is_finite())) {
            Some(x) if determinant != 0.0 => (x[0], Vec3::new(x[1], x[2], x[3]), determinant),
            _ => (shepard, Vec3::zeros(), 0.0),
        }
    }
}

/// The ghost offset of every boundary particle of `b`: a tank's through the nearest point of
/// the tank ([`tank_ghost_offset`]), an obstacle's and a gate's along its normal by its layer's
/// depth ([`ghost_offset`]; a convex box or a plate, whose shells' normals name every face a
/// particle is nearest to).
pub fn ghost_offsets(scene: &Scene, b: &BoundarySet, first_layer_depth: Real, spacing: Real) -> Vec<StoredVec3> {
    (0..b.positions.len())
        .map(|k| {
            let offset = match scene.body(b.body[k]).kind {
                BodyKind::Tank => tank_ghost_offset(&scene.tank.shape, &b.positions[k]),
                // Mirrored through the nearest point of the surface: across a cylinder's curved
                // side along the radius, across an end along the axis, across both at a rim; a
                // prism's particle across its nearest edge, or at a corner through the corner.
                BodyKind::Obstacle { ref shape } if shape.as_box().is_none() => {
                    let p = &b.positions[k];
                    2.0 * (shape.nearest_surface_point(p, 1e-6 * spacing) - p)
                }
                _ => ghost_offset(&b.normals[k], b.layer[k], first_layer_depth, spacing),
            };
            crate::math::narrow(&offset)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_approaching_fluid_meets_its_normal_velocity_reversed_and_a_receding_one_the_wall() {
        // A floor particle whose ghost lies 3 cm above it; the fluid there moves at 1 m/s
        // downwards and 0.3 m/s along x; the wall is at rest.
        let b = BoundaryState {
            body_vel: vec![StoredVec3::zeros()],
            body: vec![0],
            ghost_offset: vec![StoredVec3::new(0.0, 0.0, 0.03)],
            ..Default::default()
        };
        let kernel_sum = 0.8;
        let moments = |v: Vec3| Moments { velocity: v * kernel_sum, ..Moments::dry() };
        let v = mirrored_approach(&moments(Vec3::new(0.3, 0.0, -1.0)), kernel_sum, &b, 0, 1.0);
        // The normal part reversed, the tangential the wall's: relative to it the fluid closes
        // in at 2 m/s, as on its mirror image.
        assert!((v - Vec3::new(0.0, 0.0, 1.0)).norm() < 1e-12, "{v}");
        let half = mirrored_approach(&moments(Vec3::new(0.3, 0.0, -1.0)), kernel_sum, &b, 0, 0.5);
        assert!((half - Vec3::new(0.0, 0.0, 0.5)).norm() < 1e-12, "{half}");
        // Receding fluid, and a dry ghost, see the wall's own velocity.
        assert_eq!(mirrored_approach(&moments(Vec3::new(0.3, 0.0, 1.0)), kernel_sum, &b, 0, 1.0), Vec3::zeros());
        assert_eq!(mirrored_approach(&Moments::dry(), 0.0, &b, 0, 1.0), Vec3::zeros());
    }

    #[test]
    fn a_face_particle_mirrors_across_its_face() {
        let g = ghost_offset(&Vec3::new(0.0, 0.0, 1.0), 1, 0.5, 0.01);
        assert!((g - Vec3::new(0.0, 0.0, 0.03)).norm() < 1e-15, "{g}");
    }

    #[test]
    fn a_tank_particle_mirrors_through_the_nearest_point_of_the_tank() {
        let tank = Aabb { min: Vec3::zeros(), max: Vec3::new(1.0, 0.6, 0.5) };
        // 1.5 spacings behind the side wall y = 0.6 and 0.5 below the floor (Δp = 1 cm): the
        // ghost is 1.5 spacings in front of the wall and 0.5 above the floor.
        let p = Vec3::new(0.3, 0.615, -0.005);
        let ghost = p + tank_ghost_offset(&tank, &p);
        assert!((ghost - Vec3::new(0.3, 0.585, 0.005)).norm() < 1e-15, "{ghost}");
        // On a face, the plain mirror.
        let p = Vec3::new(0.3, 0.2, -0.025);
        assert!((p + tank_ghost_offset(&tank, &p) - Vec3::new(0.3, 0.2, 0.025)).norm() < 1e-15);
    }

    #[test]
    fn a_corner_particle_mirrors_across_every_face_it_is_on() {
        let n = Vec3::new(1.0, 1.0, 1.0).normalize();
        let g = ghost_offset(&n, 0, 0.5, 0.02);
        assert!((g - Vec3::repeat(0.02)).norm() < 1e-15, "{g}");
    }
}
