//! The solver against the laws it must keep: kernel normalisation, hydrostatic pressure with
//! each boundary plugin, exact mass, momentum conserved by the pair forces, a plugin built out
//! of tree running a scene.

mod common;

use common::hydrostatic::{hydrostatic_balance, HydrostaticPoints};
use common::scenes::{pressure_at, simulation, simulation_with, still_tank};
use nalgebra::Vector3;
use sphwave::kernel::{CubicSpline, WendlandC2};
use sphwave::math::{narrow, widen};
use sphwave::plugin::PluginSearch;

/// ∫ W dV over the support by the midpoint rule in r: 4π r² dr (3D) or 2π r dr (2D).
fn integral_of(w: impl Fn(f64) -> f64, radius: f64, dim: u32) -> f64 {
    let n = 20_000;
    let dr = radius / n as f64;
    (0..n)
        .map(|i| {
            let r = (i as f64 + 0.5) * dr;
            let shell = if dim == 3 { 4.0 * std::f64::consts::PI * r * r } else { 2.0 * std::f64::consts::PI * r };
            w(r) * shell * dr
        })
        .sum()
}

#[test]
fn cubic_spline_integrates_to_one_in_3d_and_2d() {
    let h = 0.013;
    for dim in [3u32, 2] {
        let k = CubicSpline::new(h, dim);
        let total = integral_of(|r| k.w(r), k.radius(), dim);
        assert!((total - 1.0).abs() < 1e-6, "dimension {dim}: ∫W = {total}");
    }
}

#[test]
fn kernel_sums_on_a_lattice_reproduce_one_and_the_identity_gradient() {
    let dp = 0.01;
    let k = CubicSpline::new(1.3 * dp, 3);
    let (mut sum, mut grad, mut moment) = (0.0, Vector3::zeros(), nalgebra::Matrix3::zeros());
    let reach = 4;
    for i in -reach..=reach {
        for j in -reach..=reach {
            for l in -reach..=reach {
                let rb = Vector3::new(i as f64, j as f64, l as f64) * dp;
                let rab = -rb; // particle a at the origin
                let r = rab.norm();
                let v = dp * dp * dp;
                sum += v * k.w(r);
                let g = rab * k.grad_over_r(r);
                grad += g * v;
                moment += (rb - Vector3::zeros()) * g.transpose() * v;
            }
        }
    }
    // Σ V W = 1 and Σ V (r_b − r_a) ⊗ ∇_a W = I hold on a lattice to the kernel's accuracy.
    assert!((sum - 1.0).abs() < 0.01, "Σ V W = {sum}");
    assert!(grad.norm() < 1e-9, "Σ V ∇W = {grad}");
    let identity_error = (moment - nalgebra::Matrix3::identity()).abs().max();
    assert!(identity_error < 0.01, "Σ V r ⊗ ∇W = {moment}");
}

fn hydrostatic_with(boundary: &str) {
    let depth = 0.12;
    let points = HydrostaticPoints { column: Vector3::new(0.1, 0.05, 0.0), depth };
    hydrostatic_balance(&still_tank(depth), boundary, points);
}

#[test]
fn still_tank_reaches_hydrostatic_pressure_with_the_dynamic_boundary() {
    hydrostatic_with("dynamic");
}

#[test]
fn still_tank_reaches_hydrostatic_pressure_with_the_repulsive_boundary() {
    hydrostatic_with("repulsive");
}

/// Numbers in [−1, 1] from a xorshift generator: the same sequence on every run.
fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % 2001) as f64 / 1000.0 - 1.0
    }
}

#[test]
fn pair_forces_conserve_momentum() {
    // A block of water far from every wall, no gravity: only fluid pairs act.
    let text = r#"
fluid water { density = 1000 kg/m^3  viscosity = 0.01 Pa*s  sound_speed = 20 m/s  eos = tait }
tank { min = (0, 0, 0) m  max = (0.5, 0.5, 0.5) m }
water blob { min = (0.2, 0.2, 0.2) m  max = (0.3, 0.3, 0.3) m }
solver { spacing = 10 mm  end_time = 1 s  gravity = (0, 0, 0) m/s^2  boundary = dynamic }
"#;
    let (_, mut sim) = simulation(text, &[]);
    // Random velocities and densities, so pressure and viscosity both act.
    let mut rnd = uniform(0x9e3779b97f4a7c15);
    for i in 0..sim.fluid.len() {
        sim.fluid.vel[i] = narrow(&(Vector3::new(rnd(), rnd(), rnd()) * 0.1));
        sim.fluid.rho[i] = 1000.0 * (1.0 + 0.002 * rnd());
    }
    let before = sim.fluid_momentum();
    let mut scale = 0.0;
    for _ in 0..20 {
        sim.step().expect("stable");
        scale += sim.fluid.acc.iter().map(|a| widen(a).norm()).sum::<f64>() * sim.physics.mass * sim.dt;
    }
    let change = (sim.fluid_momentum() - before).norm();
    // Pair terms cancel exactly in Real; what is left is the rounding of the stored velocities
    // and rates (f32: ~1e-9 of the scale here). A broken pair (a term applied to one side only)
    // changes the momentum by a fraction of the scale itself.
    let tolerance = if std::mem::size_of::<sphwave::math::Stored>() == 4 { 1e-7 } else { 1e-12 };
    assert!(change < tolerance * scale, "momentum changed by {change:e} against a scale of {scale:e}");
    assert!(scale > 0.0);
}

#[test]
fn a_plugin_built_out_of_tree_runs_a_scene() {
    let dir = common::build_out_of_tree_plugin();
    let mut dirs = vec![dir];
    dirs.extend(PluginSearch::from_env().dirs().iter().cloned());
    let search = PluginSearch::with_dirs(dirs);
    let text = still_tank(0.1).replace("eos = tait", "eos = stiffened");
    let (scene, mut sim) = simulation_with(&text, &[], &search);
    assert_eq!(scene.fluid.eos.name, "stiffened");
    while sim.time < 0.2 {
        sim.step().expect("stable with the out-of-tree equation of state");
    }
    let p = pressure_at(&sim, Vector3::new(0.1, 0.05, 0.05));
    let expected = 1000.0 * 9.81 * 0.05;
    // The stiffened gas adds a background pressure (zero by default): hydrostatic within 10%.
    assert!((p / expected - 1.0).abs() < 0.1, "p = {p}, ρ g h = {expected}");
}

/// The rim of an open tank (and the top of the column, which reaches it) is an edge for the
/// repulsive wall: a fluid particle just over the rim is pushed by its distance to the rim, not
/// by its vanishing distance to the wall's plane (which put S(q) at its 10²⁴ cap and blew case J
/// up at 10 mm when the splash reached the rim).
#[test]
fn an_open_rim_is_an_edge_and_a_particle_over_it_is_held_at_its_distance_to_the_rim() {
    use sphwave::solver::WallSite;
    let text = std::fs::read_to_string(common::repo_root().join("scenarios/spheric_test1.wave")).unwrap();
    let (scene, sim) = simulation(&text, &["dp=20mm"]);
    let top = scene.tank.shape.max.z;
    let b = &sim.boundary;
    let (mut rim, mut below) = (0, 0);
    for k in 0..b.pos.len() {
        let z = b.pos[k].z as f64;
        if (z - top).abs() < 1e-6 {
            rim += 1;
            assert!(matches!(b.site[k], WallSite::Edge(0 | 1) | WallSite::Vertex), "rim particle {k}: {:?}", b.site[k]);
        } else if z < top - 0.5 * scene.solver.spacing && matches!(b.site[k], WallSite::Face) {
            below += 1;
        }
    }
    assert!(rim > 100 && below > 1000, "{rim} rim particles, {below} face particles below it");
    // A rim particle of the wall at x = 0 (normal +x), a fluid particle 1 µm inside the wall's
    // plane and 4 mm above the rim: 4 mm from the wall, pushed up and in, not sideways at q ~ 0.
    let (d, along, push) = WallSite::Edge(1)
        .wall_distances(&Vector3::new(1e-6, 0.002, 0.004), &narrow(&Vector3::new(1.0, 0.0, 0.0)))
        .expect("in front of the wall");
    assert!((d - 0.004).abs() < 1e-6 && (along - 0.002).abs() < 1e-12 && push.z > 0.99, "{d} {along} {push}");
}

#[test]
fn dynamic_wall_densities_change_by_eq_3_summed_over_every_fluid_neighbour() {
    // Water against the floor and four walls, stirred with random velocities so that every
    // term is non-zero; after a step each wall particle's dρ/dt, which the solver takes from
    // the fluid side's wall pass, must be eq. (3) summed over every fluid particle in reach:
    // m Σ_a (v_k − v_a)·(r_k − r_a) ∇W/r, at the state the step evaluated (predicted fluid).
    let (_, mut sim) = simulation(&still_tank(0.06), &["dp=12mm"]);
    let mut rnd = uniform(0x2545f4914f6cdd1d);
    for v in sim.fluid.vel.iter_mut() {
        *v = narrow(&(Vector3::new(rnd(), rnd(), rnd()) * 0.2));
    }
    sim.step().expect("stable");
    let (b, f, m) = (&sim.boundary, &sim.fluid, sim.physics.mass);
    let kernel = &sim.physics.kernel;
    let radius2 = kernel.radius().powi(2);
    let (mut touched, mut largest) = (0, 0.0f64);
    for k in 0..b.len() {
        let (rk, vk) = (widen(&b.pos[k]), widen(&b.velocity(k)));
        let (mut sum, mut scale) = (0.0, 0.0);
        for a in 0..f.len() {
            let r = rk - widen(&f.pos_pred[a]);
            if r.norm_squared() < radius2 {
                let term = m * (vk - widen(&f.vel_pred[a])).dot(&r) * kernel.grad_over_r(r.norm());
                sum += term;
                scale += term.abs();
            }
        }
        let got = b.drho[k] as f64;
        // Stored as f32: a few parts in 10⁷ of the terms' magnitudes.
        assert!((got - sum).abs() <= 1e-6 * scale + 1e-12, "wall particle {k}: dρ/dt {got} against {sum}");
        touched += (scale > 0.0) as usize;
        largest = largest.max(sum.abs());
    }
    // The floor and the walls' lower fifth (3 layers of a closed 0.25 m tank, 6 cm of water).
    assert!(touched > b.len() / 6, "{touched} of {} wall particles have fluid in reach", b.len());
    assert!(largest > 1.0, "the stirred water changes the wall densities: largest |dρ/dt| {largest}");
}

#[test]
fn the_memory_estimate_check_prints_is_the_size_of_the_solvers_own_arrays() {
    // Issue 15, item 8: the per-particle figures come from the state's field types, and match
    // what a started simulation holds, for each wall model, with and without a moving gate and
    // the stored pressure.
    use sphwave::solver::{BoundaryState, FluidState};
    let text = std::fs::read_to_string("scenarios/spheric_test1.wave")
        .unwrap()
        .replace("\"../data/spheric-test1\"", "\"data/spheric-test1\"");
    for sets in
        [vec!["dp=40mm"], vec!["dp=40mm", "boundary=dynamic"], vec!["dp=40mm", "boundary=dynamic", "gate_time=0.1s"]]
    {
        let search = PluginSearch::from_env();
        let (scene, layout) = common::scenes::scene_of(&text, &sets, &search);
        let (_, sim) = simulation_with(&text, &sets, &search);
        let walls_move = sets.iter().any(|s| s.starts_with("gate_time"));
        assert_eq!(
            sim.fluid.heap_bytes(),
            sim.fluid.len() * FluidState::bytes_per_particle(scene.reads_fluid_pressure()),
            "{sets:?}"
        );
        assert_eq!(
            sim.boundary.heap_bytes(),
            sim.boundary.len() * BoundaryState::bytes_per_particle(layout.joins_sums, walls_move),
            "{sets:?}"
        );
    }
    // The f32 storage (positions and densities at the start of a step in f64): 100 bytes a
    // fluid particle with its pressure, not the 160 of an all-f64 plan the old figure assumed.
    let per_fluid = FluidState::bytes_per_particle(true);
    assert!(per_fluid == 100 || cfg!(feature = "f64-fields"), "{per_fluid} B");
}

#[test]
fn every_fluid_particle_is_kept_once_through_the_cell_sorts_of_a_dam_break() {
    // Issue 15, item 9: the check that replaced `fluid_mass() == mass0` (m times the count,
    // true by construction). 300 steps of Test 1 at 30 mm re-sort the water every step while
    // the column collapses; the SPH volume Σ m/ρ stays within the weak compressibility.
    use common::hydrostatic::{assert_every_particle_kept_once, water_volume};
    let text = std::fs::read_to_string("scenarios/spheric_test1.wave")
        .unwrap()
        .replace("\"../data/spheric-test1\"", "\"data/spheric-test1\"");
    let (_, mut sim) = simulation(&text, &["dp=30mm"]);
    let (n0, volume0) = (sim.fluid.len(), water_volume(&sim));
    for _ in 0..300 {
        sim.step().unwrap();
    }
    assert_every_particle_kept_once(&sim, n0);
    let drift = water_volume(&sim) / volume0 - 1.0;
    assert!(drift.abs() < 0.02, "the volume Σ m/ρ drifted by {:.3} %", 100.0 * drift);
    // And the check can fail: one particle written over another is caught.
    sim.fluid.id[1] = sim.fluid.id[0];
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| assert_every_particle_kept_once(&sim, n0)));
    assert!(caught.is_err());
}

#[test]
fn wendland_c2_integrates_to_one_in_3d_and_2d_and_its_gradient_is_dw_dr() {
    let h = 0.013;
    for dim in [3u32, 2] {
        let k = WendlandC2::new(h, dim);
        let total = integral_of(|r| k.w(r), k.radius(), dim);
        assert!((total - 1.0).abs() < 1e-6, "dimension {dim}: ∫W = {total}");
        // grad_over_r is (dW/dr)/r: against a central difference of W, across the support.
        for q in [0.1, 0.5, 1.0, 1.5, 1.9] {
            let (r, e) = (q * h, 1e-7 * h);
            let dw_dr = (k.w(r + e) - k.w(r - e)) / (2.0 * e);
            let g = k.grad_over_r(r) * r;
            assert!((g - dw_dr).abs() <= 1e-6 * dw_dr.abs().max(1.0), "q = {q}: {g} against {dw_dr}");
        }
        let beyond = 2.0 * h * (1.0 + 1e-12);
        assert_eq!((k.w(beyond), k.grad_over_r(beyond)), (0.0, 0.0));
        assert!(k.w(2.0 * h) < 1e-40, "W(2h) = {}", k.w(2.0 * h));
        assert!(k.grad_over_r(0.0).is_finite() && k.grad_over_r(0.0) < 0.0);
    }
}

#[test]
fn wendland_sums_on_a_lattice_reproduce_one_and_the_identity_gradient() {
    // The seed's h = 1.3 dp, and 2 dp (about DualSPHysics's h = 1.2 √3 dp for Wendland in 3D).
    for (ratio, tolerance) in [(1.3, 0.03), (2.0, 0.01)] {
        let dp = 0.01;
        let k = WendlandC2::new(ratio * dp, 3);
        let (mut sum, mut grad, mut moment) = (0.0, Vector3::zeros(), nalgebra::Matrix3::zeros());
        let reach = 5;
        for i in -reach..=reach {
            for j in -reach..=reach {
                for l in -reach..=reach {
                    let rb = Vector3::new(i as f64, j as f64, l as f64) * dp;
                    let rab = -rb;
                    let v = dp * dp * dp;
                    sum += v * k.w(rab.norm());
                    let g = rab * k.grad_over_r(rab.norm());
                    grad += g * v;
                    moment += rb * g.transpose() * v;
                }
            }
        }
        eprintln!("h = {ratio} dp: Σ V W = {sum:.5}, Σ V r ⊗ ∇W diagonal {:.5}", moment[(0, 0)]);
        assert!((sum - 1.0).abs() < tolerance, "h = {ratio} dp: Σ V W = {sum}");
        assert!(grad.norm() < 1e-9, "Σ V ∇W = {grad}");
        let identity_error = (moment - nalgebra::Matrix3::identity()).abs().max();
        assert!(identity_error < tolerance, "h = {ratio} dp: Σ V r ⊗ ∇W = {moment}");
    }
}

#[test]
fn still_tank_reaches_hydrostatic_pressure_with_the_wendland_kernel() {
    let depth = 0.12;
    let points = HydrostaticPoints { column: Vector3::new(0.1, 0.05, 0.0), depth };
    // With about DualSPHysics's smoothing for this kernel (h = 1.2 √3 dp ≈ 2 dp): at the
    // seed's 1.3 dp its too few neighbours leave the tank never settling (|v|rms grows from
    // 1.4 to 19 mm/s over the test, measured).
    let text = still_tank(depth)
        .replace("solver { spacing = $dp", "solver { kernel = wendland  smoothing = 2 x spacing  spacing = $dp");
    assert!(text.contains("kernel = wendland"), "{text}");
    hydrostatic_balance(&text, "dynamic", points);
}
