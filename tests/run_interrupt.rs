//! Ctrl-C stops a run cleanly: exit status 3, the manifest says `interrupted`, and every probe
//! row written before the signal is kept.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn ctrl_c_stops_a_run_and_keeps_what_it_wrote() {
    let out = std::env::temp_dir().join(format!("sphwave-interrupt-{}", std::process::id()));
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", "scenarios/spheric_test1.wave", "--set", "dp=25mm", "--force", "--out"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("sphwave starts");
    // Wait until stepping has written probe rows, then send SIGINT as a terminal would.
    let csv = out.join("probes/column_force.csv");
    let started = Instant::now();
    while std::fs::read_to_string(&csv).map_or(0, |t| t.lines().count()) < 2 {
        assert!(started.elapsed() < Duration::from_secs(120), "no probe rows appeared");
        std::thread::sleep(Duration::from_millis(200));
    }
    std::thread::sleep(Duration::from_millis(1500));
    let sent = Command::new("kill").args(["-INT", &child.id().to_string()]).status().expect("kill runs");
    assert!(sent.success());
    let status = child.wait().expect("sphwave exits");
    assert_eq!(status.code(), Some(3), "exit status of an interrupted run");
    let manifest = std::fs::read_to_string(out.join("manifest.json")).expect("manifest");
    assert!(manifest.contains("\"interrupted\""), "{manifest}");
    let rows = std::fs::read_to_string(&csv).expect("force rows").lines().count();
    assert!(rows > 2, "the rows written before the signal are kept ({rows} lines)");
    assert!(out.join("probes/column_force.filtered.csv").exists(), "derived files written on the way out");
    std::fs::remove_dir_all(&out).ok();
}
