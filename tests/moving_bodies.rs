//! Issue 18's moving bodies: an obstacle with `motion = sine { .. }` is translated along its
//! direction, its wall particles computed from the rest pose every step. A 2D piston moved
//! slowly (period 10 s, amplitude 1 cm) in water 0.5 m deep is pushed by the water's weight,
//! ρ g d² / 2 per metre of width, d the depth the water stands at (read by a surface gauge: the
//! walls hold the water's first row off them, so it stands higher than the fill's 0.5 m), and no
//! water gets behind it.

mod common;

use common::scenes::simulation;
use sphwave::math::{widen, Real};
use sphwave::probes::SurfaceGauge;

const DEPTH: Real = 0.5;
const DP: Real = 0.02;

/// A 2D tank 1.5 m long; the piston is a plate 4 cm thick standing at x = 0.02-0.06 m, moved
/// along x; the water fills the rest of the tank to `DEPTH`.
fn piston_tank(boundary: &str, motion: &str) -> String {
    piston_tank_shaped(boundary, motion, "min = (0.02, 0) m  max = (0.06, 0.8) m")
}

/// The same tank, the piston's shape written as `shape` (its `min`/`max`, or a `shape = ..`).
fn piston_tank_shaped(boundary: &str, motion: &str, shape: &str) -> String {
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.05 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 3 }}
plugin mdbc {{ layers = 4 }}
tank {{ min = (0, 0) m  max = (1.5, 0.8) m  top = open }}
obstacle piston {{ {shape}  motion = {motion} }}
water still {{ min = (0.06, 0) m  max = (1.5, {DEPTH}) m }}
solver {{ spacing = {DP} m  end_time = 3 s  gravity = (0, -9.81) m/s^2  boundary = {boundary} }}
probe force on_piston {{ body = piston  every = 10 ms }}
"#
    )
}

const SLOW: &str = "sine { amplitude = 1 cm  period = 10 s  direction = x }";

/// The mean horizontal force on the slow piston over 1-3 s relative to ρ g d² / 2, less 1 (d
/// the gauge's time-mean level); and at every step no fluid particle behind the piston's back
/// face.
fn slow_piston_holds_the_water_back(boundary: &str) -> Real {
    slow_piston_of_shape_holds_the_water_back(boundary, "min = (0.02, 0) m  max = (0.06, 0.8) m")
}

fn slow_piston_of_shape_holds_the_water_back(boundary: &str, shape: &str) -> Real {
    let (scene, mut sim) = simulation(&piston_tank_shaped(boundary, SLOW, shape), &[]);
    let piston = scene.bodies.iter().position(|b| b.name == "piston").unwrap();
    let gauge = SurfaceGauge::in_scene(&scene, 0.75, 0.0);
    let (mut sum, mut level, mut samples) = (0.0, 0.0, 0);
    while sim.time < 3.0 {
        sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        // The piston's back face where it now stands (its displacement is a 1 cm sine).
        let back = 0.02 + 0.01 * (2.0 * std::f64::consts::PI * sim.time / 10.0).sin();
        let behind = sim.fluid.pos.iter().filter(|p| p.x < back).count();
        assert_eq!(behind, 0, "{boundary}: {behind} fluid particles behind the piston at t = {:.3} s", sim.time);
        if sim.time > 1.0 {
            sum += sim.body_forces[piston].x;
            level += gauge.height(&sim.view());
            samples += 1;
        }
    }
    let (mean, depth) = (sum / samples as Real, level / samples as Real);
    let weight = |d: Real| -0.5 * scene.fluid.density * scene.solver.gravity.norm() * d * d;
    let off = mean / weight(depth) - 1.0;
    println!(
        "{boundary}: mean F_x on the piston {mean:.1} N/m; the water stands {depth:.4} m deep: -rho g d^2/2 = {:.1} N/m \
         ({:+.2} %; {:+.2} % against the fill's {DEPTH} m)",
        weight(depth),
        100.0 * off,
        100.0 * (mean / weight(DEPTH) - 1.0)
    );
    off
}

#[test]
fn a_slow_piston_is_pushed_by_the_waters_weight_mdbc() {
    let off = slow_piston_holds_the_water_back("mdbc");
    assert!(off.abs() < 0.03, "mdbc: {:+.2} % off rho g d^2/2", 100.0 * off);
}

/// The piston as a polygon (the same rectangle, laid out as an outline: `particles/prism_shell.rs`,
/// moved through `Solid::translated`): the same balance, and no particle behind it (measured
/// −2.14 % against the box's −1.38 %).
#[test]
fn a_slow_polygon_piston_is_pushed_by_the_waters_weight_mdbc() {
    let shape = "shape = polygon { points = [(0.02, 0) m, (0.06, 0) m, (0.06, 0.8) m, (0.02, 0.8) m] }";
    let off = slow_piston_of_shape_holds_the_water_back("mdbc", shape);
    assert!(off.abs() < 0.03, "mdbc, polygon piston: {:+.2} % off rho g d^2/2", 100.0 * off);
}

/// The dynamic wall's force on a wall in still water is high, and more so at a finer spacing
/// (+5.3 % at 20 mm, +8.3 % at 10 mm, measured): its wall particles' pressures, evolved from
/// their density, stand above the fluid's (a face probe, which reads the fluid, is within 2 %:
/// `tests/gauges_in_still_water.rs`). Pinned here so that a change to it is seen.
#[test]
fn a_slow_piston_reads_high_with_the_dynamic_wall() {
    let off = slow_piston_holds_the_water_back("dynamic");
    assert!(off > 0.02 && off < 0.12, "dynamic: {:+.2} % off rho g d^2/2", 100.0 * off);
}

/// The repulsive wall pushes back what the water weighs (-0.1 % at 20 mm), though the fluid
/// beside it is compressed (its face probe reads twice the pressure there).
#[test]
fn a_slow_piston_is_pushed_by_the_waters_weight_repulsive_wall() {
    let off = slow_piston_holds_the_water_back("repulsive");
    assert!(off.abs() < 0.03, "repulsive: {:+.2} % off rho g d^2/2", 100.0 * off);
}

/// The least and greatest x of the piston's wall particles (the piston is body 1).
fn piston_x_extent(sim: &sphwave::solver::Simulation) -> (Real, Real) {
    let b = &sim.boundary;
    (0..b.len())
        .filter(|&k| b.body[k] == 1)
        .map(|k| widen(&b.pos[k]).x)
        .fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)))
}

#[test]
fn the_pistons_wall_particles_stand_at_their_rest_position_plus_the_displacement() {
    let (_, mut sim) = simulation(
        &piston_tank("dynamic", "sine { amplitude = 2 cm  period = 0.5 s  direction = x  ramp = 0.1 s }"),
        &[],
    );
    let (lo, hi) = piston_x_extent(&sim);
    for _ in 0..200 {
        sim.step().expect("a step");
    }
    let offsets = sim.obstacle_offsets();
    assert_eq!(offsets.len(), 1);
    let d = offsets[0].1;
    assert!(d.x.abs() > 1e-3 && d.y == 0.0 && d.z == 0.0, "displaced along x only: {d:?}");
    let (lo2, hi2) = piston_x_extent(&sim);
    let ulp = 4.0 * Real::from(f32::EPSILON);
    assert!(
        (lo2 - (lo + d.x)).abs() < ulp && (hi2 - (hi + d.x)).abs() < ulp,
        "{lo} {hi} moved by {} to {lo2} {hi2}",
        d.x
    );
    let v = widen(&sim.boundary.body_vel[1]);
    assert!(v.x != 0.0 && v.y == 0.0 && v.z == 0.0, "the body's velocity is along x: {v:?}");
}

/// The shipped flume runs: its paddle moves the water at the paddle and the gauges stay wet.
#[test]
fn the_piston_flume_scenario_runs_its_first_half_second() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/piston_flume_2d.wave")).unwrap();
    let (scene, mut sim) = simulation(&text, &["dp=40mm"]);
    let gauge = SurfaceGauge::in_scene(&scene, 2.0, 0.0);
    while sim.time < 0.5 {
        sim.step().unwrap_or_else(|e| panic!("{e:?}"));
    }
    let level = gauge.height(&sim.view());
    assert!((level - 0.5).abs() < 0.05, "the gauge at 2 m reads {level} m");
    let paddle = scene.bodies.iter().position(|b| b.name == "paddle").unwrap();
    assert!(sim.obstacle_offsets().iter().any(|&(b, d)| b == paddle && d.x > 0.0), "the ramped paddle has moved");
}

/// A damping zone over the far half of a 2D dam break's tank takes the surge's energy: at
/// 1 s the kinetic energy is a fraction of the undamped run's, and in the zone's strongest
/// part the water is nearly at rest.
#[test]
fn a_damping_zone_takes_the_energy_of_the_flow_that_enters_it() {
    let tank = |zone: &str| {
        format!(
            r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin repulsive {{ s = 8  b = 1 }}
tank {{ min = (0, 0) m  max = (1.6, 0.5) m  top = open }}
water column {{ min = (0, 0) m  max = (0.3, 0.3) m }}
{zone}
solver {{ spacing = 10 mm  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = repulsive }}
"#
        )
    };
    let kinetic_at_one_second = |text: &str| {
        let (_, mut sim) = simulation(text, &[]);
        while sim.time < 1.0 {
            sim.step().unwrap_or_else(|e| panic!("{e:?}"));
        }
        let ke: Real = sim.fluid.vel.iter().map(|v| 0.5 * widen(v).norm_squared()).sum();
        let far: Vec<Real> =
            sim.fluid.pos.iter().zip(&sim.fluid.vel).filter(|(p, _)| p.x > 1.4).map(|(_, v)| widen(v).norm()).collect();
        let far_mean = far.iter().sum::<Real>() / far.len().max(1) as Real;
        (ke, far_mean, far.len())
    };
    let (free, free_far, _) = kinetic_at_one_second(&tank(""));
    let (damped, damped_far, n) =
        kinetic_at_one_second(&tank("damping far_half { from = 0.8 m  to = 1.6 m  time = 0.1 s }"));
    println!("kinetic energy at 1 s: {damped:.3} against {free:.3} (per unit mass); speed beyond x = 1.4 m: {damped_far:.3} against {free_far:.3} m/s ({n} particles)");
    assert!(damped < 0.7 * free, "{damped} against {free}"); // measured 0.48
    assert!(n > 0 && damped_far < 0.3 * free_far, "{damped_far} against {free_far} m/s");
    // measured 0.17
}
