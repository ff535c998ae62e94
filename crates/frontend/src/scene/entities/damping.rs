//! `damping NAME { from = 5.5 m  to = 6.5 m  time = 0.2 s }`: a stretch of x where the fluid's
//! velocity is relaxed towards rest (the end of a wave flume).

use super::bodies::name_label;
use crate::scenario::syntax::Entity;
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::DampingZone;
use sphwave_core::math::Aabb;
use sphwave_core::units::Dim;

pub fn lower_damping(cx: &mut Cx, e: &Entity, tank: &Aabb) -> Option<DampingZone> {
    let name = name_label(cx, e, "damping far_end { from = 5.5 m  to = 6.5 m  time = 0.2 s }")?;
    let what = format!("damping zone `{}`", name.text);
    let f = Fields::new(cx, &e.body, what.clone(), name.span, &["from", "to", "time"]);
    let from_v = f.require(cx, "from", "5.5 m")?;
    let to_v = f.require(cx, "to", "6.5 m")?;
    let from = cx.quantity(from_v, "from", Dim::LENGTH)?;
    let to = cx.quantity(to_v, "to", Dim::LENGTH)?;
    let time = match f.get("time") {
        Some(v) => cx.positive(v, "time", Dim::TIME)?,
        None => 0.2,
    };
    if from == to {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, to_v.span, format!("{what} has no length: `from` = `to`"))
                .with_hint("the zone runs along x from where the damping starts to where it is strongest"),
        );
    }
    for (v, x) in [(from_v, from), (to_v, to)] {
        if x < tank.min.x || x > tank.max.x {
            return cx.fail(
                Diagnostic::error(
                    DiagnosticKind::OutsideTank,
                    v.span,
                    format!("{what} reaches outside the tank, which spans x = {} to {} m", tank.min.x, tank.max.x),
                )
                .with_hint("the zone lies along x inside the tank, usually its last wavelength or two"),
            );
        }
    }
    Some(DampingZone { name: name.text.clone(), from, to, time })
}
