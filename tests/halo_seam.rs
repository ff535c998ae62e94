//! The seam for several ranks (`solver/halo.rs`), in one process: SPHERIC Test 1 split at
//! x = 0.2 m (through the reservoir) into two subdomains, each stepping the fluid it owns beside
//! halo copies of the other's particles within reach, exchanged at the predicted state of every
//! step; their time steps, body forces and health censuses combined. The pair takes the steps of the whole scene:
//! the same time step and, particle by particle, the same state. Measured (20 mm, 30 steps): the
//! states bit for bit, the body forces within 3e-16 (their f64 chunk sums group differently);
//! the bounds below leave room for sums taken in another order. Without the halo the first
//! step's time step already differs (3e-7 relative), and the test fails.

mod common;

use common::scenes::scene_of;
use sphwave::health::HealthMonitor;
use sphwave::math::{widen, Vec3};
use sphwave::particles::fill;
use sphwave::plugin::{plugin_env, BoundaryPlugin, EosPlugin, PluginSearch};
use sphwave::scene::Scene;
use sphwave::solver::{Simulation, StepReductions};

const SPLIT_X: f64 = 0.2;
const STEPS: usize = 30;

fn start(scene: &Scene, filled: sphwave::particles::FilledParticles) -> Simulation {
    let search = PluginSearch::from_env();
    let env = plugin_env(scene);
    let eos = EosPlugin::load(&search, &scene.fluid.eos, &env).unwrap();
    let wall = BoundaryPlugin::load(&search, &scene.solver.boundary, &env).unwrap();
    Simulation::new(scene, filled, Box::new(eos), Box::new(wall)).unwrap()
}

/// Each subdomain takes the other's particles within its reach.
fn exchange(left: &mut Simulation, right: &mut Simulation) {
    let (to_left, to_right) = (right.border(&left.reach()), left.border(&right.reach()));
    left.set_halo(to_left);
    right.set_halo(to_right);
}

fn agree(left: &mut Simulation, right: &mut Simulation) -> StepReductions {
    let whole = left.reductions().combine(&right.reductions());
    left.agree(&whole);
    right.agree(&whole);
    whole
}

/// (position, velocity, density) of every own particle, by id.
fn states(sims: &[&Simulation], n: usize) -> Vec<Option<(Vec3, Vec3, f64)>> {
    let mut out = vec![None; n];
    for sim in sims {
        let f = &sim.fluid;
        for a in (0..f.len()).filter(|&a| f.owns(a)) {
            assert!(out[f.id[a] as usize].is_none(), "particle {} owned twice", f.id[a]);
            out[f.id[a] as usize] = Some((f.pos[a], widen(&f.vel[a]), f.rho[a]));
        }
    }
    out
}

#[test]
fn two_subdomains_with_halos_take_the_steps_of_the_whole() {
    let text = std::fs::read_to_string(common::repo_root().join("scenarios/spheric_test1.wave")).unwrap();
    let (scene, layout) = scene_of(&text, &["dp=20mm"], &PluginSearch::from_env());
    let filled = fill(&scene, &layout);
    let n = filled.fluid.positions.len();
    // Each side's fill, in the whole's order, and the whole's id of each of its particles.
    let side = |left: bool| {
        let ids: Vec<u32> =
            (0..n as u32).filter(|&i| (filled.fluid.positions[i as usize].x < SPLIT_X) == left).collect();
        let mut part = filled.clone();
        part.fluid.positions = ids.iter().map(|&i| filled.fluid.positions[i as usize]).collect();
        (part, ids)
    };
    let ((left_fill, left_ids), (right_fill, right_ids)) = (side(true), side(false));
    assert!(left_ids.len() > 1000 && right_ids.len() > 1000, "{} and {}", left_ids.len(), right_ids.len());

    let mut whole = start(&scene, filled);
    let mut left = start(&scene, left_fill);
    let mut right = start(&scene, right_fill);
    for (sim, ids) in [(&mut left, &left_ids), (&mut right, &right_ids)] {
        sim.fluid.id.iter_mut().for_each(|id| *id = ids[*id as usize]);
    }
    exchange(&mut left, &mut right);
    left.refresh().unwrap();
    right.refresh().unwrap();
    let at_start = agree(&mut left, &mut right);
    assert!((at_start.dt - whole.dt).abs() <= 1e-12 * whole.dt, "{} against {}", at_start.dt, whole.dt);

    let (mut worst_pos, mut worst_vel, mut worst_rho, mut worst_force) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..STEPS {
        whole.step().unwrap();
        left.predict_half();
        right.predict_half();
        exchange(&mut left, &mut right);
        left.finish_step().unwrap();
        right.finish_step().unwrap();
        let combined = agree(&mut left, &mut right);
        assert!((combined.dt - whole.dt).abs() <= 1e-6 * whole.dt, "dt {} against {}", combined.dt, whole.dt);
        assert_eq!(combined.dt_limit, whole.dt_limit);
        for (split, all) in combined.body_forces.iter().zip(&whole.body_forces) {
            worst_force = worst_force.max((split - all).norm() / all.norm().max(1.0));
        }
    }
    assert!((left.time - whole.time).abs() <= 1e-9 && left.steps == whole.steps);
    // Every particle of the whole, once, in one subdomain, where the whole has it.
    let split = states(&[&left, &right], n);
    let all = states(&[&whole], n);
    for (id, (s, w)) in split.iter().zip(&all).enumerate() {
        let ((ps, vs, rs), (pw, vw, rw)) = (s.unwrap_or_else(|| panic!("particle {id} is lost")), w.unwrap());
        worst_pos = worst_pos.max((ps - pw).norm());
        worst_vel = worst_vel.max((vs - vw).norm());
        worst_rho = worst_rho.max((rs - rw).abs());
    }
    eprintln!(
        "after {STEPS} steps: |dr| <= {worst_pos:.2e} m, |dv| <= {worst_vel:.2e} m/s, |drho| <= {worst_rho:.2e} kg/m3, body forces within {worst_force:.2e} (relative)"
    );
    // The health census, each subdomain's own particles, combined: the whole's.
    let census = |sim: &Simulation| HealthMonitor::new(&scene, &layout, sim).census(sim);
    let (c, w) = (census(&left).combine(census(&right)), census(&whole));
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
    assert!(close(c.kinetic, w.kinetic) && close(c.potential, w.potential), "{c:?}\nagainst {w:?}");
    assert_eq!(c.density_error.0, w.density_error.0);
    assert_eq!(c.departure_from_rest.0, w.departure_from_rest.0);
    assert_eq!((c.beyond_density_limit, c.outside.0, c.crossed.0), (w.beyond_density_limit, w.outside.0, w.crossed.0));
    assert_eq!(c.non_finite, None);
    let moved = all.iter().map(|w| w.unwrap().1.norm()).fold(0.0, f64::max);
    assert!(moved > 0.01, "the water has started to fall ({moved} m/s)");
    assert!(worst_pos < 1e-9, "positions differ by {worst_pos} m");
    assert!(worst_vel < 1e-5, "velocities differ by {worst_vel} m/s");
    assert!(worst_rho < 1e-3, "densities differ by {worst_rho} kg/m3");
    assert!(worst_force < 1e-4, "body forces differ by {worst_force} (relative)");
}
