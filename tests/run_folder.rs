//! The run folder never overwrites a finished run by accident, and the manifest says what ran.

use std::path::PathBuf;

use sphwave::frontend::check_scenario;
use sphwave::output::{Manifest, OutputError, RecordedValue, RunFolder, RunStatus};
use sphwave::particles::{BodyCount, FillReport};
use sphwave::probes::ProbeSummary;
use sphwave::scene::{BodyId, BuildOptions};

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphwave-run-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

const SCENARIO: &str = "scenarios/spheric_test1.wave";

#[test]
fn a_run_folder_copies_the_scenario_and_creates_probes() {
    let outer = temp_dir("create");
    let dir = outer.join("runs/spheric_test1");
    let folder = RunFolder::create(&dir, SCENARIO.as_ref(), false).unwrap();
    assert!(folder.probes_dir().is_dir());
    assert_eq!(std::fs::read(dir.join("spheric_test1.wave")).unwrap(), std::fs::read(SCENARIO).unwrap());
    assert_eq!(RunFolder::default_for(SCENARIO.as_ref()), PathBuf::from("runs/spheric_test1"));
    std::fs::remove_dir_all(&outer).unwrap();
}

#[test]
fn an_existing_non_empty_folder_is_refused_without_force_and_kept() {
    let dir = temp_dir("refuse");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("old_result.csv"), "t,fx\n0,1\n").unwrap();
    let err = RunFolder::create(&dir, SCENARIO.as_ref(), false).unwrap_err();
    assert!(matches!(err, OutputError::NotEmpty { .. }));
    assert!(err.to_string().contains(&dir.display().to_string()), "the message names the folder: {err}");
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["old_result.csv"], "nothing added, nothing deleted");
    assert_eq!(std::fs::read_to_string(dir.join("old_result.csv")).unwrap(), "t,fx\n0,1\n");
    // Forced: writes into it, keeps the unrelated file.
    RunFolder::create(&dir, SCENARIO.as_ref(), true).unwrap();
    assert!(dir.join("old_result.csv").exists() && dir.join("probes").is_dir());
    // An empty folder is fine without force.
    let empty = temp_dir("refuse-empty");
    std::fs::create_dir_all(&empty).unwrap();
    RunFolder::create(&empty, SCENARIO.as_ref(), false).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&empty).unwrap();
}

#[test]
fn a_file_in_the_way_is_a_clear_error() {
    let dir = temp_dir("file");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("not_a_folder");
    std::fs::write(&file, "x").unwrap();
    let err = RunFolder::create(&file, SCENARIO.as_ref(), true).unwrap_err();
    assert!(matches!(err, OutputError::NotAFolder { .. }), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_manifest_records_the_run_and_round_trips() {
    let bytes = std::fs::read(SCENARIO).unwrap();
    let options = BuildOptions { name: "spheric_test1".into(), variant: Some("H".into()), ..Default::default() };
    let scene = check_scenario("spheric_test1.wave", &bytes, &options, &sphwave::plugin::HostCatalog::from_env())
        .scene
        .expect("the example scenario checks");
    let fill = FillReport {
        fluid_count: 1000,
        boundary_counts: vec![BodyCount { body: BodyId(0), count: 300 }, BodyCount { body: BodyId(1), count: 40 }],
        ..Default::default()
    };
    let mut m = Manifest::new(&scene, "spheric_test1.wave", &bytes, Some("H"), &fill);
    assert_eq!(m.run.status, RunStatus::Running);
    assert_eq!(m.scenario.fnv1a64.len(), 16);
    let dp = m.parameters.iter().find(|p| p.name == "dp").unwrap();
    assert_eq!(
        (&dp.value, dp.unit.as_deref(), dp.source.as_str()),
        (&RecordedValue::Number(0.005), Some("m"), "variant")
    );
    assert_eq!(m.boundary.name, "dynamic");
    assert_eq!(m.particles.boundary[1].body, "column");

    let dir = temp_dir("manifest");
    let folder = RunFolder::create(&dir, SCENARIO.as_ref(), false).unwrap();
    folder.write_manifest(&m).unwrap();
    let at_start = Manifest::from_json(&std::fs::read_to_string(folder.manifest_path()).unwrap()).unwrap();
    assert_eq!(at_start, m);

    m.finish(RunStatus::Failed("density blew up at step 12".into()), 2.0, 500, 0.25);
    m.probes.push(ProbeSummary {
        name: "column_force".into(),
        kind: "force".into(),
        samples: 3,
        figures: [("impulse_Ns".to_string(), 1.5)].into_iter().collect(),
    });
    folder.write_manifest(&m).unwrap();
    let text = std::fs::read_to_string(folder.manifest_path()).unwrap();
    assert!(text.contains("\"failed: density blew up at step 12\""));
    let back = Manifest::from_json(&text).unwrap();
    assert_eq!(back, m);
    // Every particle counts, fluid and boundary, as in `bench` and the run summary.
    let particles = m.particles.fluid + m.particles.boundary.iter().map(|b| b.count).sum::<usize>();
    assert!(m.particles.boundary.iter().any(|b| b.count > 0));
    assert_eq!(back.run.particle_steps_per_s, particles as f64 * 500.0 / 2.0);
    assert!(!folder.root().join("manifest.json.tmp").exists(), "the temporary file was renamed away");
    std::fs::remove_dir_all(&dir).unwrap();
}
