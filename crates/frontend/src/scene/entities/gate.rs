//! `gate NAME { x = 0.4 m  top = 0.4 m  motion = ... }`: a plate that holds water back.

use super::bodies::name_label;
use super::table::{lower_table_rows, TableOf, TABLE_KEYS};
use crate::scenario::syntax::{Entity, Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{Gate, GateMotion, WaterVolume};
use sphwave_core::math::{Aabb, Real};
use sphwave_core::units::Dim;

/// Lower a gate; `water` gives the side it holds water on and the height it must clear.
pub fn lower_gate(cx: &mut Cx, e: &Entity, tank: &Aabb, water: &[WaterVolume]) -> Option<(String, Gate)> {
    let name = name_label(cx, e, "gate gate { x = 0.4 m  motion = instant }")?;
    let what = format!("gate `{}`", name.text);
    let f = Fields::new(cx, &e.body, what.clone(), name.span, &["x", "y", "top", "motion"]);
    let (axis, pos_v) = match (f.get("x"), f.get("y")) {
        (Some(v), None) => (0, v),
        (None, Some(v)) => (1, v),
        (Some(_), Some(v)) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, v.span, format!("{what} has both `x` and `y`"))
                    .with_hint("a gate is a plate normal to one axis: give `x = ...` or `y = ...`"),
            )
        }
        (None, None) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::MissingKey, name.span, format!("{what} needs its position"))
                    .with_hint("add `x = 0.4 m` for a plate across the tank at x = 0.4 m"),
            )
        }
    };
    if axis == 1 && cx.dimension.is_plane() {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                pos_v.span,
                format!("{what} is across y, which a 2D scene has not"),
            )
            .with_hint("a 2D scene lies in the x-z plane: a gate there is `x = ...`"),
        );
    }
    let position = cx.quantity(pos_v, if axis == 0 { "x" } else { "y" }, Dim::LENGTH)?;
    if position <= tank.min[axis] || position >= tank.max[axis] {
        return cx.fail(Diagnostic::error(
            DiagnosticKind::OutsideTank,
            pos_v.span,
            format!(
                "{what} lies outside the tank, which spans {:.4} to {:.4} m along this axis",
                tank.min[axis], tank.max[axis]
            ),
        ));
    }
    let top = match f.get("top") {
        Some(v) => cx.positive(v, "top", Dim::LENGTH)?,
        None => tank.max.z,
    };

    // The water the gate holds back: blocks with a face on the gate's plane.
    let tol = 1e-9;
    let mut layer_side = 0.0;
    let mut held_height: Real = 0.0;
    for w in water.iter().filter(|w| !w.is_bed) {
        let r = &w.region;
        let crosses = r.min[axis] < position - tol && r.max[axis] > position + tol;
        if crosses {
            cx.diags.push(
                Diagnostic::error(
                    DiagnosticKind::GateHoldsNoWater,
                    pos_v.span,
                    format!("{what} cuts through water `{}` instead of holding it back", w.name),
                )
                .with_hint(format!(
                    "put the gate on a face of the water: at {:.4} m or {:.4} m",
                    r.min[axis], r.max[axis]
                )),
            );
            return None;
        }
        if (r.max[axis] - position).abs() <= tol {
            layer_side = 1.0;
            held_height = held_height.max(r.max.z - tank.min.z);
        } else if (r.min[axis] - position).abs() <= tol {
            layer_side = -1.0;
            held_height = held_height.max(r.max.z - tank.min.z);
        }
    }
    if layer_side == 0.0 {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::GateHoldsNoWater, pos_v.span, format!("{what} holds no water back"))
                .with_hint("a gate must stand on a face of a water block (a bed does not count)"),
        );
    }
    if top + tol < held_height {
        cx.diags.push(Diagnostic::warning(
            DiagnosticKind::InvalidValue,
            f.get("top").map_or(name.span, |v| v.span),
            format!("{what} is {top:.3} m high but holds water {held_height:.3} m deep: water will spill over it"),
        ));
    }
    let motion = match f.get("motion") {
        Some(v) => lower_motion(cx, v, held_height)?,
        None => GateMotion::Instant,
    };
    Some((name.text.clone(), Gate { axis, position, top, layer_side, motion }))
}

/// `instant`, `lift { speed = .. | opening_time = .., start = .. }` or `table [(t, h), ..]`.
fn lower_motion(cx: &mut Cx, v: &Value, held_height: Real) -> Option<GateMotion> {
    const KINDS: [&str; 3] = ["instant", "lift", "table"];
    let ValueKind::Word { word, settings } = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`motion` needs a kind of motion")
                .with_hint("write `motion = instant`, `motion = lift { opening_time = 0.1 s }` or `motion = table { rows = [(0 s, 0 m), (0.1 s, 0.4 m)] }`"),
        );
    };
    let empty = Default::default();
    let block = settings.as_ref().unwrap_or(&empty);
    match word.text.as_str() {
        "instant" => {
            Fields::new(cx, block, "an instant gate", word.span, &[]);
            Some(GateMotion::Instant)
        }
        "lift" => {
            let f = Fields::new(cx, block, "a lifting gate", word.span, &["speed", "opening_time", "start"]);
            let start = match f.get("start") {
                Some(s) => {
                    let t = cx.quantity(s, "start", Dim::TIME)?;
                    if t < 0.0 {
                        return cx.fail(Diagnostic::error(
                            DiagnosticKind::InvalidValue,
                            s.span,
                            format!("`start` cannot be negative, got {t} s: the run begins at 0 s"),
                        ));
                    }
                    t
                }
                None => 0.0,
            };
            let speed = match (f.get("speed"), f.get("opening_time")) {
                (Some(s), None) => cx.positive(s, "speed", Dim::SPEED)?,
                (None, Some(v)) => {
                    let t = cx.quantity(v, "opening_time", Dim::TIME)?;
                    if t < 0.0 {
                        return cx.fail(
                            Diagnostic::error(
                                DiagnosticKind::InvalidValue,
                                v.span,
                                format!("`opening_time` cannot be negative, got {t} s"),
                            )
                            .with_hint(
                                "0 s opens the gate at once (the seed's instant gate); 0.1 s is the seed's slow gate",
                            ),
                        );
                    }
                    if t == 0.0 {
                        // An opening time of zero is the seed's gate that opens infinitely fast.
                        return Some(GateMotion::Instant);
                    }
                    // Constant speed that clears the held water column in the opening time.
                    held_height / t
                }
                _ => {
                    return cx.fail(
                        Diagnostic::error(
                            DiagnosticKind::MissingKey,
                            word.span,
                            "a lifting gate needs exactly one of `speed` and `opening_time`",
                        )
                        .with_hint("write `lift { opening_time = 0.1 s }` or `lift { speed = 3 m/s }`"),
                    )
                }
            };
            Some(GateMotion::Lift { speed, start })
        }
        "table" => {
            let f = Fields::new(cx, block, "a gate motion table", word.span, &TABLE_KEYS);
            let of = TableOf { value: "lift", non_negative: true, dim: Dim::LENGTH };
            lower_table_rows(cx, &f, word.span, &of).map(GateMotion::Table)
        }
        other => {
            let hint = crate::scenario::did_you_mean(other, KINDS)
                .unwrap_or_else(|| format!("choose one of: {}", KINDS.join(", ")));
            cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, word.span, format!("`{other}` is not a gate motion"))
                    .with_hint(hint),
            )
        }
    }
}
