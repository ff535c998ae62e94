//! Bad input at the command line and on disk: `--set` values out of physical range are refused
//! with the reason before anything is written; an output folder that cannot be made, a full
//! disk and an existing run folder end with a clear error, never a panic, and lose nothing
//! already written.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run_test1(out: &Path, extra: &[&str]) -> Output {
    let until = if extra.contains(&"--until") { vec![] } else { vec!["--until", "0.05s"] };
    let mut args = vec!["run", "scenarios/spheric_test1.wave", "--set", "dp=40mm", "--out", out.to_str().unwrap()];
    args.extend(until);
    args.extend_from_slice(extra);
    common::sphwave(&args)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn set_values_out_of_physical_range_are_refused_with_the_reason_and_nothing_is_written() {
    let root = scratch("bad-sets");
    for (set, says) in [
        ("dp=0mm", "`spacing` must be greater than zero"),
        ("dp=-5mm", "`spacing` must be greater than zero"),
        ("dp=2m", "fewer than 4 particles across the tank"),
        ("viscosity=-1Pa*s", "`viscosity` cannot be negative"),
        ("sound_factor=0", "`sound_speed` must be greater than zero"),
        ("gate_time=-1s", "`opening_time` cannot be negative"),
        ("dp=12kg", "a mass"),
    ] {
        let out = root.join(set.replace(['=', '*', '/'], "_"));
        let o = common::sphwave(&["run", "scenarios/spheric_test1.wave", "--set", set, "--out", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{set}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{set}: expected `{says}` in {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
        assert!(!out.exists(), "{set}: a refused scenario writes no run folder");
    }
    // A density is checked the same way wherever it is set.
    let file = root.join("negative_density.wave");
    let text = std::fs::read_to_string(common::repo_root().join("scenarios/spheric_test1.wave")).unwrap();
    std::fs::write(
        &file,
        text.replace("density = 1000 kg/m^3", "density = $rho")
            .replace("param dp", "param rho = 1000 kg/m^3\nparam dp"),
    )
    .unwrap();
    let o = common::sphwave(&["check", file.to_str().unwrap(), "--set", "rho=-1000kg/m^3"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("`density` must be greater than zero"), "{}", stderr(&o));
}

#[test]
fn an_output_folder_that_cannot_be_made_is_a_clear_error() {
    let root = scratch("bad-out");
    let file = root.join("a-file");
    std::fs::write(&file, "not a folder").unwrap();
    let o = run_test1(&file.join("run"), &[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).starts_with("error:") || stderr(&o).contains("\nerror:"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a folder");
}

#[test]
fn an_existing_run_folder_is_refused_and_left_as_it_was() {
    let out = scratch("bad-existing");
    std::fs::write(out.join("results.csv"), "t,fx\n0,1\n").unwrap();
    let o = run_test1(&out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--force"), "the error says how to go on: {}", stderr(&o));
    assert_eq!(std::fs::read_to_string(out.join("results.csv")).unwrap(), "t,fx\n0,1\n");
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 1, "nothing was added");
}

#[test]
fn a_full_disk_stops_the_run_with_the_reason_and_keeps_everything_else() {
    // The force probe's file is /dev/full: every write to it fails with "no space left".
    let out = scratch("bad-disk-full");
    std::fs::create_dir_all(out.join("probes")).unwrap();
    std::os::unix::fs::symlink("/dev/full", out.join("probes/column_force.csv")).unwrap();
    let o = run_test1(&out, &["--force", "--until", "0.2s"]);
    let text = stderr(&o);
    assert_eq!(o.status.code(), Some(4), "{text}");
    assert!(text.contains("column_force.csv") && text.contains("No space left"), "{text}");
    assert!(!text.contains("panicked"), "{text}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert!(manifest["run"]["status"].as_str().unwrap().starts_with("failed: writing probes"), "{manifest}");
    let velocity = std::fs::read_to_string(out.join("probes/upstream_velocity.csv")).unwrap();
    assert!(velocity.lines().count() > 1, "the other probe kept its rows");
    assert!(out.join("vtk/particles_00000.vtu").is_file(), "the frames written stay");
}
