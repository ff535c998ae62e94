//! A plugin written outside the workspace, against the API crate alone, builds with cargo and is
//! loaded and called by the host like the built-in ones.

mod common;

use common::plugin_env::env;
use sphwave::plugin::{available, EosPlugin, PluginErrorKind, PluginSearch, Role};
use sphwave::scene::{PluginChoice, PluginSetting, PluginValue};

fn stiffened(settings: &[(&str, f64)]) -> PluginChoice {
    PluginChoice {
        name: "stiffened".into(),
        settings: settings
            .iter()
            .map(|(k, v)| PluginSetting { key: k.to_string(), value: PluginValue::Number(*v) })
            .collect(),
    }
}

#[test]
fn out_of_tree_eos_builds_loads_and_follows_its_formula() {
    let dir = common::build_out_of_tree_plugin();
    let search = PluginSearch::with_dirs(vec![dir]);
    assert_eq!(available(&search, Role::Eos), ["stiffened"]);

    let eos = EosPlugin::load(&search, &stiffened(&[("gamma", 7.0), ("background", 1.0e4)]), &env()).unwrap();
    assert_eq!(eos.name(), "stiffened");
    let density: Vec<f64> = (0..=40).map(|i| 990.0 + 0.5 * f64::from(i)).collect();
    let mut pressure = vec![0.0; density.len()];
    eos.pressure(&density, &mut pressure).unwrap();
    let b = 1000.0 * 24.26_f64.powi(2) / 7.0;
    for (&rho, &p) in density.iter().zip(&pressure) {
        let expected = b * ((rho / 1000.0_f64).powi(7) - 1.0) + 1.0e4;
        assert!((p - expected).abs() <= 1e-9 * b, "ρ = {rho}: {p} vs {expected}");
    }
    assert_eq!(pressure[20], 1.0e4, "P(ρ0) is the background pressure");
}

#[test]
fn out_of_tree_eos_refuses_unknown_settings_with_its_keys() {
    let search = PluginSearch::with_dirs(vec![common::build_out_of_tree_plugin()]);
    let err = EosPlugin::load(&search, &stiffened(&[("backgroud", 1.0)]), &env()).unwrap_err();
    assert_eq!(err.kind, PluginErrorKind::BadSettings);
    assert_eq!(err.plugin, "stiffened");
    assert!(err.message.contains("allowed keys: gamma, background"), "{err}");
}
