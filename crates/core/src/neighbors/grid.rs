//! A cell grid over a fixed domain. `sort` orders particles by cell (a counting sort, O(N)), with
//! x the slowest index and z the fastest, so
//! - the particles of cell c are the contiguous range `cell_start[c]..cell_start[c + 1]`;
//! - a column of cells along z is one contiguous range (a neighbour query walks at most 9);
//! - a block of cells, one cell thick in x and a few rows in y, is one contiguous range (the unit
//!   of parallel work in the symmetric pair loop, see `solver::fluid_pairs`).
//!
//! Particles outside the domain are clamped into the border cells: still found, only slower,
//! never lost.

use crate::math::{widen, Aabb, Real, StoredVec3, Vec3};
use rayon::prelude::*;
use std::ops::Range;

/// Rows of cells along y in a block of work. At least 2, so that the forward pairs of two blocks
/// two apart in y (which reach one row beyond each side) never touch the same particles.
pub const BLOCK_ROWS: usize = 2;

#[derive(Debug, Clone)]
pub struct CellGrid {
    origin: Vec3,
    cell: Real,
    inv_cell: Real,
    dims: [usize; 3],
    /// Start of each cell's range in sorted order; `len = cells + 1`.
    cell_start: Vec<u32>,
    /// Scratch of `sort`: the cell of each particle, and the order it returns.
    keys: Vec<u32>,
    order: Vec<u32>,
}

/// Where a point sits in the grid: its cell and its distances to the cell's lower and upper
/// faces, the lower bounds of its distance to any particle in the neighbouring cells.
struct Placement {
    cell: [usize; 3],
    below: [Real; 3],
    above: [Real; 3],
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
            cell,
            inv_cell: 1.0 / cell,
            dims,
            cell_start: vec![0; dims[0] * dims[1] * dims[2] + 1],
            keys: Vec::new(),
            order: Vec::new(),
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
    fn place(&self, p: &Vec3) -> Placement {
        let cell = self.coords(p);
        let below = [0, 1, 2].map(|i| (p[i] - (self.origin[i] + cell[i] as Real * self.cell)).max(0.0));
        let above = [0, 1, 2].map(|i| (self.origin[i] + (cell[i] + 1) as Real * self.cell - p[i]).max(0.0));
        Placement { cell, below, above }
    }

    #[inline(always)]
    fn index(&self, c: [usize; 3]) -> usize {
        (c[0] * self.dims[1] + c[1]) * self.dims[2] + c[2]
    }

    /// The cell of a point.
    pub fn cell_of(&self, p: &Vec3) -> usize {
        self.index(self.coords(p))
    }

    /// Sort `positions` by cell: returns `order` such that `order[k]` is the old index of the
    /// particle that goes to place k. The caller applies it to every per-particle array. The
    /// key and order buffers are kept from one sort to the next, so a step allocates nothing.
    pub fn sort(&mut self, positions: &[StoredVec3]) -> &[u32] {
        let mut keys = std::mem::take(&mut self.keys);
        keys.clear();
        keys.par_extend(positions.par_iter().map(|p| self.cell_of(&widen(p)) as u32));
        let starts = &mut self.cell_start;
        starts.iter_mut().for_each(|c| *c = 0);
        for &k in &keys {
            starts[k as usize + 1] += 1;
        }
        for c in 1..starts.len() {
            starts[c] += starts[c - 1];
        }
        // Scatter, stable (particles keep their relative order), using each cell's start as its
        // cursor: afterwards starts[c] holds the end of cell c, so shift them back by one cell.
        self.order.clear();
        self.order.resize(positions.len(), 0);
        for (i, &k) in keys.iter().enumerate() {
            let place = &mut starts[k as usize];
            self.order[*place as usize] = i as u32;
            *place += 1;
        }
        let cells = starts.len() - 1;
        starts.copy_within(..cells, 1);
        starts[0] = 0;
        self.keys = keys;
        &self.order
    }

    /// Free the buffers `sort` keeps, for a grid sorted rarely (the walls: only while a gate
    /// moves), whose scratch would otherwise stay as large as its particle arrays.
    pub fn release_scratch(&mut self) {
        self.keys = Vec::new();
        self.order = Vec::new();
    }

    /// The sorted range of the cells in column (x, y) from z-cell `z0` to `z1` inclusive.
    #[inline(always)]
    fn column(&self, x: usize, y: usize, z0: usize, z1: usize) -> Range<usize> {
        self.cell_start[self.index([x, y, z0])] as usize..self.cell_start[self.index([x, y, z1]) + 1] as usize
    }

    /// The part of column (x, y) next to placement `at` that can hold particles within
    /// `radius` (squared: `r2`), given the lower bound `gap2` of the squared distance across x
    /// and y; `None` if the whole column is out of reach.
    #[inline(always)]
    fn column_in_reach(&self, at: &Placement, x: usize, y: usize, gap2: Real, r2: Real) -> Option<Range<usize>> {
        if gap2 >= r2 {
            return None;
        }
        let cz = at.cell[2];
        let z0 = if cz > 0 && at.below[2] * at.below[2] + gap2 < r2 { cz - 1 } else { cz };
        let z1 = if cz + 1 < self.dims[2] && at.above[2] * at.above[2] + gap2 < r2 { cz + 1 } else { cz };
        let range = self.column(x, y, z0, z1);
        (!range.is_empty()).then_some(range)
    }

    /// Squared lower bound of the distance across one axis from `at` to the cells at offset
    /// `d` (-1, 0, 1) along it.
    #[inline(always)]
    fn gap2(at: &Placement, axis: usize, d: isize) -> Real {
        match d {
            -1 => at.below[axis] * at.below[axis],
            1 => at.above[axis] * at.above[axis],
            _ => 0.0,
        }
    }

    /// The sorted-index ranges that can hold particles within `radius` of `p` (at most nine
    /// column pieces of the 27 cells around it; `radius` must not exceed the cell size). Pieces
    /// that lie wholly out of reach are skipped.
    #[inline]
    pub fn neighbour_ranges(&self, p: &Vec3, radius: Real, mut visit: impl FnMut(Range<usize>)) {
        let at = self.place(p);
        let r2 = radius * radius;
        let [cx, cy, _] = at.cell;
        for dx in -1isize..=1 {
            let Some(x) = cx.checked_add_signed(dx).filter(|&x| x < self.dims[0]) else { continue };
            let gx = Self::gap2(&at, 0, dx);
            for dy in -1isize..=1 {
                let Some(y) = cy.checked_add_signed(dy).filter(|&y| y < self.dims[1]) else { continue };
                if let Some(range) = self.column_in_reach(&at, x, y, gx + Self::gap2(&at, 1, dy), r2) {
                    visit(range);
                }
            }
        }
    }

    /// The forward half of [`CellGrid::neighbour_ranges`] for the sorted particle `i` at `p`:
    /// only particles j > i, so every pair is visited once. They lie in i's own column above i,
    /// in the column at y + 1, and in the three columns at x + 1: i's slab and the next one.
    #[inline]
    pub fn forward_ranges(&self, p: &Vec3, i: usize, radius: Real, mut visit: impl FnMut(Range<usize>)) {
        let at = self.place(p);
        let r2 = radius * radius;
        let [cx, cy, cz] = at.cell;
        // Own column: i's own cell after i, and the cell above it if in reach.
        let z1 = if cz + 1 < self.dims[2] && at.above[2] * at.above[2] < r2 { cz + 1 } else { cz };
        let own = i + 1..self.cell_start[self.index([cx, cy, z1]) + 1] as usize;
        if !own.is_empty() {
            visit(own);
        }
        if cy + 1 < self.dims[1] {
            if let Some(range) = self.column_in_reach(&at, cx, cy + 1, Self::gap2(&at, 1, 1), r2) {
                visit(range);
            }
        }
        if cx + 1 < self.dims[0] {
            let gx = Self::gap2(&at, 0, 1);
            for dy in -1isize..=1 {
                let Some(y) = cy.checked_add_signed(dy).filter(|&y| y < self.dims[1]) else { continue };
                if let Some(range) = self.column_in_reach(&at, cx + 1, y, gx + Self::gap2(&at, 1, dy), r2) {
                    visit(range);
                }
            }
        }
    }

    /// The grid's blocks of work: (count along x, count along y). A block is the cells of one x
    /// slab (one cell thick) and [`BLOCK_ROWS`] consecutive y rows, at every z: one contiguous
    /// range of sorted particles.
    pub fn block_counts(&self) -> (usize, usize) {
        (self.dims[0], self.dims[1].div_ceil(BLOCK_ROWS))
    }

    /// The sorted range of the particles in block (`bx`, `by`).
    pub fn block(&self, bx: usize, by: usize) -> Range<usize> {
        let y0 = by * BLOCK_ROWS;
        let y1 = (y0 + BLOCK_ROWS).min(self.dims[1]);
        self.cell_start[self.index([bx, y0, 0])] as usize
            ..self.cell_start[self.index([bx, y1 - 1, self.dims[2] - 1]) + 1] as usize
    }

    /// Call `f(index, r²)` for every sorted particle within `radius` of `point`
    /// (`radius` must not exceed the cell size).
    pub fn for_each_within(
        &self,
        positions: &[StoredVec3],
        point: &Vec3,
        radius: Real,
        mut f: impl FnMut(usize, Real),
    ) {
        let r2max = radius * radius;
        self.neighbour_ranges(point, radius, |range| {
            for j in range {
                let r2 = (widen(&positions[j]) - point).norm_squared();
                if r2 < r2max {
                    f(j, r2);
                }
            }
        });
    }

    /// Call `f(index, d²)` for every sorted particle whose horizontal distance `d` from the
    /// vertical line through `(x, y)` is below `radius`, at any height: the cylinder a
    /// surface-height probe looks down. Walks one whole column of cells per (x, y) cell.
    pub fn for_each_in_column(
        &self,
        positions: &[StoredVec3],
        x: Real,
        y: Real,
        radius: Real,
        mut f: impl FnMut(usize, Real),
    ) {
        let r2max = radius * radius;
        let lo = self.coords(&Vec3::new(x - radius, y - radius, self.origin.z));
        let hi = self.coords(&Vec3::new(x + radius, y + radius, self.origin.z));
        for cx in lo[0]..=hi[0] {
            for cy in lo[1]..=hi[1] {
                let range = self.column(cx, cy, 0, self.dims[2] - 1);
                let start = range.start;
                for (k, p) in positions[range].iter().enumerate() {
                    let (dx, dy) = (p.x as Real - x, p.y as Real - y);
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
        self.cell
    }
}

#[cfg(test)]
#[path = "grid_tests.rs"]
mod tests;
