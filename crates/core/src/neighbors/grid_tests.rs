//! Tests of the cell grid: queries against brute force, the forward half-shell, and the blocks
//! the parallel pair loop relies on.

use super::*;
use crate::neighbors::permute;

/// 3000 random particles in a 1 × 0.5 × 0.7 m domain plus `outsider`, sorted into a grid
/// of 0.1 m cells.
fn sorted_cloud(seed: u64, outsider: Vec3) -> (CellGrid, Vec<Vec3>) {
    let (grid, pos) = sorted_field_cloud(seed, outsider);
    (grid, pos.iter().map(widen).collect())
}

/// The same cloud as stored (`Stored` precision), for the queries that take stored positions.
fn sorted_field_cloud(seed: u64, outsider: Vec3) -> (CellGrid, Vec<StoredVec3>) {
    let domain = Aabb::new(Vec3::zeros(), Vec3::new(1.0, 0.5, 0.7));
    let mut grid = CellGrid::new(&domain, 0.1);
    let mut rng = seed;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng % 10_000) as Real / 10_000.0
    };
    let mut pos: Vec<StoredVec3> =
        (0..3000).map(|_| crate::math::narrow(&Vec3::new(next(), 0.5 * next(), 0.7 * next()))).collect();
    pos.push(crate::math::narrow(&outsider));
    let order = grid.sort(&pos).to_vec();
    permute(&mut pos, &order);
    (grid, pos)
}

#[test]
fn a_query_finds_exactly_the_particles_within_the_radius() {
    // The outsider is clamped into a border cell, and still found.
    let (grid, stored) = sorted_field_cloud(12345, Vec3::new(-0.3, 2.0, 0.1));
    let pos: Vec<Vec3> = stored.iter().map(widen).collect();
    for probe in [Vec3::new(0.5, 0.25, 0.35), Vec3::new(0.0, 0.0, 0.0), Vec3::new(-0.25, 1.95, 0.1)] {
        let mut found = Vec::new();
        grid.for_each_within(&stored, &probe, 0.1, |j, _| found.push(j));
        found.sort();
        let brute: Vec<usize> = (0..pos.len()).filter(|&j| (pos[j] - probe).norm() < 0.1).collect();
        assert_eq!(found, brute);
    }
}

#[test]
fn a_column_query_finds_exactly_the_particles_within_the_cylinder() {
    // The outsider is far above the domain: clamped, still found.
    let (grid, stored) = sorted_field_cloud(987, Vec3::new(0.5, 0.25, 3.0));
    let pos: Vec<Vec3> = stored.iter().map(widen).collect();
    // A radius wider than a cell, one at a corner, one straddling the domain's edge.
    for (x, y, radius) in [(0.5, 0.25, 0.15), (0.0, 0.0, 0.05), (0.98, 0.49, 0.04)] {
        let mut found = Vec::new();
        grid.for_each_in_column(&stored, x, y, radius, |j, _| found.push(j));
        found.sort();
        let brute: Vec<usize> =
            (0..pos.len()).filter(|&j| (pos[j].x - x).powi(2) + (pos[j].y - y).powi(2) < radius * radius).collect();
        assert_eq!(found, brute);
    }
}

#[test]
fn forward_ranges_visit_every_pair_within_the_radius_exactly_once() {
    let (grid, pos) = sorted_cloud(4242, Vec3::new(1.3, -0.2, 0.35));
    let radius = 0.1;
    let mut forward = Vec::new();
    for (i, p) in pos.iter().enumerate() {
        grid.forward_ranges(p, i, radius, |range| {
            for j in range {
                if (pos[j] - p).norm() < radius {
                    forward.push((i, j));
                }
            }
        });
    }
    let n = forward.len();
    forward.sort();
    forward.dedup();
    assert_eq!(forward.len(), n, "a pair was visited twice");
    let brute: Vec<(usize, usize)> = (0..pos.len())
        .flat_map(|i| (i + 1..pos.len()).map(move |j| (i, j)))
        .filter(|&(i, j)| (pos[i] - pos[j]).norm() < radius)
        .collect();
    assert_eq!(forward, brute);
}

#[test]
fn blocks_partition_the_sorted_particles_and_forward_pairs_reach_only_the_blocks_they_may_write() {
    let (grid, pos) = sorted_cloud(77, Vec3::new(0.5, 0.25, 0.35));
    let (nx, ny) = grid.block_counts();
    let blocks: Vec<_> = (0..nx).flat_map(|bx| (0..ny).map(move |by| (bx, by))).collect();
    let ranges: Vec<_> = blocks.iter().map(|&(bx, by)| grid.block(bx, by)).collect();
    assert_eq!(ranges.first().map(|r| r.start), Some(0));
    assert_eq!(ranges.last().map(|r| r.end), Some(pos.len()));
    for pair in ranges.windows(2) {
        assert_eq!(pair[0].end, pair[1].start);
    }
    // A block's forward pairs stay within its own block, its y-neighbours and the three
    // blocks in the next slab (the write set the colouring of fluid_pairs relies on).
    for &(bx, by) in &blocks {
        let allowed: Vec<_> = [(bx, by), (bx, by + 1), (bx + 1, by.wrapping_sub(1)), (bx + 1, by), (bx + 1, by + 1)]
            .into_iter()
            .filter(|&(x, y)| x < nx && y < ny)
            .map(|(x, y)| grid.block(x, y))
            .collect();
        for i in grid.block(bx, by) {
            grid.forward_ranges(&pos[i], i, 0.1, |range| {
                for j in range {
                    assert!(allowed.iter().any(|r| r.contains(&j)), "pair ({i}, {j}) leaves the write set");
                }
            });
        }
    }
}

#[test]
fn blocks_of_one_colour_never_reach_the_same_particle() {
    // The safety of the parallel pair loop: for each colour (x mod 2, y mod 2), every
    // particle a block may write (its own, and every candidate of its forward ranges) is
    // reached by one block of that colour at most.
    let (grid, pos) = sorted_cloud(31337, Vec3::new(0.5, 0.25, 0.35));
    let (nx, ny) = grid.block_counts();
    assert!(nx >= 4 && ny >= 3, "blocks of one colour two apart in x and in y: {nx} x {ny}");
    for (cx, cy) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        let mut writer = vec![usize::MAX; pos.len()];
        for bx in (cx..nx).step_by(2) {
            for by in (cy..ny).step_by(2) {
                let id = bx * ny + by;
                let mut claim = |j: usize| {
                    assert!(writer[j] == usize::MAX || writer[j] == id, "colour ({cx}, {cy}): particle {j}");
                    writer[j] = id;
                };
                for i in grid.block(bx, by) {
                    claim(i);
                    grid.forward_ranges(&pos[i], i, 0.1, |range| range.for_each(&mut claim));
                }
            }
        }
    }
}
