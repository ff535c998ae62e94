//! Probe histories of this build against committed references (`tests/data/regression/`,
//! recorded by `scripts/record_regression.sh`): SPHERIC Test 1 at 30 mm to 0.35 s, the wave's
//! arrival and its first impact on the column (0.29–0.32 s), with the repulsive and the dynamic
//! wall, compared row by row with the tolerances below through `sphwave compare`. These judge
//! changes that alter the last bits (another order of summation) where a byte-identity test can
//! only say "different"; a change of the physics fails them.
//!
//! How the tolerances were chosen (measured with the repulsive wall): a change of 10⁻⁶ in the
//! sound factor, the size of a last-bit change in a term, moved fx by at most 0.069 N (of an
//! 85 N peak), the filtered fx by 0.055 N, the impulse by 5.0e-4 N s, a velocity sample by one
//! time step (4.3e-4 s; the bound allows two, under the 1 ms sampling interval) and its value
//! by 6.3e-3 m/s, the kernel sum by 3.1e-4; a change of 1 %
//! in the sound factor moved the velocities by 0.19 m/s and the kernel sum by 0.057, and the
//! force history lost rows. The bounds sit between: about 5 times the first, below the second.

mod common;

use std::path::PathBuf;

use sphwave::output::plots::Table;
use sphwave::validation::history::{compare_files, compare_tables, Tolerance, Tolerances};

/// Per column: (name, relative, absolute).
const TOLERANCES: &[(&str, f64, f64)] = &[
    ("t", 0.0, 9e-4),
    ("fx", 0.0, 0.4),
    ("fy", 0.0, 0.4),
    ("fz", 0.0, 0.4),
    ("fx_filtered", 0.0, 0.3),
    ("fy_filtered", 0.0, 0.3),
    ("fz_filtered", 0.0, 0.3),
    ("impulse", 0.0, 3e-3),
    ("u", 0.0, 0.03),
    ("v", 0.0, 0.03),
    ("w", 0.0, 0.03),
    ("kernel_sum", 0.0, 2e-3),
];

fn tolerances() -> Tolerances {
    Tolerances {
        // A column not listed must match exactly.
        default: Tolerance { rel: 0.0, abs: 0.0 },
        columns: TOLERANCES.iter().map(|&(n, rel, abs)| (n.to_string(), Tolerance { rel, abs })).collect(),
    }
}

fn reference(boundary: &str) -> PathBuf {
    common::repo_root().join(format!("tests/data/regression/spheric_test1_30mm_{boundary}"))
}

fn run(boundary: &str) -> PathBuf {
    let out = std::env::temp_dir().join(format!("sphwave-regression-{boundary}-{}", std::process::id()));
    let boundary_set = format!("boundary={boundary}");
    let args = ["run", "scenarios/spheric_test1.wave", "--set", "dp=30mm", "--set", &boundary_set, "--until", "0.35s"];
    let o = common::sphwave(&[&args[..], &["--out", out.to_str().unwrap(), "--force"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

fn compare_with_reference(boundary: &str) {
    let out = run(boundary);
    let reference = reference(boundary);
    let mut names: Vec<_> = std::fs::read_dir(&reference).unwrap().map(|e| e.unwrap().file_name()).collect();
    names.sort();
    assert_eq!(names.len(), 3, "{names:?}");
    for name in names {
        let c = compare_files(&reference.join(&name), &out.join("probes").join(&name), &tolerances()).unwrap();
        eprint!("{}", c.table());
        assert!(c.passed(), "{}", c.table());
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn the_repulsive_walls_histories_are_the_references_within_tolerances() {
    compare_with_reference("repulsive");
}

#[test]
fn the_dynamic_walls_histories_are_the_references_within_tolerances() {
    compare_with_reference("dynamic");
}

#[test]
fn a_change_past_a_tolerance_fails_and_the_command_exits_6() {
    let file = reference("repulsive").join("column_force.csv");
    let table = Table::read(&file).unwrap();
    assert!(compare_tables(&table, &table, &tolerances()).unwrap().iter().all(|c| c.failing_rows == 0));
    // 0.5 N more on one row of fx: past its 0.4 N.
    let mut moved = table.clone();
    let fx = moved.header.iter().position(|h| h == "fx").unwrap();
    moved.columns[fx][500] += 0.5;
    let verdicts = compare_tables(&table, &moved, &tolerances()).unwrap();
    let fx_verdict = &verdicts[fx];
    assert_eq!((fx_verdict.failing_rows, fx_verdict.worst_abs.1), (1, 500));
    // The command, on the file against a copy of it with that row changed.
    let dir = std::env::temp_dir().join(format!("sphwave-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let copy = dir.join("column_force.csv");
    let text = std::fs::read_to_string(&file).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut cells: Vec<String> = lines[501].split(',').map(String::from).collect();
    cells[fx] = format!("{}", cells[fx].parse::<f64>().unwrap() + 0.5);
    lines[501] = cells.join(",");
    std::fs::write(&copy, lines.join("\n") + "\n").unwrap();
    let same = common::sphwave(&["compare", file.to_str().unwrap(), file.to_str().unwrap()]);
    assert_eq!(same.status.code(), Some(0), "{}", String::from_utf8_lossy(&same.stdout));
    let o = common::sphwave(&["compare", file.to_str().unwrap(), copy.to_str().unwrap(), "--tolerance", "fx=0,0.4"]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(6), "{stdout}");
    assert!(stdout.contains("DIFFERENT") && stdout.contains("| fx "), "{stdout}");
    let within = common::sphwave(&["compare", file.to_str().unwrap(), copy.to_str().unwrap(), "--atol", "0.6"]);
    assert_eq!(within.status.code(), Some(0), "{}", String::from_utf8_lossy(&within.stdout));
    let _ = std::fs::remove_dir_all(&dir);
}
