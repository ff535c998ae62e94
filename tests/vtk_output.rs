//! VTK output reads back as what the solver holds: every particle, exactly the fields asked for,
//! the solver's values; a collection listing each frame with its time; the solids as polygons.

#![allow(clippy::unnecessary_cast)] // fields are stored as f32, or f64 with `f64-fields`: the casts serve both

mod common;

use std::path::{Path, PathBuf};

use common::frames::step_until_frames;
use common::scenes::simulation;
use quick_xml::events::Event;
use sphwave::output::vtk::VtkWriter;
use vtkio::model::{Attribute, DataSet, Piece, PolyDataPiece, UnstructuredGridPiece};
use vtkio::Vtk;

/// A small closed tank with an obstacle and a pressure probe, writing `fields` every 2 ms.
fn scene_text(top: &str, fields: &str) -> String {
    format!(
        r#"
param dp = 25 mm
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 3 }}
tank {{ min = (0, 0, 0) m  max = (0.4, 0.2, 0.3) m  top = {top} }}
obstacle block {{ min = (0.25, 0.05, 0) m  max = (0.3, 0.1, 0.1) m }}
water pool {{ min = (0, 0, 0) m  max = (0.2, 0.2, 0.15) m }}
solver {{ spacing = $dp  end_time = 1 s  boundary = dynamic }}
probe pressure mid {{ at = (0.1, 0.1, 0.05) m  every = 1 ms }}
output {{ vtk {{ every = 2 ms  fields = [{fields}] }} }}
"#
    )
}

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphwave-vtk-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn grid_piece(path: &Path) -> UnstructuredGridPiece {
    let vtk = Vtk::import(path).unwrap_or_else(|e| panic!("{} does not read back: {e}", path.display()));
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("not an UnstructuredGrid") };
    let Some(Piece::Inline(piece)) = pieces.into_iter().next() else { panic!("no inline piece") };
    *piece
}

fn poly_piece(path: &Path) -> PolyDataPiece {
    let vtk = Vtk::import(path).unwrap_or_else(|e| panic!("{} does not read back: {e}", path.display()));
    let DataSet::PolyData { pieces, .. } = vtk.data else { panic!("not PolyData") };
    let Some(Piece::Inline(piece)) = pieces.into_iter().next() else { panic!("no inline piece") };
    *piece
}

fn array<T: vtkio::model::Scalar>(attributes: &[Attribute], name: &str) -> Vec<T> {
    let found = attributes.iter().find(|a| a.name() == name).unwrap_or_else(|| panic!("no array `{name}`"));
    let Attribute::DataArray(a) = found else { panic!("`{name}` is no data array") };
    a.data.cast_into::<T>().unwrap_or_else(|| panic!("`{name}` has another type"))
}

/// (timestep, file) of every DataSet in a `.pvd`.
fn collection_entries(path: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut entries = Vec::new();
    loop {
        match reader.read_event().expect("the collection is well-formed XML") {
            Event::Empty(e) | Event::Start(e) if e.name().as_ref() == b"DataSet" => {
                let attr = |key: &[u8]| {
                    let a = e.try_get_attribute(key).unwrap().unwrap_or_else(|| panic!("DataSet without {key:?}"));
                    a.unescape_value().unwrap().into_owned()
                };
                entries.push((attr(b"timestep").parse().unwrap(), attr(b"file")));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    entries
}

#[test]
fn frames_hold_every_particle_with_the_requested_fields_and_the_solver_values() {
    let dir = temp_dir("frames");
    let (scene, mut sim) = simulation(&scene_text("closed", "pressure, kind, body, velocity"), &[]);
    let mut writer = VtkWriter::new(&scene, &dir).unwrap();
    let times = step_until_frames(&mut writer, &mut sim, &dir.join("vtk"), 3);
    assert_eq!(times[0], 0.0, "the first frame is at t = 0");
    assert!(times[1] >= 0.002 && times[2] >= 0.004, "frames at multiples of every: {times:?}");

    // The last frame is of the state `sim` still holds.
    let piece = grid_piece(&dir.join("vtk/particles_00002.vtu"));
    let (nf, nb) = (sim.fluid.len(), sim.boundary.len());
    assert_eq!(piece.num_points(), nf + nb, "fluid then boundary, every particle");
    assert_eq!(piece.cells.types.len(), nf + nb, "one vertex cell per particle");
    let names: Vec<&str> = piece.data.point.iter().map(|a| a.name()).collect();
    assert_eq!(names, ["pressure", "kind", "body", "velocity"], "exactly the fields asked for, in order");

    let pressure: Vec<f32> = array(&piece.data.point, "pressure");
    for (i, (&written, &p)) in pressure.iter().zip(&sim.fluid.pressure).enumerate() {
        assert_eq!(written, p as f32, "pressure {i}");
    }
    for k in 0..nb {
        assert_eq!(pressure[nf + k], sim.boundary.pressure_of(k) as f32);
    }
    let kind: Vec<u8> = array(&piece.data.point, "kind");
    assert!(kind[..nf].iter().all(|&k| k == 0) && kind[nf..].iter().all(|&k| k == 1));
    let body: Vec<i32> = array(&piece.data.point, "body");
    assert!(body[..nf].iter().all(|&b| b == -1));
    assert!((0..nb).all(|k| body[nf + k] == sim.boundary.body[k] as i32));
    let velocity: Vec<f32> = array(&piece.data.point, "velocity");
    assert_eq!(velocity.len(), 3 * (nf + nb));
    let v = sim.view();
    for i in 0..nf {
        for c in 0..3 {
            assert_eq!(velocity[3 * i + c], v.velocities[i][c] as f32);
        }
    }
    let points: Vec<f32> = piece.points.cast_into().unwrap();
    assert_eq!(points[0], v.positions[0].x as f32);
    assert_eq!(points[3 * nf + 2], sim.boundary.pos[0].z as f32);

    let entries = collection_entries(&dir.join("vtk/particles.pvd"));
    assert_eq!(entries.len(), 3);
    for (k, (t, file)) in entries.iter().enumerate() {
        assert_eq!(*t, times[k], "frame {k} listed with its simulated time");
        assert_eq!(file, &format!("particles_{k:05}.vtu"));
        assert!(dir.join("vtk").join(file).is_file());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_last_frame_is_written_once_for_a_stopped_run() {
    let dir = temp_dir("last");
    let (scene, mut sim) = simulation(&scene_text("closed", "density"), &[]);
    let mut writer = VtkWriter::new(&scene, &dir).unwrap();
    writer.write_frame(&sim).unwrap();
    writer.write_last_frame(&sim).unwrap(); // same time as the t = 0 frame: nothing new
    sim.step().unwrap();
    writer.write_frame(&sim).unwrap(); // not due yet
    writer.write_last_frame(&sim).unwrap();
    let pvd = writer.collection_path().unwrap().to_path_buf();
    let entries = collection_entries(&pvd);
    assert_eq!(entries.iter().map(|e| e.0).collect::<Vec<_>>(), [0.0, sim.time]);
    let piece = grid_piece(&dir.join("vtk/particles_00001.vtu"));
    let names: Vec<&str> = piece.data.point.iter().map(|a| a.name()).collect();
    assert_eq!(names, ["density"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn geometry_has_a_polygon_per_face_and_the_probes_their_points() {
    for (top, tank_faces) in [("closed", 6), ("open", 5)] {
        let dir = temp_dir(&format!("geometry-{top}"));
        let (scene, _sim) = simulation(&scene_text(top, "pressure"), &[]);
        VtkWriter::new(&scene, &dir).unwrap();
        let geometry = poly_piece(&dir.join("vtk/geometry.vtp"));
        assert_eq!(geometry.num_polys(), tank_faces + 6, "tank ({top} top) and one obstacle box");
        let body: Vec<i32> = array(&geometry.data.cell, "body");
        assert_eq!(body.iter().filter(|&&b| b == 0).count(), tank_faces);
        assert_eq!(body.iter().filter(|&&b| b == 1).count(), 6);
        let probes = poly_piece(&dir.join("vtk/probes.vtp"));
        assert_eq!(probes.num_points(), 1);
        assert_eq!(array::<i32>(&probes.data.point, "probe"), [0]);
        let at: Vec<f64> = probes.points.cast_into().unwrap();
        assert_eq!(at, [0.1, 0.1, 0.05]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn without_vtk_output_nothing_is_written() {
    let dir = temp_dir("none");
    let text = scene_text("closed", "pressure").replace("output {", "# output {");
    let text = text.lines().filter(|l| !l.starts_with("# output")).collect::<Vec<_>>().join("\n");
    let (scene, sim) = simulation(&text, &[]);
    let mut writer = VtkWriter::new(&scene, &dir).unwrap();
    writer.write_frame(&sim).unwrap();
    writer.write_last_frame(&sim).unwrap();
    assert!(writer.collection_path().is_none());
    assert!(!dir.join("vtk").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_lifting_gate_is_drawn_where_it_stands_in_every_frame() {
    let dir = temp_dir("gate");
    let text = r#"
fluid water { density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed  eos = tait }
tank { min = (0, 0, 0) m  max = (0.4, 0.2, 0.3) m  top = open }
water pool { min = (0, 0, 0) m  max = (0.2, 0.2, 0.15) m }
gate gate { x = 0.2 m  top = 0.2 m  motion = lift { speed = 2 m/s } }
solver { spacing = 25 mm  end_time = 1 s  boundary = dynamic }
output { vtk { every = 2 ms  fields = [pressure] } }
"#;
    let (scene, mut sim) = simulation(text, &[]);
    let mut writer = VtkWriter::new(&scene, &dir).unwrap();
    let times = step_until_frames(&mut writer, &mut sim, &dir.join("vtk"), 3);
    // The fixed solids leave the gate out; each gate frame has its plate raised by 2 m/s × t.
    assert_eq!(poly_piece(&dir.join("vtk/geometry.vtp")).num_polys(), 5, "the open tank only");
    for (k, t) in times.iter().enumerate() {
        let plate = poly_piece(&dir.join(format!("vtk/moving_{k:05}.vtp")));
        assert_eq!(plate.num_polys(), 1);
        let z: Vec<f32> = plate.points.cast_into::<f32>().unwrap().chunks(3).map(|p| p[2]).collect();
        let bottom = z.iter().copied().fold(f32::MAX, f32::min) as f64;
        let top = z.iter().copied().fold(f32::MIN, f32::max) as f64;
        assert!((bottom - 2.0 * t).abs() < 1e-6, "frame {k} at t = {t}: plate bottom at {bottom}");
        assert!((top - (0.2 + 2.0 * t)).abs() < 1e-6, "frame {k}: plate top at {top}");
    }
    assert_eq!(collection_entries(&dir.join("vtk/moving.pvd")).len(), 3);
    std::fs::remove_dir_all(&dir).unwrap();
}
