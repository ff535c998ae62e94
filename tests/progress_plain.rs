//! Without a terminal (CI, a pipe) a run reports progress as plain lines, never a redrawn bar, and
//! ends with a summary that says where its outputs went.

use std::process::{Command, Stdio};

#[test]
fn piped_stderr_gets_plain_progress_lines_and_stdout_the_summary() {
    let out = std::env::temp_dir().join(format!("sphwave-progress-plain-{}", std::process::id()));
    let run = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", "scenarios/spheric_test1.wave", "--set", "dp=30mm", "--until", "0.3s", "--force", "--out"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env_remove("SPHWAVE_PROGRESS")
        .env("SPHWAVE_PROGRESS_EVERY_S", "0.2")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .expect("sphwave runs");
    let stdout = String::from_utf8_lossy(&run.stdout);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "exit {:?}\nstdout:\n{stdout}\nstderr:\n{stderr}", run.status);

    assert!(!stderr.contains('\r') && !stderr.contains("\x1b["), "no bar redraws or escape codes:\n{stderr:?}");
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("t = ")).collect();
    assert!(!lines.is_empty(), "at least one progress line:\n{stderr}");
    for line in &lines {
        let (now, end) = simulated_times(line).unwrap_or_else(|| panic!("`t = A / B s` in `{line}`"));
        assert!((end - 0.3).abs() < 1e-9, "end time 0.3 s in `{line}`");
        assert!(now <= end + 1e-9, "simulated time within the end time in `{line}`");
        for part in ["step ", "dt ", "particle-steps/s", "s left"] {
            assert!(line.contains(part), "`{part}` in `{line}`");
        }
    }

    assert!(stdout.contains("run       completed"), "{stdout}");
    assert!(stdout.contains("particle-steps/s"), "{stdout}");
    let folder = out.display().to_string();
    assert!(stdout.lines().any(|l| l.contains("run folder") && l.trim_end().ends_with(&folder)), "{stdout}");
    assert!(stdout.contains(&out.join("manifest.json").display().to_string()), "{stdout}");
    assert!(stdout.contains(&out.join("probes").join("column_force.csv").display().to_string()), "{stdout}");
    std::fs::remove_dir_all(&out).ok();
}

/// `A` and `B` from a line that starts `t = A / B s`.
fn simulated_times(line: &str) -> Option<(f64, f64)> {
    let rest = line.strip_prefix("t = ")?;
    let (now, rest) = rest.split_once(" / ")?;
    let (end, _) = rest.split_once(" s")?;
    Some((now.trim().parse().ok()?, end.trim().parse().ok()?))
}
