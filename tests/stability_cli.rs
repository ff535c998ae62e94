//! `sphwave stability`: a small sweep at 60 mm (a second or two) classes its runs by how they
//! ended, maps them, keeps them on the next call, and refuses a malformed sweep.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn stability(out: &Path, sweep: &str, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["stability", "scenarios/stability_dam_break.wave", "--set", "dp=60mm", "--sweep", sweep, "--out"])
        .arg(out)
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sphwave runs")
}

#[test]
fn a_sweep_classes_each_run_by_how_it_ended_and_maps_them() {
    let out = scratch("stability-small");
    let report = out.join("docs").join("stability.md");
    let sweep = "boundary=repulsive,dynamic cfl=0.3,3 sound_factor=10";
    let first = stability(&out, sweep, &["--report", report.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(first.status.success(), "the monitor stopping runs is a finding, not a failure:\n{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("stability.json")).unwrap()).unwrap();
    let class = |name: &str| {
        let run = json.as_array().unwrap().iter().find(|r| r["name"] == name).unwrap_or_else(|| panic!("{name}"));
        run["class"].clone()
    };
    // Ten times the seed's CFL factor: both boundaries blow up at once, on the density.
    for boundary in ["repulsive", "dynamic"] {
        assert_eq!(
            class(&format!("boundary={boundary},cfl=3,sound_factor=10")),
            serde_json::json!({"failed": "density"})
        );
        let seed = class(&format!("boundary={boundary},cfl=0.3,sound_factor=10"));
        assert!(seed.as_object().is_none_or(|o| !o.contains_key("failed")), "{boundary} at CFL 0.3: {seed}");
    }
    // Classed by the bulk density error, the largest p99.9 of health.csv's `density_error_p999`.
    let runs = json.as_array().unwrap();
    let seed = runs.iter().find(|r| r["name"] == "boundary=dynamic,cfl=0.3,sound_factor=10").unwrap();
    let bulk = seed["max_bulk_density_error"].as_f64().expect("the bulk density error is read");
    assert!(bulk > 0.0 && bulk < 0.25, "{seed}");
    let csv = std::fs::read_to_string(out.join("boundary=dynamic,cfl=0.3,sound_factor=10/health.csv")).unwrap();
    assert!(csv.starts_with("t,step,dt,density_error,density_error_p999,energy_drift,"), "{}", &csv[..80]);
    let text = std::fs::read_to_string(&report).unwrap();
    assert!(text.contains("](stability.sweep-1.png)") && out.join("docs/stability.sweep-1.png").is_file(), "{text}");
    assert!(text.contains("| boundary = repulsive | 3 (density) |"), "the first failing CFL: {text}");
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(out.join("sweep-1.png")).unwrap()));
    assert!(decoder.read_info().expect("a PNG").info().width >= 1500, "two maps side by side");

    // Again: every run, failed or not, is a result kept.
    let again = stability(&out, sweep, &[]);
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert_eq!(stderr.matches("finished before, kept").count(), 4, "{stderr}");
    assert!(!stderr.contains("running on"), "{stderr}");
}

#[test]
fn a_malformed_sweep_is_a_usage_error_before_anything_runs() {
    let out = scratch("stability-bad");
    for (sweep, says) in [("cfl", "names no values"), ("   ", "names no settings"), ("cfl=0.3,0.3", "twice")] {
        let o = stability(&out, sweep, &[]);
        assert_eq!(o.status.code(), Some(2), "{sweep}");
        assert!(String::from_utf8_lossy(&o.stderr).contains(says), "{sweep}: {}", String::from_utf8_lossy(&o.stderr));
    }
    let negative = stability(&out, "cfl=0.3,-1", &[]);
    assert_eq!(negative.status.code(), Some(1));
    assert!(!String::from_utf8_lossy(&negative.stderr).contains("running on"));
}
