//! `symmetry NAME { normal = y  at = 0.305 m  model = mirror }`: a face of the tank that is a
//! plane of symmetry. Lowered after the tank, whose face it must be.

use super::bodies::name_label;
use crate::math::Aabb;
use crate::scenario::syntax::Entity;
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{PluginChoice, SymmetryPlane};
use crate::units::Dim;

/// The plane, and the span of its model's name (for the plugin's own findings).
pub fn lower_symmetry(cx: &mut Cx, e: &Entity, tank: &Aabb) -> Option<(SymmetryPlane, Span)> {
    let name = name_label(cx, e, "symmetry centre { normal = y  at = 0.305 m }")?;
    let what = format!("symmetry plane `{}`", name.text);
    let f = Fields::new(cx, &e.body, what.clone(), name.span, &["normal", "at", "model"]);
    let normal_v = f.require(cx, "normal", "y");
    let at_v = f.require(cx, "at", "0.305 m");
    let axes: &[&str] = if cx.dimension.is_plane() { &["x"] } else { &["x", "y"] };
    let axis = match normal_v {
        Some(v) => match cx.word(v, "normal")? {
            (w, _) if axes.contains(&w.as_str()) => Some(if w == "x" { 0 } else { 1 }),
            (w, span) => {
                let hint = match (w.as_str(), cx.dimension.is_plane()) {
                    ("z", _) => {
                        "a plane normal to z would be the floor or a lid: symmetry planes stand upright".to_string()
                    }
                    (_, true) => "a 2D scene lies in the x-z plane: its symmetry planes are normal to x".to_string(),
                    _ => "write `normal = x` or `normal = y`".to_string(),
                };
                return cx.fail(
                    Diagnostic::error(DiagnosticKind::InvalidValue, span, format!("`{w}` is not a normal for {what}"))
                        .with_hint(hint),
                );
            }
        },
        None => None,
    };
    let at = cx.quantity(at_v?, "at", Dim::LENGTH)?;
    let axis = axis?;
    let tol = 1e-9 * (tank.max[axis] - tank.min[axis]).abs().max(1.0);
    let inward = if (at - tank.min[axis]).abs() <= tol {
        1.0
    } else if (at - tank.max[axis]).abs() <= tol {
        -1.0
    } else {
        let axis_name = ["x", "y"][axis];
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                at_v?.span,
                format!(
                    "{what} is not on a face of the tank, which spans {axis_name} = {:.4} to {:.4} m",
                    tank.min[axis], tank.max[axis]
                ),
            )
            .with_hint(
                "model the half: put the tank's face on the plane (e.g. `max` at the plane), and the plane there",
            ),
        );
    };
    let (model, model_span) = match f.get("model") {
        Some(v) => {
            let (w, span) = cx.word(v, "model")?;
            (w, span)
        }
        None => ("mirror".to_string(), name.span),
    };
    let plane = SymmetryPlane {
        name: name.text.clone(),
        axis,
        at,
        inward,
        model: PluginChoice { name: model, settings: Vec::new() },
    };
    Some((plane, model_span))
}
