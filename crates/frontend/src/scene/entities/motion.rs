//! An obstacle's `motion = sine { .. }`, `table { .. }` or `wave { .. }`: a translation along a
//! direction, displacing the box as written (its pose at t = 0). `wave` makes the obstacle a
//! piston wave maker: the sine that linear wavemaker theory gives for a target wave.

use super::table::{lower_table_rows, TableOf, TABLE_KEYS};
use crate::scenario::syntax::{Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::values::{describe, wrong_type};
use crate::scene::{BodyMotion, DisplacementLaw, PistonWave, TargetWave};
use sphwave_core::math::{Real, Vec3};
use sphwave_core::units::Dim;

const KINDS: [&str; 3] = ["sine", "table", "wave"];
const EXAMPLE: &str = "motion = sine { amplitude = 1 cm  period = 2 s  direction = x }";

/// `sine { amplitude period [phase] [ramp] direction }`, `table { rows direction }` or
/// `wave { height period depth [ramp] direction }`.
pub fn lower_body_motion(cx: &mut Cx, v: &Value, what: &str) -> Option<BodyMotion> {
    let ValueKind::Word { word, settings } = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, format!("the `motion` of {what} needs a kind"))
                .with_hint(format!("write `{EXAMPLE}`")),
        );
    };
    let empty = Default::default();
    let block = settings.as_ref().unwrap_or(&empty);
    let (law, f) = match word.text.as_str() {
        "sine" => {
            let keys = ["amplitude", "period", "phase", "ramp", "direction"];
            let f = Fields::new(cx, block, "a sine motion", word.span, &keys);
            let amplitude = f.require(cx, "amplitude", "amplitude = 1 cm")?;
            let amplitude = cx.positive(amplitude, "amplitude", Dim::LENGTH)?;
            let period = f.require(cx, "period", "period = 2 s")?;
            let period = cx.positive(period, "period", Dim::TIME)?;
            // An angle is a plain number in radians; `deg` and `rad` convert.
            let phase = match f.get("phase") {
                Some(p) => cx.quantity(p, "phase", Dim::NONE)?,
                None => 0.0,
            };
            let ramp = match f.get("ramp") {
                Some(r) => non_negative(cx, r, "ramp", Dim::TIME)?,
                None => 0.0,
            };
            (DisplacementLaw::Sine { amplitude, period, phase, ramp }, f)
        }
        "wave" => {
            let keys = ["height", "period", "depth", "ramp", "direction"];
            let f = Fields::new(cx, block, "a wave maker", word.span, &keys);
            let height = f.require(cx, "height", "height = 3 cm")?;
            let height = cx.positive(height, "height", Dim::LENGTH)?;
            let period = f.require(cx, "period", "period = 1.2 s")?;
            let period = cx.positive(period, "period", Dim::TIME)?;
            let depth = f.require(cx, "depth", "depth = 0.5 m")?;
            let depth = cx.positive(depth, "depth", Dim::LENGTH)?;
            // Two periods of ramp unless told: a wave train started at full stroke sends a
            // transient ahead of it.
            let ramp = match f.get("ramp") {
                Some(r) => non_negative(cx, r, "ramp", Dim::TIME)?,
                None => 2.0 * period,
            };
            let target = TargetWave { height, period, depth, gravity: cx.gravity };
            (DisplacementLaw::Wave(PistonWave::new(target, ramp)), f)
        }
        "table" => {
            let keys = [&TABLE_KEYS[..], &["direction"]].concat();
            let f = Fields::new(cx, block, "a motion table", word.span, &keys);
            let of = TableOf { value: "displacement", non_negative: false };
            (DisplacementLaw::Table(lower_table_rows(cx, &f, word.span, &of)?), f)
        }
        other => {
            let hint = crate::scenario::did_you_mean(other, KINDS)
                .unwrap_or_else(|| format!("choose one of: {} (`{EXAMPLE}`)", KINDS.join(", ")));
            return cx.fail(
                Diagnostic::error(
                    DiagnosticKind::InvalidValue,
                    word.span,
                    format!("`{other}` is not a motion of an obstacle"),
                )
                .with_hint(hint),
            );
        }
    };
    let direction = f.require(cx, "direction", "direction = x")?;
    let direction = lower_direction(cx, direction)?;
    Some(BodyMotion { direction, law })
}

/// `x`, `y`, `z` or a vector `(1, 0, 1)` (`(1, 1)` in 2D), made a unit vector.
fn lower_direction(cx: &mut Cx, v: &Value) -> Option<Vec3> {
    let axes = if cx.dimension.is_plane() { vec!["x", "z"] } else { vec!["x", "y", "z"] };
    let d = match &v.kind {
        ValueKind::Word { .. } | ValueKind::ParamRef(_) => {
            let axis = cx.choice(v, "direction", &axes)?;
            let mut d = Vec3::zeros();
            d[["x", "y", "z"].iter().position(|a| *a == axis).unwrap_or(0)] = 1.0;
            d
        }
        ValueKind::Vector { .. } => cx.vec3(v, "direction", Dim::NONE)?,
        other => {
            return cx.fail(wrong_type(v.span, "direction", "an axis (`x`) or a vector (`(1, 0, 0)`)", describe(other)))
        }
    };
    let norm = d.norm();
    if !(norm > 0.0 && norm.is_finite()) {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, v.span, "`direction` has no length")
                .with_hint("write an axis such as `direction = x`, or a vector that is not zero"),
        );
    }
    Some(d / norm)
}

fn non_negative(cx: &mut Cx, v: &Value, key: &str, dim: Dim) -> Option<Real> {
    let x = cx.quantity(v, key, dim)?;
    if x < 0.0 {
        return cx.fail(Diagnostic::error(
            DiagnosticKind::InvalidValue,
            v.span,
            format!("`{key}` cannot be negative, got {x} (SI units)"),
        ));
    }
    Some(x)
}
