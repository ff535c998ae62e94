//! Typed readers for syntax-tree values: quantities of a required dimension, vectors, words,
//! lists. Each resolves `$refs`, converts units to SI and reports a clear error otherwise.

use super::context::Cx;
use crate::scenario::syntax::{Op, Operator, UnitText, Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::ParamValue;
use sphwave_core::math::Vec3;
use sphwave_core::units::{parse_unit, Dim, Quantity};

/// A number with its unit text, converted to SI.
pub fn quantity_of(value: f64, unit: Option<&UnitText>) -> Result<Quantity, Diagnostic> {
    let Some(unit) = unit else {
        return Ok(Quantity::new(value, Dim::NONE));
    };
    match parse_unit(&unit.text) {
        Ok((factor, dim)) => Ok(Quantity::new(value * factor, dim)),
        Err(e) => {
            let at = unit.span.start + e.at;
            let mut d = Diagnostic::error(
                DiagnosticKind::UnknownUnit,
                Span::new(at.min(unit.span.end), unit.span.end),
                e.message,
            );
            if let Some(h) = e.hint {
                d = d.with_hint(h);
            }
            Err(d)
        }
    }
}

/// A short description of what a value is, for "found ..." messages.
pub fn describe(kind: &ValueKind) -> &'static str {
    match kind {
        ValueKind::Number { .. } => "a number",
        ValueKind::Vector { .. } => "a vector",
        ValueKind::Multiple { .. } => "a multiple such as `10 x max_speed`",
        ValueKind::Arithmetic { .. } => "arithmetic such as `$x0 + 2 x $dp`",
        ValueKind::Word { .. } => "a word",
        ValueKind::Text(_) => "a text in quotes",
        ValueKind::List(_) => "a list",
        ValueKind::ParamRef(_) => "a parameter",
        ValueKind::Block(_) => "a block",
    }
}

impl Cx<'_> {
    /// The parameter a `$ref` names, or an error with a "did you mean".
    pub fn param(&mut self, name: &str, span: Span) -> Option<ParamValue> {
        match self.params.get(name) {
            Some(p) => Some(p.value.clone()),
            None => {
                let mut d =
                    Diagnostic::error(DiagnosticKind::UnknownParam, span, format!("no parameter `{name}` is declared"));
                d = d.with_hint(match self.params.suggest(name) {
                    Some(s) => s,
                    None => format!("declare it first: `param {name} = ...`"),
                });
                self.fail(d)
            }
        }
    }

    /// Any scalar quantity (number, or `$ref` to a quantity), in SI, with its dimension.
    pub fn any_quantity(&mut self, v: &Value, key: &str) -> Option<Quantity> {
        match &v.kind {
            ValueKind::Number { value, unit } => match quantity_of(*value, unit.as_ref()) {
                Ok(q) => Some(q),
                Err(d) => self.fail(d),
            },
            ValueKind::ParamRef(id) => match self.param(&id.text, v.span)? {
                ParamValue::Quantity(q) => Some(q),
                ParamValue::Word(w) => self.fail(Diagnostic::error(
                    DiagnosticKind::WrongValueType,
                    v.span,
                    format!("`{key}` needs a number, but `${}` is the word `{w}`", id.text),
                )),
            },
            ValueKind::Arithmetic { first, rest } => self.arithmetic(first, rest, key, None),
            other => self.fail(wrong_type(v.span, key, "a number with a unit", describe(other))),
        }
    }

    /// The value of `first rest...`: `x` and `/` first, then `+` and `-`, left to right; units
    /// multiply and divide, and only quantities of one dimension add (else an error at the
    /// operator). `bare_unit` (a vector's trailing unit) is given to each term of the sum written
    /// without a unit or a `$ref`, as the vector gives it to such elements.
    fn arithmetic(
        &mut self,
        first: &Value,
        rest: &[(Operator, Value)],
        key: &str,
        bare_unit: Option<Quantity>,
    ) -> Option<Quantity> {
        // The terms of the sum: (sign, product of its factors, the span it covers, whether it
        // holds a `$ref` or a unit).
        let mut terms: Vec<(Option<Operator>, Quantity, Span, bool)> = Vec::new();
        let mut term = (None, self.operand(first, key)?, first.span, written_with_unit(first));
        for (op, operand) in rest {
            let q = self.operand(operand, key)?;
            match op.op {
                Op::Multiply | Op::Divide => {
                    if op.op == Op::Divide && q.value == 0.0 {
                        return self.fail(
                            Diagnostic::error(DiagnosticKind::InvalidValue, operand.span, "division by zero")
                                .with_hint("a divisor must not be zero"),
                        );
                    }
                    term.1 = match op.op {
                        Op::Multiply => Quantity::new(term.1.value * q.value, term.1.dim.times(q.dim)),
                        _ => Quantity::new(term.1.value / q.value, term.1.dim.times(q.dim.pow(-1))),
                    };
                    term.2 = Span::new(term.2.start, operand.span.end);
                    term.3 |= written_with_unit(operand);
                }
                Op::Add | Op::Subtract => {
                    terms.push(term);
                    term = (Some(*op), q, operand.span, written_with_unit(operand));
                }
            }
        }
        terms.push(term);
        let mut total: Option<(Quantity, Span)> = None;
        for (op, mut q, span, with_unit) in terms {
            if let (Some(unit), false, true) = (bare_unit, with_unit, q.dim == Dim::NONE) {
                q = Quantity::new(q.value * unit.value, unit.dim);
            }
            total = Some(match (total, op) {
                (None, _) | (_, None) => (q, span),
                (Some((sum, sum_span)), Some(op)) => {
                    if sum.dim != q.dim {
                        return self.fail(
                            Diagnostic::error(
                                DiagnosticKind::UnitMismatch,
                                op.span,
                                format!(
                                    "`{key}`: cannot {} {} and {}",
                                    if op.op == Op::Add { "add" } else { "subtract" },
                                    sum.dim.name(),
                                    q.dim.name()
                                ),
                            )
                            .with_label(sum_span, sum.dim.name())
                            .with_label(span, q.dim.name())
                            .with_hint(match (sum.dim == Dim::NONE, q.dim == Dim::NONE) {
                                (true, _) | (_, true) => "give the plain number its unit, e.g. `0.1 m`".to_string(),
                                _ => "both sides of `+` or `-` must be quantities of one kind".to_string(),
                            }),
                        );
                    }
                    let value = if op.op == Op::Add { sum.value + q.value } else { sum.value - q.value };
                    (Quantity::new(value, q.dim), Span::new(sum_span.start, span.end))
                }
            });
        }
        total.map(|(q, _)| q)
    }

    /// One operand of arithmetic: a number with its unit, or a `$ref` to a quantity.
    fn operand(&mut self, v: &Value, key: &str) -> Option<Quantity> {
        match &v.kind {
            ValueKind::Number { .. } | ValueKind::ParamRef(_) => self.any_quantity(v, key),
            other => self.fail(wrong_type(v.span, key, "a number or a `$name`", describe(other))),
        }
    }

    /// A scalar of dimension `dim`, in SI.
    pub fn quantity(&mut self, v: &Value, key: &str, dim: Dim) -> Option<f64> {
        let q = self.any_quantity(v, key)?;
        self.check_dim(q, v, key, dim)
    }

    /// A scalar of dimension `dim` that must be strictly positive.
    pub fn positive(&mut self, v: &Value, key: &str, dim: Dim) -> Option<f64> {
        let x = self.quantity(v, key, dim)?;
        if x > 0.0 {
            Some(x)
        } else {
            self.fail(Diagnostic::error(
                DiagnosticKind::InvalidValue,
                v.span,
                format!("`{key}` must be greater than zero, got {}", Quantity::new(x, dim)),
            ))
        }
    }

    fn check_dim(&mut self, q: Quantity, v: &Value, key: &str, dim: Dim) -> Option<f64> {
        if q.dim == dim {
            return Some(q.value);
        }
        let written = match &v.kind {
            ValueKind::ParamRef(id) => format!("`${}` ({})", id.text, q),
            _ => "this value".to_string(),
        };
        let hint = if q.dim == Dim::NONE {
            format!("add a unit, e.g. {}", dim.example_unit())
        } else if dim == Dim::NONE {
            "write a plain number, without a unit".to_string()
        } else {
            format!("write it in {}", dim.example_unit())
        };
        self.fail(
            Diagnostic::error(
                DiagnosticKind::UnitMismatch,
                v.span,
                format!("{written} is {}, but `{key}` needs {}", q.dim.name(), dim.name()),
            )
            .with_hint(hint),
        )
    }

    /// A point or direction of dimension `dim`, in SI: `(x, y, z) unit`, or `(x, z) unit` in a
    /// 2D scene (y = 0).
    pub fn vec3(&mut self, v: &Value, key: &str, dim: Dim) -> Option<Vec3> {
        let written = match &v.kind {
            ValueKind::Vector { elements, .. } => elements.len(),
            _ => 0,
        };
        if self.dimension.is_plane() {
            if written == 3 {
                return self.fail(
                    Diagnostic::error(
                        DiagnosticKind::WrongValueType,
                        v.span,
                        format!("`{key}` has three values, but this scene is 2D (`dimension 2`)"),
                    )
                    .with_hint("a 2D scene lies in the x-z plane: write `(x, z)`, without y"),
                );
            }
            let xs = self.vector(v, key, &[dim, dim])?;
            return Some(Vec3::new(xs[0], 0.0, xs[1]));
        }
        if written == 2 {
            return self.fail(
                Diagnostic::error(DiagnosticKind::WrongValueType, v.span, format!("`{key}` needs 3 values, found 2"))
                    .with_hint("write `(x, y, z)`; a scene in the x-z plane says `dimension 2` first"),
            );
        }
        let xs = self.vector(v, key, &[dim, dim, dim])?;
        Some(Vec3::new(xs[0], xs[1], xs[2]))
    }

    /// A tuple whose elements have the given dimensions, e.g. `(0.1 s, 0.3 m)`.
    pub fn vector(&mut self, v: &Value, key: &str, dims: &[Dim]) -> Option<Vec<f64>> {
        let ValueKind::Vector { elements, unit } = &v.kind else {
            let want = format!("a vector of {} values such as `{}`", dims.len(), example_vector(dims));
            return self.fail(wrong_type(v.span, key, &want, describe(&v.kind)));
        };
        if elements.len() != dims.len() {
            return self.fail(Diagnostic::error(
                DiagnosticKind::WrongValueType,
                v.span,
                format!("`{key}` needs {} values, found {}", dims.len(), elements.len()),
            ));
        }
        let trailing = match unit.as_ref().map(|u| quantity_of(1.0, Some(u))) {
            Some(Err(d)) => return self.fail(d),
            Some(Ok(q)) => Some(q),
            None => None,
        };
        let mut out = Vec::with_capacity(dims.len());
        for (e, &dim) in elements.iter().zip(dims) {
            if let ValueKind::Arithmetic { first, rest } = &e.kind {
                let q = self.arithmetic(first, rest, key, trailing)?;
                out.push(self.check_dim(q, e, key, dim)?);
                continue;
            }
            let mut q = self.any_quantity(e, key)?;
            // A trailing unit applies to the elements written without one.
            if let (Some(t), true) = (trailing, q.dim == Dim::NONE && !matches!(e.kind, ValueKind::ParamRef(_))) {
                q = Quantity::new(q.value * t.value, t.dim);
            }
            out.push(self.check_dim(q, e, key, dim)?);
        }
        Some(out)
    }

    /// A bare word (or `$ref` to a word), with the span to report against.
    pub fn word(&mut self, v: &Value, key: &str) -> Option<(String, Span)> {
        match &v.kind {
            ValueKind::Word { word, settings: None } => Some((word.text.clone(), word.span)),
            ValueKind::ParamRef(id) => match self.param(&id.text, v.span)? {
                ParamValue::Word(w) => Some((w, v.span)),
                ParamValue::Quantity(q) => {
                    self.fail(wrong_type(v.span, key, "a word", &format!("`${}` = {q}", id.text)))
                }
            },
            other => self.fail(wrong_type(v.span, key, "a word", describe(other))),
        }
    }

    /// A word from a fixed set, with "did you mean" when it is not one of them.
    pub fn choice(&mut self, v: &Value, key: &str, options: &[&str]) -> Option<String> {
        let (w, span) = self.word(v, key)?;
        if options.contains(&w.as_str()) {
            return Some(w);
        }
        let hint = crate::scenario::did_you_mean(&w, options.iter().copied())
            .unwrap_or_else(|| format!("choose one of: {}", options.join(", ")));
        self.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, span, format!("`{w}` is not a valid `{key}`"))
                .with_hint(hint),
        )
    }

    /// `true` or `false`.
    pub fn boolean(&mut self, v: &Value, key: &str) -> Option<bool> {
        self.choice(v, key, &["true", "false"]).map(|w| w == "true")
    }
}

/// Whether an operand carries its own dimension: a unit written after it, or a `$ref`.
fn written_with_unit(v: &Value) -> bool {
    matches!(&v.kind, ValueKind::ParamRef(_) | ValueKind::Number { unit: Some(_), .. })
}

pub fn wrong_type(span: Span, key: &str, wanted: &str, found: &str) -> Diagnostic {
    Diagnostic::error(DiagnosticKind::WrongValueType, span, format!("`{key}` needs {wanted}, found {found}"))
}

/// A vector of the given dimensions for a hint: `(0, 1) m`, `(0, 0, 1) m`, `(0 s, 1 m)`.
fn example_vector(dims: &[Dim]) -> String {
    let values: Vec<&str> = (0..dims.len()).map(|i| if i + 1 == dims.len() { "1" } else { "0" }).collect();
    match dims.first() {
        Some(&d) if dims.iter().all(|&x| x == d) => {
            let unit = d.si_symbol();
            format!("({}){}{unit}", values.join(", "), if unit.is_empty() { "" } else { " " })
        }
        _ => {
            let parts: Vec<String> = values.iter().zip(dims).map(|(v, d)| format!("{v} {}", d.si_symbol())).collect();
            format!("({})", parts.join(", "))
        }
    }
}
