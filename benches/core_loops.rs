//! Criterion timings of the core loops on small scenes: one solver step, the cell sort, the
//! kernel. Only public entry points are called (`Simulation::step`, `CellGrid::sort`,
//! `CubicSpline::w` / `grad_over_r`), so the pair loop behind them can change freely.
//!
//! `cargo bench --bench core_loops` (plugins are found as the tests find them: beside the bench
//! binary, or in `SPHWAVE_PLUGIN_PATH`). CI only builds it (`cargo bench --no-run`).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use sphwave::kernel::CubicSpline;
use sphwave::math::{narrow, Aabb, StoredVec3, Vec3};
use sphwave::neighbors::CellGrid;

// The tests' scene builders: the same scenario text and plugin loading, no second copy.
#[path = "../tests/common/scenes.rs"]
mod scenes;

/// SPHERIC Test 1 at 20 mm: about 20 k particles, the coarse end of the scaling sweep.
const DAM_BREAK_SPACING: &str = "dp=20mm";
/// The tests' still tank at 5 mm: about 19 k fluid particles at rest, so every step costs the same.
const STILL_TANK_SPACING: &str = "dp=5mm";

fn solver_step(c: &mut Criterion) {
    let dam_break = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/spheric_test1.wave"))
        .expect("scenarios/spheric_test1.wave is readable");
    let scenes = [
        ("dam_break_test1_20mm", dam_break, DAM_BREAK_SPACING),
        ("still_tank_5mm", scenes::still_tank(0.12), STILL_TANK_SPACING),
    ];
    let mut group = c.benchmark_group("solver_step");
    // A step takes tens of milliseconds: ten samples keep one run of the group under a minute.
    group.sample_size(10).measurement_time(Duration::from_secs(10));
    for (name, text, spacing) in scenes {
        let (_, mut sim) = scenes::simulation(&text, &[spacing]);
        group.throughput(Throughput::Elements((sim.fluid.len() + sim.boundary.len()) as u64));
        // The same simulation steps on: a dam break moves on a little per sample, which is the
        // workload a run has; rebuilding it per step would time the filling instead.
        group.bench_function(name, |b| b.iter(|| sim.step().expect("the scene steps stably")));
    }
    group.finish();
}

/// A `nx × ny × nz` lattice at spacing `dp`, in a scrambled order (a fixed linear congruential
/// shuffle), so the sort has real work to do: particles that moved since the last sort.
fn scrambled_lattice(n: [usize; 3], dp: f64) -> Vec<StoredVec3> {
    let mut points: Vec<StoredVec3> = (0..n[2])
        .flat_map(|k| {
            (0..n[1]).flat_map(move |j| (0..n[0]).map(move |i| narrow(&(Vec3::new(i as f64, j as f64, k as f64) * dp))))
        })
        .collect();
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    for i in (1..points.len()).rev() {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        points.swap(i, (state >> 33) as usize % (i + 1));
    }
    points
}

fn cell_sort(c: &mut Criterion) {
    let dp = 0.02;
    let radius = 2.0 * 1.3 * dp;
    let scrambled = scrambled_lattice([40, 25, 20], dp);
    let domain = Aabb::new(Vec3::zeros(), Vec3::new(40.0, 25.0, 20.0) * dp);
    let mut grid = CellGrid::new(&domain, radius);
    let order = grid.sort(&scrambled).to_vec();
    let in_cell_order: Vec<StoredVec3> = order.iter().map(|&k| scrambled[k as usize]).collect();

    let mut group = c.benchmark_group("cell_sort");
    group.throughput(Throughput::Elements(scrambled.len() as u64));
    for (name, points) in [("20k_scrambled", &scrambled), ("20k_in_cell_order", &in_cell_order)] {
        group.bench_function(name, |b| {
            b.iter_batched_ref(|| grid.clone(), |g| black_box(g.sort(black_box(points)).len()), BatchSize::SmallInput)
        });
    }
    group.finish();
}

fn kernel(c: &mut Criterion) {
    let k = CubicSpline::new(1.3 * 0.012, 3);
    // Distances spread over the whole support and a little beyond, as a neighbour walk meets them.
    let distances: Vec<f64> = (0..1024).map(|i| k.radius() * 1.1 * (i as f64 + 0.5) / 1024.0).collect();
    let mut group = c.benchmark_group("cubic_spline");
    group.throughput(Throughput::Elements(distances.len() as u64));
    group.bench_function("w", |b| b.iter(|| black_box(&distances).iter().map(|&r| k.w(r)).sum::<f64>()));
    group.bench_function("grad_over_r", |b| {
        b.iter(|| black_box(&distances).iter().map(|&r| k.grad_over_r(r)).sum::<f64>())
    });
    group.finish();
}

criterion_group!(core_loops, solver_step, cell_sort, kernel);
criterion_main!(core_loops);
