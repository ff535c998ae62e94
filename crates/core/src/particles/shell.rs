//! A wall shell: the surface points of a grid of per-axis samples, and its wall normals.
//!
//! A grid point is on the shell when at least one of its coordinates is a face sample, so edges
//! and corners are covered once each (never twice: each grid point is visited once) in every
//! layer, as a multi-layer dynamic boundary needs.

use crate::math::{Real, Vec3};

use super::axis_samples::{AxisSamples, Face};

/// Which way the normals of a shell point: always from the wall into the fluid.
#[derive(Debug, Clone, Copy)]
pub(crate) enum NormalRule {
    /// Fluid inside the box (the tank): the sum of the inward normals of the faces a point is on.
    IntoBox,
    /// Fluid outside the box (an obstacle): the sum of the outward normals.
    OutOfBox,
    /// One normal for every point (a gate plate).
    Fixed(Vec3),
}

/// One layer of boundary particles of one body.
#[derive(Debug, Clone)]
pub(crate) struct LayerShell {
    pub(crate) layer: u8,
    pub(crate) axes: [AxisSamples; 3],
    pub(crate) normals: NormalRule,
}

impl LayerShell {
    /// The same shell for a 2D scene: its y axis cut down to the one sample y = 0, which lies on
    /// no face, so normals and wall sites come from the x and z faces alone.
    pub(crate) fn in_plane(mut self) -> Self {
        self.axes[1] = AxisSamples::in_plane(0.0);
        self
    }

    /// The same shell without its samples outside `[min, max]` along `axis`.
    pub(crate) fn clipped_along(mut self, axis: usize, min: Real, max: Real) -> Self {
        self.axes[axis] = self.axes[axis].clipped(min, max);
        self
    }

    /// Number of points on the shell, in closed form: the grid minus its interior.
    pub(crate) fn count(&self) -> u64 {
        let all = self.axes.iter().fold(1u128, |n, a| n.saturating_mul(a.kept_count() as u128));
        let inner = self
            .axes
            .iter()
            .fold(1u128, |n, a| n.saturating_mul((a.kept_count() - a.kept_on_face().count() as u64) as u128));
        u64::try_from(all - inner).unwrap_or(u64::MAX)
    }

    /// Calls `emit(position, unit normal)` for every point of the shell.
    pub(crate) fn for_each(&self, mut emit: impl FnMut(Vec3, Vec3)) {
        let [x, y, z] = &self.axes;
        let z_faces: Vec<u64> = z.kept_on_face().collect();
        for i in x.kept() {
            for j in y.kept() {
                let on_xy_face = x.face(i) != Face::None || y.face(j) != Face::None;
                let mut visit = |k: u64| {
                    let p = Vec3::new(x.coord(i), y.coord(j), z.coord(k));
                    emit(p, self.normal([x.face(i), y.face(j), z.face(k)]));
                };
                if on_xy_face {
                    z.kept().for_each(&mut visit);
                } else {
                    z_faces.iter().copied().for_each(&mut visit);
                }
            }
        }
    }

    fn normal(&self, faces: [Face; 3]) -> Vec3 {
        let sign: Real = match self.normals {
            NormalRule::Fixed(n) => return n,
            NormalRule::IntoBox => 1.0,
            NormalRule::OutOfBox => -1.0,
        };
        let mut n = Vec3::zeros();
        for (a, face) in faces.iter().enumerate() {
            n[a] = match face {
                Face::None => 0.0,
                Face::Low => sign,
                Face::High => -sign,
            };
        }
        n.normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube_shell(n: u64) -> LayerShell {
        let a = AxisSamples::spanning(0.0, n as Real, 1.0, true, true);
        LayerShell { layer: 0, axes: [a; 3], normals: NormalRule::IntoBox }
    }

    #[test]
    fn shell_count_is_the_cube_surface_lattice() {
        for n in 1..6u64 {
            let shell = cube_shell(n);
            let mut visited = 0;
            shell.for_each(|_, _| visited += 1);
            let expected = (n + 1).pow(3) - (n - 1).pow(3);
            assert_eq!(shell.count(), expected);
            assert_eq!(visited, expected);
        }
    }

    #[test]
    fn corner_normal_is_the_normalised_sum_of_its_faces() {
        let mut corner = None;
        cube_shell(2).for_each(|p, n| {
            if p == Vec3::zeros() {
                corner = Some(n);
            }
        });
        let expected = Vec3::repeat(1.0).normalize();
        assert!((corner.unwrap() - expected).norm() < 1e-15);
    }
}
