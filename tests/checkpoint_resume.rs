//! Checkpoint and restart: a run killed (SIGKILL) after a checkpoint and resumed writes the very
//! same probe CSVs, byte for byte, as the run that was never stopped, whether it ran or resumed
//! on 1 or 2 threads; Ctrl-C leaves a checkpoint too; a corrupt, foreign or missing checkpoint is
//! refused with the reason.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const FILES: [&str; 3] = ["column_force.csv", "column_force.filtered.csv", "upstream_velocity.csv"];

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn sphwave() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphwave"));
    c.current_dir(env!("CARGO_MANIFEST_DIR")).env("SPHWAVE_PROGRESS", "plain");
    c
}

/// SPHERIC Test 1 at 30 mm to 0.8 s into `out`: a few seconds.
fn test1(out: &Path, threads: &str) -> Command {
    let mut c = sphwave();
    c.args([
        "run",
        "scenarios/spheric_test1.wave",
        "--set",
        "dp=30mm",
        "--until",
        "0.8s",
        "--threads",
        threads,
        "--out",
    ])
    .arg(out);
    c
}

fn resume(out: &Path, threads: &str) -> Output {
    sphwave().args(["run", "--threads", threads, "--resume"]).arg(out).output().expect("sphwave runs")
}

/// Start the run, wait for its first checkpoint, then stop it with SIGKILL, or with SIGINT (the
/// signal of Ctrl-C) when `ctrl_c`.
fn stop_after_a_checkpoint(out: &Path, threads: &str, ctrl_c: bool) {
    let mut child = test1(out, threads)
        .args(["--checkpoint-every", "1s"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("sphwave starts");
    let started = Instant::now();
    while !out.join("checkpoint.bin").is_file() {
        assert!(started.elapsed() < Duration::from_secs(120), "no checkpoint in two minutes");
        assert!(child.try_wait().unwrap().is_none(), "the run ended before its first checkpoint");
        std::thread::sleep(Duration::from_millis(20));
    }
    if ctrl_c {
        // SAFETY: sending a signal to our own child process, which has not been waited for yet.
        assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) }, 0);
        assert_eq!(child.wait().unwrap().code(), Some(3), "Ctrl-C: the interrupted status");
    } else {
        child.kill().unwrap();
        child.wait().unwrap();
    }
}

fn assert_same_outputs(a: &Path, b: &Path) {
    for f in FILES {
        let (x, y) =
            (std::fs::read(a.join("probes").join(f)).unwrap(), std::fs::read(b.join("probes").join(f)).unwrap());
        assert!(x == y, "{f} differs between {} and {}", a.display(), b.display());
    }
    let frames = |d: &Path| std::fs::read(d.join("vtk/particles.pvd")).unwrap();
    assert_eq!(frames(a), frames(b), "the VTK collections differ");
    assert!(!b.join("checkpoint.bin").exists(), "a completed run removes its checkpoint");
}

#[test]
fn a_killed_run_resumed_is_the_uninterrupted_run_byte_for_byte_on_1_and_2_threads() {
    let whole = scratch("ckpt-whole");
    let ran = test1(&whole, "2").output().unwrap();
    assert!(ran.status.success(), "{}", String::from_utf8_lossy(&ran.stderr));

    for (run_threads, resume_threads) in [("1", "2"), ("2", "1")] {
        let out = scratch(&format!("ckpt-killed-{run_threads}-{resume_threads}"));
        stop_after_a_checkpoint(&out, run_threads, false);
        let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
        assert!(manifest.contains("\"running\""), "a killed run never finished: {manifest}");
        let resumed = resume(&out, resume_threads);
        let stderr = String::from_utf8_lossy(&resumed.stderr);
        assert!(resumed.status.success(), "{stderr}");
        assert!(stderr.contains("resume ") && stderr.contains("from t = "), "{stderr}");
        assert_same_outputs(&whole, &out);
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
        assert_eq!(manifest["run"]["status"], "completed");
        assert!((manifest["run"]["simulated_time_s"].as_f64().unwrap() - 0.8).abs() < 1e-12);
    }
}

#[test]
fn ctrl_c_leaves_a_checkpoint_to_go_on_from() {
    let whole = scratch("ckpt-int-whole");
    assert!(test1(&whole, "2").output().unwrap().status.success());
    let out = scratch("ckpt-int");
    stop_after_a_checkpoint(&out, "2", true);
    assert!(out.join("checkpoint.bin").is_file());
    let resumed = resume(&out, "2");
    assert!(resumed.status.success(), "{}", String::from_utf8_lossy(&resumed.stderr));
    assert_same_outputs(&whole, &out);
}

#[test]
fn a_corrupt_foreign_or_missing_checkpoint_is_refused_with_the_reason() {
    let out = scratch("ckpt-refused");
    stop_after_a_checkpoint(&out, "2", false);
    let checkpoint = out.join("checkpoint.bin");
    let good = std::fs::read(&checkpoint).unwrap();
    let refused = |says: &str| {
        let o = resume(&out, "2");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(says), "expected `{says}` in: {stderr}");
    };

    let mut bad = good.clone();
    let middle = bad.len() / 2;
    bad[middle] ^= 1;
    std::fs::write(&checkpoint, &bad).unwrap();
    refused("corrupt");

    // Written by another version of sphwave.
    std::fs::write(&checkpoint, &good).unwrap();
    let (mut header, payload) = sphwave::checkpoint::file::read(&checkpoint).unwrap();
    header.sphwave_version = "0.0.0-other".into();
    sphwave::checkpoint::file::write(&checkpoint, &header, &payload).unwrap();
    refused("written by sphwave 0.0.0-other");

    // The run folder's scenario changed since.
    std::fs::write(&checkpoint, &good).unwrap();
    let copy = out.join("spheric_test1.wave");
    let text = std::fs::read_to_string(&copy).unwrap();
    std::fs::write(&copy, text.replace("cfl = 0.3", "cfl = 0.2")).unwrap();
    refused("changed since the checkpoint");
    std::fs::write(&copy, text).unwrap();

    std::fs::remove_file(&checkpoint).unwrap();
    refused("nothing to resume");

    // A resumed run keeps its changes.
    let o = sphwave().args(["run", "--resume"]).arg(&out).args(["--set", "dp=20mm"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
}
