//! Issue 18's polygon and mesh obstacles in the language: an STL column is the box column's
//! scene (same fluid, the column where the box is), and what is wrong with a polygon or an STL
//! file is refused where it is written, saying what is wrong.

use std::path::{Path, PathBuf};

use sphwave::frontend::check_scenario;
use sphwave::plugin::HostCatalog;
use sphwave::scenario::DiagnosticKind as K;
use sphwave::scene::inputs::InputFiles;
use sphwave::scene::{BodyKind, BuildOptions};

const BASE: &str = include_str!("../scenarios/spheric_test1.wave");
const STL_SCENE: &str = include_str!("../scenarios/spheric_test1_stl.wave");
const COLUMN_STL: &str = include_str!("../scenarios/meshes/column.stl");

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    dir
}

/// Every error of `text` read beside `dir`: (kind, line, column, message).
fn errors_in(dir: &Path, text: &str) -> Vec<(K, usize, usize, String)> {
    let options = BuildOptions { name: "t".into(), inputs: InputFiles::Beside(dir.into()), ..Default::default() };
    let c = check_scenario("t.wave", text.as_bytes(), &options, &HostCatalog::from_env());
    c.diagnostics
        .iter()
        .filter(|d| d.severity == sphwave::scenario::Severity::Error)
        .map(|d| {
            let (l, col) = c.source.line_col(d.span.start);
            (d.kind, l, col, d.message.clone())
        })
        .collect()
}

fn position_of(text: &str, marker: &str) -> (usize, usize) {
    let at = text.find(marker).unwrap_or_else(|| panic!("marker `{marker}` not in the text"));
    sphwave::scenario::SourceFile::new("x", text).line_col(at)
}

#[test]
fn the_stl_column_stands_where_the_box_column_does_with_the_same_fluid() {
    let dir = scratch("mesh-same-scene");
    std::fs::write(dir.join("meshes/column.stl"), COLUMN_STL).unwrap();
    let options = BuildOptions { name: "t".into(), inputs: InputFiles::Beside(dir.clone()), ..Default::default() };
    let catalog = HostCatalog::from_env();
    let scene_of = |text: &str| {
        let c = check_scenario("t.wave", text.as_bytes(), &options, &catalog);
        let (scene, layout) = (c.scene.expect("valid"), c.layout.expect("layout"));
        (scene, layout)
    };
    let (boxed, box_layout) = scene_of(BASE);
    let (meshed, mesh_layout) = scene_of(STL_SCENE);
    let column = |s: &sphwave::scene::Scene| match &s.bodies[1].kind {
        BodyKind::Obstacle { shape } => shape.clone(),
        other => panic!("{other:?}"),
    };
    let (b, m) = (column(&boxed).bounds(), column(&meshed).bounds());
    assert!((b.min - m.min).norm() < 1e-9 && (b.max - m.max).norm() < 1e-9, "{b:?} against {m:?}");
    assert!((column(&meshed).volume() - column(&boxed).volume()).abs() < 1e-12);
    let fill_box = sphwave::particles::fill(&boxed, &box_layout);
    let fill_mesh = sphwave::particles::fill(&meshed, &mesh_layout);
    // The same lattice points, in another order (the box is cut from the lattice as it is laid,
    // the mesh's points are left out after).
    let sorted = |mut v: Vec<sphwave::math::Vec3>| {
        v.sort_by(|a, b| (a.z, a.y, a.x).partial_cmp(&(b.z, b.y, b.x)).unwrap());
        v
    };
    let (a, b) = (sorted(fill_box.fluid.positions), sorted(fill_mesh.fluid.positions));
    assert!(a == b, "{} fluid particles with the box, {} with the mesh", a.len(), b.len());
}

#[test]
fn an_stl_file_with_a_hole_is_refused_naming_the_file_and_the_edge() {
    let dir = scratch("mesh-hole");
    // The column without its last facet (7 lines: facet, loop, 3 vertices, endloop, endfacet).
    let lines: Vec<&str> = COLUMN_STL.lines().collect();
    let n = lines.len();
    let holed = [&lines[..n - 8], &lines[n - 1..]].concat().join("\n");
    std::fs::write(dir.join("meshes/column.stl"), holed).unwrap();
    let errors = errors_in(&dir, STL_SCENE);
    let (line, col) = position_of(STL_SCENE, "\"meshes/column.stl\"");
    let e = errors.iter().find(|e| e.0 == K::InvalidValue).unwrap_or_else(|| panic!("{errors:?}"));
    assert_eq!((e.1, e.2), (line, col), "{e:?}");
    assert!(e.3.contains("meshes/column.stl") && e.3.contains("does not enclose a volume"), "{}", e.3);

    let missing = errors_in(&scratch("mesh-missing"), STL_SCENE);
    assert!(missing.iter().any(|e| e.3.contains("cannot use `meshes/column.stl`")), "{missing:?}");
}

#[test]
fn a_mesh_needs_a_length_unit_and_three_dimensions() {
    let dir = scratch("mesh-units");
    std::fs::write(dir.join("meshes/column.stl"), COLUMN_STL).unwrap();
    let text = STL_SCENE.replace("units = mm", "units = s");
    let errors = errors_in(&dir, &text);
    let (line, col) = position_of(&text, "s  translate");
    assert!(errors.iter().any(|e| (e.1, e.2) == (line, col) && e.3.contains("not a unit of length")), "{errors:?}");

    let plane = "dimension 2\nfluid water { density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 20 m/s }\n\
                 tank { min = (0, 0) m  max = (1, 0.5) m }\nwater w { min = (0, 0) m  max = (0.3, 0.2) m }\n\
                 obstacle body { shape = mesh { file = \"meshes/column.stl\"  units = mm } }\n\
                 solver { spacing = 10 mm  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = dynamic }\n";
    let errors = errors_in(&dir, plane);
    let (line, col) = position_of(plane, "mesh {");
    assert!(errors.iter().any(|e| (e.1, e.2) == (line, col) && e.3.contains("3D body")), "{errors:?}");
}

#[test]
fn a_polygon_that_crosses_itself_or_has_no_area_is_refused_where_its_points_are() {
    let dir = scratch("polygon");
    let with = |points: &str| {
        BASE.replacen(
            "water reservoir {",
            &format!("obstacle wall {{\n  shape = polygon {{ points = {points} }}\n}}\n\nwater reservoir {{"),
            1,
        )
    };
    let fine = with("[(1.3, 0) m, (1.6, 0) m, (1.6, 0.15) m]");
    assert!(errors_in(&dir, &fine).is_empty(), "{:?}", errors_in(&dir, &fine));
    for (points, says) in [
        ("[(1.3, 0) m, (1.6, 0.2) m, (1.6, 0) m, (1.3, 0.2) m]", "crosses itself"),
        ("[(1.3, 0) m, (1.4, 0.1) m, (1.5, 0.2) m]", "no area"),
        ("[(1.3, 0) m, (1.6, 0) m]", "at least 3 corners"),
    ] {
        let text = with(points);
        let (line, col) = position_of(&text, points);
        let errors = errors_in(&dir, &text);
        assert!(errors.iter().any(|e| (e.1, e.2) == (line, col) && e.3.contains(says)), "{points}: {errors:?}");
    }
}

/// An ASCII STL of a cylinder along z, `facets` around, base centre (0, 0, 0): the facets' corners
/// on the circle, so the chord error is r (1 − cos(π / facets)).
fn cylinder_stl(radius: f64, length: f64, facets: usize) -> String {
    let corner = |k: usize, z: f64| {
        let a = std::f64::consts::TAU * k as f64 / facets as f64;
        format!("{} {} {z}", radius * a.cos(), radius * a.sin())
    };
    let mut out = String::from("solid pile\n");
    let mut facet = |corners: [String; 3]| {
        out += "facet normal 0 0 0\nouter loop\n";
        for c in corners {
            out += &format!("vertex {c}\n");
        }
        out += "endloop\nendfacet\n";
    };
    for k in 0..facets {
        let j = (k + 1) % facets;
        facet([corner(k, 0.0), corner(j, 0.0), corner(j, length)]);
        facet([corner(k, 0.0), corner(j, length), corner(k, length)]);
        facet(["0 0 0".into(), corner(j, 0.0), corner(k, 0.0)]);
        facet([format!("0 0 {length}"), corner(k, length), corner(j, length)]);
    }
    out + "endsolid pile\n"
}

#[test]
fn an_stl_pile_with_a_chord_error_under_a_tenth_spacing_lines_the_fluid_as_the_cylinder_does() {
    let dir = scratch("mesh-pile");
    let text = include_str!("../scenarios/still_tank_pile.wave");
    // r = 5 cm, Δp = 10 mm: 48 facets leave a chord error of 0.107 mm, Δp / 93.
    let (radius, facets, dp) = (0.05, 48, 0.01);
    let chord = radius * (1.0 - (std::f64::consts::PI / facets as f64).cos());
    assert!(chord < dp / 10.0);
    std::fs::write(dir.join("pile.stl"), cylinder_stl(radius, 0.3, facets)).unwrap();
    let meshed = text.replace(
        "shape = cylinder { axis = z  base = (0.15, 0.15, 0) m  radius = 5 cm  length = 0.3 m }",
        "shape = mesh { file = \"pile.stl\"  units = m  translate = (0.15, 0.15, 0) m }",
    );
    assert_ne!(meshed, text);
    let options = BuildOptions { name: "t".into(), inputs: InputFiles::Beside(dir.clone()), ..Default::default() };
    let catalog = HostCatalog::from_env();
    let filled = |text: &str| {
        let c = check_scenario("t.wave", text.as_bytes(), &options, &catalog);
        let (Some(scene), Some(layout)) = (c.scene, c.layout) else { panic!("{:?}", c.diagnostics) };
        let f = sphwave::particles::fill(&scene, &layout);
        let pile: Vec<(sphwave::math::Vec3, u8)> = (0..f.boundary.positions.len())
            .filter(|&k| f.boundary.body[k].0 == 1)
            .map(|k| (f.boundary.positions[k], f.boundary.layer[k]))
            .collect();
        (f.fluid.positions.len(), pile)
    };
    let (fluid_cylinder, pile_cylinder) = filled(text);
    let (fluid_mesh, pile_mesh) = filled(&meshed);
    println!(
        "fluid {fluid_cylinder} / {fluid_mesh}, pile particles {} / {} (cylinder / mesh)",
        pile_cylinder.len(),
        pile_mesh.len()
    );
    // The fluid differs at most by the lattice points between the circle grown by Δp/4 and the
    // polygon grown by Δp/4: a ring one chord error wide.
    let ring = std::f64::consts::TAU * (radius + 0.25 * dp) * chord * 0.2 / dp.powi(3);
    assert!((fluid_cylinder as f64 - fluid_mesh as f64).abs() <= ring.ceil() + 2.0, "{fluid_cylinder} / {fluid_mesh}");
    // Every layer of the mesh's particles lies at its depth behind the circle, within the chord
    // error, where the pile's side is (away from its ends).
    let layers = pile_cylinder.iter().map(|p| p.1).max().unwrap();
    assert_eq!(pile_mesh.iter().map(|p| p.1).max().unwrap(), layers);
    for (p, layer) in &pile_mesh {
        if p.z < 2.0 * dp || p.z > 0.3 - 2.0 * dp {
            continue;
        }
        let depth = radius - (p.x - 0.15).hypot(p.y - 0.15);
        let want = (0.5 + *layer as f64) * dp;
        assert!((depth - want).abs() <= chord + 1e-9, "{p:?} (layer {layer}) is {depth} m in, not {want}");
    }
}

#[test]
fn a_turned_box_is_the_box_when_unturned_and_a_quarter_turn_swaps_its_sides() {
    let catalog = HostCatalog::from_env();
    let options = BuildOptions { name: "t".into(), ..Default::default() };
    let built = |text: &str| {
        let c = check_scenario("t.wave", text.as_bytes(), &options, &catalog);
        let (scene, layout) = (c.scene.unwrap_or_else(|| panic!("{:?}", c.diagnostics)), c.layout.expect("layout"));
        let fill = sphwave::particles::fill(&scene, &layout);
        let shape = match &scene.bodies[1].kind {
            BodyKind::Obstacle { shape } => shape.clone(),
            other => panic!("{other:?}"),
        };
        let mut fluid = fill.fluid.positions;
        fluid.sort_by(|a, b| (a.z, a.y, a.x).partial_cmp(&(b.z, b.y, b.x)).unwrap());
        (shape, fluid)
    };
    // Test 1's column (0.12 × 0.12, centre (0.96, 0.31)) made 0.20 m long in x.
    let column = |shape: &str| BASE.replacen("  min = (0.90, 0.25, 0) m\n  max = (1.02, 0.37, 0.75) m", shape, 1);
    let plain = built(&column("  min = (0.86, 0.25, 0) m\n  max = (1.06, 0.37, 0.75) m"));
    let unturned = built(&column(
        "  shape = box { center = (0.96, 0.31, 0.375) m  size = (0.2, 0.12, 0.75) m  rotate = (0, 0, 0) deg }",
    ));
    assert!(matches!(unturned.0, sphwave::math::Solid::Box(_)), "{:?}", unturned.0);
    assert!(unturned.1 == plain.1, "the unturned box is the plain box's scene");
    // A quarter turn about z: 0.12 long in x, 0.20 in y, the same volume, and the lattice points
    // of the plain box of those sides left out (to rounding: cos 90° is 6e-17 in f64).
    let swapped = built(&column("  min = (0.90, 0.21, 0) m\n  max = (1.02, 0.41, 0.75) m"));
    let quarter = built(&column(
        "  shape = box { center = (0.96, 0.31, 0.375) m  size = (0.2, 0.12, 0.75) m  rotate = (0, 0, 90) deg }",
    ));
    let (b, q) = (swapped.0.bounds(), quarter.0.bounds());
    assert!((b.min - q.min).norm() < 1e-12 && (b.max - q.max).norm() < 1e-12, "{b:?} against {q:?}");
    assert!((quarter.0.volume() - 0.2 * 0.12 * 0.75).abs() < 1e-12, "{}", quarter.0.volume());
    assert!(quarter.1 == swapped.1, "{} fluid particles turned, {} as a box", quarter.1.len(), swapped.1.len());
    // 30°: the mesh contains its centre and the points just inside its turned corner, not those
    // just outside.
    let turned = built(&column(
        "  shape = box { center = (0.96, 0.31, 0.375) m  size = (0.2, 0.12, 0.75) m  rotate = (0, 0, 30) deg }",
    ));
    let (s, c) = (0.5_f64, 0.75_f64.sqrt());
    let corner =
        |k: f64| sphwave::math::Vec3::new(0.96 + k * (c * 0.1 - s * 0.06), 0.31 + k * (s * 0.1 + c * 0.06), 0.3);
    assert!(turned.0.contains(&corner(0.0)) && turned.0.contains(&corner(0.99)) && !turned.0.contains(&corner(1.01)));
}

#[test]
fn a_turned_box_in_2d_is_its_four_corners_and_a_zero_side_is_refused() {
    let plane = |shape: &str| {
        format!(
            "dimension 2\nfluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 20 m/s }}\n\
             tank {{ min = (0, 0) m  max = (1, 0.5) m }}\nobstacle wall {{ shape = {shape} }}\n\
             water pool {{ min = (0, 0) m  max = (0.3, 0.2) m }}\n\
             solver {{ spacing = 10 mm  end_time = 0.1 s  gravity = (0, -9.81) m/s^2  boundary = dynamic }}\n"
        )
    };
    let text = plane("box { center = (0.6, 0.1) m  size = (0.2, 0.1) m  rotate = 30 deg }");
    let c = check_scenario("t.wave", text.as_bytes(), &BuildOptions::default(), &HostCatalog::from_env());
    let scene = c.scene.unwrap_or_else(|| panic!("{:?}", c.diagnostics));
    let BodyKind::Obstacle { shape } = &scene.bodies[1].kind else { panic!() };
    // Counter-clockwise by 30° as drawn (x right, z up): the +x end rises.
    let (s, co) = (0.5_f64, 0.75_f64.sqrt());
    let end = |sign: f64| sphwave::math::Vec3::new(0.6 + sign * co * 0.099, 0.0, 0.1 + sign * s * 0.099);
    assert!(shape.contains(&end(1.0)) && shape.contains(&end(-1.0)));
    assert!(!shape.contains(&sphwave::math::Vec3::new(0.6 + co * 0.099, 0.0, 0.1 - s * 0.099)));
    assert!((shape.volume() - 0.2 * 0.1 * 0.01).abs() < 1e-12, "area × the slab's spacing: {}", shape.volume());
    let bad = plane("box { center = (0.6, 0.1) m  size = (0.2, 0) m  rotate = 30 deg }");
    let found = errors_in(Path::new("."), &bad);
    assert!(found.iter().any(|f| f.0 == K::InvalidValue && f.1 == 4 && f.3.contains("longer than 0")), "{found:?}");
}
