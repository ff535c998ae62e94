//! The force probe cross-checked against Newton's second law for the whole fluid: over a run,
//! the change of the fluid's momentum equals the time integral of the forces all boundaries
//! exert on it (minus the sum of the body forces the solver reports) plus gravity. Pair forces
//! inside the fluid cancel; so whatever the force probe reports for the column is the reaction
//! of exactly the terms that moved the fluid, with the run's own kernel and equations.

mod common;

use common::scenes::simulation;
use nalgebra::Vector3;

/// SPHERIC Test 1 at 30 mm with a gate lifted over 50 ms, to 0.6 s: the bore has hit the column
/// and climbed it, and every kind of wall (tank, moving gate, column) has pushed the water.
fn balance_with(boundary: &str) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/spheric_test1.wave")).unwrap();
    let (scene, mut sim) = simulation(&text, &["dp=30mm", "gate_time=0.05s", &format!("boundary={boundary}")]);
    let mass = sim.fluid_mass();
    let gravity = scene.solver.gravity;
    let start = sim.fluid_momentum();
    let (mut impulse, mut scale) = (Vector3::zeros(), 0.0);
    let mut column_impulse = 0.0;
    let column = scene.bodies.iter().position(|b| b.name == "column").expect("a column");
    while sim.time < 0.6 {
        sim.step().expect("stable");
        // The step's corrector used the forces of this step's evaluation, over this step's dt.
        let on_fluid: Vector3<f64> = -sim.body_forces.iter().sum::<Vector3<f64>>() + gravity * mass;
        impulse += on_fluid * sim.last_dt();
        scale += (sim.body_forces.iter().map(|f| f.norm()).sum::<f64>() + mass * gravity.norm()) * sim.last_dt();
        column_impulse += sim.body_forces[column].norm() * sim.last_dt();
    }
    let change = sim.fluid_momentum() - start;
    let mismatch = (change - impulse).norm();
    println!(
        "{boundary}: Δp = {change:?} N s, ∫(F_walls + M g) dt = {impulse:?} N s, mismatch {mismatch:.3e} \
         against a scale of {scale:.3e} N s; column impulse {column_impulse:.3} N s"
    );
    // Velocities are stored in f32: each step rounds every particle's momentum to ~1e-7 of
    // itself, randomly; measured: 3e-9 (repulsive) and 7e-10 (dynamic) of the forces' impulse,
    // held to 1e-6. A wall term missing from the body forces, or counted twice, would be a
    // sizeable part of the scale.
    assert!(
        mismatch < 1e-6 * scale,
        "{boundary}: momentum change and impulse differ by {mismatch:e} (scale {scale:e})"
    );
    assert!(column_impulse > 0.5, "{boundary}: the bore reached the column ({column_impulse} N s)");
}

#[test]
fn walls_and_gravity_account_for_the_fluids_momentum_with_the_repulsive_boundary() {
    balance_with("repulsive");
}

#[test]
fn walls_and_gravity_account_for_the_fluids_momentum_with_the_dynamic_boundary() {
    balance_with("dynamic");
}
