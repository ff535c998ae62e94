//! `sphwave bench` as a script meets it: the JSON report and its arithmetic. Speed itself is
//! benchmarked, never asserted here.

use std::process::Command;

#[test]
fn bench_json_reports_steps_particles_neighbours_and_stage_shares_that_sum_to_the_wall_time() {
    let o = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["bench", "scenarios/spheric_test1.wave", "--set", "dp=30mm", "--steps", "20", "--warmup", "2"])
        .arg("--json")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"));
    let int = |k: &str| r[k].as_u64().unwrap_or_else(|| panic!("{k} in {out}"));
    let num = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {out}"));

    assert_eq!(int("steps"), 20);
    assert_eq!(int("warmup"), 2);
    assert!(int("particles") > 0, "{out}");
    assert_eq!(int("particles"), int("fluid") + int("boundary"), "{out}");
    assert!(int("fluid") > 0 && int("boundary") > 0, "{out}");
    assert!(num("interactions_per_s") > 0.0, "{out}");
    assert!(num("particle_steps_per_s") > 0.0, "{out}");
    let neighbours = num("mean_neighbours");
    assert!((20.0..=150.0).contains(&neighbours), "mean neighbours {neighbours}");

    let stages = r["stages"].as_array().expect("stages");
    assert_eq!(stages.len(), 7, "{out}");
    let total: f64 = stages.iter().map(|s| s["percent"].as_f64().expect("percent")).sum();
    assert!((total - 100.0).abs() <= 5.0, "stage shares sum to {total} %: {out}");
    let rates = stages.iter().find(|s| s["name"] == "rates (pairs, wall)").expect("rates stage");
    assert!(rates["seconds"].as_f64().unwrap() > 0.0, "{out}");
    if cfg!(target_os = "linux") {
        assert!(int("peak_memory_bytes") > 0 && num("bytes_per_particle") > 0.0, "{out}");
    }
}
