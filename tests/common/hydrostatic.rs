//! Hydrostatic balance of a still tank, shared by the 3D and 2D tests.

#![allow(dead_code)] // not every test binary uses every helper

use nalgebra::Vector3;
use sphwave::math::widen;
use sphwave::probes::SurfaceGauge;

use super::scenes::{pressure_at, simulation};

/// Where the pressures are read: the vertical line through `column` (its z ignored), in water
/// `depth` deep.
#[derive(Debug, Clone, Copy)]
pub struct HydrostaticPoints {
    pub column: Vector3<f64>,
    pub depth: f64,
}

/// Hydrostatic balance of the still tank `text` with one boundary model, averaged over the last
/// half second: the vertical pressure gradient within 5% of ρ g, the pressure at mid-depth within
/// 10% of ρ g h; no fluid particle outside the tank; velocities settled; mass exact.
/// The fluid is 50 times more viscous than water so the start-up sloshing dies out within the
/// test; the equilibrium itself does not depend on μ.
pub fn hydrostatic_balance(text: &str, boundary: &str, at: HydrostaticPoints) {
    let depth = at.depth;
    let (scene, mut sim) = simulation(text, &[&format!("boundary={boundary}"), "viscosity=0.05Pa*s"]);
    let tank = scene.tank.shape;
    let n0 = sim.fluid.len();
    let volume0 = water_volume(&sim);
    let (x, y) = (at.column.x, at.column.y);
    let mid = Vector3::new(x, y, depth / 2.0);
    let (mut p_sum, mut level_sum, mut samples) = (0.0, 0.0, 0);
    let (low, high) = (Vector3::new(x, y, depth / 4.0), Vector3::new(x, y, 3.0 * depth / 4.0));
    let mut difference_sum = 0.0;
    let gauge = SurfaceGauge::in_scene(&scene, x, y);
    let rms = |sim: &sphwave::solver::Simulation| {
        (sim.fluid.vel.iter().map(|v| widen(v).norm_squared()).sum::<f64>() / sim.fluid.len() as f64).sqrt()
    };
    let (mut rms_early, mut rms_late_sum) = (0.0, 0.0);
    while sim.time < 1.5 {
        sim.step().expect("stable");
        if sim.time > 1.0 && sim.steps % 20 == 0 {
            p_sum += pressure_at(&sim, mid);
            level_sum += gauge.height(&sim.view());
            rms_late_sum += rms(&sim);
            difference_sum += pressure_at(&sim, low) - pressure_at(&sim, high);
            samples += 1;
        }
        if rms_early == 0.0 && sim.time > 0.25 {
            rms_early = rms(&sim);
        }
    }
    let g = scene.solver.gravity.norm();
    let p = p_sum / samples as f64;
    // Hydrostatics: p = ρ g (η − z), η the free surface the model settles at.
    let level = level_sum / samples as f64;
    // The gradient, ρ g, does not depend on where the surface is: the sharper test. The level
    // read by the gauge (the interpolated free surface over it) moves with the repulsive
    // wall's residual sloshing, so the absolute pressure is held to 10%.
    let gradient = difference_sum / samples as f64 / (high.z - low.z);
    let expected = scene.fluid.density * g * (level - mid.z);
    let vmax = sim.fluid.vel.iter().map(|v| widen(v).norm()).fold(0.0, f64::max);
    let rms_late = rms_late_sum / samples as f64;
    let d = scene.dimension.count();
    println!(
        "{d}D {boundary}: p(mid-depth) = {p:.1} Pa against ρ g (η − z) = {expected:.1} Pa, surface η = {level:.4} m \
         (filled to {depth} m); dp/dz = {gradient:.1} Pa/m; |v|max = {vmax:.4} m/s, |v|rms {rms_early:.4} -> \
         {rms_late:.4} m/s"
    );
    let weight = scene.fluid.density * g;
    assert!(
        (gradient / weight - 1.0).abs() < 0.05,
        "{d}D {boundary}: dp/dz = {gradient:.1} Pa/m, ρ g = {weight:.1} Pa/m"
    );
    assert!((p / expected - 1.0).abs() < 0.10, "{d}D {boundary}: p(mid-depth) = {p:.1} Pa, ρ g h = {expected:.1} Pa");
    for x in &sim.fluid.pos {
        assert!(tank.contains_closed(x, 1e-9), "{d}D {boundary}: a fluid particle crossed a wall at {x}");
    }
    // Settling: the mean motion, averaged over the last half second (a snapshot swings with the
    // residual sloshing), has fallen below 40% of its start-up level and under 5% of the speed
    // scale sqrt(2 g H). The repulsive wall keeps a residual jitter of a few cm/s (measured
    // 0.054-0.060 m/s against 0.168 m/s at start-up in 3D, f64 and f32 storage alike, over ±0.2%
    // changes of μ); the dynamic wall settles to under 1 mm/s. The surface stands within one
    // spacing of where the water was poured (the repulsive wall acts a little inside its
    // particles). A tank that starts in balance (the 2D dynamic wall: 0.25 mm/s at 0.25 s) has
    // no start-up motion to lose; its square lattice slowly shifts towards a denser packing,
    // releasing a little potential energy (7 mm/s, energy falling by 3e-4 of its budget by 3 s),
    // so there the motion is held under 1% of the speed scale instead.
    let quiet = 0.01 * scene.fluid.max_speed;
    assert!(
        rms_late < (0.4 * rms_early).max(quiet) && rms_late < 0.05 * scene.fluid.max_speed,
        "{d}D {boundary}: |v|rms {rms_early} -> {rms_late}"
    );
    assert!((level - depth).abs() < scene.solver.spacing, "{d}D {boundary}: surface at {level} m");
    assert_every_particle_kept_once(&sim, n0);
    // The water's volume Σ m/ρ, which the continuity equation keeps, within the weak
    // compressibility the sound speed allows (a drifting density would change it).
    let drift = water_volume(&sim) / volume0 - 1.0;
    assert!(drift.abs() < 0.01, "{d}D {boundary}: the volume Σ m/ρ drifted by {:.3} %", 100.0 * drift);
}

/// The water's volume as SPH counts it, Σ m/ρ [m³].
pub fn water_volume(sim: &sphwave::solver::Simulation) -> f64 {
    sim.fluid.rho.iter().map(|r| sim.physics.mass / r).sum()
}

/// Every fluid particle of the `n0` at the start is there once: the cell sorts permute the
/// state every step and must neither lose nor duplicate anyone (the mass, m times the count,
/// would not show a particle duplicated in place of another).
pub fn assert_every_particle_kept_once(sim: &sphwave::solver::Simulation, n0: usize) {
    let mut ids = sim.fluid.id.clone();
    ids.sort_unstable();
    assert!(ids.iter().copied().eq(0..n0 as u32), "particles lost or duplicated: {} ids, {n0} at the start", ids.len());
}
