//! `tank { ... }` lowered into the scene's tank: its box and whether its top is open.

use super::scheme::lower_body_wall_alpha;
use crate::scenario::syntax::Entity;
use crate::scenario::DiagnosticKind;
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{BodyId, DensityDiffusion, Tank};
use sphwave_core::math::Aabb;
use sphwave_core::units::Dim;

/// `tank { min = (..) m  max = (..) m  top = open|closed  periodic = x  [wall_artificial_viscosity] }`:
/// the tank and its walls' own α (`None`: the solver's).
pub fn lower_tank(cx: &mut Cx, e: &Entity, diffusion: Option<DensityDiffusion>) -> Option<(Tank, Option<f64>)> {
    if let Some(extra) = e.labels.first() {
        cx.error(DiagnosticKind::UnexpectedToken, extra.span, "a tank takes no name: it is always called `tank`");
    }
    let f = Fields::new(
        cx,
        &e.body,
        "the tank",
        e.keyword.span,
        &["min", "max", "top", "periodic", "wall_artificial_viscosity"],
    );
    let shape = lower_box(cx, &f)?;
    let open_top = match f.get("top") {
        Some(v) => cx.choice(v, "top", &["open", "closed"])? == "open",
        None => false,
    };
    let periodic_x = match f.get("periodic") {
        Some(v) => cx.choice(v, "periodic", &["x"])? == "x",
        None => false,
    };
    let wall_alpha = lower_body_wall_alpha(cx, &f, diffusion)?;
    Some((Tank { body: BodyId(0), shape, open_top, periodic_x }, wall_alpha))
}

/// `min` and `max` corners of a box, each a vector of lengths, with a positive size.
pub fn lower_box(cx: &mut Cx, f: &Fields) -> Option<Aabb> {
    let min_v = f.require(cx, "min", &cx.example_point([0.0, 0.0, 0.0]));
    let max_v = f.require(cx, "max", &cx.example_point([1.0, 1.0, 1.0]));
    let min = cx.vec3(min_v?, "min", Dim::LENGTH);
    let max = cx.vec3(max_v?, "max", Dim::LENGTH)?;
    let mut min = min?;
    let mut max = max;
    // A 2D scene's boxes are slabs one spacing thick around y = 0 (see `Dimension`).
    if cx.dimension.is_plane() {
        min.y = -cx.slab_half_width;
        max.y = cx.slab_half_width;
    }
    if (0..3).any(|i| max[i] <= min[i]) {
        let span = min_v?.span.join(max_v?.span);
        cx.error(
            DiagnosticKind::InvalidValue,
            span,
            format!("{} has no volume: every coordinate of `max` must exceed that of `min`", f.what()),
        );
        return None;
    }
    Some(Aabb::new(min, max))
}
