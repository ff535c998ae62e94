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
    assert_eq!(
        report.lines().filter(|l| l.starts_with("| A ")).count(),
        4,
        "settings, two scores and the cost table: {report}"
    );
    assert!(report.contains("](cost.png)"), "{report}");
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
    assert_eq!(stderr.matches("finished before, kept").count(), 2, "{stderr}");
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

fn sphwave(args: &[&str], out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(args)
        .arg("--out")
        .arg(out)
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sphwave runs")
}

const GRID: [&str; 6] =
    ["study", "scenarios/spheric_test1.wave", "--grid", "boundary=repulsive", "--grid", "dp=60mm,50mm"];

#[test]
fn a_grid_runs_every_point_charts_its_cost_and_another_study_takes_its_runs_over() {
    let out = scratch("study-grid");
    let reference = "docs/validation/reference/dualsphysics-5.4-test1.csv";
    let first = sphwave(&GRID, &out, &["--reference", reference]);
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(first.status.success(), "{stderr}");
    for point in ["boundary=repulsive,dp=60mm", "boundary=repulsive,dp=50mm"] {
        assert!(out.join(point).join("manifest.json").is_file(), "{point}: {stderr}");
    }
    let report = std::fs::read_to_string(out.join("study.md")).expect("study.md");
    assert!(report.contains("## Cost against accuracy") && report.contains("](cost.png)"), "{report}");
    // Each run once in the cost table, beside both rows of the reference file.
    assert_eq!(report.lines().filter(|l| l.starts_with("| boundary=repulsive,dp=50mm ")).count(), 4, "{report}");
    assert_eq!(report.lines().filter(|l| l.starts_with("| DualSPHysics 5.4 ")).count(), 2, "{report}");
    assert!(!out.join("force.png").exists(), "a grid draws no history plots");
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(out.join("cost.png")).unwrap()));
    assert!(decoder.read_info().expect("a PNG").info().width > 1200);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap()).unwrap();
    assert_eq!(json[1]["grid"], serde_json::json!([["boundary", "repulsive"], ["dp", "50mm"]]));

    // A second study with one of those points runs nothing: the same run (here reached as a
    // declared variant, A at 60 mm) is taken over from the first.
    let second = scratch("study-grid-reuse");
    let again = sphwave(
        &["study", "scenarios/spheric_test1.wave", "--only", "A", "--set", "dp=60mm"],
        &second,
        &["--reuse", out.to_str().unwrap()],
    );
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(again.status.success(), "{stderr}");
    assert!(stderr.contains("study     A: the same run was made in") && !stderr.contains("running on"), "{stderr}");
    assert!(second.join("A").join("probes").join("column_force.csv").is_file(), "{stderr}");
    assert!(std::fs::read_to_string(second.join("A.reused")).unwrap().contains("boundary=repulsive,dp=60mm"));
    // Another viscosity is not the same run.
    let other = sphwave(
        &["study", "scenarios/spheric_test1.wave", "--only", "A", "--set", "dp=60mm", "--set", "viscosity=0.002Pa*s"],
        &scratch("study-grid-other"),
        &["--reuse", out.to_str().unwrap()],
    );
    assert!(String::from_utf8_lossy(&other.stderr).contains("study     A: running on"));
}

#[test]
fn a_case_runs_at_every_spacing_and_three_spacings_are_extrapolated() {
    let out = scratch("study-case");
    let args = ["study", "scenarios/spheric_test1.wave", "--case", "walls: boundary=repulsive viscosity=0.002Pa*s"];
    let study = sphwave(&args, &out, &["--grid", "dp=60mm,50mm,40mm"]);
    let stderr = String::from_utf8_lossy(&study.stderr);
    assert!(study.status.success(), "{stderr}");
    for point in ["case=walls,dp=60mm", "case=walls,dp=50mm", "case=walls,dp=40mm"] {
        let manifest = std::fs::read_to_string(out.join(point).join("manifest.json")).expect(point);
        assert!(manifest.contains("0.002"), "{point} ran without the case's viscosity");
    }
    let report = std::fs::read_to_string(out.join("study.md")).expect("study.md");
    let section = &report[report.find("## Convergence under refinement").expect("a convergence section")..];
    assert!(section.contains("### case=walls") && section.contains("Spacings 40 / 50 / 60 mm"), "{section}");
    for figure in ["impulse 1.2 s [N s]", "impulse 2.0 s [N s]", "plateau [N]", "peak [N]"] {
        assert_eq!(section.lines().filter(|l| l.starts_with(&format!("| {figure} "))).count(), 1, "{section}");
    }
    // A case that sets what the grid sweeps is refused before anything runs.
    let clash =
        sphwave(&["study", "scenarios/spheric_test1.wave", "--case", "c: dp=30mm"], &out, &["--grid", "dp=60mm"]);
    assert_eq!(clash.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&clash.stderr).contains("swept (`--grid`)"));
}

#[test]
fn a_bad_grid_stops_the_study_before_anything_runs() {
    let out = scratch("study-bad-grid");
    let no_values = sphwave(&["study", "scenarios/spheric_test1.wave", "--grid", "dp"], &out, &[]);
    assert_eq!(no_values.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&no_values.stderr).contains("names no values"));
    // The second point is out of range: the first must not have run either.
    let negative = sphwave(&["study", "scenarios/spheric_test1.wave", "--grid", "dp=60mm,-5mm"], &out, &[]);
    let stderr = String::from_utf8_lossy(&negative.stderr);
    assert_eq!(negative.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("dp=-5mm is not a valid scene") && !stderr.contains("running on"), "{stderr}");
    let with_only = sphwave(&["study", "scenarios/spheric_test1.wave", "--grid", "dp=60mm", "--only", "A"], &out, &[]);
    assert_eq!(with_only.status.code(), Some(2));
}

#[test]
fn a_study_goes_on_from_the_checkpoint_of_a_run_that_was_cut_short() {
    let base = ["study", "scenarios/spheric_test1.wave", "--only", "A", "--set", "dp=40mm"];
    let whole = scratch("study-ckpt-whole");
    assert!(sphwave(&base, &whole, &[]).status.success());
    // The same run, cut short after a checkpoint, in another study's folder with its request.
    let cut = scratch("study-ckpt-cut");
    std::fs::create_dir_all(&cut).unwrap();
    std::fs::copy(whole.join("A.request"), cut.join("A.request")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", "scenarios/spheric_test1.wave", "--variant", "A", "--set", "dp=40mm", "--checkpoint-every", "1s"])
        .arg("--out")
        .arg(cut.join("A"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while !cut.join("A/checkpoint.bin").is_file() {
        assert!(child.try_wait().unwrap().is_none(), "the run ended before its first checkpoint");
        assert!(started.elapsed().as_secs() < 120);
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let resumed = sphwave(&base, &cut, &[]);
    let stderr = String::from_utf8_lossy(&resumed.stderr);
    assert!(resumed.status.success(), "{stderr}");
    assert!(stderr.contains("study     A: resuming from its checkpoint"), "{stderr}");
    let csv = |d: &Path| std::fs::read(d.join("A/probes/column_force.csv")).unwrap();
    assert!(csv(&whole) == csv(&cut), "the resumed run's force differs from the whole run's");
}
