//! `symmetry NAME { normal = y  at = 0.305 m }`: a face of the tank that is a plane of symmetry.
//! Lowered after the tank, whose face it must be. Its images are geometry (a reflection the
//! solver makes), not a model: `model = mirror`, the one kind there is, may be written (older
//! scenarios do) and any other word is refused.

use super::bodies::name_label;
use crate::scenario::syntax::Entity;
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::SymmetryPlane;
use sphwave_core::math::Aabb;
use sphwave_core::units::Dim;

/// The plane, and the span of its name (for the findings about planes together).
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
    if let Some(v) = f.get("model") {
        let (w, span) = cx.word(v, "model")?;
        if w != "mirror" {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, span, format!("`{w}` is not a model of {what}"))
                    .with_hint(
                        "a symmetry plane mirrors the fluid (sphwave makes the images itself): leave `model` out, \
                         or write `model = mirror`; walls are chosen in `solver { boundary = ... }`",
                    ),
            );
        }
    }
    let plane = SymmetryPlane { name: name.text.clone(), axis, at, inward };
    Some((plane, name.span))
}
