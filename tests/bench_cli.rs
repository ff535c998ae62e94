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
    assert_eq!(stages.len(), 9, "the solver's 8 stages and the health monitor: {out}");
    let total: f64 = stages.iter().map(|s| s["percent"].as_f64().expect("percent")).sum();
    assert!((total - 100.0).abs() <= 5.0, "stage shares sum to {total} %: {out}");
    for name in ["fluid pairs", "walls, gravity, forces", "health monitor"] {
        let stage = stages.iter().find(|s| s["name"] == name).unwrap_or_else(|| panic!("stage `{name}`: {out}"));
        assert!(stage["seconds"].as_f64().unwrap() > 0.0, "{out}");
    }
    if cfg!(target_os = "linux") {
        assert!(int("peak_memory_bytes") > 0 && num("bytes_per_particle") > 0.0, "{out}");
    }
}

/// A scratch folder of this test binary's own, emptied first.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn scaling_sweep_writes_json_with_every_spacing_and_thread_count_a_table_and_a_png_that_decodes() {
    let out = scratch("scaling-sweep");
    let o = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["scaling", "--spacings", "60mm,50mm", "--steps", "2", "--warmup", "1", "--threads", "2", "--out"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    let (stdout, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert_eq!(o.status.code(), Some(0), "{stdout}\n{err}");
    assert!(!err.contains("warning"), "the children's warnings stay out of the output: {err}");
    assert!(stdout.contains("| 60mm") && stdout.contains("| 50mm"), "the table is printed: {stdout}");
    assert!(stdout.contains("- 1 thread: cost per particle-step"), "{stdout}");

    let json = std::fs::read_to_string(out.join("scaling.json")).expect("scaling.json");
    let r: serde_json::Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    let rows = r["rows"].as_array().expect("rows");
    let runs: Vec<(String, u64)> = rows
        .iter()
        .map(|row| (row["spacing"].as_str().unwrap().to_string(), row["threads"].as_u64().unwrap()))
        .collect();
    let expected: Vec<(String, u64)> =
        ["60mm", "50mm"].iter().flat_map(|s| [(s.to_string(), 1), (s.to_string(), 2)]).collect();
    assert_eq!(runs, expected, "{json}");
    for row in rows {
        for key in ["ns_per_particle_step", "ns_per_interaction", "particle_steps_per_s", "mean_neighbours"] {
            let v = row[key].as_f64().unwrap_or_else(|| panic!("{key} in {row}"));
            assert!(v > 0.0 && v.is_finite(), "{key} = {v} in {row}");
        }
        assert_eq!(row["particles"].as_u64(), Some(row["fluid"].as_u64().unwrap() + row["boundary"].as_u64().unwrap()));
    }
    assert!(rows[0]["particles"].as_u64() < rows[2]["particles"].as_u64(), "a finer spacing has more particles");
    assert!(rows[1]["speedup"].as_f64().unwrap() > 0.0 && rows[0]["speedup"].is_null(), "{json}");
    let spread = r["spread"].as_array().expect("spread");
    assert_eq!(spread.len(), 2, "{json}");
    assert!(spread.iter().all(|s| s["max_over_min"].as_f64().unwrap() >= 1.0), "{json}");

    let md = std::fs::read_to_string(out.join("scaling.md")).expect("scaling.md");
    assert!(md.contains("| 50mm"), "{md}");
    let png = std::fs::File::open(out.join("scaling.png")).expect("scaling.png");
    let mut reader = png::Decoder::new(std::io::BufReader::new(png)).read_info().expect("a PNG header");
    let mut pixels = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut pixels).expect("the PNG decodes");
    assert!(frame.width > frame.height && frame.height > 100, "{}x{}", frame.width, frame.height);
}

#[test]
fn scaling_names_the_spacing_whose_child_failed_and_panics_nowhere() {
    let out = scratch("scaling-failed");
    let o = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["scaling", "--spacings", "60mm", "--steps", "1", "--set", "no_such_param=1", "--out"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "a scenario error in the child is one here: {err}");
    assert!(err.contains("error: the bench at dp=60mm on 1 thread failed: exit status 1"), "{err}");
    assert!(err.contains("no_such_param"), "the child's own message is shown: {err}");
    assert!(!err.contains("panicked") && !err.contains("internal error"), "{err}");
    assert!(!out.join("scaling.json").exists());
}

#[test]
fn scaling_rejects_a_spacing_without_a_length_unit_before_running_anything() {
    let o = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["scaling", "--spacings", "60mm,5s", "--out", "/nonexistent/never-written"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--spacings: `5s`: not a length"), "{err}");
    assert!(!err.contains("scaling   dp=60mm"), "nothing ran: {err}");
}
