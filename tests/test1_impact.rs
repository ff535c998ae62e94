//! SPHERIC Test 1 at a coarse 30 mm spacing, through the command line as a user runs it: the
//! dam-break front must hit the column at the right time with a force of the right size.

use std::process::Command;

/// (t, fx_filtered) rows of a filtered force CSV.
fn filtered_fx(path: &std::path::Path) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(path).expect("filtered force file");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,fx_filtered,fy_filtered,fz_filtered,impulse"));
    lines
        .map(|l| {
            let cols: Vec<f64> = l.split(',').map(|c| c.parse().expect("number")).collect();
            (cols[0], cols[1])
        })
        .collect()
}

#[test]
fn coarse_test1_hits_the_column_between_025_and_045_s_with_a_peak_of_10_to_100_n() {
    let out = std::env::temp_dir().join(format!("sphwave-test1-{}", std::process::id()));
    let status = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", "scenarios/spheric_test1.wave", "--set", "dp=30mm", "--until", "0.6s", "--force", "--out"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sphwave runs");
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let raw = std::fs::read_to_string(out.join("probes/column_force.csv")).expect("raw force file");
    assert!(raw.starts_with("t,fx,fy,fz\n"));
    let series = filtered_fx(&out.join("probes/column_force.filtered.csv"));
    assert!(series.last().unwrap().0 >= 0.59, "the run reached 0.6 s");
    let before: Vec<&(f64, f64)> = series.iter().filter(|(t, _)| *t < 0.25).collect();
    assert!(before.iter().all(|(_, f)| f.abs() < 5.0), "no force before the front arrives");
    let arrival = series.iter().find(|(_, f)| *f > 5.0).map(|(t, _)| *t).expect("the force rises above 5 N");
    assert!((0.25..=0.45).contains(&arrival), "arrival at {arrival} s");
    let peak = series.iter().map(|(_, f)| *f).fold(f64::MIN, f64::max);
    assert!((10.0..=100.0).contains(&peak), "peak filtered force {peak} N");
    let manifest = std::fs::read_to_string(out.join("manifest.json")).expect("manifest");
    assert!(manifest.contains("\"completed\""), "{manifest}");
    std::fs::remove_dir_all(&out).ok();
}
