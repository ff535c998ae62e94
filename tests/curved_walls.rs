//! Curved walls hold still water: a 2D still tank with a submerged circular cylinder (a pipe
//! seen end on), for every wall model. No fluid particle gets through the curved wall, and with
//! the walls that carry a pressure (dynamic, mDBC) the time-mean pressure one spacing off it, at
//! its side and over its crown, is the hydrostatic pressure of the observed water level.

mod common;

use common::scenes::{pressure_at, simulation};
use nalgebra::Vector3;
use sphwave::probes::SurfaceGauge;

const DP: f64 = 0.005;
/// The circle's centre and radius [m].
const CENTRE: (f64, f64) = (0.15, 0.09);
const RADIUS: f64 = 0.04;

fn tank_with_pipe(boundary: &str, settings: &str) -> String {
    let (x, z) = CENTRE;
    // The repulsive wall's layout is its own (one layer); the others take four.
    let plugin = if boundary == "repulsive" { String::new() } else { format!("plugin {boundary} {{ layers = 4 }}") };
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
{plugin}
tank {{ min = (0, 0) m  max = (0.3, 0.25) m  top = closed }}
obstacle pipe {{ shape = cylinder {{ center = ({x}, {z}) m  radius = {RADIUS} m }} }}
water pool {{ min = (0, 0) m  max = (0.3, 0.2) m }}
solver {{ {settings}  spacing = {DP} m  end_time = 2 s  gravity = (0, -9.81) m/s^2  boundary = {boundary} }}
"#
    )
}

/// Time means over 1–2 s of the pressure error, against ρ g (η − z), one spacing off the
/// circle beside it and over it; and how deep inside the circle any fluid particle came, in Δp.
fn settle(boundary: &str, settings: &str) -> (f64, f64, f64) {
    let (scene, mut sim) = simulation(&tank_with_pipe(boundary, settings), &[]);
    let gauge = SurfaceGauge::in_scene(&scene, 0.04, 0.0);
    let weight = scene.fluid.density * scene.solver.gravity.norm();
    let (x, z) = CENTRE;
    let (mut side, mut crown, mut samples, mut deepest) = (0.0, 0.0, 0, f64::NEG_INFINITY);
    while sim.time < 2.0 {
        sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        for p in &sim.fluid.pos {
            let inside = RADIUS - (p.x - x).hypot(p.z - z);
            deepest = deepest.max(inside / DP);
        }
        if sim.time > 1.0 && sim.steps % 10 == 0 {
            let level = gauge.height(&sim.view());
            let error = |px: f64, pz: f64| pressure_at(&sim, Vector3::new(px, 0.0, pz)) / (weight * (level - pz)) - 1.0;
            side += error(x - RADIUS - DP, z);
            crown += error(x, z + RADIUS + DP);
            samples += 1;
        }
    }
    let n = samples as f64;
    println!(
        "{boundary} ({settings}): p beside the pipe {:+.2} %, over it {:+.2} %; deepest fluid particle {deepest:.2} Δp \
         inside the circle",
        100.0 * side / n,
        100.0 * crown / n
    );
    (side / n, crown / n, deepest)
}

/// The first layer of every model lies half a spacing behind the surface: a particle deeper
/// than that is through the wall.
fn holds(boundary: &str, settings: &str) {
    let (side, crown, deepest) = settle(boundary, settings);
    assert!(deepest < 0.5, "{boundary}: a fluid particle {deepest:.2} Δp inside the circle");
    if boundary == "repulsive" {
        // A repulsive wall carries no pressure: it pushes particles off with a force, and the
        // fluid beside it reads the density its truncated kernel sum gives. Measured at 1–2 s:
        // −11 % beside the pipe and +45 % over its crown, one spacing off: a pressure there is
        // not this model's to give.
        return;
    }
    assert!(side.abs() < 0.02, "{boundary}: the pressure beside the pipe is {:+.2} % off", 100.0 * side);
    assert!(crown.abs() < 0.02, "{boundary}: the pressure over the pipe is {:+.2} % off", 100.0 * crown);
}

#[test]
fn a_submerged_pipe_holds_still_water_with_the_dynamic_wall() {
    holds("dynamic", "");
}

#[test]
fn a_submerged_pipe_holds_still_water_with_mdbc() {
    holds("mdbc", "scheme = delta_sph");
}

#[test]
fn a_submerged_pipe_holds_still_water_with_the_repulsive_wall() {
    holds("repulsive", "");
}
