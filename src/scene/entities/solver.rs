use crate::math::Vec3;
use crate::scenario::syntax::{Entity, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::model::{PluginChoice, SolverSettings};
use crate::units::Dim;

/// `solver { spacing smoothing cfl end_time gravity boundary }`. The boundary plugin's settings
/// are attached later from its `plugin` block.
/// Returns the settings and the span of the boundary model's name.
pub fn lower_solver(cx: &mut Cx, e: &Entity) -> Option<(SolverSettings, Span)> {
    let keys = ["spacing", "smoothing", "cfl", "end_time", "gravity", "boundary"];
    let f = Fields::new(cx, &e.body, "the solver", e.keyword.span, &keys);
    let spacing = f.require(cx, "spacing", "12 mm").and_then(|v| cx.positive(v, "spacing", Dim::LENGTH));
    let end_time = f.require(cx, "end_time", "2 s").and_then(|v| cx.positive(v, "end_time", Dim::TIME));
    let boundary = f.require(cx, "boundary", "repulsive").and_then(|v| cx.word(v, "boundary"));
    let cfl = match f.get("cfl") {
        Some(v) => cx.positive(v, "cfl", Dim::NONE),
        None => Some(0.3),
    };
    let gravity = match f.get("gravity") {
        Some(v) => cx.vec3(v, "gravity", Dim::ACCELERATION),
        None => Some(Vec3::new(0.0, 0.0, -9.81)),
    };
    let spacing = spacing?;
    // The smoothing length: `1.3 x spacing`, or a length.
    let smoothing_length = match f.get("smoothing") {
        None => Some(1.3 * spacing),
        Some(v) => match &v.kind {
            ValueKind::Multiple { factor, of } if of.text == "spacing" => {
                cx.positive(factor, "smoothing", Dim::NONE).map(|k| k * spacing)
            }
            ValueKind::Multiple { of, .. } => cx.fail(
                Diagnostic::error(
                    DiagnosticKind::UnknownName,
                    of.span,
                    format!("`smoothing` is a multiple of `spacing`, not of `{}`", of.text),
                )
                .with_hint("write `smoothing = 1.3 x spacing`"),
            ),
            _ => cx.positive(v, "smoothing", Dim::LENGTH),
        },
    };
    let (boundary, boundary_span) = boundary?;
    let settings = SolverSettings {
        spacing,
        smoothing_length: smoothing_length?,
        cfl: cfl?,
        end_time: end_time?,
        gravity: gravity?,
        boundary: PluginChoice { name: boundary, settings: Vec::new() },
    };
    Some((settings, boundary_span))
}
