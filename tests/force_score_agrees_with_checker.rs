//! sphwave's own SPHERIC Test 1 force score (`validation::force_score`, and `sphwave score`)
//! equals the independent checker's (`test1_force.py`) on a recorded run, figure for figure,
//! with the arrivals lined up and with no shift.
//!
//! The checker lives outside the repository (`../shared/checks/`), which a user's clone does not
//! have. Its outputs on the recorded run are committed under `tests/data/checker/` with the
//! SHA-256 of the checker file they came from (`scripts/record_checker_outputs.sh` writes them),
//! and sphwave is compared with those. Where the checker is present (CI), it is also run live:
//! a checker whose file or figures differ from the committed ones fails the suite.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;
use sha2::{Digest, Sha256};
use sphwave::validation::experiment::Experiment;
use sphwave::validation::force_score::{score, ForceFigures, ForceScore, Samples, Shift};

const RECORDED: &str = "tests/data/test1_30mm_column_force.csv";
const COMMITTED: &str = "tests/data/checker";
const LIVE_CHECKER: &str = "../shared/checks/test1_force.py";
/// The checker's `--shift` argument and the committed file of its output.
const SHIFTS: [(&str, &str); 2] =
    [("auto", "test1_30mm_column_force.shift-auto.json"), ("0", "test1_30mm_column_force.shift-0.json")];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn recorded() -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(root().join(RECORDED)).expect("recorded run");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,fx"));
    lines
        .map(|l| {
            let (t, fx) = l.split_once(',').expect("t,fx");
            (t.parse::<f64>().expect("t"), fx.parse::<f64>().expect("fx"))
        })
        .unzip()
}

/// The checker's output as committed.
fn committed(file: &str) -> Value {
    let text = std::fs::read_to_string(root().join(COMMITTED).join(file)).expect("committed checker output");
    serde_json::from_str(&text).expect("the committed checker JSON")
}

fn ours(shift: Shift) -> ForceScore {
    let (t, fx) = recorded();
    let experiment = Experiment::load(&root().join("data/spheric-test1")).unwrap();
    let force = experiment.force.expect("measured force");
    score(Samples { t: &t, v: &fx }, Samples { t: &force.t, v: &force.v }, shift)
}

/// Equal to `tolerance` of the value's size.
fn assert_close(what: &str, ours: f64, theirs: &Value, tolerance: f64) {
    let theirs = theirs.as_f64().unwrap_or_else(|| panic!("{what}: the checker gave {theirs}"));
    assert!((ours - theirs).abs() <= tolerance * theirs.abs().max(1.0), "{what}: sphwave {ours}, checker {theirs}");
}

/// Equal to 1e-9 of the value's size (the checker sums in the same order, in double precision).
fn assert_same(what: &str, ours: f64, theirs: &Value) {
    assert_close(what, ours, theirs, 1e-9);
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

/// Every number of `theirs` (keys and nesting) found in `ours` within `tolerance`.
fn assert_json_agrees(what: &str, ours: &Value, theirs: &Value, tolerance: f64) {
    match theirs {
        Value::Object(map) => {
            for (key, value) in map {
                let got = ours.get(key).unwrap_or_else(|| panic!("{what}: no key `{key}` in {ours}"));
                assert_json_agrees(&format!("{what}.{key}"), got, value, tolerance);
            }
            let extra: Vec<&String> =
                ours.as_object().map_or(vec![], |o| o.keys().filter(|k| !map.contains_key(*k)).collect());
            assert!(extra.is_empty(), "{what}: keys the checker does not write: {extra:?}");
        }
        Value::Array(items) => {
            let got = ours.as_array().unwrap_or_else(|| panic!("{what}: {ours} is not a list"));
            assert_eq!(got.len(), items.len(), "{what}");
            for (i, (a, b)) in got.iter().zip(items).enumerate() {
                assert_json_agrees(&format!("{what}[{i}]"), a, b, tolerance);
            }
        }
        Value::Number(_) => assert_close(what, ours.as_f64().unwrap_or(f64::NAN), theirs, tolerance),
        other => assert_eq!(ours, other, "{what}"),
    }
}

#[test]
fn the_score_with_arrivals_lined_up_is_the_checkers() {
    let s = ours(Shift::AlignArrivals);
    assert!(s.shift_s.abs() > 0.01, "the recorded run arrives early, so the shift is exercised: {}", s.shift_s);
    assert_agree(&s, &committed(SHIFTS[0].1));
}

#[test]
fn the_unshifted_score_is_the_checkers() {
    assert_agree(&ours(Shift::Seconds(0.0)), &committed(SHIFTS[1].1));
}

#[test]
fn a_score_that_drifts_from_the_checker_is_caught() {
    // The comparison itself can fail: the checker's figures against a score with 0.1 % more
    // impulse (what a trapezoid cut one sample late would give) must be refused.
    let mut drifted = ours(Shift::AlignArrivals);
    drifted.sim.impulse_ns[1] *= 1.001;
    let theirs = committed(SHIFTS[0].1);
    let caught = std::panic::catch_unwind(|| assert_agree(&drifted, &theirs));
    assert!(caught.is_err(), "a 0.1 % drift in the impulse went unnoticed");
}

/// A run folder of Test 1 at 30 mm whose column force is the recorded history; `tag` keeps the
/// folders of tests running at once apart.
fn run_folder_with_the_recorded_force(tag: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("score-run-{tag}-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .current_dir(root())
        .args(["run", "scenarios/spheric_test1.wave", "--set", "dp=30mm", "--until", "0.02s", "--force", "--out"])
        .arg(&dir)
        .env("SPHWAVE_PROGRESS", "plain")
        .output()
        .expect("sphwave runs");
    assert!(out.status.success(), "the short run failed: {}", String::from_utf8_lossy(&out.stderr));
    std::fs::copy(root().join(RECORDED), dir.join("probes/column_force.csv")).expect("the recorded force copied in");
    dir
}

#[test]
fn sphwave_score_json_gives_the_checkers_figures() {
    let dir = run_folder_with_the_recorded_force("json");
    for (shift, file) in SHIFTS {
        // From another working directory: the run's manifest says where its experiment is.
        let out = Command::new(env!("CARGO_BIN_EXE_sphwave"))
            .current_dir(std::env::temp_dir())
            .arg("score")
            .arg(&dir)
            .args(["--json", "--shift", shift])
            .output()
            .expect("sphwave score runs");
        assert!(out.status.success(), "sphwave score failed: {}", String::from_utf8_lossy(&out.stderr));
        let ours: Value = serde_json::from_slice(&out.stdout).expect("sphwave score's JSON");
        assert_json_agrees(&format!("--shift {shift}"), &ours, &committed(file), 1e-9);
    }
    let table = Command::new(env!("CARGO_BIN_EXE_sphwave")).arg("score").arg(&dir).output().unwrap();
    let text = String::from_utf8_lossy(&table.stdout);
    for line in ["shift applied to simulation: +0.0620 s (auto)", "impulse_1.2_Ns", "nrmse (filtered force"] {
        assert!(text.contains(line), "the table lacks `{line}`:\n{text}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_live_checker_is_the_one_the_committed_outputs_came_from() {
    let script = root().join(LIVE_CHECKER);
    if !script.is_file() {
        eprintln!("no {LIVE_CHECKER} beside this clone: compared with the committed outputs only");
        return;
    }
    let hash: String = Sha256::digest(std::fs::read(&script).unwrap()).iter().map(|b| format!("{b:02x}")).collect();
    let recorded_hash = std::fs::read_to_string(root().join(COMMITTED).join("test1_force.py.sha256")).unwrap();
    assert_eq!(
        hash,
        recorded_hash.trim(),
        "{LIVE_CHECKER} is not the checker tests/data/checker/ was recorded with: check what changed, \
         then run scripts/record_checker_outputs.sh"
    );
    for (shift, file) in SHIFTS {
        let out = Command::new("python3")
            .arg(&script)
            .arg(root().join(RECORDED))
            .args(["--json", "--shift", shift])
            .output()
            .expect("python3 runs (the checker needs it)");
        assert!(out.status.success(), "checker failed: {}", String::from_utf8_lossy(&out.stderr));
        let live: Value = serde_json::from_slice(&out.stdout).expect("the checker's JSON");
        assert_json_agrees(&format!("live checker --shift {shift}"), &live, &committed(file), 1e-12);
        assert_agree(&ours(if shift == "auto" { Shift::AlignArrivals } else { Shift::Seconds(0.0) }), &live);
    }
}

#[test]
fn sphwave_score_refuses_what_it_cannot_score_in_words() {
    let score = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_sphwave")).arg("score").args(args).output().unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
    };
    let empty = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("score-empty-{}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    let (code, message) = score(&[empty.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{message}");
    assert!(message.contains("is not a run folder"), "{message}");
    let dir = run_folder_with_the_recorded_force("refused");
    let (code, message) = score(&[dir.to_str().unwrap(), "--probe", "column"]);
    assert_eq!(code, Some(2), "{message}");
    assert!(message.contains("no force probe `column`") && message.contains("column_force"), "{message}");
    let (code, message) = score(&[dir.to_str().unwrap(), "--shift", "soon"]);
    assert_eq!(code, Some(2), "{message}");
    assert!(message.contains("--shift takes `auto` or a number"), "{message}");
    let (code, message) = score(&[dir.to_str().unwrap(), "--experiment", empty.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{message}");
    assert!(message.contains("holds no measured force"), "{message}");
    let _ = std::fs::remove_dir_all(&dir);
}
