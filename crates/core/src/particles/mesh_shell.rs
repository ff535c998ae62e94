//! The boundary layers inside a triangle-mesh solid: the points of the fluid's lattice that lie
//! inside, each moved along its direction to the surface to the depth of the layer whose band
//! holds it (layer k takes the points `d_k ± Δp/2` deep and sets them `d_k` deep).
//!
//! Each point so stands for one lattice cell of the layer's band: the layers carry the wall's
//! volume at the lattice's density whatever the surface's slope, a flat face along the lattice
//! gets a square grid at the spacing, and no face is a staircase. On a slanted face the points
//! are spaced unevenly within the layer (a 1:2 slope: gaps of Δp/√5 to about 1.3 Δp), the price
//! of keeping the count exact. Triangles that lie on a tank wall are not surface (no fluid
//! reaches them): depths are measured to the rest, so the layers beside run on to the wall.

use crate::math::{Aabb, MeshSolid, Real, SurfacePart, Vec3};

#[derive(Debug, Clone)]
pub(crate) struct MeshShell {
    pub(crate) layer: u8,
    /// The points with their outward normals.
    pub(crate) points: Vec<(Vec3, Vec3)>,
}

/// The layers at `depths` inside `mesh`, from the lattice `tank.min + (i + ½) dp`, clipped to
/// `tank`. Layers that would be empty are left out at the end.
pub(crate) fn mesh_shells(mesh: &MeshSolid, tank: &Aabb, dp: Real, depths: &[Real]) -> Vec<MeshShell> {
    let tol = 1e-9 * dp;
    let mut shells: Vec<MeshShell> =
        (0..depths.len()).map(|k| MeshShell { layer: k as u8, points: Vec::new() }).collect();
    let (Some(surface), Some(&first)) = (mesh.surface_off_walls(tank, tol), depths.first()) else {
        return Vec::new();
    };
    let Some(region) = mesh.bounds().intersection(&tank.expanded(tol)) else {
        return Vec::new();
    };
    let index = |c: Real, a: usize| (c - tank.min[a]) / dp - 0.5;
    let lo = [0, 1, 2].map(|a| index(region.min[a], a).ceil().max(0.0) as i64);
    let hi = [0, 1, 2].map(|a| index(region.max[a], a).floor() as i64);
    for k in lo[2]..=hi[2] {
        for j in lo[1]..=hi[1] {
            for i in lo[0]..=hi[0] {
                let p = tank.min + Vec3::new(i as Real + 0.5, j as Real + 0.5, k as Real + 0.5) * dp;
                // A point on the surface is the first layer's (a face along the lattice).
                if mesh.signed_distance(&p) >= tol {
                    continue;
                }
                let (nearest, depth, face_normal) = surface.nearest(&p);
                // Bands are half-open, [d_k - Δp/2, d_k + Δp/2): a point a whole number of
                // spacings deep, as rounding leaves it, goes to the deeper band, never to both.
                let band = ((depth - first) / dp + 0.5 + 1e-6).floor();
                if band < 0.0 || band as usize >= depths.len() {
                    continue;
                }
                let layer = band as usize;
                let (q, normal) = settled(&surface, p, (nearest, depth, face_normal), depths[layer], tol);
                if tank.contains_closed(&q, tol) {
                    shells[layer].points.push((q, normal));
                }
            }
        }
    }
    while shells.last().is_some_and(|s| s.points.is_empty()) {
        shells.pop();
    }
    shells
}

/// `p` set `depth` deep: moved from its nearest surface point `depth` along the way in. A
/// point on an edge, set in from one face, can stand on the other (a lattice point on the
/// column's top edge, set in from its side, is on its top): it is set in again from there, up
/// to three times. Its normal is the mean of the faces it then stands `depth` from: one face's
/// before a face, the diagonal on an edge of the shrunk surface (as a box's corner particles).
fn settled(surface: &SurfacePart, p: Vec3, first: (Vec3, Real, Vec3), depth: Real, tol: Real) -> (Vec3, Vec3) {
    let (mut q, mut sum) = (p, Vec3::zeros());
    let (mut nearest, mut gap, mut face_normal) = first;
    for _ in 0..3 {
        let normal = if gap > tol { (nearest - q) / gap } else { face_normal };
        q = nearest - normal * depth;
        sum += normal;
        (nearest, gap, face_normal) = surface.nearest(&q);
        if gap >= depth - tol {
            break;
        }
    }
    let faces = surface.normals_within(&q, depth + 1e-6 * depth.max(tol));
    let normal = match faces.len() {
        0 | 1 => sum.try_normalize(1e-12).unwrap_or(face_normal),
        _ => faces.iter().sum::<Vec3>().try_normalize(1e-12).unwrap_or(face_normal),
    };
    (q, normal)
}

impl MeshShell {
    /// The same layer without its points outside `[min, max]` along `axis`.
    pub(crate) fn clipped_along(mut self, axis: usize, min: Real, max: Real) -> Self {
        self.points.retain(|(p, _)| p[axis] >= min && p[axis] <= max);
        self
    }

    pub(crate) fn count(&self) -> u64 {
        self.points.len() as u64
    }

    pub(crate) fn for_each(&self, mut emit: impl FnMut(Vec3, Vec3)) {
        for (p, n) in &self.points {
            emit(*p, *n);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::box_mesh;

    #[test]
    fn a_box_mesh_is_lined_at_each_layers_depth_with_about_a_point_per_cell_of_its_band() {
        // The SPHERIC column at 20 mm, standing on the floor: its x faces (0.90, 1.02) halfway
        // between lattice points, its y faces (0.25, 0.37) and its top (0.45) on them.
        let tank = Aabb::new(Vec3::zeros(), Vec3::new(1.6, 0.61, 0.75));
        let column = Aabb::new(Vec3::new(0.90, 0.25, 0.0), Vec3::new(1.02, 0.37, 0.45));
        let dp = 0.02;
        let depths: Vec<Real> = (0..3).map(|k| (0.5 + k as Real) * dp).collect();
        let (v, t) = box_mesh(&column);
        let shells = mesh_shells(&MeshSolid::new(v, t).unwrap(), &tank, dp, &depths);
        assert_eq!(shells.len(), 3);
        // The volume within s of the sides and top (the floor is the tank's).
        let core = |s: Real| (0.12 - 2.0 * s).powi(2) * (0.45 - s);
        for m in &shells {
            let k = m.layer as Real;
            m.for_each(|p, n| {
                let inside = [p.x - 0.90, 1.02 - p.x, p.y - 0.25, 0.37 - p.y, 0.45 - p.z];
                let depth = inside.iter().copied().fold(Real::INFINITY, Real::min);
                assert!((depth - depths[m.layer as usize]).abs() < 1e-9, "{p:?} at {depth}");
                assert!((n.norm() - 1.0).abs() < 1e-12);
            });
            // The band [k Δp, (k + 1) Δp) in lattice cells. A lattice point on a face counts
            // whole though half its cell is outside, so a mesh whose faces lie on lattice
            // points gets more: here 526 / 314 / 126 points for 466 / 262 / 82 cells (the box
            // obstacle's own layers have 476 / 268 / 84). Fewer than the cells is a hole.
            let cells = (core(k * dp) - core((k + 1.0) * dp)) / dp.powi(3);
            let n = m.count() as Real;
            println!("layer {k}: {n} points for {cells:.0} cells");
            assert!(n >= cells && n < 1.6 * cells, "layer {k}: {n} points for {cells} cells");
        }
    }
}
