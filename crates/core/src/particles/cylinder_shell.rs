//! One layer of boundary particles inside a cylinder: a tube of rings at depth `d` behind the
//! curved side, and at each end that fluid can reach a disc of rings at the same depth behind
//! the end. The particles lie on the surface shrunk by `d`, at about the spacing along the rings
//! and between them, so the wall is as smooth as the spacing allows (a lattice cut to the shape
//! would leave steps of up to half a spacing, which the repulsive wall feels as bumps).

use std::f64::consts::PI;

use crate::math::{Aabb, Cylinder, Real, Vec3};

use super::axis_samples::{AxisSamples, Face};

#[derive(Debug, Clone)]
pub(crate) struct CylinderShell {
    pub(crate) layer: u8,
    pub(crate) cylinder: Cylinder,
    /// The layer's depth behind the surface [m].
    pub(crate) depth: Real,
    /// The samples along the axis; a sample on a face is an end's disc.
    pub(crate) along: AxisSamples,
    pub(crate) spacing: Real,
    /// Points outside this box are left out (the tank, a half scene's reach).
    pub(crate) keep: Aabb,
}

impl CylinderShell {
    /// The layer at `depth` behind the surface of `cylinder`, with discs at the ends marked in
    /// `caps` (low, high); `None` when the cylinder is too thin for it (its rings would be under
    /// half a spacing across) or too short (its discs would overlap).
    pub(crate) fn new(
        layer: u8,
        cylinder: &Cylinder,
        depth: Real,
        caps: (bool, bool),
        spacing: Real,
        keep: Aabb,
    ) -> Option<Self> {
        let (lo, hi) = cylinder.ends();
        let (lo, hi) = (lo + if caps.0 { depth } else { 0.0 }, hi - if caps.1 { depth } else { 0.0 });
        if cylinder.radius - depth < 0.25 * spacing || hi - lo < 0.5 * spacing {
            return None;
        }
        let along = AxisSamples::spanning(lo, hi, spacing, caps.0, caps.1)
            .clipped(keep.min[cylinder.axis] - 1e-9 * spacing, keep.max[cylinder.axis] + 1e-9 * spacing);
        Some(CylinderShell { layer, cylinder: *cylinder, depth, along, spacing, keep })
    }

    /// The same shell for a 2D scene (a circle in the x–z plane): one sample y = 0 along the
    /// axis, on no end.
    pub(crate) fn in_plane(mut self) -> Self {
        self.along = AxisSamples::in_plane(0.0);
        self
    }

    /// The same shell without its points outside `[min, max]` along `axis`.
    pub(crate) fn clipped_along(mut self, axis: usize, min: Real, max: Real) -> Self {
        self.keep.min[axis] = self.keep.min[axis].max(min);
        self.keep.max[axis] = self.keep.max[axis].min(max);
        if axis == self.cylinder.axis {
            self.along = self.along.clipped(min, max);
        }
        self
    }

    /// The radius of the tube.
    fn radius(&self) -> Real {
        self.cylinder.radius - self.depth
    }

    /// Number of points (by visiting them: a shell has about area / Δp² points).
    pub(crate) fn count(&self) -> u64 {
        let mut n = 0u64;
        self.for_each(|_, _| n += 1);
        n
    }

    /// Calls `emit(position, unit normal)` for every point, normals pointing out of the solid.
    pub(crate) fn for_each(&self, mut emit: impl FnMut(Vec3, Vec3)) {
        let c = &self.cylinder;
        let [u, v] = c.across();
        let rho = self.radius();
        for t in self.along.kept() {
            let s = self.along.coord(t);
            let end = match self.along.face(t) {
                Face::None => 0.0,
                Face::Low => -1.0,
                Face::High => 1.0,
            };
            // A disc at an end: rings inwards from the tube's, a spacing apart while they are
            // over a quarter spacing across, and a point at the centre when the last ring
            // leaves a gap of three quarters of a spacing or more there.
            let mut rings = vec![rho];
            while end != 0.0 && rings[rings.len() - 1] - self.spacing >= 0.25 * self.spacing {
                rings.push(rings[rings.len() - 1] - self.spacing);
            }
            if end != 0.0 && rings[rings.len() - 1] >= 0.75 * self.spacing {
                rings.push(0.0);
            }
            for (j, &ring) in rings.iter().enumerate() {
                let count = if ring == 0.0 { 1 } else { ((2.0 * PI * ring / self.spacing).round() as u64).max(3) };
                for i in 0..count {
                    let angle = 2.0 * PI * i as Real / count as Real;
                    let (sin, cos) = angle.sin_cos();
                    let mut p = c.base;
                    p[c.axis] = s;
                    p[u] += ring * cos;
                    p[v] += ring * sin;
                    if !self.keep.contains_closed(&p, 1e-9 * self.spacing) {
                        continue;
                    }
                    let mut n = Vec3::zeros();
                    if j == 0 {
                        n[u] = cos;
                        n[v] = sin;
                    }
                    n[c.axis] = end;
                    emit(p, n.normalize());
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn everywhere() -> Aabb {
        Aabb::new(Vec3::repeat(-10.0), Vec3::repeat(10.0))
    }

    #[test]
    fn a_tube_lies_at_its_depth_with_radial_normals_at_about_the_spacing() {
        let c = Cylinder { axis: 2, base: Vec3::new(0.5, 0.5, 0.0), radius: 0.1, length: 0.5 };
        let dp = 0.01;
        let shell = CylinderShell::new(1, &c, 0.015, (false, false), dp, everywhere()).unwrap();
        let mut points = Vec::new();
        shell.for_each(|p, n| points.push((p, n)));
        assert_eq!(points.len() as u64, shell.count());
        // 51 rings of round(2π 0.085 / 0.01) = 53 points.
        assert_eq!(points.len(), 51 * 53);
        for (p, n) in &points {
            let r = c.from_axis(p);
            assert!((r.norm() - 0.085).abs() < 1e-12, "{p}");
            assert!((n - r / r.norm()).norm() < 1e-12 && n.z == 0.0);
        }
    }

    #[test]
    fn an_end_is_a_disc_of_rings_and_its_rim_leans_out_of_both_faces() {
        let c = Cylinder { axis: 0, base: Vec3::new(0.0, 0.5, 0.5), radius: 0.05, length: 0.3 };
        let dp = 0.01;
        let shell = CylinderShell::new(0, &c, 0.005, (false, true), dp, everywhere()).unwrap();
        let mut top = Vec::new();
        shell.for_each(|p, n| {
            if (p.x - 0.295).abs() < 1e-12 {
                top.push((p, n));
            }
        });
        // Rings of radius 0.045, 0.035, 0.025, 0.015, 0.005 (28, 22, 16, 9, 3 points); none at
        // the centre, 0.005 being over a quarter spacing.
        assert_eq!(top.len(), 28 + 22 + 16 + 9 + 3);
        let rim = top.iter().find(|(p, _)| (c.from_axis(p).norm() - 0.045).abs() < 1e-12).unwrap();
        assert!((rim.1.x - 0.5f64.sqrt()).abs() < 1e-12, "{:?}", rim.1);
        assert!(top.iter().filter(|(p, _)| c.from_axis(p).norm() < 0.04).all(|(_, n)| n.x == 1.0));
    }

    #[test]
    fn a_cylinder_thinner_than_its_layer_has_none() {
        let c = Cylinder { axis: 2, base: Vec3::zeros(), radius: 0.01, length: 1.0 };
        assert!(CylinderShell::new(0, &c, 0.009, (false, false), 0.01, everywhere()).is_none());
    }
}
