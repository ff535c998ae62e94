//! The command line as a user meets it: exit statuses, summaries and rendered errors.

use std::process::Output;

mod common;
use common::sphwave;

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// The fluid count printed by `check`, and the expected count volume / dp^3 beside it.
fn fluid_counts(stdout: &str) -> (f64, f64) {
    let line =
        stdout.lines().find(|l| l.trim_start().starts_with("fluid ") && l.contains("spacing^3")).expect("fluid line");
    let count: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    let expected: f64 = line.split("spacing^3 = ").nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
    (count, expected)
}

#[test]
fn check_accepts_test1_at_12_and_10_mm_with_fluid_within_2_percent() {
    for set in [None, Some("dp=10mm")] {
        let mut args = vec!["check", "scenarios/spheric_test1.wave"];
        if let Some(s) = set {
            args.extend(["--set", s]);
        }
        let o = sphwave(&args);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
        let (count, expected) = fluid_counts(&out);
        assert!((count / expected - 1.0).abs() < 0.02, "{count} vs {expected}");
        assert!(out.contains("column") && out.contains("tank"), "per-body counts: {out}");
        assert!(out.contains("seed paper"), "{out}");
    }
}

#[test]
fn set_on_an_undeclared_parameter_or_with_a_wrong_unit_is_a_clear_error() {
    let o = sphwave(&["check", "scenarios/spheric_test1.wave", "--set", "dx=10mm"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("no parameter `dx`") && err.contains("did you mean `dp`?"), "{err}");

    let o = sphwave(&["check", "scenarios/spheric_test1.wave", "--set", "dp=10kg"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("unit-mismatch") && err.contains("a length") && err.contains("a mass"), "{err}");
    assert!(err.contains("--set #1:1:4"), "points into the --set text: {err}");
}

#[test]
fn scenario_errors_point_at_file_line_column_with_a_caret() {
    let dir = std::env::temp_dir().join(format!("sphwave-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.wave");
    let base = include_str!("../scenarios/still_tank.wave");
    std::fs::write(&path, base.replacen("spacing = $dp", "spacing = 12 kg", 1)).unwrap();
    let o = sphwave(&["check", path.to_str().unwrap()]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    let line = base.lines().position(|l| l.contains("spacing = $dp")).unwrap() + 1;
    assert!(err.contains(&format!("bad.wave:{line}:13")), "{err}");
    assert!(err.contains("^^^^^"), "{err}");

    std::fs::write(&path, [b't', b'a', b'n', b'k', b'\n', 0xff, 0xfe, 0]).unwrap();
    let o = sphwave(&["check", path.to_str().unwrap()]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("not-utf8") && err.contains("bad.wave:2:1"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn usage_errors_exit_2_and_every_command_has_help() {
    assert_eq!(sphwave(&["check"]).status.code(), Some(2));
    assert_eq!(sphwave(&["check", "no/such/file.wave"]).status.code(), Some(2));
    assert_eq!(sphwave(&["frobnicate"]).status.code(), Some(2));
    for cmd in [vec!["--help"], vec!["check", "--help"], vec!["run", "--help"]] {
        let o = sphwave(&cmd);
        assert_eq!(o.status.code(), Some(0));
        assert!(text(&o).0.contains("Usage"));
    }
}

#[test]
fn variants_are_reachable_from_the_command_line() {
    let o = sphwave(&["check", "scenarios/spheric_test1.wave", "--variant", "B"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("lifted at 3.000 m/s"), "{out}");
}

/// `sphwave check FILE | head -1`: the reader closes the pipe early. That is no internal error:
/// sphwave leaves quietly, as a process stopped by SIGPIPE does (status 141).
#[test]
fn a_closed_output_pipe_is_not_an_internal_error() {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["check", "scenarios/spheric_test1.wave"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // closed before the child writes its summary
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("internal error"), "{stderr}");
    assert_eq!(out.status.code(), Some(141), "{stderr}");
}
