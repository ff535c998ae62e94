//! A whole run through the library alone, no command line: the scenario checked by the front
//! end, the scene filled, its plugins and simulation started by `session`, and `session::drive`
//! stepping it to its end while hooks of the test's own write the probes and the VTK frames.

use std::path::PathBuf;

use sphwave::frontend::check_scenario;
use sphwave::health::HealthMonitor;
use sphwave::output::vtk::VtkWriter;
use sphwave::particles::fill;
use sphwave::plugin::HostCatalog;
use sphwave::probes::ProbeSet;
use sphwave::scene::BuildOptions;
use sphwave::session::{drive, load_plugins, start_simulation, End, RunEnd, RunHooks};
use sphwave::solver::Simulation;

/// What this caller records: a frame before each step, the probes after it.
struct Recorder {
    sim: Simulation,
    health: HealthMonitor,
    probes: ProbeSet,
    vtk: VtkWriter,
    steps_seen: u64,
}

impl RunHooks for Recorder {
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>) {
        (&mut self.sim, Some(&mut self.health))
    }

    fn before_step(&mut self) -> Result<(), String> {
        self.vtk.write_frame(&self.sim).map_err(|e| e.to_string())
    }

    fn after_step(&mut self) -> Result<(), String> {
        self.steps_seen += 1;
        self.probes.sample(&self.sim.view()).map_err(|e| e.to_string())
    }
}

#[test]
fn a_scene_runs_to_its_end_through_the_library_writing_probes_and_vtk() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("scenarios/spheric_test1.wave"))
        .unwrap()
        .replace("param dp = 12 mm", "param dp = 30 mm")
        .replace("end_time = 2 s", "end_time = 0.05 s")
        .replace("vtk { every = 20 ms", "vtk { every = 10 ms");
    let options = BuildOptions { name: "spheric_test1".into(), ..Default::default() };
    let checked = check_scenario("library.wave", text.as_bytes(), &options, &HostCatalog::from_env());
    let (scene, layout) = (checked.scene.expect("a valid scene"), checked.layout.unwrap());
    let sim = start_simulation(&scene, fill(&scene, &layout), load_plugins(&scene).unwrap()).unwrap();
    let folder = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("session-api-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).unwrap();
    let mut recorder = Recorder {
        health: HealthMonitor::new(&scene, &layout, &sim),
        probes: ProbeSet::new(&scene, &folder).unwrap(),
        vtk: VtkWriter::new(&scene, &folder).unwrap(),
        sim,
        steps_seen: 0,
    };
    let end = drive(End::Time(scene.solver.end_time), &mut recorder);
    assert!(matches!(end, RunEnd::Completed), "{end:?}");
    // Landed on the end time, every step seen by the hooks.
    assert!((recorder.sim.time - 0.05).abs() < 1e-12, "t = {}", recorder.sim.time);
    assert_eq!(recorder.steps_seen, recorder.sim.steps);
    recorder.probes.finish().unwrap();
    // The force probe: a header and a row per step (at 30 mm a step, 0.44 ms, is longer than
    // the probe's 0.1 ms, so it samples every step).
    let csv = std::fs::read_to_string(folder.join("probes/column_force.csv")).unwrap();
    let rows = (csv.lines().count() - 1) as u64;
    assert!(csv.starts_with("t,fx"), "{}", &csv[..40.min(csv.len())]);
    let steps = recorder.sim.steps;
    assert!((steps..=steps + 1).contains(&rows), "{rows} force samples in {steps} steps");
    // The VTK frames at 0, 10, ..., 50 ms, listed in the collection ParaView opens.
    let pvd = std::fs::read_to_string(folder.join("vtk/particles.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count(), 6, "{pvd}");
    let _ = std::fs::remove_dir_all(&folder);
}
