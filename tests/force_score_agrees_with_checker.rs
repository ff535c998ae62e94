//! sphwave's own SPHERIC Test 1 force score equals the independent checker's
//! (`../shared/checks/test1_force.py`) on a recorded run, figure for figure, with the arrivals
//! lined up and with no shift. The checker is run with `python3` (standard library only); the
//! test fails, saying so, where there is none.

use std::path::Path;
use std::process::Command;

use serde_json::Value;
use sphwave::output::plots::Experiment;
use sphwave::validation::force_score::{score, ForceFigures, ForceScore, Samples, Shift};

const RECORDED: &str = "tests/data/test1_30mm_column_force.csv";
const CHECKER: &str = "../shared/checks/test1_force.py";

fn recorded() -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(RECORDED)).expect("recorded run");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,fx"));
    lines
        .map(|l| {
            let (t, fx) = l.split_once(',').expect("t,fx");
            (t.parse::<f64>().expect("t"), fx.parse::<f64>().expect("fx"))
        })
        .unzip()
}

fn checker(shift: &str) -> Value {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let script = root.join(CHECKER);
    assert!(script.is_file(), "the independent checker is at {}", script.display());
    let out = Command::new("python3")
        .arg(&script)
        .arg(root.join(RECORDED))
        .args(["--json", "--shift", shift])
        .output()
        .expect("python3 runs (the checker needs it)");
    assert!(out.status.success(), "checker failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("the checker's JSON")
}

fn ours(shift: Shift) -> ForceScore {
    let (t, fx) = recorded();
    let experiment = Experiment::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/spheric-test1")).unwrap();
    let force = experiment.force.expect("measured force");
    score(Samples { t: &t, v: &fx }, Samples { t: &force.t, v: &force.v }, shift)
}

/// Equal to 1e-9 of the value's size (the checker sums in the same order, in double precision).
fn assert_same(what: &str, ours: f64, theirs: &Value) {
    let theirs = theirs.as_f64().unwrap_or_else(|| panic!("{what}: the checker gave {theirs}"));
    assert!((ours - theirs).abs() <= 1e-9 * theirs.abs().max(1.0), "{what}: sphwave {ours}, checker {theirs}");
}

fn assert_figures(side: &str, ours: &ForceFigures, theirs: &Value) {
    assert_same(&format!("{side} arrival"), ours.arrival_s.expect("arrives"), &theirs["arrival_s"]);
    assert_same(&format!("{side} peak"), ours.peak_n, &theirs["peak_N"]);
    assert_same(&format!("{side} peak time"), ours.peak_t_s, &theirs["peak_t_s"]);
    assert_same(&format!("{side} plateau"), ours.plateau_n, &theirs["plateau_N"]);
    assert_same(&format!("{side} trough"), ours.trough_n, &theirs["trough_N"]);
    for (value, key) in ours.impulse_ns.iter().zip(["impulse_0.6_Ns", "impulse_1.2_Ns", "impulse_2.0_Ns"]) {
        assert_same(&format!("{side} {key}"), *value, &theirs[key]);
    }
}

fn assert_agree(ours: &ForceScore, theirs: &Value) {
    assert_same("shift", ours.shift_s, &theirs["shift_s"]);
    assert_figures("simulation", &ours.sim, &theirs["sim"]);
    assert_figures("experiment", &ours.exp, &theirs["exp"]);
    assert_same("nrmse", ours.nrmse, &theirs["nrmse"]);
    assert_same("peak error", ours.relative_error(|f| f.peak_n), &theirs["err_peak_N"]);
    assert_same("impulse error at 1.2 s", ours.relative_error(|f| f.impulse_ns[1]), &theirs["err_impulse_1.2_Ns"]);
}

#[test]
fn the_score_with_arrivals_lined_up_is_the_checkers() {
    let s = ours(Shift::AlignArrivals);
    assert!(s.shift_s.abs() > 0.01, "the recorded run arrives early, so the shift is exercised: {}", s.shift_s);
    assert_agree(&s, &checker("auto"));
}

#[test]
fn the_unshifted_score_is_the_checkers() {
    assert_agree(&ours(Shift::Seconds(0.0)), &checker("0"));
}
