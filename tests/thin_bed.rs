//! A still bed one particle row deep: Test 1's 10 mm of water on the floor at 12 mm spacing,
//! around a column (placed off the particle grid across the tank, as Test 1's is), with nothing
//! to move it. It must stay where it is, above the floor, and push nothing.
//!
//! Measured (delta_sph, this scene): the dynamic wall holds the row within 0.001 Δp of its rest
//! height for 1 s, its lowest particle 0.49 Δp above the floor, with a column force under
//! 0.04 N; so the thin-bed artefact of Test 1's dynamic runs at 12 and 16 mm comes from the
//! flood running over the row, not from the still row. The modified dynamic boundary with
//! English et al.'s fallback (the Shepard density where the correction matrix is singular,
//! which is everywhere under a single row) gives the floor the row's own near-zero pressure:
//! nothing carries the row's weight, and within 0.3 s a particle is 0.46 Δp inside the floor.
//! With the fallback continued hydrostatically (the `mdbc` plugin's default, `hydrostatic = 1`)
//! the row stays within 0.07 Δp of its rest height, the lowest particle 0.12 Δp below the
//! floor's surface (at the column's foot), the column force under 0.08 N.

mod common;

use common::scenes::simulation;
use sphwave::solver::Simulation;

const DP: f64 = 0.012;

/// A 0.36 × 0.3 m open tank, 5 cm high, with a 0.12 m square column and a 10 mm bed, Test 1's
/// sound speed. The column's faces across the tank (y = 0.09, 0.21 m) are off the particle grid.
fn bed_around_a_column(boundary: &str, settings: &str, plugin_settings: &str) -> String {
    format!(
        r#"
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 24.3 m/s  eos = tait }}
plugin {boundary} {{ layers = 4 {plugin_settings} }}
tank {{ min = (0, 0, 0) m  max = (0.36, 0.3, 0.05) m  top = open }}
obstacle column {{ min = (0.12, 0.09, 0) m  max = (0.24, 0.21, 0.05) m }}
water bed {{ depth = 10 mm }}
solver {{ {settings}  spacing = {DP} m  end_time = 1 s  gravity = (0, 0, -9.81) m/s^2  boundary = {boundary} }}
"#
    )
}

fn mean_height(sim: &Simulation) -> f64 {
    sim.fluid.pos.iter().map(|x| x.z).sum::<f64>() / sim.fluid.len() as f64
}

/// What the still bed shows over a run.
#[derive(Debug)]
struct StillBed {
    /// Largest |mean height − rest height| of the bed, in Δp.
    largest_rise: f64,
    /// Largest |net force| on the column, 13 ms moving mean [N].
    largest_force: f64,
    /// The lowest any fluid particle came, in Δp above the floor's surface (z = 0).
    lowest: f64,
}

fn still_bed(boundary: &str, settings: &str, plugin_settings: &str, until: f64) -> StillBed {
    let (_, mut sim) = simulation(&bed_around_a_column(boundary, settings, plugin_settings), &[]);
    let rest = mean_height(&sim);
    let column = 1; // the tank is body 0
    let mut bed = StillBed { largest_rise: 0.0, largest_force: 0.0, lowest: f64::INFINITY };
    let mut window: Vec<(f64, nalgebra::Vector3<f64>)> = Vec::new();
    while sim.time < until {
        sim.step().unwrap_or_else(|e| panic!("{boundary}: {e:?}"));
        bed.largest_rise = bed.largest_rise.max((mean_height(&sim) - rest).abs() / DP);
        bed.lowest = sim.fluid.pos.iter().fold(bed.lowest, |low, x| low.min(x.z / DP));
        window.push((sim.time, sim.body_forces[column]));
        window.retain(|(t, _)| *t > sim.time - 0.013);
        if sim.time > 0.013 {
            let mean = window.iter().fold(nalgebra::Vector3::zeros(), |s, (_, f)| s + f) / window.len() as f64;
            bed.largest_force = bed.largest_force.max(mean.norm());
        }
    }
    println!(
        "{boundary} ({settings}; {plugin_settings}), {until} s: bed height off its rest by at most {:.4} Δp, lowest \
         particle {:+.3} Δp, column force at most {:.3} N (13 ms mean)",
        bed.largest_rise, bed.lowest, bed.largest_force
    );
    bed
}

#[test]
fn the_dynamic_wall_family_holds_a_one_row_bed_still_and_off_the_column() {
    for boundary in ["dynamic", "mdbc"] {
        let bed = still_bed(boundary, "scheme = delta_sph", "", 1.0);
        assert!(bed.largest_rise < 0.1, "{boundary}: {bed:?}");
        assert!(bed.largest_force < 0.5, "{boundary}: {bed:?}");
        assert!(bed.lowest > -0.25, "{boundary}: fluid inside the floor, {bed:?}");
    }
}

/// Measured with the fill of 5740d52 (no point within Δp/4 of a wall, so no row on the column's
/// y = 0.21 m face any more): 0.46 Δp into the floor and 0.18 Δp off the rest height within
/// 0.3 s, no further by 0.6 s (before that fill, with the row on the face, 0.92 Δp).
#[test]
fn without_the_hydrostatic_fallback_the_row_sinks_into_the_floor() {
    let bed = still_bed("mdbc", "scheme = delta_sph", "hydrostatic = 0", 0.3);
    assert!(bed.lowest < -0.3 && bed.largest_rise > 0.1, "{bed:?}");
}

/// The approach mirror (mDBC's `approach_mirror`, which keeps Test 1's impacts from leaking
/// through the walls) lifts the still one-row bed: it mirrors the fluid's approach only, so the
/// row's small motions are rectified into a push up. Measured: the bed up to 0.335 Δp off its
/// rest height within 1 s (issue 17 asks 0.1), lowest particle −0.012 Δp, column force at most
/// 0.086 N. Pinned so that a change of the mirror shows here; why the mirror is not the default.
#[test]
fn the_approach_mirror_lifts_a_still_one_row_bed() {
    let bed = still_bed("mdbc", "scheme = delta_sph", "approach_mirror = 1", 1.0);
    assert!((0.2..0.5).contains(&bed.largest_rise), "{bed:?}");
    assert!(bed.largest_force < 0.5, "{bed:?}");
    assert!(bed.lowest > -0.25, "fluid inside the floor, {bed:?}");
}
