//! Syntax tree → checked scene: parameters first, then the entities in dependency order (tank,
//! solids and water, gates, solver, fluid, probes, output), then the whole-scene checks.

use super::checks::{check_scene, EntitySpans};
use super::context::Cx;
use super::entities::{bodies, damping, dimension, fluid, gate, output, probe, solver, symmetry, tank};
use super::params::{read_variants, Override, ParamTable};
use super::plugin_blocks::{self, KnownPlugins};
use crate::scenario::syntax::{Document, Entity, Item};
use crate::scenario::{did_you_mean, Diagnostic, DiagnosticKind, Origin, Span};
use crate::scene::inputs::{InputFile, InputFiles};
use crate::scene::{Body, BodyKind, BoundaryLayout, OutputSettings, ParamSource, Scene};
use crate::scene::{PluginCatalog, PluginRole};

/// What the command line adds to a scenario: a variant to apply, then `--set` overrides.
#[derive(Debug, Default, Clone)]
pub struct BuildOptions {
    /// Name used when the scenario has no `scenario "title"` (usually the file stem).
    pub name: String,
    pub variant: Option<String>,
    pub overrides: Vec<Override>,
    /// The folder the scenario's relative paths (`output { experiment }`) are read from, to
    /// check that they exist; `None`: not looked up (a run folder's copy of a scenario).
    pub scenario_dir: Option<std::path::PathBuf>,
    /// Start a scene that needs more than `frontend::MAX_STEPS` steps (warned, not refused).
    pub no_step_limit: bool,
    /// Where the files the scenario names (motion tables) are read from.
    pub inputs: InputFiles,
}

/// The scene (when there are no errors), the particle layout its boundary model asks for, and
/// every finding, errors and warnings alike.
pub struct BuildOutcome {
    pub scene: Option<Scene>,
    pub layout: Option<BoundaryLayout>,
    pub diagnostics: Vec<Diagnostic>,
    /// The files the scenario read, with their bytes.
    pub inputs: Vec<InputFile>,
}

/// Check a syntax tree and build its scene; `catalog` says which plugins exist.
pub fn build(doc: &Document, options: &BuildOptions, catalog: &dyn PluginCatalog) -> BuildOutcome {
    let mut diags = Vec::new();
    let mut params = ParamTable::declare(doc, &mut diags);
    let variants = read_variants(doc, &params, &mut diags);
    if let Some(chosen) = &options.variant {
        match variants.iter().find(|(v, _)| &v.name == chosen) {
            Some((v, _)) => params.apply_variant(v),
            None => {
                let names: Vec<&str> = variants.iter().map(|(v, _)| v.name.as_str()).collect();
                let hint = did_you_mean(chosen, names.iter().copied()).unwrap_or_else(|| {
                    if names.is_empty() {
                        "the scenario declares no variants".into()
                    } else {
                        format!("variants: {}", names.join(", "))
                    }
                });
                diags.push(
                    Diagnostic::error(
                        DiagnosticKind::UnknownName,
                        Span::default(),
                        format!("the scenario has no variant `{chosen}`"),
                    )
                    .with_hint(hint)
                    .with_origin(Origin::Argument),
                );
            }
        }
    }
    for (i, o) in options.overrides.iter().enumerate() {
        if let Err(d) = params.assign(&o.name, o.name_span, &o.value, ParamSource::CommandLine) {
            diags.push(d.with_origin(Origin::Override(i)));
        }
    }
    let mut cx = Cx::new(&params);
    cx.diags = diags;
    cx.inputs = options.inputs.clone();
    let lowered = lower_entities(&mut cx, doc, options, catalog, variants.into_iter().map(|(v, _)| v).collect());
    match lowered {
        Some((scene, layout)) if !cx.has_errors() => {
            BuildOutcome { scene: Some(scene), layout: Some(layout), diagnostics: cx.diags, inputs: cx.inputs_read }
        }
        _ => BuildOutcome { scene: None, layout: None, diagnostics: cx.diags, inputs: Vec::new() },
    }
}

/// The entities of one keyword, in order.
fn entities<'a>(doc: &'a Document, keyword: &'a str) -> impl Iterator<Item = &'a Entity> + 'a {
    doc.items.iter().filter_map(move |i| match i {
        Item::Entity(e) if e.keyword.text == keyword => Some(e),
        _ => None,
    })
}

/// The one entity of a keyword that a scene must have exactly once.
fn single<'a>(cx: &mut Cx, doc: &'a Document, keyword: &'a str, required: bool, example: &str) -> Option<&'a Entity> {
    let mut all = entities(doc, keyword);
    let first = all.next();
    for extra in all {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::DuplicateName,
                extra.keyword.span,
                format!("a scene has one `{keyword}`; this is a second"),
            )
            .with_label(first.map_or(extra.keyword.span, |f| f.keyword.span), "the first"),
        );
    }
    if first.is_none() && required {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::MissingEntity,
                Span::default(),
                format!("the scenario has no `{keyword}`"),
            )
            .with_hint(format!("add `{example}`")),
        );
    }
    first
}

fn lower_entities(
    cx: &mut Cx,
    doc: &Document,
    options: &BuildOptions,
    catalog: &dyn PluginCatalog,
    variants: Vec<crate::scene::Variant>,
) -> Option<(Scene, BoundaryLayout)> {
    // First: the dimension decides how every point, and every example in a hint, is written.
    cx.dimension = dimension::read_dimension(cx, doc);
    let tank_example = format!(
        "tank {{ min = {}  max = {} }}",
        cx.example_point([0.0, 0.0, 0.0]),
        cx.example_point([1.6, 0.61, 0.75])
    );
    let tank_e = single(cx, doc, "tank", true, &tank_example);
    let solver_e = single(cx, doc, "solver", true, "solver { spacing = 12 mm  end_time = 2 s  boundary = repulsive }");
    let fluid_e = single(
        cx,
        doc,
        "fluid",
        true,
        "fluid water { density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = 10 x max_speed }",
    );
    let output_e = single(cx, doc, "output", false, "");
    if entities(doc, "water").next().is_none() {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::MissingEntity,
                Span::default(),
                "the scenario has no `water`: nothing would move",
            )
            .with_hint(format!(
                "add `water reservoir {{ min = {}  max = {} }}`",
                cx.example_point([0.0, 0.0, 0.0]),
                cx.example_point([0.4, 0.61, 0.3])
            )),
        );
    }

    // The solver first: a 2D scene's boxes are as thick as its spacing.
    let solver = solver_e.and_then(|e| solver::lower_solver(cx, e));
    if let Some((s, _)) = &solver {
        cx.slab_half_width = 0.5 * s.spacing;
        cx.gravity = s.gravity.norm();
    }
    let diffusion = solver.as_ref().map(|(s, _)| s.diffusion);
    let (tank, tank_wall_alpha) = tank::lower_tank(cx, tank_e?, diffusion)?;
    let mut spans = EntitySpans { bodies: vec![tank_e?.keyword.span], ..Default::default() };
    let mut tank_body = Body::new("tank", BodyKind::Tank, None);
    tank_body.wall_artificial_viscosity = tank_wall_alpha;
    let mut bodies_out = vec![tank_body];

    for e in entities(doc, "obstacle") {
        if let Some(body) = bodies::lower_obstacle(cx, e, &tank.shape, diffusion) {
            add_body(cx, &mut bodies_out, &mut spans.bodies, body, e);
        }
    }
    let mut water = Vec::new();
    for e in entities(doc, "water") {
        if let Some(w) = bodies::lower_water(cx, e, &tank.shape) {
            if let Some(i) = water.iter().position(|x: &crate::scene::WaterVolume| x.name == w.name) {
                let first = spans.water[i];
                cx.diags.push(
                    Diagnostic::error(
                        DiagnosticKind::DuplicateName,
                        e.labels[0].span,
                        format!("water `{}` is declared twice", w.name),
                    )
                    .with_label(first, "first declared here"),
                );
                continue;
            }
            water.push(w);
            spans.water.push(e.labels[0].span);
        }
    }
    for e in entities(doc, "gate") {
        if let Some((name, g)) = gate::lower_gate(cx, e, &tank.shape, &water) {
            add_body(cx, &mut bodies_out, &mut spans.bodies, Body::new(name, BodyKind::Gate(g), None), e);
        }
    }

    let mut planes = Vec::new();
    let damping: Vec<_> = entities(doc, "damping").filter_map(|e| damping::lower_damping(cx, e, &tank.shape)).collect();
    for e in entities(doc, "symmetry") {
        if let Some((plane, span)) = symmetry::lower_symmetry(cx, e, &tank.shape) {
            if planes
                .iter()
                .any(|(p, _): &(crate::scene::SymmetryPlane, Span)| p.axis == plane.axis && p.at == plane.at)
            {
                cx.error(
                    DiagnosticKind::DuplicateName,
                    e.labels[0].span,
                    "this face of the tank is already a symmetry plane",
                );
                continue;
            }
            // Near the edge where two perpendicular planes meet the fluid would need the images
            // reflected across both; they are not made, so such a pair is refused.
            if let Some((first, first_span)) =
                planes.iter().find(|(p, _): &&(crate::scene::SymmetryPlane, Span)| p.axis != plane.axis)
            {
                cx.diags.push(
                    Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        e.labels[0].span,
                        format!(
                            "symmetry planes `{}` (normal to {}) and `{}` (normal to {}) meet at right angles, which sphwave does not support",
                            first.name,
                            ["x", "y"][first.axis],
                            plane.name,
                            ["x", "y"][plane.axis]
                        ),
                    )
                    .with_label(*first_span, "the other plane")
                    .with_hint(
                        "near their common edge the fluid would need its images reflected across both planes, which are \
                         not made: keep one plane and model the scene's other half",
                    ),
                );
                continue;
            }
            planes.push((plane, span));
        }
    }

    let (mut solver, boundary_span) = solver?;
    let g = solver.gravity.norm();
    let column = water.iter().map(|w| w.region.max.z - tank.shape.min.z).fold(0.0, f64::max);
    // The speed a column of height H reaches falling freely: the dam-break front's scale.
    let default_max_speed = (2.0 * g * column).sqrt().max(1e-3);
    let (mut fluid, eos_span) = fluid::lower_fluid(cx, fluid_e?, default_max_speed)?;

    let known = KnownPlugins::of(catalog);
    let plugin_blocks = plugin_blocks::gather(cx, doc, &known);
    let boundary_ok =
        plugin_blocks::attach(cx, &mut solver.boundary, boundary_span, &plugin_blocks, &known, PluginRole::Boundary);
    let eos_ok = plugin_blocks::attach(cx, &mut fluid.eos, eos_span, &plugin_blocks, &known, PluginRole::Eos);
    let mut probes = Vec::new();
    for e in entities(doc, "probe") {
        if let Some((p, place_span)) = probe::lower_probe(cx, e, &bodies_out) {
            if probes.iter().any(|q: &crate::scene::Probe| q.name == p.name) {
                cx.error(
                    DiagnosticKind::DuplicateName,
                    e.labels[1].span,
                    format!("probe `{}` is declared twice", p.name),
                );
                continue;
            }
            probes.push(p);
            spans.probes.push(place_span);
        }
    }
    let output = match output_e {
        Some(e) => output::lower_output(cx, e, options.scenario_dir.as_deref())?,
        None => OutputSettings { vtk: None, probe_csv: true, experiment: None },
    };
    let name = doc
        .items
        .iter()
        .find_map(|i| match i {
            Item::Title { text, .. } => Some(text.clone()),
            _ => None,
        })
        .unwrap_or_else(|| options.name.clone());

    if !(boundary_ok && eos_ok) {
        return None;
    }
    let scene = Scene {
        name,
        params: cx.params.resolved(),
        dimension: cx.dimension,
        fluid,
        tank,
        bodies: bodies_out,
        water,
        symmetry: planes.into_iter().map(|(p, _)| p).collect(),
        damping,
        boundary: solver.boundary.clone(),
        solver,
        probes,
        output,
        variants,
    };
    // Every block's settings are judged by its plugin, at the block; the chosen plugins then
    // judge what only the scene's choice decides (a wall model that is a retired symmetry
    // model). A refused block of a plugin the scene does not use leaves the rest of the scene to check.
    let refused = plugin_blocks::check_all(cx, &plugin_blocks, &known, catalog, &scene);
    let chosen = |name: &String| *name == scene.solver.boundary.name || *name == scene.fluid.eos.name;
    if refused.iter().any(chosen) {
        return None;
    }
    let layout = match catalog.boundary_layout(&scene) {
        Ok(l) => l,
        Err(why) => return cx.fail(Diagnostic::error(DiagnosticKind::InvalidValue, boundary_span, why)),
    };
    if let Err(why) = catalog.check_eos(&scene) {
        return cx.fail(Diagnostic::error(DiagnosticKind::InvalidValue, eos_span, why));
    }
    check_scene(cx, &scene, &layout, &spans);
    Some((scene, layout))
}

fn add_body(cx: &mut Cx, bodies: &mut Vec<Body>, spans: &mut Vec<Span>, body: Body, e: &Entity) {
    let span = e.labels.first().map_or(e.keyword.span, |l| l.span);
    if let Some(i) = bodies.iter().position(|b| b.name == body.name) {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::DuplicateName,
                span,
                format!("a body called `{}` already exists", body.name),
            )
            .with_label(spans[i], "first declared here"),
        );
        return;
    }
    bodies.push(body);
    spans.push(span);
}
