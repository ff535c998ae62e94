//! Plugins written in C against the generated headers, compiled by the test with the system C
//! compiler and loaded by the host like the Rust ones: a wall-state model of the mDBC family
//! and an equation of state against ABI version 2, and a pair-force boundary model against the
//! frozen version-1 header, which the host adapts.

mod common;

use sphwave::plugin::{available, BoundaryPlugin, EosPlugin, PluginErrorKind, PluginSearch, Role};
use sphwave::scene::{BoundaryLayout, PluginChoice, PluginSetting, PluginValue};
use sphwave::solver::GhostSamples;

use common::plugin_env::{env, CS, DP, H, RHO0};

fn choice(name: &str, settings: &[(&str, f64)]) -> PluginChoice {
    PluginChoice {
        name: name.into(),
        settings: settings
            .iter()
            .map(|(k, v)| PluginSetting { key: k.to_string(), value: PluginValue::Number(*v) })
            .collect(),
    }
}

fn search() -> PluginSearch {
    PluginSearch::with_dirs(vec![common::build_c_plugins()])
}

#[test]
fn c_plugins_are_found_by_their_file_names() {
    assert_eq!(available(&search(), Role::Boundary), ["legacy_spring", "shepard"]);
    assert_eq!(available(&search(), Role::Eos), ["offset_linear"]);
}

#[test]
fn a_c_wall_state_model_takes_the_shepard_density_at_least_rho0() {
    let shepard = BoundaryPlugin::load(&search(), &choice("shepard", &[]), &env()).unwrap();
    assert_eq!(shepard.abi_version(), 2);
    assert_eq!(shepard.layout(), BoundaryLayout { layers: 3, first_layer_depth: 0.5, joins_sums: true });
    let t = shepard.traits();
    assert!(t.joins_sums && t.ghost_state && !t.pair_forces, "{t:?}");

    // Wet above ρ0, wet below ρ0 (clamped), dry (ρ0 whatever the Shepard array holds).
    let shepard_density = [1000.9, 999.2, f64::NAN];
    let kernel_sum = [0.98, 0.5, 0.0];
    let corrected = [2000.0; 3]; // ignored by the zeroth-order model
    let scalars = [0.5; 3];
    let vectors = [[0.0, 0.0, -0.015]; 3];
    let ghosts = GhostSamples {
        shepard_density: &shepard_density,
        corrected_density: &corrected,
        density_gradient: &vectors,
        kernel_sum: &kernel_sum,
        determinant: &scalars,
        wall_offset: &vectors,
        ghost_position: &vectors,
        normal: &vectors,
        wall_velocity: &vectors,
    };
    let mut density = [f64::NAN; 3];
    shepard.wall_density(&ghosts, &mut density).unwrap();
    assert_eq!(density, [1000.9, RHO0, RHO0]);
    let err = BoundaryPlugin::load(&search(), &choice("shepard", &[("layers", 2.0)]), &env()).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::BadSettings);
}

#[test]
fn a_c_equation_of_state_reads_its_setting_and_the_environment() {
    let eos = EosPlugin::load(&search(), &choice("offset_linear", &[("background", 250.0)]), &env()).unwrap();
    let mut pressure = [f64::NAN; 3];
    eos.pressure(&[999.0, 1000.0, 1002.0], &mut pressure).unwrap();
    let c2 = CS * CS;
    assert_eq!(pressure, [-c2 + 250.0, 250.0, 2.0 * c2 + 250.0]);
    let err = EosPlugin::load(&search(), &choice("offset_linear", &[("backgroud", 1.0)]), &env()).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::BadSettings);
    assert!(err.message.contains("allowed keys: background"), "{err}");
}

#[test]
fn a_version_1_plugin_still_loads_and_computes() {
    let spring = BoundaryPlugin::load(&search(), &choice("legacy_spring", &[("stiffness", 2.0)]), &env()).unwrap();
    assert_eq!(spring.abi_version(), 1);
    assert_eq!(spring.layout(), BoundaryLayout { layers: 1, first_layer_depth: 0.5, joins_sums: false });
    let t = spring.traits();
    assert!(!t.joins_sums && t.pair_forces && !t.ghost_state, "{t:?}");
    assert_eq!(t.force_range, 1.0);

    // a = 2 c² / h (1 − q) within q < 1 and |x| < Δp.
    let perpendicular = [0.0, 0.5 * H, 0.75 * H, 1.5 * H, 0.5 * H];
    let tangential = [0.0, 0.0, 0.5 * DP, 0.0, 2.0 * DP];
    let mut accel = [f64::NAN; 5];
    spring.wall_acceleration(&perpendicular, &tangential, &mut accel).unwrap();
    let scale = 2.0 * CS * CS / H;
    let expected = [scale, 0.5 * scale, 0.25 * scale, 0.0, 0.0];
    for (a, e) in accel.iter().zip(expected) {
        assert!((a - e).abs() <= 1e-12 * scale, "{accel:?} vs {expected:?}");
    }
    // A version-1 boundary model has no ghost state.
    let err = spring.wall_density(&empty_ghosts(), &mut []).unwrap_err();
    assert!(err.message.contains("sets no wall density"), "{err}");
    // Its declared keys and its `create` both see the settings.
    let err = BoundaryPlugin::load(&search(), &choice("legacy_spring", &[("stifness", 1.0)]), &env()).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::BadSettings);
    assert!(err.message.contains("allowed keys: stiffness"), "{err}");
}

fn empty_ghosts() -> GhostSamples<'static> {
    GhostSamples {
        shepard_density: &[],
        corrected_density: &[],
        density_gradient: &[],
        kernel_sum: &[],
        determinant: &[],
        wall_offset: &[],
        ghost_position: &[],
        normal: &[],
        wall_velocity: &[],
    }
}
