//! Turns pest's pairs into the syntax tree. It never panics on a shape it did not expect: it
//! skips what it cannot read, so a grammar change shows up as a failing test, not a crash.
//! Numbers are checked here (finite, well formed), since the grammar reads them loosely.

use pest::iterators::Pair;

use super::diagnostic::{Diagnostic, DiagnosticKind, Span};
use super::grammar::Rule;
use super::syntax::{Block, Entity, Entry, Ident, Item, Op, Operator, ParamDecl, UnitText, Value, ValueKind};

/// Lowers the pairs of text that starts at byte `offset` of the file, collecting diagnostics.
pub(super) struct Lowering<'d> {
    pub offset: usize,
    pub diagnostics: &'d mut Vec<Diagnostic>,
}

fn children<'i>(pair: &Pair<'i, Rule>, rule: Rule) -> impl Iterator<Item = Pair<'i, Rule>> {
    pair.clone().into_inner().filter(move |p| p.as_rule() == rule)
}

fn child<'i>(pair: &Pair<'i, Rule>, rule: Rule) -> Option<Pair<'i, Rule>> {
    children(pair, rule).next()
}

impl Lowering<'_> {
    fn span(&self, pair: &Pair<Rule>) -> Span {
        let span = pair.as_span();
        Span::new(span.start() + self.offset, span.end() + self.offset)
    }

    fn ident(&self, pair: &Pair<Rule>) -> Ident {
        Ident { text: pair.as_str().to_string(), span: self.span(pair) }
    }

    /// A `title_item`, `param_item`, `dimension_item` or `entity_item`.
    pub(super) fn item(&mut self, pair: Pair<Rule>) -> Option<Item> {
        let inner = pair.into_inner().next()?;
        match inner.as_rule() {
            Rule::title => {
                let text = child(&inner, Rule::string).map(|s| unescape(&s)).unwrap_or_default();
                Some(Item::Title { text, span: self.span(&inner) })
            }
            Rule::param_decl => {
                let name = self.ident(&child(&inner, Rule::param_name)?);
                let value = self.value(child(&inner, Rule::value)?)?;
                Some(Item::Param(ParamDecl { name, value, span: self.span(&inner) }))
            }
            Rule::dimension_decl => {
                let number = child(&inner, Rule::quantity)?;
                let value = Value { span: self.span(&number), kind: self.quantity(&number)? };
                Some(Item::Dimension { value, span: self.span(&inner) })
            }
            Rule::entity => {
                let keyword = self.ident(&child(&inner, Rule::entity_keyword)?);
                let labels = children(&inner, Rule::label).map(|l| self.ident(&l)).collect();
                let body = self.block(&child(&inner, Rule::block)?);
                Some(Item::Entity(Entity { keyword, labels, body, span: self.span(&inner) }))
            }
            _ => None,
        }
    }

    fn block(&mut self, pair: &Pair<Rule>) -> Block {
        let entries = children(pair, Rule::entry).filter_map(|e| self.entry(&e)).collect();
        Block { entries, span: self.span(pair) }
    }

    /// `key = value` or `key { ... }`; `None` when the value held an invalid number.
    fn entry(&mut self, pair: &Pair<Rule>) -> Option<Entry> {
        let key = self.ident(&child(pair, Rule::key)?);
        let value = match child(pair, Rule::value) {
            Some(value) => self.value(value)?,
            None => {
                let block = child(pair, Rule::block)?;
                Value { span: self.span(&block), kind: ValueKind::Block(self.block(&block)) }
            }
        };
        Some(Entry { key, value, span: self.span(pair) })
    }

    /// A `value` pair; `None` when it held an invalid number (already reported).
    pub(super) fn value(&mut self, pair: Pair<Rule>) -> Option<Value> {
        let span = self.span(&pair);
        let inner = pair.into_inner().next()?;
        let kind = match inner.as_rule() {
            Rule::arithmetic => self.arithmetic(&inner)?,
            Rule::multiple => self.multiple(&inner)?,
            Rule::quantity => self.quantity(&inner)?,
            Rule::vector => self.vector(&inner)?,
            Rule::list => ValueKind::List(children(&inner, Rule::value).filter_map(|v| self.value(v)).collect()),
            Rule::string => ValueKind::Text(unescape(&inner)),
            Rule::param_ref => ValueKind::ParamRef(self.param_ref(&inner)?),
            Rule::word => ValueKind::Word {
                word: self.ident(&child(&inner, Rule::word_name)?),
                settings: child(&inner, Rule::block).map(|b| self.block(&b)),
            },
            Rule::block => ValueKind::Block(self.block(&inner)),
            _ => return None,
        };
        Some(Value { kind, span })
    }

    fn param_ref(&self, pair: &Pair<Rule>) -> Option<Ident> {
        Some(self.ident(&child(pair, Rule::param_ref_name)?))
    }

    fn multiple(&mut self, pair: &Pair<Rule>) -> Option<ValueKind> {
        let factor_pair = child(pair, Rule::factor)?;
        let inner = factor_pair.clone().into_inner().next()?;
        let kind = match inner.as_rule() {
            Rule::number => ValueKind::Number { value: self.number(&inner)?, unit: None },
            _ => ValueKind::ParamRef(self.param_ref(&inner)?),
        };
        let factor = Box::new(Value { kind, span: self.span(&factor_pair) });
        let of = self.ident(&child(pair, Rule::multiple_of)?);
        Some(ValueKind::Multiple { factor, of })
    }

    fn arithmetic(&mut self, pair: &Pair<Rule>) -> Option<ValueKind> {
        let mut operands = Vec::new();
        let mut operators = Vec::new();
        for part in pair.clone().into_inner() {
            match part.as_rule() {
                Rule::operand => {
                    let span = self.span(&part);
                    let inner = part.into_inner().next()?;
                    let kind = match inner.as_rule() {
                        Rule::quantity => self.quantity(&inner)?,
                        _ => ValueKind::ParamRef(self.param_ref(&inner)?),
                    };
                    operands.push(Value { kind, span });
                }
                Rule::operator => {
                    let op = match part.as_str() {
                        "+" => Op::Add,
                        "-" => Op::Subtract,
                        "x" => Op::Multiply,
                        _ => Op::Divide,
                    };
                    operators.push(Operator { op, span: self.span(&part) });
                }
                _ => {}
            }
        }
        let mut operands = operands.into_iter();
        let first = Box::new(operands.next()?);
        Some(ValueKind::Arithmetic { first, rest: operators.into_iter().zip(operands).collect() })
    }

    fn quantity(&mut self, pair: &Pair<Rule>) -> Option<ValueKind> {
        let value = self.number(&child(pair, Rule::number)?)?;
        Some(ValueKind::Number { value, unit: self.unit(pair) })
    }

    fn unit(&self, pair: &Pair<Rule>) -> Option<UnitText> {
        child(pair, Rule::unit).map(|u| UnitText { text: u.as_str().to_string(), span: self.span(&u) })
    }

    fn vector(&mut self, pair: &Pair<Rule>) -> Option<ValueKind> {
        let body = child(pair, Rule::vector_body)?;
        let mut elements = Vec::new();
        for element in children(&body, Rule::vector_element) {
            let span = self.span(&element);
            let inner = element.into_inner().next()?;
            let kind = match inner.as_rule() {
                Rule::arithmetic => self.arithmetic(&inner)?,
                Rule::quantity => self.quantity(&inner)?,
                _ => ValueKind::ParamRef(self.param_ref(&inner)?),
            };
            elements.push(Value { kind, span });
        }
        if !(2..=3).contains(&elements.len()) {
            self.diagnostics.push(
                Diagnostic::error(
                    DiagnosticKind::InvalidValue,
                    self.span(&body),
                    format!("a vector has 2 or 3 elements, this one has {}", elements.len()),
                )
                .with_hint("write a point as `(x, y, z) m` or a pair as `(t, x)`"),
            );
        }
        Some(ValueKind::Vector { elements, unit: self.unit(pair) })
    }

    /// A finite number, or `None` after reporting why not.
    fn number(&mut self, pair: &Pair<Rule>) -> Option<f64> {
        let text = pair.as_str();
        let problem = match text.parse::<f64>() {
            Ok(value) if value.is_finite() => return Some(value),
            Ok(_) => format!("`{text}` is too large to be a number here"),
            Err(_) => format!("`{text}` is not a valid number"),
        };
        self.diagnostics.push(
            Diagnostic::error(DiagnosticKind::InvalidNumber, self.span(pair), problem)
                .with_hint("numbers look like `12`, `-9.81`, `0.5` or `1e-3`"),
        );
        None
    }
}

/// The text of a `string` pair, with `\"`, `\\`, `\n` and `\t` decoded.
fn unescape(pair: &Pair<Rule>) -> String {
    let raw = child(pair, Rule::string_content).map_or("", |c| c.as_str());
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some(other) => out.push(other),
            None => {}
        }
    }
    out
}
