//! Issue 18's wave maker: `motion = wave { height period depth }` moves a piston by the stroke
//! linear wavemaker theory gives (Biesel), computed here independently (the dispersion relation
//! by bisection); the checks that guard it; and `sphwave waves`, which scores a flume run's
//! gauges against the theory, reading the run folder alone.

mod common;

use common::scenes::scene_of;
use common::sphwave;
use sphwave::frontend::check_scenario;
use sphwave::plugin::{HostCatalog, PluginSearch};
use sphwave::scene::{BuildOptions, DisplacementLaw, Scene};
use std::f64::consts::PI;

fn flume_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/piston_flume_2d.wave")).unwrap()
}

fn paddle_displacement(scene: &Scene, t: f64) -> f64 {
    let paddle = scene.bodies.iter().find(|b| b.name == "paddle").unwrap();
    let motion = paddle.motion.as_ref().unwrap();
    assert!(matches!(motion.law, DisplacementLaw::Wave(_)), "{:?}", motion.law);
    motion.at(t).place(&sphwave::math::Vec3::zeros()).x
}

/// k of w^2 = g k tanh(k d) by bisection, and Biesel's piston H / S from it.
fn biesel_stroke(height: f64, period: f64, depth: f64) -> f64 {
    let w = 2.0 * PI / period;
    let (mut lo, mut hi) = (1e-6, 1e3);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if 9.81 * mid * (mid * depth).tanh() > w * w {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let kd2 = 2.0 * lo * depth;
    height / (2.0 * (kd2.cosh() - 1.0) / (kd2.sinh() + kd2))
}

#[test]
fn the_piston_moves_by_half_the_biesel_stroke_after_its_ramp() {
    let (scene, _) = scene_of(&flume_text(), &[], &PluginSearch::from_env());
    let stroke = biesel_stroke(0.04, 1.2, 0.5);
    assert!((stroke - 0.02823).abs() < 1e-4, "S = {stroke}");
    for t in [2.3, 3.1, 4.75, 9.0] {
        // After the 2 s ramp: (S / 2) sin(2 pi t / T).
        let expected = 0.5 * stroke * (2.0 * PI * t / 1.2).sin();
        assert!((paddle_displacement(&scene, t) - expected).abs() < 1e-12, "t = {t}");
    }
    assert_eq!(paddle_displacement(&scene, 0.0), 0.0);
    // A change of height is a change of stroke in proportion (linear theory).
    let (higher, _) = scene_of(&flume_text(), &["height=6cm"], &PluginSearch::from_env());
    let ratio = paddle_displacement(&higher, 3.1) / paddle_displacement(&scene, 3.1);
    assert!((ratio - 1.5).abs() < 1e-12, "{ratio}");
}

fn warnings_and_errors(text: &str) -> (Vec<String>, Vec<(String, Vec<String>)>) {
    let catalog = HostCatalog { search: PluginSearch::from_env() };
    let checked = check_scenario("f.wave", text.as_bytes(), &BuildOptions::default(), &catalog);
    let warnings = checked
        .diagnostics
        .iter()
        .filter(|d| d.severity == sphwave::scenario::Severity::Warning)
        .map(|d| d.message.clone())
        .collect();
    let errors = checked
        .diagnostics
        .iter()
        .filter(|d| d.severity == sphwave::scenario::Severity::Error)
        .map(|d| (d.message.clone(), d.hints.clone()))
        .collect();
    (warnings, errors)
}

#[test]
fn a_wave_maker_that_cannot_make_its_wave_is_warned_of_or_refused() {
    let text = flume_text();
    let (warnings, errors) = warnings_and_errors(&text);
    assert!(errors.is_empty(), "{errors:?}");
    assert!(warnings.iter().any(|w| w.contains("2.0 spacings high")), "{warnings:?}");
    assert!(!warnings.iter().any(|w| w.contains("deep") || w.contains("H / L")), "{warnings:?}");
    // The depth written is not the water's.
    let (warnings, _) = warnings_and_errors(&text.replace("depth = 0.5 m", "depth = 0.6 m"));
    assert!(warnings.iter().any(|w| w.contains("0.6000 m") && w.contains("0.5000 m deep")), "{warnings:?}");
    // 30 cm waves of 1.2 s break at the paddle (H / L = 0.146 > 0.142 tanh kd = 0.13).
    let (warnings, _) = warnings_and_errors(&text.replace("param height = 4 cm", "param height = 30 cm"));
    assert!(warnings.iter().any(|w| w.contains("breaking limit")), "{warnings:?}");
    // 8 cm: steep for first-order generation, not breaking.
    let (warnings, _) = warnings_and_errors(&text.replace("param height = 4 cm", "param height = 8 cm"));
    assert!(warnings.iter().any(|w| w.contains("first-order")) && !warnings.iter().any(|w| w.contains("breaking")));
    // Without its depth: an error whose hint writes one.
    let (_, errors) = warnings_and_errors(&text.replace("depth = 0.5 m  ", ""));
    assert!(
        errors.iter().any(|(m, h)| m.contains("depth") && h.iter().any(|h| h.contains("depth = 0.5 m"))),
        "{errors:?}"
    );
}

#[test]
fn sphwave_waves_scores_a_flume_run_from_its_folder() {
    let out = std::env::temp_dir().join(format!("sphwave-waves-{}", std::process::id()));
    let out_s = out.to_str().unwrap();
    // 40 mm, to 3.5 s: the waves are one spacing high, so only the plumbing is judged here
    // (the scene rebuilt with the run's --set, the windows of the theory, the record's end);
    // the heights against theory are docs/validation/wave-flume.md's. The dynamic wall: at
    // 40 mm mDBC lets a particle through the floor under the moving paddle at 0.5 s (the run
    // stops at 0.9 s), where at the scenario's 20 mm it holds for 10 s.
    let run = sphwave(&[
        "run",
        "scenarios/piston_flume_2d.wave",
        "--set",
        "dp=40mm",
        "--set",
        "period=1s",
        "--set",
        "boundary=dynamic",
        "--until",
        "3.5s",
        "--out",
        out_s,
        "--force",
    ]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let scored = sphwave(&["waves", out_s]);
    let text = String::from_utf8_lossy(&scored.stdout).to_string();
    assert!(scored.status.success(), "{text}{}", String::from_utf8_lossy(&scored.stderr));
    // T = 1 s from the manifest's --set, not the scenario's 1.2 s.
    assert!(text.contains("T = 1 s in d = 0.5 m"), "{text}");
    assert!(text.contains("recorded   to 3.500 s"), "{text}");
    for gauge in ["wg1", "wg2", "wg3"] {
        assert!(text.lines().any(|l| l.starts_with(gauge)), "{text}");
    }
    // The run ends before the reflection: not measured, and said so.
    assert!(text.contains("reflection not measured"), "{text}");
    let not_a_flume = sphwave(&["waves", "scenarios"]);
    assert_eq!(not_a_flume.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&not_a_flume.stderr).contains("not a run folder"));
    std::fs::remove_dir_all(&out).ok();
}
