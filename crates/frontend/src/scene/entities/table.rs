//! The rows of a motion table, written out (`rows = [(0 s, 0 m), (0.1 s, 0.4 m)]`) or read from
//! a CSV file beside the scenario (`file = "lift.csv"  units = [s, mm]`): (time, value) pairs,
//! times increasing from zero or later.

use crate::scenario::syntax::{Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::inputs::read_table;
use crate::scene::values::{describe, wrong_type};
use sphwave_core::math::Real;
use sphwave_core::units::{parse_unit, Dim};

/// The keys a table's block may hold besides those of its owner.
pub const TABLE_KEYS: [&str; 3] = ["rows", "file", "units"];

/// What the table's values are, for messages and checks.
pub struct TableOf<'a> {
    /// "lift", "displacement".
    pub value: &'a str,
    /// A gate's lift cannot be negative; a displacement can.
    pub non_negative: bool,
    /// The values' dimension: a length, or none (an angle in radians).
    pub dim: Dim,
}

/// The rows of the table block `f` (anchored at `at`): `rows` or `file` with `units`.
pub fn lower_table_rows(cx: &mut Cx, f: &Fields, at: Span, of: &TableOf) -> Option<Vec<(Real, Real)>> {
    let example = format!("rows = [(0 s, 0 m), (0.1 s, 0.1 m)]` or `file = \"{}.csv\"  units = [s, m]", of.value);
    let rows = match (f.get("rows"), f.get("file")) {
        (Some(rows), None) => written_rows(cx, rows, of)?,
        (None, Some(file)) => file_rows(cx, f, file, of)?,
        (Some(_), Some(file)) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, file.span, "a table has `rows` or a `file`, not both")
                    .with_hint("keep one of them"),
            )
        }
        (None, None) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::MissingKey, at, "a motion table needs its rows")
                    .with_hint(format!("write `{example}`")),
            )
        }
    };
    Some(rows)
}

fn written_rows(cx: &mut Cx, v: &Value, of: &TableOf) -> Option<Vec<(Real, Real)>> {
    let ValueKind::List(rows) = &v.kind else {
        let wanted = format!("a list of (time, {}) rows", of.value);
        return cx.fail(wrong_type(v.span, "rows", &wanted, describe(&v.kind)));
    };
    let mut out: Vec<(Real, Real)> = Vec::with_capacity(rows.len());
    for row in rows {
        let xs = cx.vector(row, "rows", &[Dim::TIME, of.dim])?;
        if let Some(why) = bad_row(&out, (xs[0], xs[1]), of) {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, row.span, why)
                    .with_hint("for example `[(0 s, 0 m), (50 ms, 0.1 m), (0.1 s, 0.4 m)]`"),
            );
        }
        out.push((xs[0], xs[1]));
    }
    if out.is_empty() {
        return cx.fail(Diagnostic::error(
            DiagnosticKind::InvalidValue,
            v.span,
            "a motion table needs at least one row",
        ));
    }
    Some(out)
}

/// Why `row` cannot follow `before`, if it cannot.
fn bad_row(before: &[(Real, Real)], (t, value): (Real, Real), of: &TableOf) -> Option<String> {
    if t < 0.0 || before.last().is_some_and(|&(t0, _)| t <= t0) {
        return Some("table rows need times that increase from zero".into());
    }
    if of.non_negative && value < 0.0 {
        return Some(format!("a {} cannot be negative, got {value} m", of.value));
    }
    None
}

fn file_rows(cx: &mut Cx, f: &Fields, file: &Value, of: &TableOf) -> Option<Vec<(Real, Real)>> {
    let ValueKind::Text(written) = &file.kind else {
        return cx.fail(wrong_type(file.span, "file", "a file name in quotes", describe(&file.kind)));
    };
    let example = format!("units = [s, m]` (the units of the file's time and {} columns)", of.value);
    let units = f.get("units");
    let Some(units_v) = units else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::MissingKey, file.span, "a table read from a file needs its `units`")
                .with_hint(format!("add `{example}")),
        );
    };
    let (time_unit, value_unit) = column_units(cx, units_v, of.dim)?;
    let bytes = cx.read_input(written, file.span)?;
    let rows = match read_table(&bytes, time_unit, value_unit) {
        Ok(rows) => rows,
        Err(why) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, file.span, format!("`{written}`: {why}"))
                    .with_hint("a row is `0.05, 0.1`: a time and a value; a first line of column names is allowed"),
            )
        }
    };
    for (k, &row) in rows.iter().enumerate() {
        if let Some(why) = bad_row(&rows[..k], row, of) {
            let message = format!("`{written}`, row {} of numbers: {why}", k + 1);
            return cx.fail(Diagnostic::error(DiagnosticKind::InvalidValue, file.span, message));
        }
    }
    Some(rows)
}

/// `[s, mm]` (`[s, deg]` for an angle): the SI factors of a time unit and a unit of `dim`.
fn column_units(cx: &mut Cx, v: &Value, dim: Dim) -> Option<(Real, Real)> {
    let hint = "write `units = [s, m]`: the unit of the time column, then of the value column";
    let ValueKind::List(items) = &v.kind else {
        return cx.fail(wrong_type(v.span, "units", "a list of two units such as `[s, mm]`", describe(&v.kind)));
    };
    if items.len() != 2 {
        let message = format!("`units` needs two units, found {}", items.len());
        return cx.fail(Diagnostic::error(DiagnosticKind::WrongValueType, v.span, message).with_hint(hint));
    }
    let mut factors = [0.0; 2];
    for (k, (item, dim)) in items.iter().zip([Dim::TIME, dim]).enumerate() {
        let ValueKind::Word { word, settings: None } = &item.kind else {
            return cx.fail(wrong_type(item.span, "units", "a unit such as `s` or `mm`", describe(&item.kind)));
        };
        match parse_unit(&word.text) {
            Ok((factor, d)) if d == dim => factors[k] = factor,
            _ => {
                let what = match (k, dim == Dim::NONE) {
                    (0, _) => "a time",
                    (_, true) => "an angle",
                    _ => "a length",
                };
                let message = format!("`{}` is not a unit of {what}", word.text);
                return cx.fail(Diagnostic::error(DiagnosticKind::InvalidValue, item.span, message).with_hint(hint));
            }
        }
    }
    Some((factors[0], factors[1]))
}
