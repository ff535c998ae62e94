//! `output { vtk { every fields }  csv = true }`.

use crate::scenario::syntax::{Entity, Value, ValueKind};
use crate::scenario::{did_you_mean, Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{Field, OutputSettings, VtkOutput};
use sphwave_core::units::Dim;
use std::path::Path;

/// The output settings; `scenario_dir`, when given, is where `experiment` must be found.
pub fn lower_output(cx: &mut Cx, e: &Entity, scenario_dir: Option<&Path>) -> Option<OutputSettings> {
    let f = Fields::new(cx, &e.body, "the output", e.keyword.span, &["vtk", "csv", "experiment"]);
    let probe_csv = match f.get("csv") {
        Some(v) => cx.boolean(v, "csv")?,
        None => true,
    };
    let vtk = match f.get("vtk") {
        Some(v) => Some(lower_vtk(cx, v)?),
        None => None,
    };
    let experiment = match f.get("experiment") {
        Some(Value { kind: ValueKind::Text(path), span }) => {
            if let Some(dir) = scenario_dir {
                let folder = dir.join(path);
                if !folder.is_dir() {
                    cx.diags.push(
                        Diagnostic::error(
                            DiagnosticKind::InvalidValue,
                            *span,
                            format!("no folder `{path}` beside the scenario (looked for {})", folder.display()),
                        )
                        .with_hint(
                            "`experiment` is a folder of measured data relative to this scenario file                              (the format of data/spheric-test1/); remove the line to run without one",
                        ),
                    );
                }
            }
            Some(path.clone())
        }
        Some(v) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`experiment` needs a folder in quotes")
                    .with_hint("write `experiment = \"../data/spheric-test1\"` (relative to this scenario file)"),
            )
        }
        None => None,
    };
    Some(OutputSettings { vtk, probe_csv, experiment })
}

fn lower_vtk(cx: &mut Cx, v: &Value) -> Option<VtkOutput> {
    let ValueKind::Block(block) = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`vtk` needs a block")
                .with_hint("write `vtk { every = 20 ms  fields = [velocity, pressure] }`"),
        );
    };
    let f = Fields::new(cx, block, "VTK output", v.span, &["every", "fields"]);
    let every = f.require(cx, "every", "20 ms").and_then(|x| cx.positive(x, "every", Dim::TIME));
    let fields = match f.get("fields") {
        Some(list) => lower_fields(cx, list)?,
        None => vec![Field::Velocity, Field::Pressure],
    };
    Some(VtkOutput { every: every?, fields })
}

fn lower_fields(cx: &mut Cx, v: &Value) -> Option<Vec<Field>> {
    let ValueKind::List(items) = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`fields` needs a list")
                .with_hint("write `fields = [velocity, pressure, density]`"),
        );
    };
    let names = Field::ALL.map(|(_, n)| n);
    let mut out = Vec::new();
    for item in items {
        let (word, span) = cx.word(item, "fields")?;
        match Field::ALL.iter().find(|(_, n)| *n == word) {
            Some((field, _)) if !out.contains(field) => out.push(*field),
            Some(_) => cx.warn(DiagnosticKind::DuplicateKey, span, format!("field `{word}` is listed twice")),
            None => {
                let hint = did_you_mean(&word, names).unwrap_or_else(|| format!("fields: {}", names.join(", ")));
                cx.diags.push(
                    Diagnostic::error(DiagnosticKind::InvalidValue, span, format!("`{word}` is not an output field"))
                        .with_hint(hint),
                );
            }
        }
    }
    Some(out)
}
