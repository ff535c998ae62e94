//! Obstacles and water volumes: named boxes, and obstacles of another shape (`shapes.rs`).

use super::motion::lower_body_motion;
use super::scheme::lower_body_wall_alpha;
use super::shapes::lower_shape;
use super::tank::lower_box;
use crate::scenario::syntax::{Entity, Ident};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{Body, BodyKind, DensityDiffusion, WaterVolume};
use sphwave_core::math::{Aabb, Solid, Vec3};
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

/// `obstacle NAME { min max [motion] [wall_artificial_viscosity] }`: a rigid box, such as the
/// column, at rest or moved as its `motion` says (a piston paddle); or `obstacle NAME { shape =
/// cylinder { .. } [motion] }`. `diffusion` is the solver's, against which its own α is checked.
pub fn lower_obstacle(cx: &mut Cx, e: &Entity, tank: &Aabb, diffusion: Option<DensityDiffusion>) -> Option<Body> {
    let name = name_label(cx, e, "obstacle column { min = (..) m  max = (..) m }")?;
    let what = format!("obstacle `{}`", name.text);
    let f = Fields::new(
        cx,
        &e.body,
        what.clone(),
        name.span,
        &["min", "max", "shape", "motion", "wall_artificial_viscosity"],
    );
    let shape = match f.get("shape") {
        Some(v) => {
            if let Some(corner) = f.get("min").or(f.get("max")) {
                return cx.fail(
                    Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        corner.span,
                        format!("{what} has both a `shape` and a box corner"),
                    )
                    .with_hint("a box is `min`/`max` alone; another shape is `shape = cylinder { .. }` or `shape = polygon { .. }` alone"),
                );
            }
            lower_shape(cx, v, &what, tank)?
        }
        None => Solid::Box(lower_box(cx, &f)?),
    };
    let motion = match f.get("motion") {
        Some(v) => Some(lower_body_motion(cx, v, &what)?),
        None => None,
    };
    let wall_alpha = lower_body_wall_alpha(cx, &f, diffusion)?;
    let mut body = Body::new(name.text.clone(), BodyKind::Obstacle { shape }, motion);
    body.wall_artificial_viscosity = wall_alpha;
    Some(body)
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
