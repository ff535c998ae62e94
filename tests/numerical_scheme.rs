//! The WCSPH options beside the seed's scheme (`solver { scheme kernel density_diffusion delta
//! integrator }`), in still water, where the answer is known: δ-SPH's density diffusion with and
//! without the hydrostatic correction of Fourtakas et al. (2019), the symplectic integrator's
//! energy against the predictor–corrector's, and the one combination that fails (the symplectic
//! integrator with no diffusion: its sound waves grow).

mod common;

use common::hydrostatic::{hydrostatic_balance, HydrostaticPoints};
use common::scenes::{pressure_at, simulation};
use nalgebra::Vector3;
use sphwave::math::widen;
use sphwave::solver::Simulation;

const DEPTH: f64 = 0.12;

/// A 2D still tank, 0.2 m wide, 5 mm spacing, water DEPTH deep, dynamic wall of four layers,
/// with `settings` in its solver block: the same physics as the 3D tank at a tenth of its cost.
fn tank_2d_with(settings: &str) -> String {
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 4 }}
tank {{ min = (0, 0) m  max = (0.2, 0.2) m  top = closed }}
water pool {{ min = (0, 0) m  max = (0.2, {DEPTH}) m }}
solver {{ {settings}  spacing = 5 mm  end_time = 2 s  gravity = (0, -9.81) m/s^2  boundary = dynamic }}
"#
    )
}

/// Kinetic plus potential energy of the fluid at the end-of-step state [J].
fn energy(sim: &Simulation) -> f64 {
    let (m, g) = (sim.physics.mass, sim.physics.gravity);
    sim.fluid.vel.iter().zip(&sim.fluid.pos).map(|(v, x)| m * (0.5 * widen(v).norm_squared() - g.dot(x))).sum()
}

fn rms_speed(sim: &Simulation) -> f64 {
    (sim.fluid.vel.iter().map(|v| widen(v).norm_squared()).sum::<f64>() / sim.fluid.len() as f64).sqrt()
}

/// What two seconds of still water show.
struct StillWater {
    /// Pressure at mid-depth averaged over 1.5-2 s, against ρ g DEPTH/2, less one.
    pressure_error: f64,
    /// |v|rms averaged over 1.5-2 s [m/s].
    rms: f64,
    /// Energy at 2 s less at 0, in units of m g DEPTH of the whole fluid.
    energy_change: f64,
}

fn still_water(settings: &str) -> StillWater {
    let (scene, mut sim) = simulation(&tank_2d_with(settings), &[]);
    let e0 = energy(&sim);
    let mid = Vector3::new(0.1, 0.0, DEPTH / 2.0);
    let (mut p, mut rms, mut samples) = (0.0, 0.0, 0);
    while sim.time < 2.0 {
        sim.step().unwrap_or_else(|e| panic!("{settings}: {e:?}"));
        if sim.time > 1.5 && sim.steps % 10 == 0 {
            p += pressure_at(&sim, mid);
            rms += rms_speed(&sim);
            samples += 1;
        }
    }
    let weight = scene.fluid.density * scene.solver.gravity.norm();
    let scale = sim.fluid_mass() * scene.solver.gravity.norm() * DEPTH;
    let found = StillWater {
        pressure_error: p / samples as f64 / (weight * DEPTH / 2.0) - 1.0,
        rms: rms / samples as f64,
        energy_change: (energy(&sim) - e0) / scale,
    };
    println!(
        "{settings}: p(mid-depth) {:+.2} % of ρ g d/2, |v|rms {:.2} mm/s, energy change {:.5e} m g d",
        100.0 * found.pressure_error,
        1e3 * found.rms,
        found.energy_change
    );
    found
}

/// In 2D (the 3D tank at 10 mm passes too, at ten times the cost: 60 s of the test suite).
#[test]
fn the_delta_sph_scheme_holds_a_still_tank_in_hydrostatic_balance() {
    let text = common::scenes::still_tank_2d(DEPTH, 4, "delta_sph");
    let points = HydrostaticPoints { column: Vector3::new(0.1, 0.0, 0.0), depth: DEPTH };
    hydrostatic_balance(&text, "dynamic", points);
}

/// Measured (Wendland C2, h = 2 Δp, predictor–corrector, 2 s; 2D at 5 mm, and the 3D tank at
/// 10 mm in brackets): Molteni's diffusion pulls the water towards a uniform density against its
/// hydrostatic gradient, so the pressure at mid-depth sinks (−1.25 %; 3D −3.5 %), the motion is
/// larger (|v|rms 0.88 mm/s; 3D 5.4) and 7.6e-3 of m g d is lost (3D 1.0e-2); with Fourtakas's
/// correction the pressure stays within +0.6 % (3D +0.8 %) and |v|rms at 0.40 mm/s (3D 1.1).
/// The correction is taken to first order, so the curvature of the Tait profile still diffuses
/// a little: +1.2e-4 m g d of energy in 2 s (3D +3.7e-4; the kernel alone −4e-5).
#[test]
fn the_hydrostatic_correction_keeps_still_water_at_rest_where_molteni_diffusion_does_not() {
    let molteni = still_water("kernel = wendland  density_diffusion = molteni");
    let fourtakas = still_water("kernel = wendland  density_diffusion = fourtakas");
    assert!(fourtakas.pressure_error.abs() < 0.01, "Fourtakas: {:+.4}", fourtakas.pressure_error);
    assert!(molteni.pressure_error < -0.008, "Molteni: {:+.4}", molteni.pressure_error);
    assert!(fourtakas.rms < 0.6 * molteni.rms, "|v|rms {} against {}", fourtakas.rms, molteni.rms);
    assert!(fourtakas.rms < 1e-3, "|v|rms {}", fourtakas.rms);
    assert!(fourtakas.energy_change.abs() < 5e-4, "energy change {}", fourtakas.energy_change);
    assert!(molteni.energy_change < -3e-3, "energy change {}", molteni.energy_change);
}

/// Still water over 2 s with Fourtakas's diffusion: the symplectic integrator's energy change is
/// no larger than the predictor–corrector's (measured in 3D 3.739e-4 against 3.741e-4 m g d;
/// in 2D both 1.16e-4), and its pressure and motion the same.
#[test]
fn the_symplectic_integrator_drifts_no_more_energy_than_the_predictor_corrector() {
    let pc = still_water("kernel = wendland  density_diffusion = fourtakas");
    let symplectic = still_water("kernel = wendland  density_diffusion = fourtakas  integrator = symplectic");
    assert!(
        symplectic.energy_change.abs() <= 1.01 * pc.energy_change.abs(),
        "energy change {} against {}",
        symplectic.energy_change,
        pc.energy_change
    );
    assert!(symplectic.pressure_error.abs() < 0.015, "{:+.4}", symplectic.pressure_error);
    assert!(symplectic.rms < 2e-3, "|v|rms {}", symplectic.rms);
}

/// Where the method fails: kick–drift–kick without density diffusion integrates the acoustic
/// pair (density, velocity) with no damping, and each mode grows by about (ω dt)⁴/8 a step
/// (`check` warns). Measured in 3D (10 mm): the seed's scheme holds the tank at 0.3 mm/s, the
/// symplectic integrator without diffusion reaches 1.4 m/s at 2 s, the energy up by more than
/// m g d. In this 2D tank at 1 s: the seed's scheme 16.5 mm/s of start-up motion, the undamped
/// one 2.05 m/s.
#[test]
fn the_symplectic_integrator_without_density_diffusion_lets_sound_waves_grow() {
    let (_, mut seed) = simulation(&tank_2d_with("scheme = seed"), &[]);
    let (_, mut undamped) = simulation(&tank_2d_with("integrator = symplectic"), &[]);
    // A blow-up may end in a solver error: that is the failure this test shows.
    let mut failed = false;
    while seed.time < 1.0 {
        seed.step().expect("the seed's scheme is stable here");
    }
    while !failed && undamped.time < 1.0 {
        failed = undamped.step().is_err();
    }
    let (calm, loud) = (rms_speed(&seed), rms_speed(&undamped));
    println!(
        "|v|rms at 1 s: seed {:.2} mm/s; symplectic without diffusion {:.1} mm/s (failed: {failed})",
        1e3 * calm,
        1e3 * loud
    );
    assert!(calm < 0.03, "the seed's scheme: |v|rms {calm}");
    assert!(failed || loud > 20.0 * calm, "|v|rms {loud} against {calm}");
}

/// A 2D dam break, 5 mm, δ-SPH with the fluid's α = 0.01, onto a low block: the solver's wall α
/// `solver_alpha`, and the tank's and the block's own where given (`wall_artificial_viscosity` in
/// their blocks).
fn dam_break_on_block(solver_alpha: f64, tank_alpha: Option<f64>, block_alpha: Option<f64>) -> String {
    let own = |alpha: Option<f64>| alpha.map_or(String::new(), |a| format!("wall_artificial_viscosity = {a}"));
    format!(
        r#"
dimension 2
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 4 }}
tank {{ min = (0, 0) m  max = (0.4, 0.2) m  top = open  {} }}
obstacle block {{ min = (0.3, 0) m  max = (0.34, 0.04) m  {} }}
water column {{ min = (0, 0) m  max = (0.1, 0.1) m }}
solver {{ scheme = delta_sph  artificial_viscosity = 0.01  wall_artificial_viscosity = {solver_alpha}
          spacing = 5 mm  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = dynamic }}
"#,
        own(tank_alpha),
        own(block_alpha)
    )
}

/// The x of the fluid's leading particle.
fn front(sim: &Simulation) -> f64 {
    sim.fluid.pos.iter().map(|p| p.x).fold(f64::MIN, f64::max)
}

/// Each run to `until`: the front at each step, and the block's horizontal force at each step.
fn front_and_block_force(text: &str, until: f64) -> (Vec<f64>, Vec<f64>) {
    let (scene, mut sim) = simulation(text, &[]);
    let block = scene.bodies.iter().position(|b| b.name == "block").expect("the block");
    let (mut fronts, mut forces) = (Vec::new(), Vec::new());
    while sim.time < until {
        sim.step().unwrap_or_else(|e| panic!("{e:?}"));
        fronts.push(front(&sim));
        forces.push(sim.body_forces[block].x);
    }
    (fronts, forces)
}

#[test]
fn each_body_takes_its_own_wall_friction_and_the_others_keep_the_solvers() {
    // Every wall at α = 0.3 through the solver, or through each body's own key: the same run, bit
    // for bit (the per-body table routes each pair to its wall's α, and nothing else changes).
    let until = 0.25;
    let all = front_and_block_force(&dam_break_on_block(0.3, None, None), until);
    let by_body = front_and_block_force(&dam_break_on_block(0.01, Some(0.3), Some(0.3)), until);
    assert_eq!(all, by_body);
    // The block's friction alone: until the water reaches the block (x = 0.3 m less the kernel's
    // reach) the run is the frictionless one bit for bit; the floor's friction slows the front.
    let block_only = front_and_block_force(&dam_break_on_block(0.01, None, Some(0.3)), until);
    let none = front_and_block_force(&dam_break_on_block(0.01, None, None), until);
    let reach = 0.3 - 0.02 - 0.01;
    let before = none.0.iter().position(|&x| x > reach).expect("the front reaches the block");
    assert_eq!(block_only.0[..before], none.0[..before]);
    assert!(block_only.1[before..].iter().zip(&none.1[before..]).any(|(a, b)| a != b), "the block's α acts");
    let at = before - 1;
    println!(
        "front at step {at}: no wall friction {:.4} m, the block's alone {:.4} m, every wall's {:.4} m",
        none.0[at], block_only.0[at], all.0[at]
    );
    // Measured: 0.2698 m without, 0.2660 m with the floor's α = 0.3 (3.8 mm, 2 % of the travel).
    assert!(all.0[at] < none.0[at] - 0.001, "the floor's α = 0.3 holds the front back by more than a millimetre");
}
