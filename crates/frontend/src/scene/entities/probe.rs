//! `probe KIND NAME { ... }`: force on a body, velocity or pressure at a point, surface height,
//! surge front.

use crate::scenario::syntax::{Entity, Value, ValueKind};
use crate::scenario::{did_you_mean, Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{Body, BodyId, BodyKind, Face, FaceOf, Filter, Probe, ProbeKind};
use sphwave_core::units::Dim;

const KINDS: [&str; 5] = ["force", "velocity", "pressure", "surface", "front"];

/// Lower a probe; `bodies` are the solids a force probe may name. Returns the probe and the
/// span of its location (for the domain checks that follow).
pub fn lower_probe(cx: &mut Cx, e: &Entity, bodies: &[Body]) -> Option<(Probe, Span)> {
    let (kind_id, name) = match e.labels.as_slice() {
        [kind, name] => (kind, name),
        _ => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::MissingKey, e.keyword.span, "a probe needs a kind and a name")
                    .with_hint(format!(
                        "write `probe force {b}_force {{ body = {b}  every = 0.1 ms }}`",
                        b = example_body(bodies)
                    )),
            )
        }
    };
    if !KINDS.contains(&kind_id.text.as_str()) {
        let hint = did_you_mean(&kind_id.text, KINDS).unwrap_or_else(|| format!("probe kinds: {}", KINDS.join(", ")));
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::UnknownKeyword,
                kind_id.span,
                format!("`{}` is not a kind of probe", kind_id.text),
            )
            .with_hint(hint),
        );
    }
    let what = format!("probe `{}`", name.text);
    let place_key = if kind_id.text == "force" { "body" } else { "at" };
    let keys: &[&str] = match kind_id.text.as_str() {
        "front" => &["every"],
        "pressure" => &["at", "every", "filter", "on", "face"],
        _ => &[place_key, "every", "filter"],
    };
    let f = Fields::new(cx, &e.body, what, name.span, keys);
    let every = f.require(cx, "every", "1 ms").and_then(|v| cx.positive(v, "every", Dim::TIME));
    let filter = match f.get("filter") {
        Some(v) => Some(lower_filter(cx, v)?),
        None => None,
    };
    if kind_id.text == "front" {
        return Some((Probe { name: name.text.clone(), kind: ProbeKind::Front, every: every?, filter }, name.span));
    }
    let example = match kind_id.text.as_str() {
        "force" => example_body(bodies),
        "surface" => cx.dimension.write_gauge(0.8, 0.3).trim_start_matches("x = ").to_string(),
        _ => cx.example_point([0.8, 0.3, 0.03]),
    };
    let place = f.require(cx, place_key, &example)?;
    let kind = match kind_id.text.as_str() {
        "force" => ProbeKind::Force { bodies: bodies_named(cx, place, bodies)? },
        "velocity" => ProbeKind::Velocity { at: cx.vec3(place, "at", Dim::LENGTH)? },
        "pressure" => {
            let at = cx.vec3(place, "at", Dim::LENGTH)?;
            let on = on_face(cx, &f, at, place.span, bodies)?;
            ProbeKind::Pressure { at, on }
        }
        _ if cx.dimension.is_plane() => ProbeKind::SurfaceHeight { x: surface_x(cx, place)?, y: 0.0 },
        _ => {
            let xy = cx.vector(place, "at", &[Dim::LENGTH, Dim::LENGTH])?;
            ProbeKind::SurfaceHeight { x: xy[0], y: xy[1] }
        }
    };
    Some((Probe { name: name.text.clone(), kind, every: every?, filter }, place.span))
}

/// `on = BODY  face = FACE` of a pressure probe: the obstacle's face its point lies on, checked
/// to be on that face (in its plane, within its rectangle). `Some(None)` when neither is written.
fn on_face(
    cx: &mut Cx,
    f: &Fields,
    at: sphwave_core::math::Vec3,
    at_span: Span,
    bodies: &[Body],
) -> Option<Option<FaceOf>> {
    let example = format!("on = {}  face = x_min", example_body(bodies));
    let (on, face) = match (f.get("on"), f.get("face")) {
        (None, None) => return Some(None),
        (Some(on), Some(face)) => (on, face),
        (Some(v), None) | (None, Some(v)) => {
            return cx.fail(
                Diagnostic::error(
                    DiagnosticKind::MissingKey,
                    v.span,
                    "a pressure probe on a face needs both `on` and `face`",
                )
                .with_hint(format!("write `{example}`: the solid, and which of its faces")),
            )
        }
    };
    let body = body_named(cx, on, bodies)?;
    let BodyKind::Obstacle { shape: solid } = &bodies[body.0].kind else {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                on.span,
                format!("`{}` is not an obstacle: `on` places a probe on an obstacle's face", bodies[body.0].name),
            )
            .with_hint("on the tank's walls or a gate, give the point with `at` alone"),
        );
    };
    let Some(shape) = solid.as_box() else {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                on.span,
                format!("`{}` is a {}: `on` places a probe on a box's face", bodies[body.0].name, solid.kind()),
            )
            .with_hint("give the point in the water beside the surface with `at` alone"),
        );
    };
    if bodies[body.0].motion.is_some() {
        // The probe reads the pressure one spacing inside the water off a fixed face.
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                on.span,
                format!("`{}` moves: a probe on a moving face is not supported yet", bodies[body.0].name),
            )
            .with_hint(
                "probe the load with `probe force NAME { body = ... }`, or a point in the fluid with `at` alone",
            ),
        );
    }
    let mut words: Vec<&str> = Face::ALL.iter().map(|f| f.word()).collect();
    if cx.dimension.is_plane() {
        words.retain(|w| !w.starts_with('y'));
    }
    words.extend(["bottom", "top"]);
    let word = cx.choice(face, "face", &words)?;
    let face = match word.as_str() {
        "bottom" => Face::ZMin,
        "top" => Face::ZMax,
        w => *Face::ALL.iter().find(|f| f.word() == w)?,
    };
    let (axis, upper) = face.axis();
    let plane = if upper { shape.max[axis] } else { shape.min[axis] };
    let names = ["x", "y", "z"];
    let tolerance = 1e-9 * (1.0 + plane.abs());
    if (at[axis] - plane).abs() > tolerance {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::ProbeOutside,
                at_span,
                format!(
                    "`at` is not on the {} face of `{}`: its {} is {} m, the face's {} m",
                    face.word(),
                    bodies[body.0].name,
                    names[axis],
                    at[axis],
                    plane
                ),
            )
            .with_hint(format!("write {} = {} m in `at`, or name the face the point is on", names[axis], plane)),
        );
    }
    let across: Vec<usize> = (0..3).filter(|&k| k != axis && !(cx.dimension.is_plane() && k == 1)).collect();
    if let Some(&k) = across.iter().find(|&&k| at[k] < shape.min[k] - tolerance || at[k] > shape.max[k] + tolerance) {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::ProbeOutside,
                at_span,
                format!(
                    "`at` is in the plane of `{}`'s {} face but off the face: its {} is {} m, the face spans {} to {} m",
                    bodies[body.0].name,
                    face.word(),
                    names[k],
                    at[k],
                    shape.min[k],
                    shape.max[k]
                ),
            )
            .with_hint("move the point onto the face"),
        );
    }
    Some(Some(FaceOf { body, face }))
}

/// A body to name in a hint: the first obstacle or gate of the scene, else the tank.
fn example_body(bodies: &[Body]) -> String {
    bodies.iter().find(|b| b.name != "tank").or(bodies.first()).map_or_else(|| "tank".into(), |b| b.name.clone())
}

/// Where a 2D surface probe stands: `at = 0.3 m`, an x alone.
fn surface_x(cx: &mut Cx, place: &Value) -> Option<f64> {
    if let ValueKind::Vector { .. } = place.kind {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, place.span, "a 2D surface probe stands at one x")
                .with_hint("write `at = 0.3 m`: in the x-z plane the height is measured along z at that x"),
        );
    }
    cx.quantity(place, "at", Dim::LENGTH)
}

/// `body = NAME`, or `body = [A, B, ...]` for the sum of several bodies' forces (each once).
fn bodies_named(cx: &mut Cx, v: &Value, bodies: &[Body]) -> Option<Vec<BodyId>> {
    let ValueKind::List(items) = &v.kind else { return body_named(cx, v, bodies).map(|b| vec![b]) };
    if items.is_empty() {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, v.span, "a force probe needs at least one body")
                .with_hint(format!("write `body = {}` or `body = [a, b]`", example_body(bodies))),
        );
    }
    let mut ids: Vec<BodyId> = Vec::new();
    let mut ok = true;
    for item in items {
        match body_named(cx, item, bodies) {
            Some(id) if ids.contains(&id) => {
                cx.error(
                    DiagnosticKind::InvalidValue,
                    item.span,
                    format!("`{}` is listed twice: its force would count twice", bodies[id.0].name),
                );
                ok = false;
            }
            Some(id) => ids.push(id),
            None => ok = false,
        }
    }
    ok.then_some(ids)
}

fn body_named(cx: &mut Cx, v: &Value, bodies: &[Body]) -> Option<BodyId> {
    let (name, span) = cx.word(v, "body")?;
    if let Some(i) = bodies.iter().position(|b| b.name == name) {
        return Some(BodyId(i));
    }
    let names = bodies.iter().map(|b| b.name.as_str());
    let hint = did_you_mean(&name, names.clone())
        .unwrap_or_else(|| format!("bodies in this scene: {}", names.collect::<Vec<_>>().join(", ")));
    cx.fail(Diagnostic::error(DiagnosticKind::UnknownName, span, format!("no body is called `{name}`")).with_hint(hint))
}

/// `triangular { width = 13 ms }`: the seed's triangular-weighted double-sided average.
fn lower_filter(cx: &mut Cx, v: &Value) -> Option<Filter> {
    match &v.kind {
        ValueKind::Word { word, settings } if word.text == "triangular" => {
            let empty = Default::default();
            let block = settings.as_ref().unwrap_or(&empty);
            let f = Fields::new(cx, block, "a triangular filter", word.span, &["width"]);
            let width = f.require(cx, "width", "13 ms").and_then(|w| cx.positive(w, "width", Dim::TIME))?;
            Some(Filter::Triangular { width })
        }
        ValueKind::Word { word, .. } => cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, word.span, format!("`{}` is not a filter", word.text))
                .with_hint(did_you_mean(&word.text, ["triangular"]).unwrap_or_else(|| "filters: triangular".into())),
        ),
        _ => cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`filter` needs a filter")
                .with_hint("write `filter = triangular { width = 13 ms }`"),
        ),
    }
}
