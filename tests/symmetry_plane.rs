//! Symmetry planes: a symmetric scene run whole and as its half (cut by a `symmetry` plane with
//! sphwave's own reflection) gives the same probe results, with half the particles; the errors of a
//! misplaced plane or a wall model named as its model.
//!
//! The scene (tests/data/symmetry/): a 2D column of water in the middle of a tank collapses both
//! ways and runs over a block on each side. The two runs are the same computation until the
//! surge breaks over the block (0.2 s), after which the splash makes any two SPH runs part, so
//! there the integrals are compared instead.

mod common;

use sphwave::frontend::check_scenario;
use sphwave::plugin::HostCatalog;
use sphwave::scene::BuildOptions;

const WHOLE: &str = "tests/data/symmetry/whole_2d.wave";
const HALF: &str = "tests/data/symmetry/half_2d.wave";

/// (t, value) rows of one probe column of a run.
fn probe(run: &std::path::Path, name: &str) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(run.join(format!("probes/{name}.csv"))).expect("probe written");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
        .map(|l| {
            let mut v = l.split(',').map(|x| x.trim().parse::<f64>().expect("a number"));
            (v.next().unwrap(), v.next().unwrap())
        })
        .collect()
}

/// Runs `file` with `boundary` into a fresh folder; returns it and the particle count.
fn run(file: &str, boundary: &str) -> (std::path::PathBuf, u64) {
    let stem = std::path::Path::new(file).file_stem().unwrap().to_string_lossy().into_owned();
    let out = std::env::temp_dir().join(format!("sphwave-symmetry-{stem}-{boundary}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let set = format!("boundary={boundary}");
    let result = common::sphwave(&["run", file, "--set", &set, "--out", out.to_str().unwrap()]);
    assert!(result.status.success(), "{file}: {}", String::from_utf8_lossy(&result.stderr));
    let manifest = std::fs::read_to_string(out.join("manifest.json")).expect("manifest");
    let json: serde_json::Value = serde_json::from_str(&manifest).expect("manifest is JSON");
    let boundary: u64 = json["particles"]["boundary"]
        .as_array()
        .expect("boundary counts")
        .iter()
        .map(|b| b["count"].as_u64().unwrap())
        .sum();
    let particles = json["particles"]["fluid"].as_u64().expect("fluid count") + boundary;
    (out, particles)
}

fn whole_and_half_agree(boundary: &str) {
    let (whole, whole_particles) = run(WHOLE, boundary);
    let (half, half_particles) = run(HALF, boundary);
    // Half the fluid and about half the walls: the wall particles within reach of the plane on
    // its far side are the only extra.
    let ratio = half_particles as f64 / whole_particles as f64;
    assert!(ratio < 0.53, "{boundary}: {half_particles} particles in the half, {whole_particles} whole");

    let (fw, fh) = (probe(&whole, "front"), probe(&half, "front"));
    assert_eq!(fw.len(), fh.len());
    for (w, h) in fw.iter().zip(&fh).filter(|(w, _)| w.0 <= 0.2) {
        assert!((w.1 - h.1).abs() < 1e-3, "{boundary}: front at t = {} s: whole {} m, half {} m", w.0, w.1, h.1);
    }
    let impulse =
        |rows: &[(f64, f64)]| rows.windows(2).map(|p| 0.5 * (p[0].1 + p[1].1) * (p[1].0 - p[0].0)).sum::<f64>();
    let (iw, ih) = (impulse(&probe(&whole, "block")), impulse(&probe(&half, "block")));
    assert!(iw > 10.0, "{boundary}: the surge pushes the block: impulse {iw} N s/m");
    assert!((ih / iw - 1.0).abs() < 0.10, "{boundary}: impulse on the block: whole {iw:.2}, half {ih:.2} N s/m");
    let mean = |rows: &[(f64, f64)]| rows.iter().map(|r| r.1).sum::<f64>() / rows.len() as f64;
    let (gw, gh) = (mean(&probe(&whole, "gauge")), mean(&probe(&half, "gauge")));
    assert!((gh / gw - 1.0).abs() < 0.05, "{boundary}: mean surface height: whole {gw:.4}, half {gh:.4} m");
    println!(
        "{boundary}: particles {half_particles}/{whole_particles} = {ratio:.3}; block impulse {iw:.3} / {ih:.3} N s/m; \
         mean gauge {gw:.4} / {gh:.4} m"
    );
    let _ = std::fs::remove_dir_all(&whole);
    let _ = std::fs::remove_dir_all(&half);
}

#[test]
fn a_symmetric_scene_run_as_its_half_matches_the_whole_with_the_dynamic_wall() {
    whole_and_half_agree("dynamic");
}

#[test]
fn a_symmetric_scene_run_as_its_half_matches_the_whole_with_the_repulsive_wall() {
    whole_and_half_agree("repulsive");
}

fn first_error(text: &str) -> String {
    let options = BuildOptions { name: "test".into(), ..Default::default() };
    let checked = check_scenario("case.wave", text.as_bytes(), &options, &HostCatalog::from_env());
    let error = checked.diagnostics.iter().find(|d| d.is_error()).expect("an error");
    format!("{} {}", error.message, error.hints.join(" "))
}

#[test]
fn a_plane_off_the_tank_face_or_a_wall_model_as_its_model_is_refused_in_words() {
    let half = std::fs::read_to_string(common::repo_root().join(HALF)).unwrap();
    let off = half.replace("normal = x  at = 0 m", "normal = x  at = 0.1 m");
    assert!(first_error(&off).contains("not on a face of the tank"), "{}", first_error(&off));
    // The images are geometry, not a model: `mirror` (or nothing) is the only model there is.
    let wall = half.replace("model = mirror", "model = dynamic");
    assert!(first_error(&wall).contains("`dynamic` is not a model of symmetry plane"), "{}", first_error(&wall));
    let unwritten = half.replace("  model = mirror", "");
    let options = BuildOptions { name: "test".into(), ..Default::default() };
    let checked = check_scenario("case.wave", unwritten.as_bytes(), &options, &HostCatalog::from_env());
    assert!(checked.scene.is_some_and(|s| s.symmetry.len() == 1), "{:?}", checked.diagnostics);
    let upright = half.replace("normal = x", "normal = z");
    assert!(first_error(&upright).contains("stand upright"), "{}", first_error(&upright));
    // `mirror` was a plugin once; it is no wall model now, nor any plugin.
    let as_wall = half.replace("boundary = $boundary", "boundary = mirror");
    assert!(first_error(&as_wall).contains("available: dynamic, mdbc, repulsive"), "{}", first_error(&as_wall));
}

#[test]
fn two_perpendicular_symmetry_planes_are_refused_with_the_reason() {
    // The doubly reflected images near their common edge are not made: refused, in words.
    let half = std::fs::read_to_string(common::repo_root().join("scenarios/symmetric_column_half.wave")).unwrap();
    let quarter = half.replace(
        "symmetry centre_line {",
        "symmetry upstream { normal = x  at = 0 m  model = mirror }\nsymmetry centre_line {",
    );
    let error = first_error(&quarter);
    assert!(error.contains("meet at right angles") && error.contains("reflected across both"), "{error}");
    // Two parallel planes (the two ends of a 2D tank) are not affected.
    let whole = std::fs::read_to_string(common::repo_root().join(HALF)).unwrap();
    let both_ends = whole
        .replace("symmetry centre {", "symmetry far_end { normal = x  at = 0.6 m  model = mirror }\nsymmetry centre {");
    let options = BuildOptions { name: "test".into(), ..Default::default() };
    let checked = check_scenario("case.wave", both_ends.as_bytes(), &options, &HostCatalog::from_env());
    assert!(checked.diagnostics.iter().all(|d| !d.message.contains("right angles")), "{:?}", checked.diagnostics);
}
