//! The fluid lattice: points `tank.min + (i + 1/2) dp` on each axis, kept where a water region
//! holds them and no solid does.
//!
//! Every box (water or solid) is turned into a half-open range of lattice indices per axis, with
//! the very coordinate formula and `>=` / `<` tests of `Aabb::contains_half_open`. The index
//! axes are then cut at every range end into runs whose points all lie in the same boxes, so the
//! count is a closed-form sum over run triples and the fill emits exactly what the count counts.

use crate::math::{Aabb, Real, Vec3};

use super::monotone::first_index_where;

/// The cell-centred lattice of one axis inside the tank.
#[derive(Debug, Clone, Copy)]
struct LatticeAxis {
    origin: Real,
    dp: Real,
    /// Points with coordinate below the tank's far face.
    count: u64,
}

impl LatticeAxis {
    fn new(origin: Real, end: Real, dp: Real) -> Self {
        let cells = (end - origin) / dp;
        let limit = (cells.max(0.0).ceil() as u64).saturating_add(2);
        let mut axis = LatticeAxis { origin, dp, count: limit };
        axis.count = axis.first_at_or_above(end);
        axis
    }

    fn coord(&self, i: u64) -> Real {
        self.origin + (i as Real + 0.5) * self.dp
    }

    /// The first index whose coordinate is `>= c` (`count` if none).
    fn first_at_or_above(&self, c: Real) -> u64 {
        let guess = (c - self.origin) / self.dp - 0.5;
        first_index_where(self.count, guess, |i| self.coord(i) >= c)
    }
}

/// A run of consecutive lattice indices on one axis that lie in the same set of boxes.
#[derive(Debug, Clone)]
struct Run {
    start: u64,
    end: u64,
    /// Bit b set when box b contains the run on this axis.
    inside: Vec<u64>,
}

/// The fluid lattice of a scene, ready to be counted or filled.
#[derive(Debug, Clone)]
pub(crate) struct FluidLattice {
    axes: [LatticeAxis; 3],
    runs: [Vec<Run>; 3],
    water_bits: Vec<u64>,
    solid_bits: Vec<u64>,
}

impl FluidLattice {
    /// The lattice of `tank` at spacing `dp` (positive, finite); a point is fluid when it lies
    /// in some `water` box and in no `solids` box, all tested half-open.
    pub(crate) fn new(tank: &Aabb, dp: Real, water: &[Aabb], solids: &[Aabb]) -> Self {
        let axes = [0, 1, 2].map(|a| LatticeAxis::new(tank.min[a], tank.max[a], dp));
        let boxes: Vec<&Aabb> = water.iter().chain(solids).collect();
        let words = boxes.len().div_ceil(64);
        let mut water_bits = vec![0u64; words];
        let mut solid_bits = vec![0u64; words];
        for b in 0..boxes.len() {
            let bits = if b < water.len() { &mut water_bits } else { &mut solid_bits };
            bits[b / 64] |= 1 << (b % 64);
        }
        let runs = [0, 1, 2].map(|a| {
            let axis = &axes[a];
            let ranges: Vec<(u64, u64)> =
                boxes.iter().map(|b| (axis.first_at_or_above(b.min[a]), axis.first_at_or_above(b.max[a]))).collect();
            axis_runs(axis.count, &ranges, words)
        });
        FluidLattice { axes, runs, water_bits, solid_bits }
    }

    /// Number of fluid points, saturating at `u64::MAX`.
    pub(crate) fn count(&self) -> u64 {
        let mut total: u64 = 0;
        self.for_each_fluid_block(|[x, y, z]| {
            let n = [x, y, z].iter().fold(1u64, |n, r| n.saturating_mul(r.end - r.start));
            total = total.saturating_add(n);
        });
        total
    }

    /// Appends every fluid point to `out`.
    pub(crate) fn fill(&self, out: &mut Vec<Vec3>) {
        let [ax, ay, az] = &self.axes;
        self.for_each_fluid_block(|[x, y, z]| {
            for k in z.start..z.end {
                for j in y.start..y.end {
                    for i in x.start..x.end {
                        out.push(Vec3::new(ax.coord(i), ay.coord(j), az.coord(k)));
                    }
                }
            }
        });
    }

    /// Number of fluid points in the closed box `region` for which `counts` holds, by visiting
    /// them: the points a curved solid removes from the count, found near it alone.
    pub(crate) fn count_within(&self, region: &Aabb, counts: impl Fn(&Vec3) -> bool) -> u64 {
        let [ax, ay, az] = &self.axes;
        let span = |a: &LatticeAxis, k: usize, r: &Run| {
            let lo = a.first_at_or_above(region.min[k]).max(r.start);
            let hi = a.first_at_or_above(region.max[k]).saturating_add(1).min(r.end);
            lo..hi.max(lo)
        };
        let mut total = 0u64;
        self.for_each_fluid_block(|[x, y, z]| {
            for k in span(az, 2, z) {
                for j in span(ay, 1, y) {
                    for i in span(ax, 0, x) {
                        let p = Vec3::new(ax.coord(i), ay.coord(j), az.coord(k));
                        if region.contains_closed(&p, 0.0) && counts(&p) {
                            total += 1;
                        }
                    }
                }
            }
        });
        total
    }

    fn for_each_fluid_block(&self, mut visit: impl FnMut([&Run; 3])) {
        let [xs, ys, zs] = &self.runs;
        for z in zs {
            for y in ys {
                for x in xs {
                    if self.is_fluid([x, y, z]) {
                        visit([x, y, z]);
                    }
                }
            }
        }
    }

    fn is_fluid(&self, [x, y, z]: [&Run; 3]) -> bool {
        let mut in_water = false;
        for w in 0..self.water_bits.len() {
            let inside = x.inside[w] & y.inside[w] & z.inside[w];
            if inside & self.solid_bits[w] != 0 {
                return false;
            }
            in_water |= inside & self.water_bits[w] != 0;
        }
        in_water
    }
}

/// Cuts `0..count` at every range end into runs, each tagged with the ranges that hold it.
fn axis_runs(count: u64, ranges: &[(u64, u64)], words: usize) -> Vec<Run> {
    let mut cuts: Vec<u64> = vec![0, count];
    cuts.extend(ranges.iter().flat_map(|&(lo, hi)| [lo, hi]));
    cuts.sort_unstable();
    cuts.dedup();
    cuts.windows(2)
        .map(|w| {
            let mut inside = vec![0u64; words];
            for (b, &(lo, hi)) in ranges.iter().enumerate() {
                if lo <= w[0] && w[0] < hi {
                    inside[b / 64] |= 1 << (b % 64);
                }
            }
            Run { start: w[0], end: w[1], inside }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(min: [Real; 3], max: [Real; 3]) -> Aabb {
        Aabb::new(Vec3::from(min), Vec3::from(max))
    }

    #[test]
    fn lattice_point_count_equals_cells_for_a_commensurate_box() {
        let tank = cube([0.0; 3], [1.0, 0.5, 0.3]);
        let lattice = FluidLattice::new(&tank, 0.1, &[tank], &[]);
        assert_eq!(lattice.count(), 10 * 5 * 3);
    }

    #[test]
    fn half_open_faces_split_touching_boxes_without_double_count() {
        let tank = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let halves = [cube([0.0; 3], [0.55, 1.0, 1.0]), cube([0.45, 0.0, 0.0], [1.0, 1.0, 1.0])];
        let lattice = FluidLattice::new(&tank, 0.1, &halves, &[]);
        assert_eq!(lattice.count(), 1000);
        let mut points = Vec::new();
        lattice.fill(&mut points);
        assert_eq!(points.len(), 1000);
    }

    #[test]
    fn a_solid_removes_exactly_the_points_it_holds() {
        let tank = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let solid = cube([0.2, 0.2, 0.0], [0.4, 0.4, 1.0]);
        let lattice = FluidLattice::new(&tank, 0.1, &[tank], &[solid]);
        assert_eq!(lattice.count(), 1000 - 2 * 2 * 10);
    }
}
