//! Issue 18's motion files: a gate lifted by a table read from a CSV file beside the scenario
//! (`motion = table { file = "lift.csv"  units = [s, mm] }`) runs the very run of the same table
//! written as rows (probe CSVs byte for byte); the run folder keeps a copy of the file, so a run
//! killed and resumed reads the same motion even when the original file is gone.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const FILES: [&str; 3] = ["column_force.csv", "column_force.filtered.csv", "upstream_velocity.csv"];
const ROWS: &str = "[(0 s, 0 mm), (20 ms, 40 mm), (60 ms, 250 mm), (0.1 s, 400 mm)]";
const CSV: &str = "# the gate's lift, measured\ntime [s],lift [mm]\n0,0\n0.02,40\n0.06,250\n0.1,400\n";

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Test 1 with its gate lifted by `motion`, written into `dir` as `test1.wave` (without the
/// experiment folder, which is not beside it).
fn scenario(dir: &Path, motion: &str) -> PathBuf {
    let base = include_str!("../scenarios/spheric_test1.wave");
    let text = base
        .replace("motion = lift { opening_time = $gate_time }", &format!("motion = {motion}"))
        .replace("  experiment = \"../data/spheric-test1\"", "");
    assert_ne!(text, base);
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("test1.wave");
    std::fs::write(&path, text).unwrap();
    path
}

fn run(file: &Path, out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphwave"));
    c.current_dir(env!("CARGO_MANIFEST_DIR")).env("SPHWAVE_PROGRESS", "plain");
    c.arg("run").arg(file).args(["--set", "dp=30mm", "--until", "0.6s", "--out"]).arg(out);
    c
}

fn probes(dir: &Path) -> Vec<Vec<u8>> {
    FILES.iter().map(|f| std::fs::read(dir.join("probes").join(f)).unwrap()).collect()
}

#[test]
fn a_gate_lifted_by_a_csv_file_runs_as_the_same_rows_written_out() {
    let dir = scratch("motion-files-same");
    let rows = scenario(&dir.join("rows"), &format!("table {{ rows = {ROWS} }}"));
    let file = scenario(&dir.join("file"), "table { file = \"lift.csv\"  units = [s, mm] }");
    std::fs::write(dir.join("file/lift.csv"), CSV).unwrap();
    for (f, out) in [(&rows, dir.join("rows/run")), (&file, dir.join("file/run"))] {
        let o = run(f, &out).output().unwrap();
        assert!(o.status.success(), "{}: {}", f.display(), String::from_utf8_lossy(&o.stderr));
    }
    assert!(probes(&dir.join("rows/run")) == probes(&dir.join("file/run")), "the probe CSVs differ");
    // The run folder keeps the file and the manifest names it with its fingerprint.
    assert_eq!(std::fs::read_to_string(dir.join("file/run/inputs/lift.csv")).unwrap(), CSV);
    let manifest = std::fs::read_to_string(dir.join("file/run/manifest.json")).unwrap();
    assert!(manifest.contains("\"inputs\"") && manifest.contains("lift.csv"), "{manifest}");
}

#[test]
fn a_resumed_run_reads_the_run_folders_copy_of_its_motion_file() {
    let dir = scratch("motion-files-resume");
    std::fs::write(dir.join("lift.csv"), CSV).unwrap();
    let file = scenario(&dir, "table { file = \"lift.csv\"  units = [s, mm] }");
    let whole = dir.join("whole");
    let o = run(&file, &whole).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    let killed = dir.join("killed");
    let mut child = run(&file, &killed)
        .args(["--checkpoint-every", "1s"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while !killed.join("checkpoint.bin").is_file() {
        assert!(started.elapsed() < Duration::from_secs(120), "no checkpoint in two minutes");
        assert!(child.try_wait().unwrap().is_none(), "the run ended before its first checkpoint");
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    // The original is gone (or changed): the resumed run reads the folder's copy.
    std::fs::write(dir.join("lift.csv"), "0,0\n0.1,10\n").unwrap();
    let mut resume = Command::new(env!("CARGO_BIN_EXE_sphwave"));
    resume.current_dir(env!("CARGO_MANIFEST_DIR")).env("SPHWAVE_PROGRESS", "plain");
    let o = resume.args(["run", "--resume"]).arg(&killed).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(probes(&whole) == probes(&killed), "the resumed run differs from the whole one");
}

#[test]
fn a_motion_file_that_is_missing_or_malformed_is_an_error_naming_it() {
    let dir = scratch("motion-files-bad");
    let file = scenario(&dir, "table { file = \"lift.csv\"  units = [s, mm] }");
    let check = |f: &Path| {
        let o = Command::new(env!("CARGO_BIN_EXE_sphwave")).arg("check").arg(f).output().unwrap();
        (o.status.success(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (ok, err) = check(&file);
    assert!(!ok, "{err}");
    assert!(err.contains("cannot use `lift.csv`") && err.contains("test1.wave:"), "{err}");
    std::fs::write(dir.join("lift.csv"), "0,0\n0.05,forty\n").unwrap();
    let (ok, err) = check(&file);
    assert!(!ok, "{err}");
    assert!(err.contains("line 2") && err.contains("0.05,forty"), "{err}");
    let no_units = scenario(&dir, "table { file = \"lift.csv\" }");
    let (_, err) = check(&no_units);
    assert!(err.contains("needs its `units`") && err.contains("units = [s, m]"), "{err}");
}

/// A flap turned by a CSV of angles (`units = [s, deg]`) is the flap of the same rows written
/// out, to the last bit of every angle; a length unit for a turn's values is refused, naming the
/// key and what it wants.
#[test]
fn a_flap_turned_by_a_csv_of_angles_is_the_same_rows_written_out() {
    let dir = scratch("motion-files-flap");
    std::fs::write(dir.join("flap.csv"), "time [s],angle [deg]\n0,0\n0.5,2.5\n1.5,-2.5\n2,0\n").unwrap();
    let base = include_str!("../scenarios/flap_flume_2d.wave");
    let wave = "motion = wave { height = $height  period = $period  depth = 0.5 m  ramp = 2 s  hinge = (0.45, 0) m }";
    assert!(base.contains(wave));
    let with = |motion: &str| {
        let path = dir.join("flap.wave");
        std::fs::write(&path, base.replace(wave, &format!("motion = {motion}"))).unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_sphwave")).arg("check").arg(&path).output().unwrap();
        (o.status.success(), String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr))
    };
    let (ok, from_file) = with("table { file = \"flap.csv\"  units = [s, deg]  hinge = (0.45, 0) m }");
    assert!(ok, "{from_file}");
    let rows =
        "table { rows = [(0 s, 0 deg), (0.5 s, 2.5 deg), (1.5 s, -2.5 deg), (2 s, 0 deg)]  hinge = (0.45, 0) m }";
    let (ok, written) = with(rows);
    assert!(ok, "{written}");
    let moving = |s: &str| s.lines().find(|l| l.starts_with("moving")).map(str::to_owned);
    assert_eq!(moving(&from_file), moving(&written));
    assert!(moving(&written).is_some_and(|l| l.contains("a table of 4 rows (rad)") && l.contains("turning about")));
    // The scenes' laws, value for value.
    let law = |text: &str| {
        let options = sphwave::scene::BuildOptions {
            inputs: sphwave::scene::inputs::InputFiles::Beside(dir.clone()),
            ..Default::default()
        };
        let c = sphwave::frontend::check_scenario(
            "flap.wave",
            text.as_bytes(),
            &options,
            &sphwave::plugin::HostCatalog::from_env(),
        );
        let scene = c.scene.unwrap_or_else(|| panic!("{:?}", c.diagnostics));
        scene.bodies.iter().find_map(|b| b.motion.clone()).unwrap().law
    };
    let text = |motion: &str| base.replace(wave, &format!("motion = {motion}"));
    assert_eq!(law(&text("table { file = \"flap.csv\"  units = [s, deg]  hinge = (0.45, 0) m }")), law(&text(rows)));
    let (ok, err) = with("table { file = \"flap.csv\"  units = [s, mm]  hinge = (0.45, 0) m }");
    assert!(!ok && err.contains("`mm` is not a unit of an angle"), "{err}");
}
