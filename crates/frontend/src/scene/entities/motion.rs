//! An obstacle's `motion = sine { .. }`, `table { .. }` or `wave { .. }`: a translation along a
//! `direction`, or a rotation about a `hinge` line (its `axis`; y, the only one, in 2D), moving
//! the shape as written (its pose at t = 0). `wave` makes the obstacle a wave maker: the sine
//! that linear wavemaker theory gives for a target wave, a piston's or, with a hinge, a flap's.

use super::table::{lower_table_rows, TableOf, TABLE_KEYS};
use crate::scenario::syntax::{Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::values::{describe, wrong_type};
use crate::scene::{BodyMotion, DisplacementLaw, MotionPath, TargetWave, WaveMaker};
use sphwave_core::math::{Real, Vec3};
use sphwave_core::units::Dim;

const KINDS: [&str; 3] = ["sine", "table", "wave"];
const EXAMPLE: &str = "motion = sine { amplitude = 1 cm  period = 2 s  direction = x }";
/// How a motion moves the body: these or `hinge` (with `axis` in 3D).
const PATH_KEYS: [&str; 3] = ["direction", "hinge", "axis"];

/// `sine { amplitude period [phase] [ramp] PATH }`, `table { rows PATH }` or
/// `wave { height period depth [ramp] PATH }`, PATH being `direction` or `hinge [axis]`; with a
/// hinge the amplitude and the table's values are angles.
pub fn lower_body_motion(cx: &mut Cx, v: &Value, what: &str) -> Option<BodyMotion> {
    let ValueKind::Word { word, settings } = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, format!("the `motion` of {what} needs a kind"))
                .with_hint(format!("write `{EXAMPLE}`")),
        );
    };
    let empty = Default::default();
    let block = settings.as_ref().unwrap_or(&empty);
    // A hinge makes the value an angle (a plain number in radians; `deg` converts).
    let turns = block.entries.iter().any(|e| e.key.text == "hinge");
    let (value_dim, amplitude_example) =
        if turns { (Dim::NONE, "amplitude = 5 deg") } else { (Dim::LENGTH, "amplitude = 1 cm") };
    let (law, f) = match word.text.as_str() {
        "sine" => {
            let keys = [&["amplitude", "period", "phase", "ramp"][..], &PATH_KEYS].concat();
            let f = Fields::new(cx, block, "a sine motion", word.span, &keys);
            let amplitude = f.require(cx, "amplitude", amplitude_example)?;
            let amplitude = cx.positive(amplitude, "amplitude", value_dim)?;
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
            let keys = [&["height", "period", "depth", "ramp"][..], &PATH_KEYS].concat();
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
            let maker = if turns { WaveMaker::flap(target, ramp) } else { WaveMaker::piston(target, ramp) };
            (DisplacementLaw::Wave(maker), f)
        }
        "table" => {
            let keys = [&TABLE_KEYS[..], &PATH_KEYS].concat();
            let f = Fields::new(cx, block, "a motion table", word.span, &keys);
            let of = match turns {
                true => TableOf { value: "angle", non_negative: false, dim: Dim::NONE },
                false => TableOf { value: "displacement", non_negative: false, dim: Dim::LENGTH },
            };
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
    let path = lower_path(cx, &f, word.span)?;
    Some(BodyMotion { path, law })
}

/// `direction = x`, or `hinge = (x, z) m` (2D, about y) / `hinge = (x, y, z) m  axis = y` (3D).
fn lower_path(cx: &mut Cx, f: &Fields, at: Span) -> Option<MotionPath> {
    match (f.get("direction"), f.get("hinge")) {
        (Some(direction), None) => {
            if let Some(axis) = f.get("axis") {
                return cx.fail(
                    Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        axis.span,
                        "`axis` belongs to a turn about a `hinge`",
                    )
                    .with_hint("a translation takes its `direction` alone; for a turn write `hinge = (0.45, 0) m`"),
                );
            }
            Some(MotionPath::Along(lower_direction(cx, direction)?))
        }
        (None, Some(hinge)) => {
            let hinge = cx.vec3(hinge, "hinge", Dim::LENGTH)?;
            let axis = match (f.get("axis"), cx.dimension.is_plane()) {
                (Some(axis), false) => lower_unit(cx, axis, "axis", &["x", "y", "z"])?,
                (None, true) => Vec3::y(),
                (Some(axis), true) => {
                    return cx.fail(
                        Diagnostic::error(DiagnosticKind::InvalidValue, axis.span, "a 2D scene turns about y alone")
                            .with_hint("leave `axis` out: the hinge line runs across the (x, z) plane"),
                    )
                }
                (None, false) => {
                    return cx.fail(
                        Diagnostic::error(
                            DiagnosticKind::MissingKey,
                            at,
                            "a turn about a `hinge` needs its `axis` in 3D",
                        )
                        .with_hint("add `axis = y` (a flap across a flume along x)"),
                    )
                }
            };
            Some(MotionPath::About { hinge, axis })
        }
        (Some(_), Some(hinge)) => cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                hinge.span,
                "a motion has a `direction` or a `hinge`, not both",
            )
            .with_hint("keep `direction` for a translation, `hinge` for a turn"),
        ),
        (None, None) => cx.fail(
            Diagnostic::error(
                DiagnosticKind::MissingKey,
                at,
                "a motion needs its `direction` (or a `hinge` to turn about)",
            )
            .with_hint("add `direction = x`, or `hinge = (0.45, 0) m` for a flap"),
        ),
    }
}

/// `x`, `y`, `z` or a vector `(1, 0, 1)` (`(1, 1)` in 2D), made a unit vector.
fn lower_direction(cx: &mut Cx, v: &Value) -> Option<Vec3> {
    let axes = if cx.dimension.is_plane() { vec!["x", "z"] } else { vec!["x", "y", "z"] };
    lower_unit(cx, v, "direction", &axes)
}

/// One of `axes` or a vector, made a unit vector, for `key`.
fn lower_unit(cx: &mut Cx, v: &Value, key: &str, axes: &[&str]) -> Option<Vec3> {
    let d = match &v.kind {
        ValueKind::Word { .. } | ValueKind::ParamRef(_) => {
            let axis = cx.choice(v, key, axes)?;
            let mut d = Vec3::zeros();
            d[["x", "y", "z"].iter().position(|a| *a == axis).unwrap_or(0)] = 1.0;
            d
        }
        ValueKind::Vector { .. } => cx.vec3(v, key, Dim::NONE)?,
        other => return cx.fail(wrong_type(v.span, key, "an axis (`x`) or a vector (`(1, 0, 0)`)", describe(other))),
    };
    let norm = d.norm();
    if !(norm > 0.0 && norm.is_finite()) {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, v.span, format!("`{key}` has no length"))
                .with_hint(format!("write an axis such as `{key} = x`, or a vector that is not zero")),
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
