//! The VTK files read back with the reference VTK library (PyPI `vtk` 9, driven by
//! `tests/vtk_python/check_frames.py`) hold what the solver held: point count, field names,
//! values, frame times, solid polygons. `.ci/run` installs `vtk` into a virtual environment and
//! sets `SPHWAVE_VTK_PYTHON` to its interpreter; without that variable (a developer machine with
//! no `vtk`), the test says so and checks nothing.

mod common;

use common::frames::step_until_frames;
use common::scenes::simulation;
use sphwave::output::vtk::VtkWriter;
use std::process::Command;

const SCENE: &str = r#"
fluid water { density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }
tank { min = (0, 0, 0) m  max = (0.4, 0.2, 0.3) m  top = open }
obstacle block { min = (0.25, 0.05, 0) m  max = (0.3, 0.1, 0.1) m }
water pool { min = (0, 0, 0) m  max = (0.2, 0.2, 0.15) m }
solver { spacing = 25 mm  end_time = 1 s  boundary = dynamic }
output { vtk { every = 2 ms  fields = [pressure, velocity, density] } }
"#;

#[test]
fn the_reference_vtk_reader_sees_what_the_solver_held() {
    let Some(python) = std::env::var_os("SPHWAVE_VTK_PYTHON") else {
        eprintln!("SPHWAVE_VTK_PYTHON is not set: skipping the PyPI vtk reader check (CI runs it)");
        return;
    };
    let dir = std::env::temp_dir().join(format!("sphwave-vtk-python-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (scene, mut sim) = simulation(SCENE, &[]);
    let mut writer = VtkWriter::new(&scene, &dir).unwrap();
    let times = step_until_frames(&mut writer, &mut sim, &dir.join("vtk"), 3);
    let view = sim.view();
    let (nf, nb) = (sim.fluid.len(), sim.boundary.len());
    let picks = [0, nf / 2, nf - 1];
    let pressure: Vec<String> = picks.iter().map(|&i| format!("[{i}, {}]", view.pressures[i])).collect();
    let velocity: Vec<String> = picks
        .iter()
        .map(|&i| format!("[{i}, [{}, {}, {}]]", view.velocities[i].x, view.velocities[i].y, view.velocities[i].z))
        .collect();
    let position: Vec<String> = picks
        .iter()
        .map(|&i| format!("[{i}, [{}, {}, {}]]", view.positions[i].x, view.positions[i].y, view.positions[i].z))
        .chain(std::iter::once(format!(
            "[{}, [{}, {}, {}]]",
            nf, sim.boundary.pos[0].x, sim.boundary.pos[0].y, sim.boundary.pos[0].z
        )))
        .collect();
    let times_json: Vec<String> = times.iter().map(|t| format!("{t:?}")).collect();
    // An open tank has 5 faces; the obstacle 6.
    let expected = format!(
        r#"{{"times": [{}], "points": {}, "fields": ["pressure", "velocity", "density"], "pressure": [{}], "velocity": [{}], "position": [{}], "polygons": 11}}"#,
        times_json.join(", "),
        nf + nb,
        pressure.join(", "),
        velocity.join(", "),
        position.join(", ")
    );
    let expected_path = dir.join("expected.json");
    std::fs::write(&expected_path, expected).unwrap();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/vtk_python/check_frames.py");
    let out = Command::new(python).arg(script).arg(dir.join("vtk")).arg(&expected_path).output().expect("python runs");
    assert!(out.status.success(), "{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    println!("{}", String::from_utf8_lossy(&out.stdout));
    std::fs::remove_dir_all(&dir).ok();
}
