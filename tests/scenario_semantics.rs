//! Semantic errors of scenarios: each case edits a valid scenario and asserts the kind and the
//! line:column of the finding. The position is that of a marker text in the edited scenario,
//! so the table stays readable; the assertion is still an exact line:column.

use std::path::Path;

use sphwave::frontend::check_scenario;
use sphwave::plugin::HostCatalog;
use sphwave::scenario::{DiagnosticKind as K, Severity};
use sphwave::scene::inputs::InputFiles;
use sphwave::scene::{BodyId, BuildOptions, Face, GateMotion, Override, ParamValue, ProbeKind};

const BASE: &str = include_str!("../scenarios/spheric_test1.wave");

/// The plugins built with the tests (the plugin crates are dev-dependencies).
fn catalog() -> HostCatalog {
    HostCatalog::from_env()
}

/// A `--set` override.
fn set(text: &str) -> Override {
    Override::parse(text, 0).unwrap()
}

fn options() -> BuildOptions {
    BuildOptions { name: "test".into(), ..Default::default() }
}

/// (kind, line, column, severity) of every finding for `text`.
fn findings(text: &str, options: &BuildOptions) -> Vec<(K, usize, usize, Severity)> {
    let checked = check_scenario("case.wave", text.as_bytes(), options, &catalog());
    checked
        .diagnostics
        .iter()
        .map(|d| {
            let (l, c) = checked.source.line_col(d.span.start);
            (d.kind, l, c, d.severity)
        })
        .collect()
}

fn position_of(text: &str, marker: &str) -> (usize, usize) {
    let at = text.find(marker).unwrap_or_else(|| panic!("marker `{marker}` not in the edited text"));
    sphwave::scenario::SourceFile::new("x", text).line_col(at)
}

/// The line of the base scenario's `scheme = $scheme`, where the scheme tests write their keys.
fn scheme_line() -> usize {
    position_of(BASE, "  scheme = $scheme").0
}

/// Replace `from` by `to` in the base scenario; expect an error of `kind` at `marker`.
fn assert_edit(from: &str, to: &str, kind: K, marker: &str) {
    assert!(BASE.contains(from), "`{from}` is not in the base scenario");
    let text = BASE.replacen(from, to, 1);
    let (line, col) = position_of(&text, marker);
    let got = findings(&text, &options());
    assert!(
        got.iter().any(|&(k, l, c, _)| k == kind && l == line && c == col),
        "edit `{from}` -> `{to}`: expected {kind:?} at {line}:{col}, got {got:?}"
    );
}

#[test]
fn the_seed_scenario_is_valid_with_only_the_bed_warning() {
    let checked = check_scenario("s.wave", BASE.as_bytes(), &options(), &catalog());
    let scene = checked.scene.expect("valid");
    assert!(checked.diagnostics.iter().all(|d| d.severity == Severity::Warning), "{:?}", checked.diagnostics);
    // The 10 mm bed is thinner than two 12 mm spacings: warned, not refused.
    assert!(checked.diagnostics.iter().any(|d| d.kind == K::TooCoarse));
    assert!((scene.solver.spacing - 0.012).abs() < 1e-15);
    assert!((scene.solver.smoothing_length - 1.3 * 0.012).abs() < 1e-15);
    assert_eq!(scene.bodies.len(), 3, "tank, column, gate");
    // Sound speed: 10 x sqrt(2 g H) with H = 0.3 m.
    let vmax = (2.0f64 * 9.81 * 0.3).sqrt();
    assert!((scene.fluid.sound_speed - 10.0 * vmax).abs() < 1e-12);
    assert!((scene.fluid.viscosity - 1e-3).abs() < 1e-18);
    assert_eq!(scene.solver.boundary.name, "repulsive");
    assert_eq!(scene.solver.boundary.number("s"), Some(8.0));
    assert_eq!(scene.variants.len(), 8);
}

#[test]
fn wrong_units_are_reported_where_written() {
    assert_edit("spacing = $dp", "spacing = 12 kg", K::UnitMismatch, "12 kg");
    assert_edit("density = 1000 kg/m^3", "density = 1000 kg/m^2", K::UnitMismatch, "1000 kg/m^2");
    assert_edit("end_time = 2 s", "end_time = 2", K::UnitMismatch, "2\n");
    assert_edit("every = 1 ms", "every = 1 mm", K::UnitMismatch, "1 mm");
    assert_edit("width = 13 ms", "width = 13 mss", K::UnknownUnit, "mss");
    assert_edit("gravity = (0, 0, -9.81) m/s^2", "gravity = (0, 0, -9.81) m/s", K::UnitMismatch, "0, 0, -9.81");
}

#[test]
fn unknown_names_get_did_you_mean() {
    assert_edit("body = column", "body = colum", K::UnknownName, "colum\n");
    assert_edit("spacing = $dp", "spacing = $pd", K::UnknownParam, "$pd");
    assert_edit("cfl = 0.3", "clf = 0.3", K::UnknownKey, "clf");
    assert_edit("eos = tait\n", "eos = tiat\n", K::UnknownPlugin, "tiat");
    assert_edit("top = open", "top = opn", K::InvalidValue, "opn");
    assert_edit("fields = [velocity,", "fields = [velocty,", K::InvalidValue, "velocty");
    let text = BASE.replacen("body = column", "body = colum", 1);
    let checked = check_scenario("s.wave", text.as_bytes(), &options(), &catalog());
    let d = checked.diagnostics.iter().find(|d| d.kind == K::UnknownName).unwrap();
    assert!(d.hints.iter().any(|h| h.contains("`column`")), "{:?}", d.hints);
}

#[test]
fn geometry_outside_the_tank_is_an_error() {
    assert_edit("max = (0.4, 0.61, 0.3) m", "max = (0.4, 0.71, 0.3) m", K::OutsideTank, "reservoir");
    assert_edit("max = (1.02, 0.37, 0.75) m", "max = (1.02, 0.37, 0.95) m", K::OutsideTank, "column {");
    assert_edit("x = 0.4 m", "x = 1.7 m", K::OutsideTank, "1.7 m");
    assert_edit(
        "at = (0.814, 0.305, 0.026) m",
        "at = (0.814, 0.305, 0.926) m",
        K::ProbeOutside,
        "(0.814, 0.305, 0.926) m",
    );
    assert_edit("at = (0.814, 0.305, 0.026) m", "at = (0.95, 0.3, 0.026) m", K::ProbeOutside, "(0.95, 0.3, 0.026) m");
}

/// Issue 18: a surface gauge measures in the open stretch of its line above the still water, so
/// one under a hanging deck is a valid gauge; one whose line a solid covers all the way up is
/// refused, and the message names that solid.
#[test]
fn a_surface_gauge_under_a_deck_is_accepted_and_one_in_a_solid_names_it() {
    let with = |probe: &str| {
        BASE.replacen("probe velocity upstream_velocity", &format!("{probe}\n\nprobe velocity upstream_velocity"), 1)
    };
    let deck = "obstacle deck {\n  min = (1.2, 0, 0.5) m\n  max = (1.4, 0.61, 0.6) m\n}\n\nprobe surface under_deck {\n  at = (1.3, 0.3) m\n  every = 1 ms\n}";
    let got = findings(&with(deck), &options());
    assert!(got.iter().all(|f| f.3 == Severity::Warning), "{got:?}");
    let text = with("probe surface in_column {\n  at = (0.95, 0.3) m\n  every = 1 ms\n}");
    let (line, col) = position_of(&text, "(0.95, 0.3) m");
    let got = findings_with_hints(&text);
    let error = got.iter().find(|f| f.0 == K::ProbeOutside && f.3 == Severity::Error).expect("refused");
    assert_eq!((error.1, error.2), (line, col), "{error:?}");
    assert!(error.4.contains("`in_column`") && error.4.contains("`column` covers"), "{error:?}");
    assert!(error.5.iter().any(|h| h.contains("move `at` off the solid")), "{error:?}");
}

/// Issue 18: a force probe may sum several bodies; a body listed twice is refused.
#[test]
fn a_force_probe_sums_the_bodies_it_lists() {
    let text = BASE.replacen("body = column", "body = [column, tank]", 1);
    let checked = check_scenario("case.wave", text.as_bytes(), &options(), &catalog());
    let scene = checked.scene.expect("valid");
    let force = scene.probes.iter().find(|p| p.name == "column_force").unwrap();
    assert_eq!(force.kind, ProbeKind::Force { bodies: vec![BodyId(1), BodyId(0)] });
    let twice = BASE.replacen("body = column", "body = [column, column]", 1);
    let got = findings_with_hints(&twice);
    assert!(got.iter().any(|f| f.0 == K::InvalidValue && f.4.contains("listed twice")), "{got:?}");
    let unknown = BASE.replacen("body = column", "body = [column, colum]", 1);
    let got = findings_with_hints(&unknown);
    assert!(got.iter().any(|f| f.0 == K::UnknownName && f.5.iter().any(|h| h.contains("column"))), "{got:?}");
}

/// Issue 18: a pressure probe on a solid's face; a point off the face, or a face without its
/// solid, is an error that says what to write.
#[test]
fn a_pressure_probe_on_a_face_must_lie_on_it() {
    let with = |probe: &str| {
        BASE.replacen("probe velocity upstream_velocity", &format!("{probe}\n\nprobe velocity upstream_velocity"), 1)
    };
    let on = "probe pressure front_face {\n  at = (0.9, 0.31, 0.05) m\n  on = column  face = x_min\n  every = 1 ms\n}";
    let checked = check_scenario("case.wave", with(on).as_bytes(), &options(), &catalog());
    let scene = checked.scene.expect("valid");
    let probe = scene.probes.iter().find(|p| p.name == "front_face").unwrap();
    assert!(
        matches!(&probe.kind, ProbeKind::Pressure { on: Some(f), .. } if f.body == BodyId(1) && f.face == Face::XMin),
        "{:?}",
        probe.kind
    );
    let off = with(&on.replace("(0.9, 0.31", "(0.89, 0.31"));
    let got = findings_with_hints(&off);
    assert!(got.iter().any(|f| f.0 == K::ProbeOutside && f.4.contains("not on the x_min face of `column`")), "{got:?}");
    let beside = with(&on.replace("0.31, 0.05", "0.45, 0.05"));
    let got = findings_with_hints(&beside);
    assert!(got.iter().any(|f| f.0 == K::ProbeOutside && f.4.contains("off the face")), "{got:?}");
    let alone = with(&on.replace("  on = column  face = x_min\n", "  face = x_min\n"));
    let got = findings_with_hints(&alone);
    assert!(got.iter().any(|f| f.0 == K::MissingKey && f.5.iter().any(|h| h.contains("on = "))), "{got:?}");
}

/// Issue 18: arithmetic in values, with its units checked: `x` and `/` before `+` and `-`, a
/// vector's unit given to its terms written without one, a sum of unlike quantities refused at
/// the operator.
#[test]
fn arithmetic_in_values_is_evaluated_with_its_units() {
    let column = "  min = (0.90, 0.25, 0) m\n  max = (1.02, 0.37, 0.75) m";
    assert!(BASE.contains(column));
    let with = |text: &str| {
        BASE.replacen(column, text, 1).replacen(
            "param dp = 12 mm",
            "param dp = 12 mm\nparam x0 = 0.9 m\nparam width = 0.12 m",
            1,
        )
    };
    let shape = |text: &str| {
        let checked = check_scenario("case.wave", with(text).as_bytes(), &options(), &catalog());
        let scene = checked.scene.unwrap_or_else(|| panic!("{text}: {:?}", checked.diagnostics));
        let column = scene.bodies.iter().find(|b| b.name == "column").unwrap();
        match &column.kind {
            sphwave::scene::BodyKind::Obstacle { shape } => shape.bounds(),
            other => panic!("{other:?}"),
        }
    };
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    // `$x0 + $width`, and a bare number given the vector's unit.
    let s = shape("  min = ($x0, 0.25, 0) m\n  max = ($x0 + $width, 0.37, 0.75) m");
    assert!(close(s.min.x, 0.9) && close(s.max.x, 1.02), "{s:?}");
    let s = shape("  min = ($x0, 0.25, 0) m\n  max = ($x0 + 0.12, 0.37, 0.75) m");
    assert!(close(s.max.x, 1.02), "{s:?}");
    // Precedence and units: 10 x 12 mm = 0.12 m; 0.06 m / 0.5 = 0.12 m; 1.14 - 0.12 = 1.02.
    let s = shape("  min = ($x0, 0.25, 0) m\n  max = ($x0 + 10 x $dp, 0.37, 0.75) m");
    assert!(close(s.max.x, 1.02), "{s:?}");
    let s = shape("  min = ($x0, 0.25, 0) m\n  max = (1.14 - $width / 0.5 / 2, 0.37, 0.75) m");
    assert!(close(s.max.x, 1.02), "{s:?}");
    // A length plus a plain number outside a vector: refused at the `+`, with the fix.
    let text = BASE.replacen("  spacing = $dp", "  spacing = $dp + 1", 1);
    let (line, col) = position_of(&text, "+ 1");
    let got = findings_with_hints(&text);
    let error = got.iter().find(|f| f.0 == K::UnitMismatch).unwrap_or_else(|| panic!("{got:?}"));
    assert_eq!((error.1, error.2), (line, col), "{error:?}");
    assert!(error.4.contains("cannot add a length and a plain number"), "{error:?}");
    assert!(error.5.iter().any(|h| h.contains("give the plain number its unit")), "{error:?}");
    // Units multiply: a length times a length is no spacing.
    let got = findings_with_hints(&BASE.replacen("  spacing = $dp", "  spacing = $dp x $dp", 1));
    assert!(got.iter().any(|f| f.0 == K::UnitMismatch && f.4.contains("needs a length")), "{got:?}");
    // A parameter holds a literal; arithmetic goes where it is used.
    let got = findings_with_hints(&BASE.replacen("param dp = 12 mm", "param dp = 10 mm + 2 mm", 1));
    assert!(
        got.iter().any(|f| f.0 == K::WrongValueType && f.5.iter().any(|h| h.contains("where the parameter is used"))),
        "{got:?}"
    );
}

#[test]
fn overlapping_solids_are_an_error() {
    let text = BASE.replacen(
        "water reservoir {",
        "obstacle second { min = (0.95, 0.3, 0) m  max = (1.1, 0.5, 0.2) m }\nwater reservoir {",
        1,
    );
    let (line, col) = position_of(&text, "second");
    let got = findings(&text, &options());
    assert!(got.iter().any(|&(k, l, c, _)| k == K::Overlap && l == line && c == col), "{got:?}");
}

#[test]
fn a_gate_must_hold_water_back() {
    assert_edit("x = 0.4 m", "x = 0.8 m", K::GateHoldsNoWater, "0.8 m");
    assert_edit("x = 0.4 m", "x = 0.2 m", K::GateHoldsNoWater, "0.2 m");
}

#[test]
fn missing_entities_and_keys_are_named() {
    let text = BASE.replacen("tank {", "tonk_removed {", 1);
    // `tonk_removed` is not a keyword: that is a syntax error, caught before the meaning.
    assert!(findings(&text, &options()).iter().any(|f| f.0 == K::UnknownKeyword));
    let no_solver = "fluid w { density = 1000 kg/m^3 viscosity = 0.001 Pa*s sound_speed = 20 m/s }\n\
                     tank { min = (0,0,0) m max = (1,1,1) m }\nwater a { min = (0,0,0) m max = (0.5,0.5,0.5) m }\n";
    let got = findings(no_solver, &options());
    assert!(got.iter().any(|f| f.0 == K::MissingEntity), "{got:?}");
    assert_edit("  spacing = $dp\n", "\n", K::MissingKey, "solver {");
}

#[test]
fn spacing_coarser_than_the_tank_is_refused_and_too_fine_is_refused() {
    let coarse = Override::parse("dp=0.3m", 0).unwrap();
    let got = findings(BASE, &BuildOptions { overrides: vec![coarse], ..options() });
    assert!(got.iter().any(|f| f.0 == K::InvalidValue && f.3 == Severity::Error), "{got:?}");
    let fine = Override::parse("dp=0.1mm", 0).unwrap();
    let got = findings(BASE, &BuildOptions { overrides: vec![fine], ..options() });
    assert!(got.iter().any(|f| f.0 == K::TooManyParticles), "{got:?}");
}

#[test]
fn overrides_change_parameters_and_keep_their_dimension() {
    let set = |s: &str| Override::parse(s, 0).unwrap();
    let ok = check_scenario(
        "s",
        BASE.as_bytes(),
        &BuildOptions { overrides: vec![set("dp=10mm")], ..options() },
        &catalog(),
    );
    let scene = ok.scene.unwrap();
    assert!((scene.solver.spacing - 0.010).abs() < 1e-15);

    let wrong_unit = check_scenario(
        "s",
        BASE.as_bytes(),
        &BuildOptions { overrides: vec![set("dp=10kg")], ..options() },
        &catalog(),
    );
    assert!(wrong_unit.scene.is_none());
    assert!(wrong_unit.diagnostics.iter().any(|d| d.kind == K::UnitMismatch));

    let undeclared = check_scenario(
        "s",
        BASE.as_bytes(),
        &BuildOptions { overrides: vec![set("dx=10mm")], ..options() },
        &catalog(),
    );
    let d = undeclared.diagnostics.iter().find(|d| d.kind == K::UnknownParam).expect("unknown param");
    assert!(d.hints.iter().any(|h| h.contains("`dp`")), "{:?}", d.hints);

    let word = check_scenario(
        "s",
        BASE.as_bytes(),
        &BuildOptions { overrides: vec![set("boundary=dynamic")], ..options() },
        &catalog(),
    );
    assert_eq!(word.scene.unwrap().solver.boundary.name, "dynamic");
    assert!(Override::parse("dp", 0).is_err());
}

#[test]
fn variants_reproduce_the_seed_table() {
    let case = |v: &str| {
        let c =
            check_scenario("s", BASE.as_bytes(), &BuildOptions { variant: Some(v.into()), ..options() }, &catalog());
        c.scene.unwrap_or_else(|| panic!("variant {v}: {:?}", c.diagnostics))
    };
    let h = case("H");
    assert!((h.solver.spacing - 0.005).abs() < 1e-15);
    assert_eq!(h.solver.boundary.name, "dynamic");
    assert_eq!(h.solver.boundary.number("layers"), Some(2.0));
    let i = case("I");
    assert!((i.fluid.viscosity - 0.01).abs() < 1e-15);
    // Case K: a 100 ms opening clears the 0.3 m water column at 3 m/s.
    let k = case("K");
    let (_, gate) = k.gates().next().unwrap();
    match gate.motion {
        GateMotion::Lift { speed, .. } => assert!((speed - 3.0).abs() < 1e-12),
        ref m => panic!("{m:?}"),
    }
    let a = case("A");
    assert_eq!(a.gates().next().unwrap().1.motion, GateMotion::Instant);
    assert!(a
        .params
        .iter()
        .any(|p| p.name == "dp" && matches!(p.value, ParamValue::Quantity(q) if (q.value - 0.012).abs() < 1e-15)));
    let missing =
        check_scenario("s", BASE.as_bytes(), &BuildOptions { variant: Some("Z".into()), ..options() }, &catalog());
    assert!(missing.diagnostics.iter().any(|d| d.kind == K::UnknownName));
}

#[test]
fn every_shipped_scenario_is_valid() {
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"));
    // The files a scenario names (an STL body) are read from beside it.
    let options = BuildOptions { inputs: InputFiles::Beside(dir.to_path_buf()), ..options() };
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "wave") {
            continue;
        }
        let bytes = std::fs::read(&path).unwrap();
        let c = check_scenario(&path.display().to_string(), &bytes, &options, &catalog());
        assert!(c.scene.is_some(), "{}: {:?}", path.display(), c.diagnostics);
    }
}

#[test]
fn the_experiment_folder_is_text_in_quotes() {
    assert_edit(r#"experiment = "../data/spheric-test1""#, "experiment = data", K::WrongValueType, "data   #");
    let checked = check_scenario("s.wave", BASE.as_bytes(), &options(), &catalog());
    assert_eq!(checked.scene.unwrap().output.experiment.as_deref(), Some("../data/spheric-test1"));
}

/// Every finding for `text` with its hints: (kind, line, column, severity, message, hints).
fn findings_with_hints(text: &str) -> Vec<(K, usize, usize, Severity, String, Vec<String>)> {
    let checked = check_scenario("case.wave", text.as_bytes(), &options(), &catalog());
    checked
        .diagnostics
        .iter()
        .map(|d| {
            let (l, c) = checked.source.line_col(d.span.start);
            (d.kind, l, c, d.severity, d.message.clone(), d.hints.clone())
        })
        .collect()
}

#[test]
fn every_plugin_block_is_checked_against_its_plugin_used_or_not() {
    // Issue 15, item 2. The base scene uses `repulsive`; its `dynamic` block is kept for a
    // one-word switch, and a typo in it is an error at the block, with a "did you mean".
    for (from, to, kind, marker, hint) in [
        (
            "plugin dynamic { layers = $wall_layers }",
            "plugin dynamic { layerz = 2 }",
            K::UnknownKey,
            "layerz",
            "`layers`",
        ),
        ("plugin dynamic { layers = $wall_layers }", "plugin dynamic { layers = 2.5 }", K::InvalidValue, "2.5", ""),
        (
            "plugin dynamic { layers = $wall_layers }",
            "plugin dynamc { layers = 2 }",
            K::UnknownPlugin,
            "dynamc",
            "`dynamic`",
        ),
        ("plugin dynamic { layers = $wall_layers }", "plugin mirror { layers = 2 }", K::UnknownPlugin, "mirror {", ""),
        ("plugin tait { gamma = 7 }", "plugin linear { gamma = 7 }", K::UnknownKey, "gamma", ""),
        ("plugin repulsive { s = 8  b = 1 }", "plugin repulsive { s = 8  bb = 1 }", K::UnknownKey, "bb", "`b`"),
    ] {
        let text = BASE.replacen(from, to, 1);
        let (line, col) = position_of(&text, marker);
        let got = findings_with_hints(&text);
        let found = got.iter().find(|f| f.0 == kind && f.1 == line && f.2 == col && f.3 == Severity::Error);
        let Some(f) = found else { panic!("`{to}`: expected an error {kind:?} at {line}:{col}, got {got:#?}") };
        assert!(
            hint.is_empty() || f.5.iter().any(|h| h.contains(hint)),
            "`{to}`: hint `{hint}` expected, got {:?}",
            f.5
        );
        // Reported once, at the block, even when the scene switches to the plugin.
        let switched = BuildOptions { overrides: vec![Override::parse("boundary=dynamic", 0).unwrap()], ..options() };
        if to.contains("dynamic {") {
            let checked = check_scenario("case.wave", text.as_bytes(), &switched, &catalog());
            let at_block: Vec<_> =
                checked.diagnostics.iter().filter(|d| checked.source.line_col(d.span.start).0 == line).collect();
            assert_eq!(at_block.len(), 1, "`{to}` with boundary=dynamic: {:#?}", checked.diagnostics);
            assert_eq!(checked.diagnostics.len(), 1, "`{to}` with boundary=dynamic: {:#?}", checked.diagnostics);
        }
    }
}

#[test]
fn hints_name_a_body_the_scene_has() {
    // Issue 15, item 4: the scene's obstacle is `pile`, not the seed's `column`.
    let text = BASE.replace("obstacle column", "obstacle pile").replace("body = column\n", "");
    let got = findings_with_hints(&text);
    let missing = got.iter().find(|f| f.0 == K::MissingKey).unwrap_or_else(|| panic!("{got:#?}"));
    assert_eq!(missing.5, vec!["add `body = pile`".to_string()], "{missing:?}");
    let unnamed = text.replace("probe force column_force {", "probe column_force {");
    let got = findings_with_hints(&unnamed);
    let f = got.iter().find(|f| f.4.contains("needs a kind and a name")).unwrap_or_else(|| panic!("{got:#?}"));
    assert!(f.5[0].contains("body = pile"), "{f:?}");
}

#[test]
fn thinness_is_judged_to_within_rounding_not_by_where_a_slab_sits() {
    // Issue 15, item 5: five 20 mm slabs at 10 mm spacing, written at different places. In
    // floating point some are 19.999999999999 mm and some 20.000000000001 mm; none is thinner
    // than two spacings, and a 19 mm slab is.
    let mut slabs = String::new();
    for (i, (a, b)) in
        [("0.45", "0.47"), ("0.55", "0.57"), ("0.65", "0.67"), ("0.93", "0.95"), ("1.21", "1.23")].iter().enumerate()
    {
        slabs.push_str(&format!("obstacle slab{i} {{ min = ({a}, 0.05, 0) m  max = ({b}, 0.15, 0.1) m }}\n"));
    }
    slabs.push_str("obstacle thin { min = (1.3, 0.05, 0) m  max = (1.319, 0.15, 0.1) m }\n");
    let text = BASE.replace("param dp = 12 mm", "param dp = 10 mm") + &slabs;
    let thin: Vec<_> =
        findings_with_hints(&text).into_iter().filter(|f| f.0 == K::TooCoarse && f.4.contains("obstacle")).collect();
    assert_eq!(thin.len(), 1, "{thin:#?}");
    assert!(thin[0].4.contains("`thin` is 19.0 mm thin"), "{thin:?}");
}

#[test]
fn a_missing_experiment_folder_is_an_error_at_its_line() {
    // Issue 15, item 6: the folder is looked up beside the scenario file.
    let beside =
        BuildOptions { scenario_dir: Some(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")), ..options() };
    assert!(findings(BASE, &beside).iter().all(|f| f.0 != K::InvalidValue), "{:?}", findings(BASE, &beside));
    let text = BASE.replace("\"../data/spheric-test1\"", "\"../data/spheric-tset1\"");
    let (line, col) = position_of(&text, "\"../data/spheric-tset1\"");
    let got = findings(&text, &beside);
    assert!(
        got.iter().any(|&(k, l, c, s)| k == K::InvalidValue && (l, c) == (line, col) && s == Severity::Error),
        "{got:?}"
    );
    // A run folder's copy of the scenario (no folder to look beside) is not refused for it.
    assert!(findings(&text, &options()).iter().all(|f| f.3 != Severity::Error));
}

#[test]
fn a_gate_lifted_faster_than_sound_is_warned_of_with_the_reason() {
    // Issue 15, item 6: 0.3 m in 1 ms is 300 m/s, twelve times the sound speed; the seed's
    // 50 ms lift (6 m/s) is not warned of.
    let warned = |gate_time: &str| {
        let o = BuildOptions { overrides: vec![set(&format!("gate_time={gate_time}"))], ..options() };
        let checked = check_scenario("s", BASE.as_bytes(), &o, &catalog());
        checked
            .diagnostics
            .into_iter()
            .filter(|d| d.message.contains("faster than the sound speed"))
            .collect::<Vec<_>>()
    };
    let fast = warned("1ms");
    assert_eq!(fast.len(), 1, "{fast:?}");
    assert_eq!(fast[0].severity, Severity::Warning);
    assert!(fast[0].message.contains("300.000 m/s") && fast[0].message.contains("outruns"), "{}", fast[0].message);
    assert!(warned("50ms").is_empty() && warned("100ms").is_empty());
    // A table with one steep row is the same.
    let table = BASE.replace(
        "motion = lift { opening_time = $gate_time }",
        "motion = table { rows = [(0 s, 0 m), (10 ms, 0.01 m), (11 ms, 0.4 m)] }",
    );
    let checked = check_scenario("s", table.as_bytes(), &options(), &catalog());
    assert!(checked.diagnostics.iter().any(|d| d.message.contains("up to 390.000 m/s")), "{:?}", checked.diagnostics);
}

#[test]
fn a_scene_that_needs_more_than_1e8_steps_is_refused_naming_the_value_that_limits_its_step() {
    // Issue 15, item 10: a unit slip in the viscosity makes the viscous limit 5.7e-32 s.
    let o = BuildOptions { overrides: vec![set("dp=30mm"), set("viscosity=1e30Pa*s")], ..options() };
    let checked = check_scenario("s", BASE.as_bytes(), &o, &catalog());
    assert!(checked.scene.is_none(), "refused");
    let d = checked.diagnostics.iter().find(|d| d.kind == K::TooManySteps).expect("the step-count error");
    assert_eq!(d.severity, Severity::Error);
    assert_eq!(checked.source.line_col(d.span.start), position_of(BASE, "$viscosity\n"), "{d:?}");
    assert!(d.message.contains("viscous") && d.message.contains("1e30 Pa*s"), "{}", d.message);
    assert!(d.hints[0].contains("--no-step-limit"), "{:?}", d.hints);
    // A sound speed past any physical sense is the Courant term's.
    let o = BuildOptions { overrides: vec![set("sound_factor=1e30")], ..options() };
    let checked = check_scenario("s", BASE.as_bytes(), &o, &catalog());
    let d = checked.diagnostics.iter().find(|d| d.kind == K::TooManySteps).expect("the step-count error");
    assert!(d.message.contains("Courant"), "{}", d.message);
    assert_eq!(checked.source.line_col(d.span.start), position_of(BASE, "$sound_factor x max_speed"));
    // Lifted on request: a warning, and the scene.
    let o =
        BuildOptions { overrides: vec![set("dp=30mm"), set("viscosity=1e30Pa*s")], no_step_limit: true, ..options() };
    let checked = check_scenario("s", BASE.as_bytes(), &o, &catalog());
    assert!(checked.scene.is_some());
    assert!(checked.diagnostics.iter().any(|d| d.kind == K::TooManySteps && d.severity == Severity::Warning));
    // The seed's cases are far from it (5 mm: about 1e5 steps).
    let o = BuildOptions { overrides: vec![set("dp=5mm")], ..options() };
    assert!(check_scenario("s", BASE.as_bytes(), &o, &catalog()).diagnostics.iter().all(|d| d.kind != K::TooManySteps));
}

#[test]
fn the_kernel_is_a_word_of_two_and_a_misspelt_one_points_at_the_right_one() {
    let wendland = BASE.replacen("  spacing = $dp\n", "  spacing = $dp\n  kernel = wendland\n", 1);
    let checked = check_scenario("case.wave", wendland.as_bytes(), &options(), &catalog());
    let scene = checked.scene.expect("valid");
    assert_eq!(scene.solver.kernel, sphwave::scene::KernelChoice::WendlandC2);
    let unwritten = check_scenario("case.wave", BASE.as_bytes(), &options(), &catalog()).scene.unwrap();
    assert_eq!(unwritten.solver.kernel, sphwave::scene::KernelChoice::CubicSpline);
    let typo = BASE.replacen("  spacing = $dp\n", "  spacing = $dp\n  kernel = wendlnd\n", 1);
    let found = findings_with_hints(&typo);
    let (kind, line, _, severity, message, hints) = found.first().expect("an error").clone();
    assert_eq!(
        (kind, severity, line),
        (K::InvalidValue, Severity::Error, position_of(&typo, "kernel = wendlnd").0),
        "{found:?}"
    );
    assert!(message.contains("`wendlnd`") && hints.iter().any(|h| h.contains("`wendland`")), "{found:?}");
}

#[test]
fn a_scheme_preset_sets_its_choices_and_a_key_beside_it_changes_one() {
    use sphwave::scene::{DensityDiffusion, Integrator, KernelChoice};
    // The scenario's own `artificial_viscosity = $artificial_viscosity` (the line after `scheme`)
    // goes, so that a test can write its own.
    let solver_with = |text: &str| {
        BASE.replacen("  scheme = $scheme", text, 1).replacen("  artificial_viscosity = $artificial_viscosity\n", "", 1)
    };
    let scene_of = |text: &str| {
        let checked = check_scenario("case.wave", text.as_bytes(), &options(), &catalog());
        checked.scene.unwrap_or_else(|| panic!("{:?}", checked.diagnostics))
    };
    let seed = scene_of(BASE).solver;
    assert_eq!(
        (seed.kernel, seed.diffusion, seed.integrator),
        (KernelChoice::CubicSpline, DensityDiffusion::None, Integrator::PredictorCorrector)
    );
    assert!((seed.smoothing_length / seed.spacing - 1.3).abs() < 1e-12);
    let modern = scene_of(&solver_with("  scheme = delta_sph")).solver;
    assert_eq!(
        (modern.kernel, modern.diffusion, modern.integrator),
        (KernelChoice::WendlandC2, DensityDiffusion::Fourtakas { delta: 0.1 }, Integrator::Symplectic)
    );
    // The kernel's usual smoothing where none is written: 2 dp for Wendland C2.
    assert!((modern.smoothing_length / modern.spacing - 2.0).abs() < 1e-12);
    let changed = scene_of(&solver_with("  scheme = delta_sph\n  density_diffusion = molteni\n  delta = 0.05")).solver;
    assert_eq!(changed.diffusion, DensityDiffusion::Molteni { delta: 0.05 });
    assert_eq!(changed.integrator, Integrator::Symplectic);
    let by_keys = scene_of(&solver_with("  density_diffusion = fourtakas\n  smoothing = 1.5 x spacing")).solver;
    assert_eq!(
        (by_keys.kernel, by_keys.diffusion),
        (KernelChoice::CubicSpline, DensityDiffusion::Fourtakas { delta: 0.1 })
    );
    assert!((by_keys.smoothing_length / by_keys.spacing - 1.5).abs() < 1e-12);
    // Artificial viscosity: none in either preset, α where written beside a diffusion.
    assert_eq!((seed.artificial_viscosity, modern.artificial_viscosity), (0.0, 0.0));
    let damped = scene_of(&solver_with("  scheme = delta_sph\n  artificial_viscosity = 0.02")).solver;
    assert_eq!(damped.artificial_viscosity, 0.02);
}

#[test]
fn artificial_viscosity_needs_a_diffusion_and_lies_between_0_and_1() {
    let solver_with = |text: &str| {
        BASE.replacen("  scheme = $scheme", text, 1).replacen("  artificial_viscosity = $artificial_viscosity\n", "", 1)
    };
    let first = |text: &str| findings_with_hints(text).into_iter().find(|f| f.3 == Severity::Error).expect("an error");
    let (kind, line, _, _, message, hints) = first(&solver_with("  artificial_viscosity = 0.01"));
    assert_eq!((kind, line), (K::InvalidValue, scheme_line()));
    assert!(
        message.contains("momentum half of δ-SPH") && hints.iter().any(|h| h.contains("density_diffusion = fourtakas")),
        "{message} {hints:?}"
    );
    let (kind, _, _, _, message, hints) = first(&solver_with("  scheme = delta_sph\n  artificial_viscosity = 1.5"));
    assert!(kind == K::InvalidValue && message.contains("not from 0 to 1"), "{message}");
    assert!(hints.iter().any(|h| h.contains("artificial_viscosity = 0.01")), "{hints:?}");
    // 0 is the seed's own value: allowed without diffusion.
    let found = findings_with_hints(&solver_with("  artificial_viscosity = 0"));
    assert!(found.iter().all(|f| f.3 != Severity::Error), "{found:?}");
}

#[test]
fn a_wrong_scheme_word_or_a_delta_without_diffusion_is_refused_where_written() {
    let solver_with = |text: &str| BASE.replacen("  scheme = $scheme", text, 1);
    let first = |text: &str| findings_with_hints(text).into_iter().find(|f| f.3 == Severity::Error).expect("an error");
    let (kind, line, _, _, message, hints) = first(&solver_with("  scheme = delta_sp"));
    assert_eq!((kind, line), (K::InvalidValue, scheme_line()));
    assert!(message.contains("`delta_sp`") && hints.iter().any(|h| h.contains("`delta_sph`")), "{message} {hints:?}");
    let (kind, line, _, _, message, hints) = first(&solver_with("  delta = 0.1"));
    assert_eq!((kind, line), (K::InvalidValue, scheme_line()));
    assert!(
        message.contains("`delta`") && hints.iter().any(|h| h.contains("density_diffusion = fourtakas")),
        "{hints:?}"
    );
    let (kind, _, _, _, message, _) = first(&solver_with("  density_diffusion = fourtakas\n  delta = 2"));
    assert!(kind == K::InvalidValue && message.contains("past 1"), "{message}");
    let (_, _, _, _, message, hints) = first(&solver_with("  density_diffusion = fourtaka"));
    assert!(message.contains("`fourtaka`") && hints.iter().any(|h| h.contains("`fourtakas`")), "{hints:?}");
    // The one combination that is valid but fails in use: a warning, at the integrator.
    let found = findings_with_hints(&solver_with("  integrator = symplectic"));
    let warning = found.iter().find(|f| f.3 == Severity::Warning && f.4.contains("symplectic")).expect("a warning");
    assert_eq!(warning.1, scheme_line());
    assert!(warning.5.iter().any(|h| h.contains("density_diffusion = fourtakas")), "{found:?}");
}

/// A turn about a hinge: `hinge` with its `axis` (3D), angles for the amplitude and the table's
/// values, each wrong combination refused at its key with the way out, and a turn that dips the
/// body deeper into a wall than the wall's particles reach refused with the reason.
#[test]
fn a_turning_obstacle_takes_a_hinge_its_axis_and_angles() {
    use sphwave::scene::{DisplacementLaw, MotionPath};
    let column = "  min = (0.90, 0.25, 0) m\n  max = (1.02, 0.37, 0.75) m\n";
    let turned = |motion: &str| BASE.replacen(column, &format!("{column}  motion = {motion}\n"), 1);
    let motion_of = |text: &str| {
        let c = check_scenario("s", text.as_bytes(), &options(), &catalog());
        let scene = c.scene.unwrap_or_else(|| panic!("{:?}", c.diagnostics));
        scene.bodies.iter().find_map(|b| b.motion.clone()).expect("a motion")
    };
    let m = motion_of(&turned("sine { amplitude = 2 deg  period = 1 s  hinge = (1.02, 0.31, 0) m  axis = y }"));
    let hinge = sphwave::math::Vec3::new(1.02, 0.31, 0.0);
    assert_eq!(m.path, MotionPath::About { hinge, axis: sphwave::math::Vec3::y() });
    let DisplacementLaw::Sine { amplitude, .. } = m.law else { panic!("{:?}", m.law) };
    assert!((amplitude - 2f64.to_radians()).abs() < 1e-15);
    let m = motion_of(&turned("table { rows = [(0 s, 0 deg), (1 s, 2 deg)]  hinge = (1.02, 0.31, 0) m  axis = y }"));
    assert_eq!(m.law, DisplacementLaw::Table(vec![(0.0, 0.0), (1.0, 2f64.to_radians())]));

    let refused = |motion: &str, kind: K, says: &str, hint: &str| {
        let got = findings_with_hints(&turned(motion));
        let found = got.iter().find(|f| f.0 == kind && f.4.contains(says));
        let found = found.unwrap_or_else(|| panic!("`{motion}`: no {kind:?} saying `{says}` in {got:?}"));
        assert!(found.5.iter().any(|h| h.contains(hint)), "`{motion}`: no hint `{hint}` in {found:?}");
    };
    refused(
        "sine { amplitude = 2 deg  period = 1 s  hinge = (1.02, 0.31, 0) m }",
        K::MissingKey,
        "`axis` in 3D",
        "axis = y",
    );
    refused(
        "sine { amplitude = 2 deg  period = 1 s  hinge = (1.02, 0.31, 0) m  axis = y  direction = x }",
        K::InvalidValue,
        "not both",
        "`hinge` for a turn",
    );
    refused(
        "sine { amplitude = 2 cm  period = 1 s  direction = x  axis = y }",
        K::InvalidValue,
        "`axis` belongs",
        "hinge",
    );
    refused(
        "sine { amplitude = 2 cm  period = 1 s  hinge = (1.02, 0.31, 0) m  axis = y }",
        K::UnitMismatch,
        "amplitude",
        "",
    );
    // 30° about the downstream foot: the upstream foot dips 6 cm into the floor, whose one
    // layer of repulsive particles reaches 12 mm.
    refused(
        "sine { amplitude = 30 deg  period = 1 s  hinge = (1.02, 0.31, 0) m  axis = y }",
        K::OutsideTank,
        "over its motion",
        "may reach 12.0 mm into the tank's walls",
    );
}

#[test]
fn a_moving_obstacle_is_checked_over_its_whole_motion() {
    let column = "  min = (0.90, 0.25, 0) m\n  max = (1.02, 0.37, 0.75) m\n";
    let moved = |motion: &str| BASE.replacen(column, &format!("{column}  motion = {motion}\n"), 1);
    // Along y by 5 cm: the column stays in the tank and clear of the gate.
    let fine = moved("sine { amplitude = 5 cm  period = 1 s  direction = y }");
    let checked = check_scenario("s", fine.as_bytes(), &options(), &catalog());
    let scene = checked.scene.expect("valid");
    let motion = scene.bodies.iter().find(|b| b.name == "column").and_then(|b| b.motion.clone()).expect("a motion");
    assert_eq!(motion.path, sphwave::scene::MotionPath::Along(sphwave::math::Vec3::new(0.0, 1.0, 0.0)));
    // By 30 cm it would leave through the tank's side: refused, with the reason.
    let out = moved("sine { amplitude = 30 cm  period = 1 s  direction = y }");
    let got = check_scenario("s", out.as_bytes(), &options(), &catalog());
    assert!(got.scene.is_none());
    assert!(
        got.diagnostics.iter().any(|d| d.kind == K::OutsideTank && d.message.contains("over its motion")),
        "{:?}",
        got.diagnostics
    );
    // A table whose last row would push the column through the tank's upstream wall.
    let through = moved("table { rows = [(0 s, 0 m), (1 s, -0.5 m), (2 s, -1 m)]  direction = x }");
    let got = check_scenario("s", through.as_bytes(), &options(), &catalog());
    assert!(got.diagnostics.iter().any(|d| d.kind == K::OutsideTank), "{:?}", got.diagnostics);
    // A phase in degrees is the same as in radians.
    let deg = moved("sine { amplitude = 1 cm  period = 1 s  phase = 90 deg  direction = (0, 2, 0) }");
    let rad = moved("sine { amplitude = 1 cm  period = 1 s  phase = 1.5707963267948966  direction = y }");
    let law = |text: &str| {
        let s = check_scenario("s", text.as_bytes(), &options(), &catalog()).scene.expect("valid");
        s.bodies.iter().find_map(|b| b.motion.clone()).expect("a motion")
    };
    assert_eq!(law(&deg), law(&rad));
}

#[test]
fn a_motion_written_wrong_is_an_error_with_a_hint() {
    let column = "  max = (1.02, 0.37, 0.75) m\n";
    let with = |motion: &str| BASE.replacen(column, &format!("{column}  motion = {motion}\n"), 1);
    for (motion, marker, expect) in [
        ("sinus { amplitude = 1 cm }", "sinus", "choose one of: sine, table"),
        ("sine { amplitude = 1 cm  period = 1 s  direction = (0, 0, 0) }", "(0, 0, 0) }", "a vector that is not zero"),
        ("sine { amplitude = 1 cm  period = 1 s }", "sine", "direction = x"),
        ("sine { amplitude = 1 s  period = 1 s  direction = x }", "1 s  period", "length"),
    ] {
        let text = with(motion);
        let got = findings_with_hints(&text);
        let (line, col) = position_of(&text, marker);
        assert!(
            got.iter().any(|(_, l, c, _, m, h)| *l == line
                && *c == col
                && (m.contains(expect) || h.iter().any(|h| h.contains(expect)))),
            "`{motion}`: expected `{expect}` at {line}:{col}, got {got:?}"
        );
    }
}

#[test]
fn a_pressure_probe_on_a_moving_face_is_refused_with_a_way_out() {
    let column = "  max = (1.02, 0.37, 0.75) m\n";
    let text = BASE.replacen(
        column,
        &format!("{column}  motion = sine {{ amplitude = 1 cm  period = 1 s  direction = y }}\n"),
        1,
    ) + "probe pressure on_front { at = (0.9, 0.31, 0.05) m  on = column  face = x_min  every = 1 ms }\n";
    let got = findings_with_hints(&text);
    let (line, col) = position_of(&text, "column  face");
    assert!(
        got.iter().any(|(_, l, c, _, m, h)| *l == line
            && *c == col
            && m.contains("moves")
            && h.iter().any(|h| h.contains("probe force"))),
        "{got:?}"
    );
}

#[test]
fn a_damping_zone_is_read_and_checked() {
    let text = format!("{BASE}\ndamping far_end {{ from = 1.2 m  to = 1.6 m  time = 0.1 s }}\n");
    let scene = check_scenario("s", text.as_bytes(), &options(), &catalog()).scene.expect("valid");
    assert_eq!(scene.damping.len(), 1);
    let z = &scene.damping[0];
    assert_eq!((z.from, z.to, z.time), (1.2, 1.6, 0.1));
    assert_eq!(z.factor(1.0, 0.01), 1.0, "before the zone: untouched");
    assert!((z.factor(1.6, 0.01) - 0.9).abs() < 1e-12, "at full strength: 1 - dt / time");
    assert!((z.factor(1.4, 0.01) - (1.0 - 0.25 * 0.1)).abs() < 1e-12, "half way: a quarter of the strength");
    let outside = format!("{BASE}\ndamping far_end {{ from = 1.2 m  to = 2 m }}\n");
    let got = findings_with_hints(&outside);
    let (line, col) = position_of(&outside, "2 m }");
    assert!(got.iter().any(|(k, l, c, ..)| *k == K::OutsideTank && *l == line && *c == col), "{got:?}");
}

/// Issue 18: a cylinder obstacle. A pile beside the column is valid; an unknown shape, a shape
/// written beside a box corner, and a point probe inside the pile are refused where written,
/// the probe's error naming the pile; a pile touching the column is an overlap.
#[test]
fn a_cylinder_pile_is_checked_like_a_box() {
    let with = |obstacle: &str| BASE.replacen("water reservoir {", &format!("{obstacle}\n\nwater reservoir {{"), 1);
    let pile =
        "obstacle pile {\n  shape = cylinder { axis = z  base = (1.3, 0.3, 0) m  radius = 5 cm  length = 0.75 m }\n}";
    let got = findings(&with(pile), &options());
    assert!(got.iter().all(|f| f.3 == Severity::Warning), "{got:?}");

    let text = with(&pile.replace("cylinder {", "cylindre {"));
    let (line, col) = position_of(&text, "cylindre");
    let got = findings_with_hints(&text);
    let error = got.iter().find(|f| f.3 == Severity::Error).expect("refused");
    assert_eq!((error.0, error.1, error.2), (K::InvalidValue, line, col), "{error:?}");
    assert!(error.5.iter().any(|h| h.contains("cylinder")), "{error:?}");

    let text = with(&pile.replace("  shape", "  min = (1.2, 0.2, 0) m\n  shape"));
    let (line, col) = position_of(&text, "(1.2, 0.2, 0) m");
    let got = findings(&text, &options());
    assert!(
        got.iter().any(|&(k, l, c, s)| k == K::InvalidValue && (l, c) == (line, col) && s == Severity::Error),
        "{got:?}"
    );

    let probe = "probe pressure in_pile {\n  at = (1.31, 0.3, 0.1) m\n  every = 1 ms\n}";
    let text = with(&format!("{pile}\n\n{probe}"));
    let got = findings_with_hints(&text);
    let error = got.iter().find(|f| f.0 == K::ProbeOutside && f.3 == Severity::Error).expect("refused");
    assert!(error.4.contains("`pile`"), "{error:?}");

    // Its circle reaches the column's face at x = 1.02 from x = 1.06 - 0.05.
    let touching = pile.replace("(1.3, 0.3, 0)", "(1.06, 0.3, 0)");
    let got = findings(&with(&touching), &options());
    assert!(got.iter().any(|f| f.0 == K::Overlap && f.3 == Severity::Error), "{got:?}");
    // Beside the column's corner, clear of it though the boxes overlap.
    let corner = pile.replace("(1.3, 0.3, 0)", "(1.06, 0.41, 0)");
    let got = findings(&with(&corner), &options());
    assert!(got.iter().all(|f| f.3 == Severity::Warning), "{got:?}");
}

#[test]
fn a_bodys_own_wall_friction_is_read_and_needs_a_diffusion() {
    let column_with = |text: &str| {
        BASE.replacen("  max = (1.02, 0.37, 0.75) m\n", &format!("  max = (1.02, 0.37, 0.75) m\n{text}\n"), 1)
    };
    let line = "  wall_artificial_viscosity = 0.5";
    // The seed's scheme has no artificial viscosity: refused at the value, with the way out.
    let found = findings_with_hints(&column_with(line));
    let (kind, at, _, _, message, hints) = found.iter().find(|f| f.3 == Severity::Error).expect("an error").clone();
    assert_eq!((kind, at), (K::InvalidValue, position_of(&column_with(line), "wall_artificial_viscosity = 0.5").0));
    assert!(message.contains("obstacle `column`") && message.contains("δ-SPH"), "{message}");
    assert!(hints.iter().any(|h| h.contains("scheme = delta_sph")), "{hints:?}");
    // With δ-SPH: the column's α, the tank's left to the solver's.
    let modern = column_with(line).replacen("param scheme = seed", "param scheme = delta_sph", 1);
    let checked = check_scenario("case.wave", modern.as_bytes(), &options(), &catalog());
    let scene = checked.scene.unwrap_or_else(|| panic!("{:?}", checked.diagnostics));
    let alpha_of = |name: &str| scene.bodies.iter().find(|b| b.name == name).unwrap().wall_artificial_viscosity;
    assert_eq!((alpha_of("column"), alpha_of("tank")), (Some(0.5), None));
    // Out of range, as the solver's.
    let found = findings_with_hints(&column_with("  wall_artificial_viscosity = 2").replacen(
        "param scheme = seed",
        "param scheme = delta_sph",
        1,
    ));
    assert!(found.iter().any(|f| f.3 == Severity::Error && f.4.contains("not from 0 to 1")), "{found:?}");
}
