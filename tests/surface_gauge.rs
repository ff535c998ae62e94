//! Issue 18's gauges in a settled tank: a 2D tank of still water 0.2 m deep with a submerged
//! step (a stand-in for a beach: a solid under the gauge's line) and a deck hanging above the
//! water. The gauges over the open floor, over the step and under the deck read the still-water
//! level within Δp / 2, and a droplet put above the water changes none of them.

mod common;

use common::scenes::simulation;
use sphwave::math::Real;
use sphwave::probes::SurfaceGauge;

const DP: Real = 0.01;
const DEPTH: Real = 0.2;

fn tank(boundary: &str) -> String {
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.05 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 3 }}
tank {{ min = (0, 0) m  max = (0.6, 0.4) m  top = open }}
obstacle step {{ min = (0.3, 0) m  max = (0.45, 0.1) m }}
obstacle deck {{ min = (0.1, 0.3) m  max = (0.2, 0.34) m }}
water still {{ min = (0, 0) m  max = (0.6, {DEPTH}) m }}
solver {{ spacing = {DP} m  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = {boundary} }}
probe surface open_floor {{ at = 0.05 m  every = 10 ms }}
probe surface over_step {{ at = 0.375 m  every = 10 ms }}
probe surface under_deck {{ at = 0.15 m  every = 10 ms }}
"#
    )
}

fn still_gauges(boundary: &str) {
    let (scene, mut sim) = simulation(&tank(boundary), &[]);
    let gauges: Vec<(&str, SurfaceGauge)> = [("open floor", 0.05), ("over the step", 0.375), ("under the deck", 0.15)]
        .into_iter()
        .map(|(name, x)| (name, SurfaceGauge::in_scene(&scene, x, 0.0)))
        .collect();
    assert_eq!((gauges[1].1.from, gauges[1].1.to), (0.1, 0.4), "over the step: from its top to the tank's");
    assert_eq!((gauges[2].1.from, gauges[2].1.to), (0.0, 0.3), "under the deck: from the floor to its underside");
    let mut sums = vec![0.0; gauges.len()];
    let mut samples = 0;
    while sim.time < 1.0 {
        sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        if sim.time > 0.5 && sim.steps % 10 == 0 {
            for (sum, (_, g)) in sums.iter_mut().zip(&gauges) {
                *sum += g.height(&sim.view());
            }
            samples += 1;
        }
    }
    let levels: Vec<Real> = sums.iter().map(|s| s / samples as Real).collect();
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
fn gauges_over_a_step_and_under_a_deck_read_the_still_water_with_the_dynamic_wall() {
    still_gauges("dynamic");
}

#[test]
fn gauges_over_a_step_and_under_a_deck_read_the_still_water_with_the_repulsive_wall() {
    still_gauges("repulsive");
}
