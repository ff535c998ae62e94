//! The plugin host against the built-in plugins (found next to the test binary, as built by
//! `cargo test`) and against deliberately broken ones built from `tests/bad-plugins/`.

mod common;

use sphwave::plugin::{available, BoundaryPlugin, EosPlugin, PluginError, PluginErrorKind, PluginSearch, Role};
use sphwave::scene::{BoundaryLayout, PluginChoice, PluginSetting, PluginValue};
use sphwave::solver::GhostSamples;

use common::plugin_env::{env, CS, DP, H, RHO0};

fn choice(name: &str, settings: &[(&str, PluginValue)]) -> PluginChoice {
    PluginChoice {
        name: name.into(),
        settings: settings.iter().map(|(k, v)| PluginSetting { key: k.to_string(), value: v.clone() }).collect(),
    }
}

fn n(v: f64) -> PluginValue {
    PluginValue::Number(v)
}

fn eos(name: &str, settings: &[(&str, PluginValue)]) -> Result<EosPlugin, PluginError> {
    EosPlugin::load(&PluginSearch::from_env(), &choice(name, settings), &env())
}

fn boundary(name: &str, settings: &[(&str, PluginValue)]) -> Result<BoundaryPlugin, PluginError> {
    BoundaryPlugin::load(&PluginSearch::from_env(), &choice(name, settings), &env())
}

fn bad_eos(name: &str) -> Result<EosPlugin, PluginError> {
    EosPlugin::load(&PluginSearch::with_dirs(vec![common::build_bad_plugins()]), &choice(name, &[]), &env())
}

/// Densities 990..=1010 kg/m³ in steps of 0.5 (1000 exactly at index 20).
fn densities() -> Vec<f64> {
    (0..=40).map(|i| 990.0 + 0.5 * f64::from(i)).collect()
}

#[test]
fn built_plugins_are_found_next_to_the_test_binary() {
    let search = PluginSearch::from_env();
    let eos = available(&search, Role::Eos);
    let boundary = available(&search, Role::Boundary);
    for name in ["linear", "tait"] {
        assert!(eos.contains(&name.to_string()), "{name} not in {eos:?}, searched {:?}", search.dirs());
    }
    for name in ["dynamic", "mdbc", "repulsive"] {
        assert!(boundary.contains(&name.to_string()), "{name} not in {boundary:?}, searched {:?}", search.dirs());
    }
    let exe_dir = std::env::current_exe().unwrap().parent().unwrap().to_path_buf();
    assert!(search.dirs().contains(&exe_dir));
    if exe_dir.ends_with("deps") {
        assert!(search.dirs().contains(&exe_dir.parent().unwrap().to_path_buf()), "the parent of deps/ is searched");
    }
    let tait = self::eos("tait", &[]).unwrap();
    assert!(tait.path().is_file());
}

// ---- equations of state ----

#[test]
fn tait_plugin_follows_seed_eq_7() {
    let tait = eos("tait", &[]).unwrap();
    assert_eq!(tait.name(), "tait");
    let density = densities();
    let mut pressure = vec![f64::NAN; density.len()];
    tait.pressure(&density, &mut pressure).unwrap();
    let p0 = RHO0 * CS * CS / 7.0;
    for (&rho, &p) in density.iter().zip(&pressure) {
        let expected = p0 * ((rho / RHO0).powi(7) - 1.0);
        assert!((p - expected).abs() <= 1e-9 * p0, "ρ = {rho}: {p} vs {expected}");
    }
    assert_eq!(density[20], RHO0);
    assert_eq!(pressure[20], 0.0, "no pressure at the reference density");
    // P0 = ρ0 c² / γ makes dP/dρ = c² at ρ0.
    let (mut lo, mut hi) = ([0.0], [0.0]);
    tait.pressure(&[RHO0 - 1e-3], &mut lo).unwrap();
    tait.pressure(&[RHO0 + 1e-3], &mut hi).unwrap();
    let slope = (hi[0] - lo[0]) / 2e-3;
    assert!((slope - CS * CS).abs() < 1e-6 * CS * CS, "dP/dρ = {slope}, c² = {}", CS * CS);
}

#[test]
fn tait_gamma_setting_changes_the_exponent() {
    let tait = eos("tait", &[("gamma", n(3.0))]).unwrap();
    let mut p = [0.0];
    tait.pressure(&[1010.0], &mut p).unwrap();
    let p0 = RHO0 * CS * CS / 3.0;
    let expected = p0 * (1.01_f64.powi(3) - 1.0);
    assert!((p[0] - expected).abs() <= 1e-9 * p0, "{} vs {expected}", p[0]);
}

#[test]
fn tait_refuses_unknown_keys_words_and_gamma_at_most_one() {
    let unknown = eos("tait", &[("gama", n(7.0))]).unwrap_err();
    assert_eq!((unknown.kind, unknown.plugin.as_str()), (PluginErrorKind::BadSettings, "tait"));
    assert!(unknown.message.contains("unknown setting `gama`") && unknown.message.contains("allowed keys: gamma"));
    let one = eos("tait", &[("gamma", n(1.0))]).unwrap_err();
    assert_eq!(one.kind, PluginErrorKind::BadSettings);
    assert!(one.message.contains("greater than 1, got 1"), "{one}");
    let word = eos("tait", &[("gamma", PluginValue::Word("seven".into()))]).unwrap_err();
    assert_eq!(word.kind, PluginErrorKind::BadSettings);
    assert!(word.message.contains("got the word `seven`"), "{word}");
}

#[test]
fn linear_plugin_is_c_squared_times_density_excess() {
    let linear = eos("linear", &[]).unwrap();
    let density = densities();
    let mut pressure = vec![f64::NAN; density.len()];
    linear.pressure(&density, &mut pressure).unwrap();
    for (&rho, &p) in density.iter().zip(&pressure) {
        let expected = CS * CS * (rho - RHO0);
        assert!((p - expected).abs() <= 1e-12 * CS * CS * RHO0, "ρ = {rho}: {p} vs {expected}");
    }
    assert_eq!(pressure[20], 0.0);
    assert_eq!(pressure[40], CS * CS * 10.0);
    let err = eos("linear", &[("gamma", n(7.0))]).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::BadSettings);
    assert!(err.message.contains("takes no settings"), "{err}");
}

#[test]
fn empty_batches_are_fine() {
    eos("tait", &[]).unwrap().pressure(&[], &mut []).unwrap();
    boundary("repulsive", &[]).unwrap().wall_acceleration(&[], &[], &mut []).unwrap();
}

// ---- boundary models ----

/// Seed eqs. (8)–(10) written out independently of the plugin: acceleration along n̂_k.
fn seed_repulsive(r_perp: f64, x: f64, s: f64, b: f64) -> f64 {
    let q = r_perp / H;
    let knee = s * b / (s + 2.0);
    let big_s = if q < knee {
        (knee / q).powf(s)
    } else if q < b {
        ((s + 2.0) / (2.0 * b)).powi(2) * (q - b).powi(2)
    } else {
        0.0
    };
    let big_b = if x < DP { 1.0 - x / DP } else { 0.0 };
    0.01 * CS * CS / H * big_b * big_s
}

fn repulsive_at(plugin: &BoundaryPlugin, q: &[f64], x_over_dp: &[f64]) -> Vec<f64> {
    let perp: Vec<f64> = q.iter().map(|q| q * H).collect();
    let tang: Vec<f64> = x_over_dp.iter().map(|x| x * DP).collect();
    let mut accel = vec![f64::NAN; q.len()];
    plugin.wall_acceleration(&perp, &tang, &mut accel).unwrap();
    accel
}

#[test]
fn repulsive_plugin_follows_seed_eqs_8_to_10() {
    let plugin = boundary("repulsive", &[]).unwrap();
    let scale = 0.01 * CS * CS / H;
    let qs = [0.05, 0.2, 0.4, 0.6, 0.79, 0.8, 0.81, 0.9, 0.99, 1.0, 1.2, 2.0];
    let xs = [0.0, 0.25, 0.5, 0.75, 1.0, 1.5];
    let (mut q_all, mut x_all) = (vec![], vec![]);
    for &q in &qs {
        for &x in &xs {
            q_all.push(q);
            x_all.push(x);
        }
    }
    let got = repulsive_at(&plugin, &q_all, &x_all);
    for ((&q, &x), &a) in q_all.iter().zip(&x_all).zip(&got) {
        let expected = seed_repulsive(q * H, x * DP, 8.0, 1.0);
        assert!((a - expected).abs() <= 1e-12 * expected.abs().max(scale), "q = {q}, x = {x} Δp: {a} vs {expected}");
    }
    // Worked values with s = 8, b = 1 (knee at q = 0.8): S(0.4) = 2^8, S(0.9) = 25 · 0.1².
    let a = repulsive_at(&plugin, &[0.4, 0.9], &[0.5, 0.0]);
    assert!((a[0] - scale * 0.5 * 256.0).abs() <= 1e-9 * scale * 128.0, "{}", a[0]);
    assert!((a[1] - scale * 0.25).abs() <= 1e-9 * scale, "{}", a[1]);
}

#[test]
fn repulsive_force_is_continuous_at_its_branch_points() {
    let plugin = boundary("repulsive", &[]).unwrap();
    let scale = 0.01 * CS * CS / H;
    let eps = 1e-12;
    // q = s b / (s+2) = 0.8: both branches give S = 1.
    let knee = repulsive_at(&plugin, &[0.8 - eps, 0.8, 0.8 + eps], &[0.0; 3]);
    for a in &knee {
        assert!((a - scale).abs() <= 1e-9 * scale, "S near the knee: {}", a / scale);
    }
    // q = b = 1: the force falls to 0.
    let edge = repulsive_at(&plugin, &[1.0 - eps, 1.0, 1.0 + eps], &[0.0; 3]);
    assert!(edge[0] > 0.0 && edge[0] <= 1e-9 * scale, "{}", edge[0]);
    assert_eq!(&edge[1..], &[0.0, 0.0]);
}

#[test]
fn repulsive_tangential_weight_and_range() {
    let plugin = boundary("repulsive", &[]).unwrap();
    let scale = 0.01 * CS * CS / H;
    // B(0) = 1, B(Δp/2) = 1/2, B(Δp) = 0, beyond Δp 0; at q = 0.8 where S = 1.
    let a = repulsive_at(&plugin, &[0.8; 4], &[0.0, 0.5, 1.0, 3.0]);
    assert!((a[0] - scale).abs() <= 1e-12 * scale && (a[1] - 0.5 * scale).abs() <= 1e-12 * scale, "{a:?}");
    assert_eq!(&a[2..], &[0.0, 0.0]);
    // S = 0 for q ≥ b.
    assert_eq!(repulsive_at(&plugin, &[1.0, 1.5, 10.0], &[0.0; 3]), [0.0; 3]);
    // q → 0 is capped, finite and the largest value.
    let near = repulsive_at(&plugin, &[0.0, 1e-9, 0.05], &[0.0; 3]);
    assert!(near.iter().all(|a| a.is_finite()));
    assert_eq!(near[0], near[1]);
    assert!((near[0] - scale * 1e24).abs() <= 1e-9 * scale * 1e24, "cap at q = 1e-3 · 0.8: {}", near[0]);
    assert!(near[0] > near[2]);
}

#[test]
fn repulsive_layout_and_settings() {
    let plugin = boundary("repulsive", &[]).unwrap();
    assert_eq!(plugin.layout(), BoundaryLayout { layers: 1, first_layer_depth: 0.5, joins_sums: false });
    let t = plugin.traits();
    assert!(!t.joins_sums && t.pair_forces && !t.ghost_state);
    assert_eq!(t.force_range, 1.0);

    let wide = boundary("repulsive", &[("s", n(4.0)), ("b", n(1.5))]).unwrap();
    assert_eq!(wide.traits().force_range, 1.5);
    let a = repulsive_at(&wide, &[0.5, 1.2, 1.5], &[0.0; 3]);
    for (q, a) in [0.5, 1.2, 1.5].iter().zip(&a) {
        let expected = seed_repulsive(q * H, 0.0, 4.0, 1.5);
        assert!((a - expected).abs() <= 1e-12 * expected.max(1.0), "q = {q}: {a} vs {expected}");
    }
    assert!(a[1] > 0.0 && a[2] == 0.0);

    let err = boundary("repulsive", &[("c", n(1.0))]).unwrap_err();
    assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::BadSettings, "repulsive"));
    assert!(err.message.contains("allowed keys: s, b"), "{err}");
}

#[test]
fn dynamic_plugin_layers_from_its_setting() {
    let two = boundary("dynamic", &[]).unwrap();
    assert_eq!(two.layout(), BoundaryLayout { layers: 2, first_layer_depth: 0.5, joins_sums: true });
    let t = two.traits();
    assert!(t.joins_sums && !t.pair_forces && !t.ghost_state);
    assert_eq!(t.force_range, 0.0);
    assert_eq!(two.abi_version(), sphwave_plugin_api::ABI_VERSION);
    let three = boundary("dynamic", &[("layers", n(3.0))]).unwrap();
    assert_eq!(three.layout().layers, 3);
    let err = two.wall_acceleration(&[0.0], &[0.0], &mut [0.0]).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::Failed);
}

#[test]
fn dynamic_plugin_refuses_bad_layers_naming_itself_and_its_keys() {
    for (key, value, says) in [
        ("layers", 2.5, "whole number from 1 to 8, got 2.5"),
        ("layers", 0.0, "whole number from 1 to 8, got 0"),
        ("layers", 9.0, "got 9"),
        ("layer", 2.0, "unknown setting `layer`"),
    ] {
        let err = boundary("dynamic", &[(key, n(value))]).unwrap_err();
        assert_eq!(err.kind, PluginErrorKind::BadSettings, "{key} = {value}: {err}");
        assert_eq!(err.plugin, "dynamic");
        assert!(err.message.contains(says), "{key} = {value}: {err}");
        assert!(err.message.contains("allowed keys: layers"), "{key} = {value}: {err}");
        assert!(err.to_string().contains("plugin `dynamic`: bad settings"), "{err}");
    }
}

/// Ghost samples of three boundary particles under still water (ρ0 = 1000 kg/m³): wet and well
/// conditioned, wet with a near-singular correction matrix, and dry.
struct Ghosts {
    shepard: [f64; 3],
    corrected: [f64; 3],
    gradient: [[f64; 3]; 3],
    kernel_sum: [f64; 3],
    determinant: [f64; 3],
    offset: [[f64; 3]; 3],
    zero: [[f64; 3]; 3],
}

fn still_water_ghosts() -> Ghosts {
    Ghosts {
        shepard: [1000.9, 1000.4, f64::NAN],
        corrected: [1001.0, 1000.5, f64::NAN],
        gradient: [[0.0, 0.0, -0.7], [0.0, 0.0, -0.7], [0.0; 3]],
        kernel_sum: [0.98, 0.4, 0.0],
        determinant: [0.5, 1e-4, 0.0],
        offset: [[0.0, 0.0, -0.015]; 3],
        zero: [[0.0; 3]; 3],
    }
}

impl Ghosts {
    fn samples(&self) -> GhostSamples<'_> {
        GhostSamples {
            shepard_density: &self.shepard,
            corrected_density: &self.corrected,
            density_gradient: &self.gradient,
            kernel_sum: &self.kernel_sum,
            determinant: &self.determinant,
            wall_offset: &self.offset,
            ghost_position: &self.zero,
            normal: &self.zero,
            wall_velocity: &self.zero,
        }
    }
}

#[test]
fn mdbc_plugin_extrapolates_wall_densities_from_its_ghost_nodes() {
    let mdbc = boundary("mdbc", &[]).unwrap();
    assert_eq!(mdbc.layout(), BoundaryLayout { layers: 3, first_layer_depth: 0.5, joins_sums: true });
    let t = mdbc.traits();
    assert!(t.joins_sums && t.ghost_state && !t.pair_forces, "{t:?}");
    let ghosts = still_water_ghosts();
    let mut density = [f64::NAN; 3];
    mdbc.wall_density(&ghosts.samples(), &mut density).unwrap();
    // 1001 + (−0.015)(−0.7); the Shepard density continued 1.5 cm down by ρ g Δz / c² (the
    // environment's gravity, 9.81 m/s² down z); ρ0 for the dry ghost.
    assert!((density[0] - 1001.0105).abs() < 1e-12, "{density:?}");
    let continued = 1000.4 * (1.0 + 9.81 * 0.015 / (CS * CS));
    assert!((density[1] - continued).abs() < 1e-9, "{density:?}");
    assert_eq!(density[2], RHO0);
    // Through the solver's trait too.
    use sphwave::solver::WallModel;
    assert!(WallModel::traits(&mdbc).ghost_state);
    let mut again = [0.0; 3];
    WallModel::wall_density(&mdbc, &ghosts.samples(), &mut again).unwrap();
    assert_eq!(again, density);
    // A model without ghost state refuses the call.
    let err = boundary("dynamic", &[]).unwrap().wall_density(&ghosts.samples(), &mut again).unwrap_err();
    assert!(err.message.contains("sets no wall density"), "{err}");
}

#[test]
fn mdbc_settings_move_the_clamp_and_the_determinant_limit() {
    let ghosts = still_water_ghosts();
    let mut density = [0.0; 3];
    // The second ghost extrapolates once the limit is below its determinant.
    let loose = boundary("mdbc", &[("determinant_limit", n(1e-5))]).unwrap();
    loose.wall_density(&ghosts.samples(), &mut density).unwrap();
    assert!((density[1] - 1000.5105).abs() < 1e-12, "{density:?}");
    // A still-water ghost that reads low is lifted to ρ0 by the default clamp, not with it off.
    let mut low = still_water_ghosts();
    low.shepard[1] = 999.0;
    for (minimum, expected) in [(1.0, RHO0), (0.0, 999.0)] {
        let m = boundary("mdbc", &[("minimum_density", n(minimum)), ("hydrostatic", n(0.0))]).unwrap();
        m.wall_density(&low.samples(), &mut density).unwrap();
        assert_eq!(density[1], expected, "minimum_density = {minimum}");
    }
    // `hydrostatic = 0` is English et al.'s fallback, the Shepard density alone.
    let shepard_only = boundary("mdbc", &[("hydrostatic", n(0.0))]).unwrap();
    shepard_only.wall_density(&ghosts.samples(), &mut density).unwrap();
    assert_eq!(density[1], 1000.4);
    // A wall density of zero or below is refused by the host, naming the particle.
    let mut broken = still_water_ghosts();
    broken.shepard[1] = -1.0; // clamped at 0 · ρ0, still not positive
    let unclamped = boundary("mdbc", &[("minimum_density", n(0.0)), ("hydrostatic", n(0.0))]).unwrap();
    let err = unclamped.wall_density(&broken.samples(), &mut density).unwrap_err();
    assert!(err.message.contains("wall density[1] = 0 kg/m³: a density must be positive"), "{err}");
    for (key, value, says) in [
        ("layers", 9.0, "whole number from 1 to 8"),
        ("determinant_limit", -1.0, "at least 0"),
        ("minimum_density", -0.5, "0 disables the clamp"),
        ("minimum_density", 1.5, "from 0 to 1"),
        ("hydrostatic", 0.5, "whole number from 0 to 1"),
        ("approach_mirror", 1.5, "from 0 (the wall's own velocity) to 1"),
        ("approach_mirror", -0.1, "from 0 (the wall's own velocity) to 1"),
        ("layer", 2.0, "unknown setting `layer`"),
    ] {
        let err = boundary("mdbc", &[(key, n(value))]).unwrap_err();
        assert_eq!(err.kind, PluginErrorKind::BadSettings, "{key}: {err}");
        assert!(err.message.contains(says), "{key}: {err}");
        assert!(err.message.contains("allowed keys: layers, determinant_limit, minimum_density"), "{err}");
    }
    assert_eq!(boundary("mdbc", &[("layers", n(4.0))]).unwrap().layout().layers, 4);
    // The approach mirror reaches the solver's traits through the layout (0 unless written).
    assert_eq!(boundary("mdbc", &[]).unwrap().traits().approach_mirror, 0.0);
    assert_eq!(boundary("mdbc", &[("approach_mirror", n(1.0))]).unwrap().traits().approach_mirror, 1.0);
}

// ---- discovery errors ----

#[test]
fn a_missing_plugin_lists_where_it_looked_and_what_there_is() {
    let search = PluginSearch::from_env();
    let err = EosPlugin::load(&search, &choice("nonesuch", &[]), &env()).unwrap_err();
    assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::NotFound, "nonesuch"));
    for dir in search.dirs() {
        assert!(err.message.contains(&dir.display().to_string()), "{dir:?} not in: {err}");
    }
    assert!(err.message.contains("sphwave_eos_nonesuch"), "{err}");
    assert!(err.message.contains("available: linear, tait"), "{err}");
    // An empty search path says so.
    let err = EosPlugin::load(&PluginSearch::with_dirs(vec![]), &choice("tait", &[]), &env()).unwrap_err();
    assert!(err.message.contains("no directories") && err.message.contains("available: none"), "{err}");
}

#[test]
fn plugin_names_that_are_paths_are_refused() {
    for name in ["../x", "a/b", "Tait", "/tmp/libx", "tait.so", ""] {
        let err = eos(name, &[]).unwrap_err();
        assert_eq!(err.kind, PluginErrorKind::InvalidName, "{name:?}: {err}");
        let err = boundary(name, &[]).unwrap_err();
        assert_eq!(err.kind, PluginErrorKind::InvalidName, "{name:?}: {err}");
    }
}

#[test]
fn a_plugin_of_the_other_role_is_not_found() {
    let err = boundary("tait", &[]).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::NotFound);
    assert!(err.message.contains("available: dynamic, mdbc, repulsive"), "{err}");
}

// ---- broken plugins ----

#[test]
fn bad_plugins_are_listed_from_file_names_without_loading() {
    let search = PluginSearch::with_dirs(vec![common::build_bad_plugins()]);
    assert_eq!(available(&search, Role::Eos), ["nan", "nan_later", "no_descriptor", "panics", "wrong_abi"]);
    assert!(available(&search, Role::Boundary).is_empty());
}

#[test]
fn a_wrong_abi_version_is_refused_naming_both_versions() {
    // The plugin reports 99; the host reads the current version and version 1 only.
    let err = bad_eos("wrong_abi").unwrap_err();
    assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::AbiMismatch, "wrong_abi"));
    let ours = sphwave_plugin_api::ABI_VERSION;
    assert!(err.message.contains("built for plugin ABI version 99"), "{err}");
    assert!(err.message.contains(&format!("this sphwave uses version {ours} (and still loads version 1)")), "{err}");
    assert!(err.message.contains(&format!("rebuild the plugin against sphwave-plugin-api with ABI_VERSION = {ours}")));
}

#[test]
fn a_missing_descriptor_symbol_is_reported() {
    let err = bad_eos("no_descriptor").unwrap_err();
    assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::MissingSymbol, "no_descriptor"));
    assert!(err.message.contains("does not export `sphwave_plugin_descriptor`"), "{err}");
}

#[test]
fn a_panic_inside_a_plugin_becomes_an_error_not_an_abort() {
    let plugin = bad_eos("panics").unwrap();
    for _ in 0..2 {
        let err = plugin.pressure(&[1000.0, 1001.0], &mut [0.0, 0.0]).unwrap_err();
        assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::Panicked, "panics"));
        assert!(err.message.contains("deliberate panic at index 0"), "{err}");
    }
    // The plugin still answers calls that do not panic.
    let mut p = [1.0];
    plugin.pressure(&[-1.0], &mut p).unwrap();
    assert_eq!(p, [0.0]);
}

#[test]
fn non_finite_output_is_caught_with_its_index_and_value() {
    let plugin = bad_eos("nan").unwrap();
    let mut p = [0.0; 4];
    let err = plugin.pressure(&[1000.0, 1001.0, 1002.0, 1003.0], &mut p).unwrap_err();
    assert_eq!((err.kind, err.plugin.as_str()), (PluginErrorKind::NonFiniteOutput, "nan"));
    assert!(err.message.contains("pressure[2] = NaN"), "{err}");
    assert!(err.message.contains("for density 1002"), "{err}");
    // Batches that avoid index 2 are fine.
    plugin.pressure(&[1000.0, 1001.0], &mut p[..2]).unwrap();
    assert_eq!(&p[..2], &[0.0, 1.0]);
}

// ---- threads ----

fn assert_send_sync<T: Send + Sync>() {}

#[test]
fn concurrent_pressure_calls_on_disjoint_chunks_match_the_serial_call() {
    assert_send_sync::<EosPlugin>();
    assert_send_sync::<BoundaryPlugin>();
    let tait = eos("tait", &[]).unwrap();
    let density: Vec<f64> = (0..100_000).map(|i| 990.0 + 20.0 * f64::from(i) / 100_000.0).collect();
    let mut serial = vec![0.0; density.len()];
    tait.pressure(&density, &mut serial).unwrap();

    let mut parallel = vec![f64::NAN; density.len()];
    let chunk = density.len().div_ceil(8);
    std::thread::scope(|scope| {
        for (d, p) in density.chunks(chunk).zip(parallel.chunks_mut(chunk)) {
            let tait = &tait;
            scope.spawn(move || {
                for _ in 0..20 {
                    tait.pressure(d, p).unwrap();
                }
            });
        }
    });
    assert_eq!(serial, parallel);

    let wall = boundary("repulsive", &[]).unwrap();
    let perp: Vec<f64> = (0..10_000).map(|i| f64::from(i) * 1e-4 * H).collect();
    let tang: Vec<f64> = (0..10_000).map(|i| f64::from(i % 100) * 1e-2 * DP).collect();
    let mut serial = vec![0.0; perp.len()];
    wall.wall_acceleration(&perp, &tang, &mut serial).unwrap();
    let mut parallel = vec![f64::NAN; perp.len()];
    std::thread::scope(|scope| {
        for ((r, x), a) in perp.chunks(1000).zip(tang.chunks(1000)).zip(parallel.chunks_mut(1000)) {
            let wall = &wall;
            scope.spawn(move || wall.wall_acceleration(r, x, a).unwrap());
        }
    });
    assert_eq!(serial, parallel);
}

#[test]
fn two_instances_of_one_library_keep_their_own_settings() {
    let (seven, three) = (eos("tait", &[]).unwrap(), eos("tait", &[("gamma", n(3.0))]).unwrap());
    let (mut a, mut b) = ([0.0], [0.0]);
    seven.pressure(&[1010.0], &mut a).unwrap();
    three.pressure(&[1010.0], &mut b).unwrap();
    assert!((a[0] - RHO0 * CS * CS / 7.0 * (1.01_f64.powi(7) - 1.0)).abs() < 1e-9 * RHO0 * CS * CS);
    assert!((b[0] - RHO0 * CS * CS / 3.0 * (1.01_f64.powi(3) - 1.0)).abs() < 1e-9 * RHO0 * CS * CS);
    drop(seven);
    three.pressure(&[1010.0], &mut b).unwrap();
}
