//! `sphwave study`: variants run into their own folders, a completed one is kept on the next
//! call (the study resumes), a changed request runs again, and the report scores each run as
//! the independent checker would.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn study(out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["study", "scenarios/spheric_test1.wave", "--only", "A,H", "--set", "dp=60mm", "--out"])
        .arg(out)
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sphwave runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn a_study_runs_each_variant_once_and_scores_it() {
    let out = scratch("study-a-h");
    let first = study(&out, &["--jobs", "2"]);
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(first.status.success(), "{stderr}");
    for v in ["A", "H"] {
        assert!(out.join(v).join("manifest.json").is_file(), "run folder of {v}");
        assert!(stderr.contains(&format!("study     {v}: completed (")), "{stderr}");
    }
    let report = std::fs::read_to_string(out.join("study.md")).expect("study.md");
    assert!(report.contains("## Arrivals lined up") && report.contains("## As simulated (no shift)"), "{report}");
    assert_eq!(report.lines().filter(|l| l.starts_with("| A ")).count(), 3, "settings and two scores: {report}");
    for png in ["force.png", "impulse.png"] {
        let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(out.join(png)).expect(png)));
        let info = decoder.read_info().expect("a PNG").info().clone();
        assert!(info.width > 600 && info.height > 400, "{png}: {}x{}", info.width, info.height);
        assert!(report.contains(&format!("]({png})")), "{png} linked from the report: {report}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap()).unwrap();
    let a = &json[0];
    assert_eq!(a["variant"], "A");
    assert_eq!(a["status"], "completed");
    assert!(a["aligned"]["exp"]["peak_n"].as_f64().unwrap() > 30.0, "the measured peak is 33 N: {a}");
    assert!(a["wall_time_s"].as_f64().unwrap() > 0.0);
    // H is the dynamic boundary: its settings come from the variant, the spacing from --set.
    let boundary = json[1]["parameters"].as_array().unwrap().iter().find(|p| p[0] == "boundary").cloned();
    assert_eq!(boundary, Some(serde_json::json!(["boundary", "dynamic"])));

    // Again: both kept, nothing run; the report also written elsewhere, figures beside it.
    let report_file = out.join("docs").join("test1.md");
    let again = study(&out, &["--report", report_file.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(again.status.success(), "{stderr}");
    assert_eq!(stderr.matches("completed before, kept").count(), 2, "{stderr}");
    assert!(!stderr.contains("running on"), "{stderr}");
    let copy = std::fs::read_to_string(&report_file).expect("the report copy");
    // Text written under the hand-written marker survives the next regeneration.
    std::fs::write(&report_file, format!("{copy}\nThe bore arrives early.\n")).unwrap();
    assert!(study(&out, &["--report", report_file.to_str().unwrap()]).status.success());
    let regenerated = std::fs::read_to_string(&report_file).unwrap();
    assert!(regenerated.contains("Written by hand from here on") && regenerated.ends_with("The bore arrives early.\n"));
    assert_eq!(regenerated.matches("# Study of").count(), 1, "{regenerated}");
    for png in ["test1.force.png", "test1.impulse.png"] {
        assert!(out.join("docs").join(png).is_file() && copy.contains(&format!("]({png})")), "{png}: {copy}");
    }

    // A different request (another viscosity) runs again.
    let changed = study(&out, &["--set", "viscosity=0.002Pa*s"]);
    assert!(changed.status.success());
    assert_eq!(String::from_utf8_lossy(&changed.stderr).matches("running on").count(), 2);
}

#[test]
fn an_unknown_variant_is_a_usage_error_naming_the_declared_ones() {
    let out = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["study", "scenarios/spheric_test1.wave", "--only", "A,Z", "--out"])
        .arg(scratch("study-unknown"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("no variant `Z`") && stderr.contains("A, B, C, F, H, I, J, K"), "{stderr}");
}
