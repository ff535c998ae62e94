//! Obstacles and water volumes: named boxes, and obstacles that are cylinders.

use super::motion::lower_body_motion;
use super::tank::lower_box;
use crate::scenario::syntax::ValueKind;
use crate::scenario::syntax::{Entity, Ident};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::values::{describe, wrong_type};
use crate::scene::{BodyMotion, WaterVolume};
use sphwave_core::math::{Aabb, Cylinder, Solid, Vec3};
use sphwave_core::units::Dim;

/// The single name label of an entity such as `obstacle column`.
pub fn name_label<'a>(cx: &mut Cx, e: &'a Entity, example: &str) -> Option<&'a Ident> {
    match e.labels.as_slice() {
        [name] => Some(name),
        [] => cx.fail(
            Diagnostic::error(
                DiagnosticKind::MissingKey,
                e.keyword.span,
                format!("this {} needs a name", e.keyword.text),
            )
            .with_hint(format!("write `{example}`")),
        ),
        [_, extra, ..] => cx.fail(Diagnostic::error(
            DiagnosticKind::UnexpectedToken,
            extra.span,
            format!("a {} takes one name, found another word here", e.keyword.text),
        )),
    }
}

/// `obstacle NAME { min max [motion] }`: a rigid box, such as the column, at rest or moved as
/// its `motion` says (a piston paddle); or `obstacle NAME { shape = cylinder { .. } [motion] }`.
pub fn lower_obstacle(cx: &mut Cx, e: &Entity) -> Option<(String, Solid, Option<BodyMotion>)> {
    let name = name_label(cx, e, "obstacle column { min = (..) m  max = (..) m }")?;
    let what = format!("obstacle `{}`", name.text);
    let f = Fields::new(cx, &e.body, what.clone(), name.span, &["min", "max", "shape", "motion"]);
    let shape = match f.get("shape") {
        Some(v) => {
            if let Some(corner) = f.get("min").or(f.get("max")) {
                return cx.fail(
                    Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        corner.span,
                        format!("{what} has both a `shape` and a box corner"),
                    )
                    .with_hint("a box is `min`/`max` alone; a cylinder is `shape = cylinder { .. }` alone"),
                );
            }
            lower_shape(cx, v, &what)?
        }
        None => Solid::Box(lower_box(cx, &f)?),
    };
    let motion = match f.get("motion") {
        Some(v) => Some(lower_body_motion(cx, v, &what)?),
        None => None,
    };
    Some((name.text.clone(), shape, motion))
}

const SHAPES: [&str; 1] = ["cylinder"];

/// `cylinder { axis base radius length }` in 3D (a pile along z, a pipe along x or y, `base`
/// the centre of its low end), `cylinder { center radius }` in 2D (a circle in the x–z plane,
/// a cylinder across the whole slab).
fn lower_shape(cx: &mut Cx, v: &crate::scenario::syntax::Value, what: &str) -> Option<Solid> {
    let example = if cx.dimension.is_plane() {
        "shape = cylinder { center = (0.5, 0.1) m  radius = 5 cm }"
    } else {
        "shape = cylinder { axis = z  base = (0.96, 0.31, 0) m  radius = 6 cm  length = 0.75 m }"
    };
    let ValueKind::Word { word, settings } = &v.kind else {
        return cx.fail(wrong_type(v.span, "shape", &format!("a shape such as `{example}`"), describe(&v.kind)));
    };
    if word.text != "cylinder" {
        let hint = crate::scenario::did_you_mean(&word.text, SHAPES)
            .unwrap_or_else(|| format!("choose one of: {} (`{example}`)", SHAPES.join(", ")));
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, word.span, format!("`{}` is not a shape", word.text))
                .with_hint(hint),
        );
    }
    let empty = Default::default();
    let block = settings.as_ref().unwrap_or(&empty);
    let context = format!("the cylinder of {what}");
    if cx.dimension.is_plane() {
        let f = Fields::new(cx, block, context, word.span, &["center", "radius"]);
        let center = f.require(cx, "center", "center = (0.5, 0.1) m");
        let radius = f.require(cx, "radius", "radius = 5 cm");
        let center = cx.vec3(center?, "center", Dim::LENGTH);
        let radius = cx.positive(radius?, "radius", Dim::LENGTH)?;
        let mut base = center?;
        base.y = -cx.slab_half_width;
        return Some(Solid::Cylinder(Cylinder { axis: 1, base, radius, length: 2.0 * cx.slab_half_width }));
    }
    let f = Fields::new(cx, block, context, word.span, &["axis", "base", "radius", "length"]);
    let axis = f.require(cx, "axis", "axis = z");
    let base = f.require(cx, "base", "base = (0.96, 0.31, 0) m");
    let radius = f.require(cx, "radius", "radius = 6 cm");
    let length = f.require(cx, "length", "length = 0.75 m");
    let axis = cx.choice(axis?, "axis", &["x", "y", "z"]);
    let base = cx.vec3(base?, "base", Dim::LENGTH);
    let radius = cx.positive(radius?, "radius", Dim::LENGTH);
    let length = cx.positive(length?, "length", Dim::LENGTH)?;
    let axis = axis?;
    let axis = ["x", "y", "z"].iter().position(|a| *a == axis)?;
    Some(Solid::Cylinder(Cylinder { axis, base: base?, radius: radius?, length }))
}

/// `water NAME { min max }` (a block) or `water NAME { depth }` (a bed over the whole floor).
pub fn lower_water(cx: &mut Cx, e: &Entity, tank: &Aabb) -> Option<WaterVolume> {
    let name = name_label(cx, e, "water reservoir { min = (..) m  max = (..) m }")?;
    let what = format!("water `{}`", name.text);
    let f = Fields::new(cx, &e.body, what.clone(), name.span, &["min", "max", "depth"]);
    if let Some(depth_v) = f.get("depth") {
        if f.get("min").is_some() || f.get("max").is_some() {
            return cx.fail(
                Diagnostic::error(
                    DiagnosticKind::InvalidValue,
                    depth_v.span,
                    format!("{what} has both `depth` and a box"),
                )
                .with_hint("a bed is `depth = 10 mm` alone; a block is `min`/`max`"),
            );
        }
        let depth = cx.positive(depth_v, "depth", Dim::LENGTH)?;
        let top = Vec3::new(tank.max.x, tank.max.y, tank.min.z + depth);
        return Some(WaterVolume { name: name.text.clone(), region: Aabb::new(tank.min, top), is_bed: true });
    }
    let region = lower_box(cx, &f)?;
    Some(WaterVolume { name: name.text.clone(), region, is_bed: false })
}
