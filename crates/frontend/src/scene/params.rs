//! Declared parameters (`param dp = 12 mm`), variants (`variant A { dp = 12 mm }`) and
//! command-line overrides (`--set dp=10mm`), checked against each other by kind and dimension.

use super::values::{describe, quantity_of};
use crate::scenario::syntax::{Document, Entity, Item, Value, ValueKind};
use crate::scenario::{did_you_mean, parse_value, Diagnostic, DiagnosticKind, Origin, Span};
use crate::scene::{ParamSource, ParamValue, ResolvedParam, Variant};

/// A `--set NAME=VALUE` from the command line; spans are relative to `text`.
#[derive(Debug, Clone)]
pub struct Override {
    pub name: String,
    pub name_span: Span,
    pub value: Value,
    pub text: String,
}

impl Override {
    /// Read `NAME=VALUE` (the `index`-th `--set`).
    pub fn parse(text: &str, index: usize) -> Result<Override, Diagnostic> {
        let origin = Origin::Override(index);
        let Some((name, value)) = text.split_once('=') else {
            return Err(Diagnostic::error(
                DiagnosticKind::UnexpectedToken,
                Span::new(0, text.len()),
                format!("`--set {text}` needs the form NAME=VALUE"),
            )
            .with_hint("for example `--set dp=10mm`")
            .with_origin(origin));
        };
        let name_trim = name.trim();
        if name_trim.is_empty() {
            return Err(Diagnostic::error(
                DiagnosticKind::UnexpectedToken,
                Span::new(0, 1),
                "missing parameter name before `=`",
            )
            .with_origin(origin));
        }
        let offset = name.len() + 1;
        let mut value = parse_value(value).map_err(|d| shifted(d, offset).with_origin(origin))?;
        shift_value(&mut value, offset);
        let start = name.find(name_trim).unwrap_or(0);
        Ok(Override {
            name: name_trim.to_string(),
            name_span: Span::new(start, start + name_trim.len()),
            value,
            text: text.to_string(),
        })
    }
}

fn shifted(mut d: Diagnostic, by: usize) -> Diagnostic {
    d.span = Span::new(d.span.start + by, d.span.end + by);
    d
}

fn shift_value(v: &mut Value, by: usize) {
    v.span = Span::new(v.span.start + by, v.span.end + by);
    match &mut v.kind {
        ValueKind::Number { unit: Some(u), .. } => u.span = Span::new(u.span.start + by, u.span.end + by),
        ValueKind::Word { word, .. } => word.span = Span::new(word.span.start + by, word.span.end + by),
        ValueKind::ParamRef(id) => id.span = Span::new(id.span.start + by, id.span.end + by),
        _ => {}
    }
}

/// The parameters in force, with the span of each declaration.
#[derive(Debug, Default)]
pub struct ParamTable {
    params: Vec<(ResolvedParam, Span)>,
}

impl ParamTable {
    pub fn get(&self, name: &str) -> Option<&ResolvedParam> {
        self.params.iter().map(|(p, _)| p).find(|p| p.name == name)
    }

    /// "did you mean" over the declared names.
    pub fn suggest(&self, name: &str) -> Option<String> {
        did_you_mean(name, self.params.iter().map(|(p, _)| p.name.as_str()))
    }

    pub fn resolved(&self) -> Vec<ResolvedParam> {
        self.params.iter().map(|(p, _)| p.clone()).collect()
    }

    /// Collect every `param` of the document.
    pub fn declare(doc: &Document, diags: &mut Vec<Diagnostic>) -> ParamTable {
        let mut table = ParamTable::default();
        for item in &doc.items {
            let Item::Param(decl) = item else { continue };
            if let Some((_, first)) = table.params.iter().find(|(p, _)| p.name == decl.name.text) {
                diags.push(
                    Diagnostic::error(
                        DiagnosticKind::DuplicateName,
                        decl.name.span,
                        format!("parameter `{}` is declared twice", decl.name.text),
                    )
                    .with_label(*first, "first declared here"),
                );
                continue;
            }
            match literal(&decl.value) {
                Ok(value) => table.params.push((
                    ResolvedParam { name: decl.name.text.clone(), value, source: ParamSource::Scenario },
                    decl.name.span,
                )),
                Err(d) => diags.push(d),
            }
        }
        table
    }

    /// Give parameter `name` a new value of the same kind and dimension as its declaration.
    pub fn assign(
        &mut self,
        name: &str,
        name_span: Span,
        value: &Value,
        source: ParamSource,
    ) -> Result<(), Diagnostic> {
        let new = literal(value)?;
        let Some(param) = self.params.iter_mut().map(|(p, _)| p).find(|p| p.name == name) else {
            let d = Diagnostic::error(
                DiagnosticKind::UnknownParam,
                name_span,
                format!("the scenario declares no parameter `{name}`"),
            );
            let names: Vec<&str> = self.params.iter().map(|(p, _)| p.name.as_str()).collect();
            let hint = did_you_mean(name, names.iter().copied()).unwrap_or_else(|| {
                if names.is_empty() {
                    "it declares no parameters at all".to_string()
                } else {
                    format!("declared parameters: {}", names.join(", "))
                }
            });
            return Err(d.with_hint(hint));
        };
        match (&param.value, &new) {
            (ParamValue::Quantity(old), ParamValue::Quantity(q)) if old.dim != q.dim => Err(Diagnostic::error(
                DiagnosticKind::UnitMismatch,
                value.span,
                format!("`{name}` is {}, but this value is {}", old.dim.name(), q.dim.name()),
            )
            .with_hint(format!("write it in {}, as its declaration `{}` does", old.dim.example_unit(), old))),
            (ParamValue::Quantity(old), ParamValue::Word(w)) => Err(Diagnostic::error(
                DiagnosticKind::WrongValueType,
                value.span,
                format!("`{name}` is a number ({old}), not the word `{w}`"),
            )),
            (ParamValue::Word(old), ParamValue::Quantity(_)) => Err(Diagnostic::error(
                DiagnosticKind::WrongValueType,
                value.span,
                format!("`{name}` is a word (declared as `{old}`), not a number"),
            )),
            _ => {
                param.value = new;
                param.source = source;
                Ok(())
            }
        }
    }
}

/// A parameter's value as written: a number with unit, or a bare word.
fn literal(v: &Value) -> Result<ParamValue, Diagnostic> {
    match &v.kind {
        ValueKind::Number { value, unit } => Ok(ParamValue::Quantity(quantity_of(*value, unit.as_ref())?)),
        ValueKind::Word { word, settings: None } => Ok(ParamValue::Word(word.text.clone())),
        ValueKind::Arithmetic { .. } => Err(Diagnostic::error(
            DiagnosticKind::WrongValueType,
            v.span,
            "a parameter holds a number with a unit or a word, not arithmetic",
        )
        .with_hint("write the arithmetic where the parameter is used, e.g. `max = ($x0 + 0.12 m, 0.37, 0.75) m`")),
        other => Err(Diagnostic::error(
            DiagnosticKind::WrongValueType,
            v.span,
            format!("a parameter holds a number with a unit or a word, found {}", describe(other)),
        )
        .with_hint("for example `param dp = 12 mm` or `param boundary = repulsive`")),
    }
}

/// Read every `variant NAME { param = value ... }`, checking each against the declarations.
pub fn read_variants<'a>(
    doc: &'a Document,
    table: &ParamTable,
    diags: &mut Vec<Diagnostic>,
) -> Vec<(Variant, &'a Entity)> {
    let mut out: Vec<(Variant, &Entity)> = Vec::new();
    for item in &doc.items {
        let Item::Entity(e) = item else { continue };
        if e.keyword.text != "variant" {
            continue;
        }
        let Some(name) = e.labels.first() else {
            diags.push(
                Diagnostic::error(DiagnosticKind::MissingKey, e.keyword.span, "a variant needs a name")
                    .with_hint("write `variant A { dp = 12 mm }`"),
            );
            continue;
        };
        if let Some((_, first)) = out.iter().find(|(v, _)| v.name == name.text) {
            diags.push(
                Diagnostic::error(
                    DiagnosticKind::DuplicateName,
                    name.span,
                    format!("variant `{}` is declared twice", name.text),
                )
                .with_label(first.labels[0].span, "first declared here"),
            );
            continue;
        }
        // Check the assignments on a scratch copy so each is validated like a `--set`.
        let mut scratch = ParamTable { params: table.params.clone() };
        let mut assignments = Vec::new();
        for entry in &e.body.entries {
            match scratch.assign(&entry.key.text, entry.key.span, &entry.value, ParamSource::Variant) {
                Ok(()) => {
                    assignments.push((entry.key.text.clone(), scratch.get(&entry.key.text).unwrap().value.clone()))
                }
                Err(d) => diags.push(d),
            }
        }
        out.push((Variant { name: name.text.clone(), assignments }, e));
    }
    out
}

impl ParamTable {
    /// Apply a variant's assignments (already checked).
    pub fn apply_variant(&mut self, variant: &Variant) {
        for (name, value) in &variant.assignments {
            if let Some((p, _)) = self.params.iter_mut().find(|(p, _)| &p.name == name) {
                p.value = value.clone();
                p.source = ParamSource::Variant;
            }
        }
    }
}
