//! A cell grid over a fixed domain. `sort` orders particles by cell (a counting sort, O(N)), so
//! the particles of cell c are the contiguous range `cell_start[c]..cell_start[c + 1]` and a
//! neighbour query walks at most 27 ranges. Particles outside the domain are clamped into the
//! border cells: still found, only slower, never lost.

use crate::math::{Aabb, Real, Vec3};

#[derive(Debug, Clone)]
pub struct CellGrid {
    origin: Vec3,
    inv_cell: Real,
    dims: [usize; 3],
    /// Start of each cell's range in sorted order; `len = cells + 1`.
    cell_start: Vec<u32>,
}

impl CellGrid {
    /// A grid over `domain` with cells no smaller than `min_cell` (the kernel radius).
    pub fn new(domain: &Aabb, min_cell: Real) -> Self {
        let size = domain.size();
        let dims = [0, 1, 2].map(|i| ((size[i] / min_cell).floor() as usize).clamp(1, 4096));
        // Cells as large as min_cell exactly would leave a thin last row; stretch to fit instead.
        let cell = (0..3).map(|i| size[i] / dims[i] as Real).fold(Real::INFINITY, Real::min).max(min_cell);
        let dims = [0, 1, 2].map(|i| ((size[i] / cell).ceil() as usize).max(1));
        CellGrid {
            origin: domain.min,
            inv_cell: 1.0 / cell,
            dims,
            cell_start: vec![0; dims[0] * dims[1] * dims[2] + 1],
        }
    }

    pub fn cell_count(&self) -> usize {
        self.dims[0] * self.dims[1] * self.dims[2]
    }

    #[inline(always)]
    fn coords(&self, p: &Vec3) -> [usize; 3] {
        [0, 1, 2].map(|i| {
            let c = ((p[i] - self.origin[i]) * self.inv_cell).floor();
            (c.max(0.0) as usize).min(self.dims[i] - 1)
        })
    }

    #[inline(always)]
    fn index(&self, c: [usize; 3]) -> usize {
        (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]
    }

    /// The cell of a point.
    pub fn cell_of(&self, p: &Vec3) -> usize {
        self.index(self.coords(p))
    }

    /// Sort `positions` by cell: returns `order` such that `order[k]` is the old index of the
    /// particle that goes to place k. The caller applies it to every per-particle array.
    pub fn sort(&mut self, positions: &[Vec3]) -> Vec<u32> {
        let keys: Vec<u32> = positions.iter().map(|p| self.cell_of(p) as u32).collect();
        self.cell_start.iter_mut().for_each(|c| *c = 0);
        for &k in &keys {
            self.cell_start[k as usize + 1] += 1;
        }
        for c in 0..self.cell_count() {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        let mut next = self.cell_start.clone();
        let mut order = vec![0u32; positions.len()];
        for (i, &k) in keys.iter().enumerate() {
            order[next[k as usize] as usize] = i as u32;
            next[k as usize] += 1;
        }
        order
    }

    /// The sorted-index ranges of the up to 27 cells around `p` (its own and the adjacent ones).
    #[inline]
    pub fn neighbour_ranges(&self, p: &Vec3, mut visit: impl FnMut(std::ops::Range<usize>)) {
        let c = self.coords(p);
        let lo = c.map(|x| x.saturating_sub(1));
        let hi = [0, 1, 2].map(|i| (c[i] + 1).min(self.dims[i] - 1));
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                // Cells adjacent in x are contiguous in the sorted order: one range per row.
                let first = self.index([lo[0], y, z]);
                let last = self.index([hi[0], y, z]);
                let range = self.cell_start[first] as usize..self.cell_start[last + 1] as usize;
                if !range.is_empty() {
                    visit(range);
                }
            }
        }
    }

    /// Call `f(index, r²)` for every sorted particle within `radius` of `point`
    /// (`radius` must not exceed the cell size).
    pub fn for_each_within(&self, positions: &[Vec3], point: &Vec3, radius: Real, mut f: impl FnMut(usize, Real)) {
        let r2max = radius * radius;
        self.neighbour_ranges(point, |range| {
            for j in range {
                let r2 = (positions[j] - point).norm_squared();
                if r2 < r2max {
                    f(j, r2);
                }
            }
        });
    }

    /// Call `f(index, d²)` for every sorted particle whose horizontal distance `d` from the
    /// vertical line through `(x, y)` is below `radius`, at any height: the cylinder a
    /// surface-height probe looks down. Walks one range of cells per (y, z) row of the column.
    pub fn for_each_in_column(
        &self,
        positions: &[Vec3],
        x: Real,
        y: Real,
        radius: Real,
        mut f: impl FnMut(usize, Real),
    ) {
        let r2max = radius * radius;
        let lo = self.coords(&Vec3::new(x - radius, y - radius, self.origin.z));
        let hi = self.coords(&Vec3::new(x + radius, y + radius, self.origin.z));
        for z in 0..self.dims[2] {
            for cy in lo[1]..=hi[1] {
                let first = self.index([lo[0], cy, z]);
                let last = self.index([hi[0], cy, z]);
                let start = self.cell_start[first] as usize;
                let row = &positions[start..self.cell_start[last + 1] as usize];
                for (k, p) in row.iter().enumerate() {
                    let (dx, dy) = (p.x - x, p.y - y);
                    let d2 = dx * dx + dy * dy;
                    if d2 < r2max {
                        f(start + k, d2);
                    }
                }
            }
        }
    }

    /// The cell edge length.
    pub fn cell_size(&self) -> Real {
        1.0 / self.inv_cell
    }
}

/// Reorder `values` so that place k holds the old `values[order[k]]`.
pub fn permute<T: Copy>(values: &mut Vec<T>, order: &[u32]) {
    let sorted: Vec<T> = order.iter().map(|&i| values[i as usize]).collect();
    *values = sorted;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 3000 random particles in a 1 × 0.5 × 0.7 m domain plus `outsider`, sorted into a grid
    /// of 0.1 m cells.
    fn sorted_cloud(seed: u64, outsider: Vec3) -> (CellGrid, Vec<Vec3>) {
        let domain = Aabb::new(Vec3::zeros(), Vec3::new(1.0, 0.5, 0.7));
        let mut grid = CellGrid::new(&domain, 0.1);
        let mut rng = seed;
        let mut next = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng % 10_000) as Real / 10_000.0
        };
        let mut pos: Vec<Vec3> = (0..3000).map(|_| Vec3::new(next(), 0.5 * next(), 0.7 * next())).collect();
        pos.push(outsider);
        let order = grid.sort(&pos);
        permute(&mut pos, &order);
        (grid, pos)
    }

    #[test]
    fn a_query_finds_exactly_the_particles_within_the_radius() {
        // The outsider is clamped into a border cell, and still found.
        let (grid, pos) = sorted_cloud(12345, Vec3::new(-0.3, 2.0, 0.1));
        for probe in [Vec3::new(0.5, 0.25, 0.35), Vec3::new(0.0, 0.0, 0.0), Vec3::new(-0.25, 1.95, 0.1)] {
            let mut found = Vec::new();
            grid.for_each_within(&pos, &probe, 0.1, |j, _| found.push(j));
            found.sort();
            let brute: Vec<usize> = (0..pos.len()).filter(|&j| (pos[j] - probe).norm() < 0.1).collect();
            assert_eq!(found, brute);
        }
    }

    #[test]
    fn a_column_query_finds_exactly_the_particles_within_the_cylinder() {
        // The outsider is far above the domain: clamped, still found.
        let (grid, pos) = sorted_cloud(987, Vec3::new(0.5, 0.25, 3.0));
        // A radius wider than a cell, one at a corner, one straddling the domain's edge.
        for (x, y, radius) in [(0.5, 0.25, 0.15), (0.0, 0.0, 0.05), (0.98, 0.49, 0.04)] {
            let mut found = Vec::new();
            grid.for_each_in_column(&pos, x, y, radius, |j, _| found.push(j));
            found.sort();
            let brute: Vec<usize> =
                (0..pos.len()).filter(|&j| (pos[j].x - x).powi(2) + (pos[j].y - y).powi(2) < radius * radius).collect();
            assert_eq!(found, brute);
        }
    }
}
