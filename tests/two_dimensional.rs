//! 2D scenes (`dimension 2`, the x-z plane): the 2D kernel on a lattice, a hydrostatic still
//! tank with each boundary plugin, the classic dam break with its surge front written by a
//! front probe, and the errors a 3D habit gets in a 2D scene.

mod common;

use common::hydrostatic::{hydrostatic_balance, HydrostaticPoints};
use common::scenes::scene_of;
use nalgebra::{Matrix2, Vector2, Vector3};
use sphwave::frontend::check_scenario;
use sphwave::kernel::CubicSpline;
use sphwave::plugin::{HostCatalog, PluginSearch};
use sphwave::scene::BuildOptions;

const DAM_BREAK: &str = include_str!("../scenarios/dam_break_2d.wave");

fn still_tank_2d(depth: f64) -> String {
    common::scenes::still_tank_2d(depth, 3, "seed")
}

#[test]
fn kernel_sums_on_a_2d_lattice_reproduce_one_and_the_identity_gradient() {
    let dp = 0.01;
    let k = CubicSpline::new(1.3 * dp, 2);
    let (mut sum, mut grad, mut moment) = (0.0, Vector2::zeros(), Matrix2::zeros());
    let area = dp * dp;
    for i in -4i32..=4 {
        for j in -4i32..=4 {
            let rb = Vector2::new(i as f64, j as f64) * dp;
            let rab = -rb; // particle a at the origin
            let g = rab * k.grad_over_r(rab.norm());
            sum += area * k.w(rab.norm());
            grad += g * area;
            moment += rb * g.transpose() * area;
        }
    }
    // σ = 10 / (7π) makes the 2D sum one; the 3D σ = 1/π with h⁻³ would not even have the
    // right units.
    assert!((sum - 1.0).abs() < 0.01, "Σ V W = {sum}");
    assert!(grad.norm() < 1e-9, "Σ V ∇W = {grad}");
    // The 2D lattice sum of the gradient moment is 1.0105 at h = 1.3 dp (the kernel's own
    // discretisation error; 3D gives under 1%).
    let identity_error = (moment - Matrix2::identity()).abs().max();
    assert!(identity_error < 0.015, "Σ V r ⊗ ∇W = {moment}");
}

#[test]
fn a_2d_scene_fills_one_row_at_y_0_with_area_over_spacing_squared_particles() {
    let (scene, layout) = scene_of(&still_tank_2d(0.12), &[], &PluginSearch::from_env());
    assert_eq!(scene.dimension.count(), 2);
    let filled = sphwave::particles::fill(&scene, &layout);
    assert_eq!(filled.fluid.positions.len(), 20 * 12, "0.2 m x 0.12 m at 10 mm");
    assert!(filled.fluid.positions.iter().all(|p| p.y == 0.0));
    assert!(filled.boundary.positions.iter().all(|p| p.y == 0.0));
    // Three layers around the walls and floor and lid of a 0.2 m x 0.25 m tank: every layer a
    // rectangle's perimeter, no y faces at all.
    let per_layer = |k: f64| {
        let d = (0.5 + k) * 0.01;
        let (nx, nz) = (((0.2 + 2.0 * d) / 0.01f64).round(), ((0.25 + 2.0 * d) / 0.01f64).round());
        2.0 * (nx + nz)
    };
    let expected: f64 = (0..3).map(|k| per_layer(k as f64)).sum();
    assert_eq!(filled.boundary.positions.len(), expected as usize);
}

#[test]
fn a_2d_still_tank_reaches_hydrostatic_pressure_with_the_dynamic_boundary() {
    let depth = 0.12;
    let points = HydrostaticPoints { column: Vector3::new(0.1, 0.0, 0.0), depth };
    hydrostatic_balance(&still_tank_2d(depth), "dynamic", points);
}

#[test]
fn a_2d_still_tank_reaches_hydrostatic_pressure_with_the_repulsive_boundary() {
    let depth = 0.12;
    let points = HydrostaticPoints { column: Vector3::new(0.1, 0.0, 0.0), depth };
    hydrostatic_balance(&still_tank_2d(depth), "repulsive", points);
}

/// The scenario's dam break at 10 mm through `sphwave run`: the front probe's CSV against what
/// the physics allows. Z = x/a, T = t sqrt(2 g / a), a = 0.25 m.
/// - The front starts at the column's face (Z = 1) and never moves back by more than a spacing.
/// - It never outruns Ritter's ideal (frictionless, shallow-water) front speed 2 sqrt(g a), the
///   upper bound every experiment stays under.
/// - At T = 2 it stands where the experiments and SPH put it: Martin & Moyce's square column
///   and the SPH literature give Z between about 2.2 and 2.6 there; 1.9 to 2.9 allows for the
///   coarse spacing. (Measured: Z = 2.48 at 5 mm.)
#[test]
fn the_2d_dam_break_front_probe_follows_the_surge() {
    let out = std::env::temp_dir().join(format!("sphwave-2d-dam-break-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let result = common::sphwave(&[
        "run",
        "scenarios/dam_break_2d.wave",
        "--set",
        "dp=10mm",
        "--out",
        out.to_str().unwrap(),
        "--until",
        "0.3s",
    ]);
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    let text = std::fs::read_to_string(out.join("probes/surge_front.csv")).expect("front probe written");
    // The VTK frames of a 2D run: points in the x-z plane, y = 0 (ParaView shows them flat).
    let frame = std::fs::read_dir(out.join("vtk"))
        .expect("VTK written")
        .filter_map(Result::ok)
        .find(|e| e.path().extension().is_some_and(|x| x == "vtu"))
        .expect("a particle frame");
    let vtk = vtkio::Vtk::import(frame.path()).expect("the frame reads back");
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("an unstructured grid") };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else { panic!("an inline piece") };
    let points: Vec<f64> = piece.points.clone().cast_into::<f64>().expect("points");
    assert!(points.len() > 3 && points.chunks(3).all(|p| p[1] == 0.0), "every point at y = 0");
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
        .map(|l| {
            let mut v = l.split(',').map(|x| x.trim().parse::<f64>().expect("a number"));
            (v.next().unwrap(), v.next().unwrap())
        })
        .collect();
    let _ = std::fs::remove_dir_all(&out);
    let (a, g, dp): (f64, f64, f64) = (0.25, 9.81, 0.01);
    let scale = (2.0 * g / a).sqrt();
    assert!(rows.len() > 250, "one sample a millisecond to 0.3 s: {}", rows.len());
    assert!((rows[0].1 - a).abs() < 1e-6, "the front starts at the column's face: {}", rows[0].1);
    let ritter = 2.0 * (g * a).sqrt();
    for pair in rows.windows(10) {
        let (t0, x0) = pair[0];
        let (t1, x1) = pair[9];
        assert!(x1 > x0 - dp, "the front went back from {x0} to {x1} m between {t0} and {t1} s");
        let speed = (x1 - x0) / (t1 - t0);
        assert!(speed < ritter, "front speed {speed:.2} m/s at {t0} s beats Ritter's {ritter:.2} m/s");
    }
    let at_t2 = rows.iter().find(|(t, _)| t * scale >= 2.0).expect("the run reaches T = 2").1 / a;
    assert!((1.9..2.9).contains(&at_t2), "Z = {at_t2:.2} at T = 2");
}

fn errors_of(text: &str) -> Vec<(String, Option<String>)> {
    let options = BuildOptions { name: "test".into(), ..Default::default() };
    let checked = check_scenario("case.wave", text.as_bytes(), &options, &HostCatalog::from_env());
    checked.diagnostics.iter().filter(|d| d.is_error()).map(|d| (d.message.clone(), d.hints.first().cloned())).collect()
}

#[test]
fn a_3d_point_in_a_2d_scene_is_an_error_with_a_hint() {
    let text = DAM_BREAK.replace("max = (0.25, 0.25) m", "max = (0.25, 0.1, 0.25) m");
    let errors = errors_of(&text);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].0.contains("this scene is 2D"), "{errors:?}");
    assert!(errors[0].1.as_deref().unwrap_or("").contains("(x, z)"), "{errors:?}");
}

#[test]
fn a_2d_point_in_a_3d_scene_points_at_dimension_2() {
    let text = DAM_BREAK.replace("dimension 2", "");
    let errors = errors_of(&text);
    assert!(!errors.is_empty());
    assert!(errors.iter().all(|(_, hint)| hint.as_deref().unwrap_or("").contains("dimension 2")), "{errors:?}");
}

#[test]
fn a_gate_across_y_and_a_dimension_of_4_are_refused_in_words() {
    let gate = DAM_BREAK.replace("probe front", "gate g { y = 0.1 m  motion = instant }\nprobe front");
    assert!(errors_of(&gate).iter().any(|(m, _)| m.contains("across y")), "{:?}", errors_of(&gate));
    let four = DAM_BREAK.replace("dimension 2", "dimension 4");
    assert!(errors_of(&four).iter().any(|(m, _)| m.contains("2 or 3")), "{:?}", errors_of(&four));
    let twice = DAM_BREAK.replace("dimension 2", "dimension 2\ndimension 2");
    assert!(errors_of(&twice).iter().any(|(m, _)| m.contains("one `dimension`")), "{:?}", errors_of(&twice));
}

/// The text between the first pair of backticks.
fn quoted(text: &str) -> &str {
    text.split('`').nth(1).unwrap_or_else(|| panic!("nothing quoted in `{text}`"))
}

#[test]
fn hints_in_a_2d_scene_give_2d_values_that_lead_to_a_valid_file() {
    // Issue 15, item 3: each hint, followed to the letter, gives a valid 2D file.
    let without_min = DAM_BREAK.replacen("tank {\n  min = (0, 0) m\n", "tank {\n", 1);
    let errors = errors_of(&without_min);
    let hint = errors[0].1.clone().expect("a hint");
    assert_eq!(quoted(&hint), "min = (0, 0) m", "{errors:?}");
    let fixed = without_min.replacen("tank {\n", &format!("tank {{\n  {}\n", quoted(&hint)), 1);
    assert!(errors_of(&fixed).is_empty(), "{:?}", errors_of(&fixed));

    let probe = "probe velocity v { every = 1 ms }\n";
    let errors = errors_of(&format!("{DAM_BREAK}\n{probe}"));
    let hint = errors[0].1.clone().expect("a hint");
    assert_eq!(quoted(&hint), "at = (0.8, 0.03) m", "{errors:?}");
    let fixed = format!("{DAM_BREAK}\nprobe velocity v {{ every = 1 ms  {} }}\n", quoted(&hint));
    assert!(errors_of(&fixed).is_empty(), "{:?}", errors_of(&fixed));

    let errors = errors_of(&format!("{DAM_BREAK}\nprobe velocity v {{ every = 1 ms  at = 0.3 m }}\n"));
    assert!(errors[0].0.contains("`(0, 1) m`"), "{errors:?}");

    let without_tank = DAM_BREAK.replacen("tank {\n  min = (0, 0) m\n  max = (1.5, 0.5) m\n  top = closed\n}", "", 1);
    let errors = errors_of(&without_tank);
    let hint = errors[0].1.clone().expect("a hint");
    let fixed = format!("{without_tank}\n{}\n", quoted(&hint));
    assert!(errors_of(&fixed).is_empty(), "{hint}: {:?}", errors_of(&fixed));

    let without_water = DAM_BREAK.replacen("water column {\n  min = (0, 0) m\n  max = (0.25, 0.25) m\n}", "", 1);
    let errors = errors_of(&without_water);
    let hint = errors[0].1.clone().expect("a hint");
    let fixed = format!("{without_water}\n{}\n", quoted(&hint));
    assert!(errors_of(&fixed).is_empty(), "{hint}: {:?}", errors_of(&fixed));
}

#[test]
fn check_writes_a_2d_gauge_and_point_as_the_scenario_does() {
    let text = format!("{DAM_BREAK}\nprobe velocity v {{ every = 1 ms  at = (0.8, 0.03) m }}\n");
    let dir = std::env::temp_dir().join(format!("sphwave-2d-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("d.wave"), text).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .arg("check")
        .arg(dir.join("d.wave"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("free-surface height at x = 0.5 m"), "{stdout}");
    assert!(stdout.contains("velocity at (0.8, 0.03) m"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}
