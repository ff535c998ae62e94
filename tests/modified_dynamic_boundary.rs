//! The modified dynamic boundary (mDBC, English et al. 2022; `boundary = mdbc`): the wall
//! particles' density extrapolated from their ghost nodes in the fluid, so that the wall's
//! pressure is the fluid's pressure continued across the wall surface. Still water, where the
//! answer is known: the hydrostatic pressure down to the floor, and no gap between the water and
//! the wall (the seed's dynamic wall holds its first fluid row more than a spacing off).

mod common;

use common::scenes::{pressure_at, simulation};
use nalgebra::Vector3;
use sphwave::probes::SurfaceGauge;
use sphwave::solver::Simulation;

const DEPTH: f64 = 0.12;
const DP: f64 = 0.005;

/// A 2D still tank, 0.2 m wide, 5 mm spacing, water DEPTH deep, with `boundary` and `settings`
/// in its solver block and `plugin_settings` in the boundary plugin's.
fn tank_2d(boundary: &str, settings: &str, plugin_settings: &str) -> String {
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin {boundary} {{ layers = 4 {plugin_settings} }}
tank {{ min = (0, 0) m  max = (0.2, 0.2) m  top = closed }}
water pool {{ min = (0, 0) m  max = (0.2, {DEPTH}) m }}
solver {{ {settings}  spacing = {DP} m  end_time = 2 s  gravity = (0, -9.81) m/s^2  boundary = {boundary} }}
"#
    )
}

/// Time means over the last half second of 1.5 s of still water.
#[derive(Debug)]
struct Settled {
    /// Pressure at mid-depth of the observed water, against ρ g (η − z), less one.
    mid_depth_error: f64,
    /// Pressure one spacing above the floor's surface, against ρ g (η − z), less one.
    near_floor_error: f64,
    /// Mean distance of the lowest fluid particle of each column from the floor's surface, in Δp.
    first_row_gap: f64,
}

/// The floor's surface is at z = 0: the wall particles stand half a spacing and more below it.
fn first_row_gap(sim: &Simulation) -> f64 {
    let columns = (0.2 / DP).round() as usize;
    let mut lowest = vec![f64::INFINITY; columns];
    for x in &sim.fluid.pos {
        let c = ((x.x / DP) as usize).min(columns - 1);
        lowest[c] = lowest[c].min(x.z);
    }
    let found: Vec<f64> = lowest.into_iter().filter(|z| z.is_finite()).collect();
    found.iter().sum::<f64>() / found.len() as f64 / DP
}

fn settle(boundary: &str, settings: &str, plugin_settings: &str) -> Settled {
    let (scene, mut sim) = simulation(&tank_2d(boundary, settings, plugin_settings), &[]);
    // The observed surface as the top of the highest particle (the measure these figures were
    // first taken with).
    let gauge = SurfaceGauge::in_scene(&scene, 0.1, 0.0);
    let weight = scene.fluid.density * scene.solver.gravity.norm();
    let (mut mid, mut near, mut gap, mut samples) = (0.0, 0.0, 0.0, 0);
    while sim.time < 1.5 {
        sim.step().unwrap_or_else(|e| panic!("{boundary} {settings}: {e:?}"));
        if sim.time > 1.0 && sim.steps % 10 == 0 {
            let level = gauge.highest_particle(&sim.view());
            let at = |z: f64| pressure_at(&sim, Vector3::new(0.1, 0.0, z)) / (weight * (level - z)) - 1.0;
            mid += at(level / 2.0);
            near += at(DP);
            gap += first_row_gap(&sim);
            samples += 1;
        }
    }
    let n = samples as f64;
    let settled = Settled { mid_depth_error: mid / n, near_floor_error: near / n, first_row_gap: gap / n };
    println!(
        "{boundary} ({settings}; {plugin_settings}): p mid-depth {:+.2} %, one spacing above the floor {:+.2} %; first row {:.3} Δp \
         off the floor",
        100.0 * settled.mid_depth_error,
        100.0 * settled.near_floor_error,
        settled.first_row_gap
    );
    settled
}

#[test]
fn mdbc_holds_the_hydrostatic_pressure_down_to_the_floor_with_no_gap() {
    let mdbc = settle("mdbc", "scheme = delta_sph", "");
    assert!(mdbc.mid_depth_error.abs() < 0.01, "{mdbc:?}");
    assert!(mdbc.near_floor_error.abs() < 0.02, "{mdbc:?}");
    assert!(mdbc.first_row_gap < 0.6, "{mdbc:?}");
}

/// The approach mirror (`approach_mirror = 1`) takes the fluid's approach only, so the small
/// motions of still water are rectified into a push off the wall: measured, the first row
/// stands 0.642 Δp off the floor (0.501 without), p +0.77 % at mid-depth and +1.00 % one
/// spacing above the floor. Past issue 17's 0.6 Δp: why the mirror is not mDBC's default. The
/// mirror of both ways (receding fluid too) passes here (0.521 Δp) but lets a one-row bed
/// fall through the floor (`tests/thin_bed.rs`'s scene: a particle 1740 Δp down in 1 s).
#[test]
fn the_approach_mirror_pushes_still_water_off_the_floor() {
    let mirrored = settle("mdbc", "scheme = delta_sph", "approach_mirror = 1");
    assert!(mirrored.mid_depth_error.abs() < 0.01, "{mirrored:?}");
    assert!(mirrored.near_floor_error.abs() < 0.02, "{mirrored:?}");
    assert!((0.6..0.7).contains(&mirrored.first_row_gap), "{mirrored:?}");
}
