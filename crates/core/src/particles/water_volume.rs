//! The exact volume of the water at t = 0, by coordinate compression.
//!
//! The box faces cut space into cells, and every cell lies wholly inside or outside each box; so
//! the volume of "in some water region, in no solid, inside the tank" is a sum of whole cells.

use crate::math::{Aabb, Real, Solid, Vec3};

/// Volume [m^3] of the union of `water` minus the union of `solids`, clipped to `tank`.
pub fn exact_water_volume(tank: &Aabb, water: &[Aabb], solids: &[Aabb]) -> Real {
    let water: Vec<Aabb> = water.iter().filter_map(|w| w.intersection(tank)).collect();
    let solids: Vec<Aabb> = solids.iter().filter_map(|s| s.intersection(tank)).collect();
    if water.is_empty() {
        return 0.0;
    }
    let cuts = [0, 1, 2].map(|a| {
        let mut c: Vec<Real> = water.iter().chain(&solids).flat_map(|b| [b.min[a], b.max[a]]).collect();
        c.sort_by(Real::total_cmp);
        c.dedup();
        c
    });
    let mut volume = 0.0;
    for z in cuts[2].windows(2) {
        for y in cuts[1].windows(2) {
            for x in cuts[0].windows(2) {
                let centre = Vec3::new(x[0] + x[1], y[0] + y[1], z[0] + z[1]) * 0.5;
                let wet = water.iter().any(|w| w.contains_half_open(&centre))
                    && !solids.iter().any(|s| s.contains_half_open(&centre));
                if wet {
                    volume += (x[1] - x[0]) * (y[1] - y[0]) * (z[1] - z[0]);
                }
            }
        }
    }
    volume
}

/// Cells per axis of the sampling in [`curved_solids_water_volume`]: 128³ midpoints, a relative
/// error of about 1/128 of the curved solids' wetted volume.
const CURVED_SAMPLES: usize = 128;

/// The volume [m^3] of the water of [`exact_water_volume`] that lies inside `curved` solids,
/// by midpoint sampling of the box around them: the water at t = 0 is that volume less this.
pub fn curved_solids_water_volume(tank: &Aabb, water: &[Aabb], solids: &[Aabb], curved: &[Solid]) -> Real {
    let Some(region) = curved
        .iter()
        .filter_map(|s| s.bounds().intersection(tank))
        .reduce(|r, b| Aabb { min: r.min.inf(&b.min), max: r.max.sup(&b.max) })
    else {
        return 0.0;
    };
    let n = CURVED_SAMPLES;
    let cell = region.size() / n as Real;
    let mut wet = 0usize;
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let p = region.min + Vec3::new(i as Real + 0.5, j as Real + 0.5, k as Real + 0.5).component_mul(&cell);
                if curved.iter().any(|s| s.contains(&p))
                    && water.iter().any(|w| w.contains_half_open(&p))
                    && !solids.iter().any(|s| s.contains_half_open(&p))
                {
                    wet += 1;
                }
            }
        }
    }
    wet as Real * cell.x * cell.y * cell.z
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(min: [Real; 3], max: [Real; 3]) -> Aabb {
        Aabb::new(Vec3::from(min), Vec3::from(max))
    }

    #[test]
    fn overlapping_water_counts_once_and_solids_are_removed() {
        let tank = cube([0.0; 3], [2.0, 1.0, 1.0]);
        let water = [cube([0.0; 3], [1.0, 1.0, 0.5]), cube([0.5, 0.0, 0.0], [1.5, 1.0, 0.5])];
        let solid = cube([1.0, 0.0, 0.0], [1.2, 1.0, 1.0]);
        let v = exact_water_volume(&tank, &water, &[solid]);
        assert!((v - (1.5 - 0.2) * 0.5).abs() < 1e-12, "{v}");
    }

    #[test]
    fn a_pile_standing_in_the_water_takes_its_wetted_volume_off() {
        let tank = cube([0.0; 3], [2.0, 1.0, 1.0]);
        let water = [cube([0.0; 3], [2.0, 1.0, 0.4])];
        let pile = crate::math::Cylinder { axis: 2, base: Vec3::new(1.0, 0.5, 0.0), radius: 0.1, length: 1.0 };
        let v = curved_solids_water_volume(&tank, &water, &[], &[Solid::Cylinder(pile)]);
        let exact = std::f64::consts::PI * 0.01 * 0.4;
        assert!((v / exact - 1.0).abs() < 0.01, "{v} against {exact}");
    }

    #[test]
    fn water_outside_the_tank_is_clipped() {
        let tank = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let v = exact_water_volume(&tank, &[cube([0.5, 0.5, 0.5], [3.0, 3.0, 3.0])], &[]);
        assert!((v - 0.125).abs() < 1e-12, "{v}");
    }
}
