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
use sphwave::scene::BodyPose;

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
    let poses = sim.obstacle_poses();
    assert_eq!(poses.len(), 1);
    let BodyPose::Shifted { offset: d, .. } = poses[0].1 else { panic!("a piston is shifted: {poses:?}") };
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

/// A flap hinged on the floor at (0.06, 0), its face, turned by a 2° sine: every wall particle
/// of the flap stands where one rotation of its rest position puts it, computed here in f64
/// by hand (x' = h_x + Δx cos θ + Δz sin θ, z' = h_z − Δx sin θ + Δz cos θ), within one unit in
/// the last place of its stored (f32) coordinates, after 400 steps; its normal is the rest
/// normal turned, its velocity ω × (x − hinge); the tank's particles have not moved.
#[test]
fn a_flaps_wall_particles_follow_the_rotation_of_their_rest_pose_to_one_ulp() {
    let (hx, hz) = (0.06, 0.0);
    let motion = format!("sine {{ amplitude = 2 deg  period = 1 s  hinge = ({hx}, {hz}) m  ramp = 0.2 s }}");
    for boundary in ["mdbc", "dynamic", "repulsive"] {
        let (scene, mut sim) = simulation(&piston_tank(boundary, &motion), &[]);
        let flap = scene.bodies.iter().position(|b| b.name == "piston").unwrap() as u32;
        let flap_of = |sim: &sphwave::solver::Simulation| -> Vec<usize> {
            (0..sim.boundary.pos.len()).filter(|&k| sim.boundary.body[k] == flap).collect()
        };
        let tank_before: Vec<_> = (0..sim.boundary.pos.len())
            .filter(|&k| sim.boundary.body[k] != flap)
            .map(|k| sim.boundary.pos[k])
            .collect();
        assert!(!flap_of(&sim).is_empty());
        for _ in 0..400 {
            sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        }
        let poses = sim.obstacle_poses();
        let BodyPose::Turned(turn) = poses[0].1 else { panic!("a flap turns: {poses:?}") };
        assert!(turn.angle.abs() > 0.005, "{boundary}: the flap has turned ({} rad)", turn.angle);
        let (sin, cos) = turn.angle.sin_cos();
        let b = &sim.boundary;
        let mut worst: Real = 0.0;
        for k in flap_of(&sim) {
            let rest = widen(&b.rest[k]);
            let (dx, dz) = (rest.x - hx, rest.z - hz);
            let exact = [hx + dx * cos + dz * sin, rest.y, hz - dx * sin + dz * cos];
            for (axis, &want) in exact.iter().enumerate() {
                let stored = b.pos[k][axis];
                let ulp = Real::from(f32::EPSILON) * (want as f32).abs().max(f32::MIN_POSITIVE) as Real;
                let off = (Real::from(stored) - want).abs();
                assert!(off <= ulp, "{boundary}: particle {k} axis {axis}: {stored} vs {want} ({:.2} ulp)", off / ulp);
                worst = worst.max(off / ulp);
            }
            let n0 = widen(&b.rest_normal[k]);
            let n = widen(&b.normal[k]);
            let turned = [n0.x * cos + n0.z * sin, n0.y, -n0.x * sin + n0.z * cos];
            assert!((0..3).all(|a| (n[a] - turned[a]).abs() < 1e-6), "{boundary}: normal {n} vs {turned:?}");
            let v = widen(&b.velocity(k));
            let arm = widen(&b.pos[k]) - sphwave::math::Vec3::new(hx, 0.0, hz);
            let want = sphwave::math::Vec3::new(turn.rate * arm.z, 0.0, -turn.rate * arm.x);
            assert!((v - want).norm() < 1e-5 * (1.0 + want.norm()), "{boundary}: velocity {v} vs {want}");
        }
        let tank_after: Vec<_> = (0..b.pos.len()).filter(|&k| b.body[k] != flap).map(|k| b.pos[k]).collect();
        let sorted = |mut v: Vec<sphwave::math::StoredVec3>| {
            v.sort_by(|p, q| p.as_slice().partial_cmp(q.as_slice()).unwrap());
            v
        };
        assert_eq!(sorted(tank_before.clone()), sorted(tank_after), "{boundary}: the tank's particles stay");
        println!("{boundary}: the flap at {:.4} rad; worst coordinate {worst:.3} ulp off the f64 rotation", turn.angle);
    }
}

/// A turned flap's state goes through a checkpoint: a simulation restored from one taken mid-turn
/// steps on as the saved one does, to the last bit (positions, normals, wall velocities and the
/// body's force), for each wall model.
#[test]
fn a_turning_flap_checkpoints_and_resumes_to_the_last_bit() {
    use sphwave::checkpoint::{Decoder, Encoder};
    let motion = "sine { amplitude = 2 deg  period = 0.5 s  hinge = (0.06, 0) m }";
    for boundary in ["mdbc", "dynamic", "repulsive"] {
        let text = piston_tank(boundary, motion);
        let (_, mut sim) = simulation(&text, &[]);
        for _ in 0..150 {
            sim.step().unwrap();
        }
        let mut e = Encoder::default();
        sim.save(&mut e);
        let bytes = e.into_bytes();
        let (_, mut resumed) = simulation(&text, &[]);
        resumed.restore(&mut Decoder::new(&bytes)).unwrap_or_else(|e| panic!("{boundary}: {e}"));
        for _ in 0..150 {
            sim.step().unwrap();
            resumed.step().unwrap();
        }
        let (a, b) = (&sim.boundary, &resumed.boundary);
        assert_eq!(a.pos, b.pos, "{boundary}: wall positions");
        assert_eq!(a.normal, b.normal, "{boundary}: wall normals");
        assert_eq!(a.particle_vel, b.particle_vel, "{boundary}: wall velocities");
        assert_eq!(sim.fluid.pos, resumed.fluid.pos, "{boundary}: fluid positions");
        assert_eq!(sim.body_forces, resumed.body_forces, "{boundary}: forces");
        assert!(!a.particle_vel.is_empty() && a.particle_vel.iter().any(|v| v.x != 0.0));
    }
}

/// The shipped flap flume runs, shortened to 3.5 m at its own 20 mm: the flap turns, moves the
/// water in front of it, and the water stays in front of it (none half a spacing behind the
/// face line). At 40 mm the piston's flume and the flap's alike lose a particle under the
/// paddle's foot at 0.17 s (mDBC that coarse), before either has moved much.
#[test]
fn the_flap_flume_scenario_runs_its_first_second() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/flap_flume_2d.wave")).unwrap();
    let (scene, mut sim) = simulation(&text, &["length=3.5m", "zone=1m", "end=1s"]);
    let gauge = SurfaceGauge::in_scene(&scene, 2.0, 0.0);
    let paddle = scene.bodies.iter().position(|b| b.name == "flap").unwrap();
    let mut top_speed: Real = 0.0;
    while sim.time < 1.0 {
        sim.step().unwrap_or_else(|e| panic!("{e:?}"));
        top_speed = sim.fluid.vel.iter().map(|v| widen(v).norm()).fold(top_speed, Real::max);
        let BodyPose::Turned(turn) = sim.obstacle_poses()[0].1 else { panic!("the flap turns") };
        // The face line x = 0.45 + z tan θ; nothing behind it but the flap.
        let behind: Vec<_> = sim.fluid.pos.iter().filter(|p| p.x < 0.45 + p.z * turn.angle.tan() - 0.01).collect();
        assert!(behind.is_empty(), "fluid particles behind the flap at t = {:.3} s: {behind:?}", sim.time);
    }
    let level = gauge.height(&sim.view());
    assert!((level - 0.5).abs() < 0.05, "the gauge at 2 m reads {level} m");
    assert!(top_speed > 0.01 && top_speed < 1.0, "the flap moves the water, gently: {top_speed} m/s");
    let BodyPose::Turned(turn) = sim.obstacle_poses()[0].1 else { panic!("the flap turns") };
    assert!(turn.angle != 0.0 && paddle == 1);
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
    let moved = |pose: &BodyPose| matches!(pose, BodyPose::Shifted { offset, .. } if offset.x > 0.0);
    assert!(sim.obstacle_poses().iter().any(|(b, pose)| *b == paddle && moved(pose)), "the ramped paddle has moved");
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
