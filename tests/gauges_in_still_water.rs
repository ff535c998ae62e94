//! Issue 18's gauges in a settled tank: a 2D tank of still water 0.2 m deep with a submerged
//! step (a stand-in for a beach: a solid under the gauge's line) and a deck hanging above the
//! water. The gauges over the open floor, over the step and under the deck read the still-water
//! level within Δp / 2, and a droplet put above the water changes none of them; pressure probes
//! on the step's faces (`on = step  face = ...`) read ρ g (η − z).

mod common;

use std::path::Path;

use common::scenes::simulation;
use sphwave::math::Real;
use sphwave::probes::{ProbeSet, SurfaceGauge};

const DP: Real = 0.01;
const DEPTH: Real = 0.2;

fn tank(boundary: &str, scheme: &str) -> String {
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.05 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 3 }}
plugin mdbc {{ layers = 4 }}
tank {{ min = (0, 0) m  max = (0.6, 0.4) m  top = open }}
obstacle step {{ min = (0.3, 0) m  max = (0.45, 0.1) m }}
obstacle deck {{ min = (0.1, 0.3) m  max = (0.2, 0.34) m }}
water still {{ min = (0, 0) m  max = (0.6, {DEPTH}) m }}
solver {{ scheme = {scheme}  spacing = {DP} m  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = {boundary} }}
probe surface open_floor {{ at = 0.05 m  every = 10 ms }}
probe surface over_step {{ at = 0.375 m  every = 10 ms }}
probe surface under_deck {{ at = 0.15 m  every = 10 ms }}
probe pressure step_side {{ at = (0.3, 0.05) m  on = step  face = x_min  every = 10 ms }}
probe pressure step_top {{ at = (0.375, 0.1) m  on = step  face = top  every = 10 ms }}
"#
    )
}

/// How far a face probe may read from the weight of the water above it.
enum FacePressure {
    /// Within this fraction.
    Within(Real),
    /// Off by more than this fraction, all faces, high: the repulsive wall's fluid is
    /// compressed against the wall (`docs/validation/speed-accuracy.md`: its plateau stays
    /// 16-22 % high); what the probe reads is the fluid's pressure there.
    HighBy(Real),
}

fn still_gauges(boundary: &str, scheme: &str, faces: FacePressure) {
    let (scene, mut sim) = simulation(&tank(boundary, scheme), &[]);
    let gauges: Vec<(&str, SurfaceGauge)> = [("open floor", 0.05), ("over the step", 0.375), ("under the deck", 0.15)]
        .into_iter()
        .map(|(name, x)| (name, SurfaceGauge::in_scene(&scene, x, 0.0)))
        .collect();
    assert_eq!((gauges[1].1.from, gauges[1].1.to), (0.1, 0.4), "over the step: from its top to the tank's");
    assert_eq!((gauges[2].1.from, gauges[2].1.to), (0.0, 0.3), "under the deck: from the floor to its underside");
    let mut probes = ProbeSet::new(&scene, Path::new("/nonexistent")).expect("probes");
    let mut sums = vec![0.0; gauges.len()];
    let mut samples = 0;
    while sim.time < 1.0 {
        sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        probes.sample(&sim.view()).expect("sampled");
        if sim.time > 0.5 && sim.steps % 10 == 0 {
            for (sum, (_, g)) in sums.iter_mut().zip(&gauges) {
                *sum += g.height(&sim.view());
            }
            samples += 1;
        }
    }
    let levels: Vec<Real> = sums.iter().map(|s| s / samples as Real).collect();
    // The faces' pressures, time means over 0.5-1 s, against the weight of the water above them
    // (its surface read by the gauge over the step).
    let weight = scene.fluid.density * scene.solver.gravity.norm();
    for (name, z) in [("step_side", 0.05), ("step_top", 0.1)] {
        let rows: Vec<&[Real]> = probes.samples(name).unwrap().rows().filter(|r| r[0] > 0.5).collect();
        let p = rows.iter().map(|r| r[1]).sum::<Real>() / rows.len() as Real;
        let expected = weight * (levels[1] - z);
        println!(
            "{boundary}: {name}: {p:.1} Pa against rho g (eta - z) = {expected:.1} Pa ({:+.2} %)",
            100.0 * (p / expected - 1.0)
        );
        let error = p / expected - 1.0;
        match faces {
            FacePressure::Within(bound) => {
                assert!(error.abs() < bound, "{boundary}: {name} reads {p} Pa, the water above it weighs {expected} Pa")
            }
            FacePressure::HighBy(bound) => assert!(error > bound, "{boundary}: {name}: {p} Pa against {expected} Pa"),
        }
    }
    for ((name, _), level) in gauges.iter().zip(&levels) {
        println!("{boundary}: gauge {name}: {level:.4} m ({:+.2} dp from the still water)", (level - DEPTH) / DP);
        assert!((level - DEPTH).abs() < 0.5 * DP, "{boundary}: gauge {name} reads {level} m, still water {DEPTH} m");
    }

    // A droplet 5 spacings above the water over each gauge (a particle taken from the far end
    // of the tank, out of every gauge's reach; one step sorts it in): no gauge moves.
    let view = sim.view();
    let before: Vec<Real> = gauges.iter().map(|(_, g)| g.height(&view)).collect();
    let far: Vec<usize> = (0..sim.fluid.len()).filter(|&i| sim.fluid.pos[i].x > 0.55).take(gauges.len()).collect();
    for (&i, (_, g)) in far.iter().zip(&gauges) {
        sim.fluid.pos[i] = nalgebra::Vector3::new(g.x, 0.0, DEPTH + 5.0 * DP);
    }
    sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
    let view = sim.view();
    for ((name, g), was) in gauges.iter().zip(&before) {
        let now = g.height(&view);
        assert!((now - was).abs() < 0.05 * DP, "{boundary}: gauge {name}: {was} m before the droplet, {now} m with it");
        assert!(g.highest_particle(&view) > DEPTH + 4.0 * DP, "{boundary}: the droplet over {name} is there");
    }
}

#[test]
fn gauges_and_face_pressures_read_the_still_water_with_the_dynamic_wall() {
    still_gauges("dynamic", "seed", FacePressure::Within(0.025));
}

#[test]
fn gauges_and_face_pressures_read_the_still_water_with_mdbc() {
    still_gauges("mdbc", "delta_sph", FacePressure::Within(0.025));
}

/// The repulsive wall: the gauges hold, the faces read the near-wall fluid's excess pressure.
#[test]
fn gauges_read_the_still_water_with_the_repulsive_wall_and_its_faces_read_high() {
    still_gauges("repulsive", "seed", FacePressure::HighBy(0.3));
}
