//! A symmetry plane (`symmetry NAME { normal = y  at = 0.305 m  model = mirror }`): the fluid
//! near the plane sees the mirror images of the fluid across it, positions reflected and the
//! velocity's normal component reversed, with their densities and pressures. The flow of a
//! symmetric scene is then that of the whole, computed on one half: no fluid crosses the plane
//! (the images push back as the fluid would), the tangential flow slides freely.
//!
//! The image of r across the plane through p with unit normal n is r - 2 ((r - p)·n) n, that of
//! v is v - 2 (v·n) n: an isometry that is its own inverse, as the host's neighbour search
//! needs. No settings; places no boundary particles.

use sphwave_plugin_api::{BoundaryLayoutC, BoundaryModel, Environment, Failure, Plane, Settings};

/// The mirror has no state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mirror;

impl Mirror {
    /// The mirror image of `v`: a position when `position` is true, else a vector (a velocity).
    fn reflect(plane: &Plane, v: [f64; 3], position: bool) -> [f64; 3] {
        let n = plane.normal;
        let along = if position {
            (0..3).map(|i| (v[i] - plane.point[i]) * n[i]).sum::<f64>()
        } else {
            (0..3).map(|i| v[i] * n[i]).sum::<f64>()
        };
        [v[0] - 2.0 * along * n[0], v[1] - 2.0 * along * n[1], v[2] - 2.0 * along * n[2]]
    }
}

impl BoundaryModel for Mirror {
    const IMAGES: bool = true;

    fn new(_settings: &Settings, _env: &Environment) -> Result<Self, Failure> {
        Ok(Mirror)
    }

    /// No particles and no terms of its own: all it does is `images`.
    fn layout(&self) -> BoundaryLayoutC {
        BoundaryLayoutC { layers: 0, first_layer_depth: 0.0, joins_sums: 0, pair_forces: 0, force_range: 0.0 }
    }

    fn images(
        &self,
        plane: Plane,
        points: &[f64],
        velocities: &[f64],
        points_out: &mut [f64],
        velocities_out: &mut [f64],
    ) -> Result<(), Failure> {
        let norm: f64 = plane.normal.iter().map(|c| c * c).sum::<f64>().sqrt();
        // A NaN length is not a unit one either.
        let unit = (norm - 1.0).abs() < 1e-9;
        if !unit {
            return Err(Failure::failed(format!("the plane's normal has length {norm}, not 1")));
        }
        for (i, (p, v)) in points.chunks_exact(3).zip(velocities.chunks_exact(3)).enumerate() {
            let rp = Mirror::reflect(&plane, [p[0], p[1], p[2]], true);
            let rv = Mirror::reflect(&plane, [v[0], v[1], v[2]], false);
            points_out[3 * i..3 * i + 3].copy_from_slice(&rp);
            velocities_out[3 * i..3 * i + 3].copy_from_slice(&rv);
        }
        Ok(())
    }
}

sphwave_plugin_api::boundary_plugin!(
    Mirror,
    name = "mirror",
    keys = [],
    description = "A symmetry plane: mirror images of the fluid across it, velocities mirrored",
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_image_of_the_image_is_the_point_and_distances_are_kept() {
        let plane = Plane { point: [0.0, 0.305, 0.0], normal: [0.0, -1.0, 0.0] };
        let (p, v) = ([0.4, 0.29, 0.1], [1.0, 0.5, -0.2]);
        let rp = Mirror::reflect(&plane, p, true);
        let rv = Mirror::reflect(&plane, v, false);
        assert!((rp[1] - 0.32).abs() < 1e-12 && rp[0] == 0.4 && rp[2] == 0.1);
        assert_eq!(rv, [1.0, -0.5, -0.2]);
        let back = Mirror::reflect(&plane, rp, true);
        assert!((0..3).all(|i| (back[i] - p[i]).abs() < 1e-12));
    }
}
