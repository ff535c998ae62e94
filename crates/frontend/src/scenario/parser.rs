//! The scenario parser: text in, syntax tree and every diagnostic out, in one pass. It never
//! fails and never panics. It parses one top-level item at a time with pest and, after an
//! error, resumes at the next item (see `recovery`), so one file shows all its errors at once.

use pest::Parser;

use super::diagnostic::{Diagnostic, DiagnosticKind, Span};
use super::grammar::{Rule, ScenarioGrammar};
use super::lower_pairs::Lowering;
use super::nesting::NestingGuard;
use super::recovery::resume_point;
use super::source::SourceFile;
use super::syntax::{Document, Value};
use super::syntax_errors::{syntax_error, too_deep};
use super::text_walk::{ident_at, skip_trivia};
use super::top_level_errors::{stray_token, unknown_keyword};

/// The words that begin a top-level item.
pub const TOP_LEVEL_KEYWORDS: &[&str] = &[
    "scenario",
    "param",
    "dimension",
    "fluid",
    "plugin",
    "tank",
    "obstacle",
    "water",
    "gate",
    "symmetry",
    "damping",
    "solver",
    "probe",
    "output",
    "variant",
];

/// Parses a whole scenario: the tree of everything readable, and all syntax diagnostics.
pub fn parse(source: &SourceFile) -> (Document, Vec<Diagnostic>) {
    let text = source.text.as_str();
    let mut document = Document::default();
    let mut diagnostics = Vec::new();
    let mut pos = skip_trivia(text, text.strip_prefix('\u{feff}').map_or(0, |_| 3));
    if pos >= text.len() {
        let empty = Diagnostic::error(
            DiagnosticKind::EmptyFile,
            Span::new(0, 0),
            "the scenario is empty: it holds no items, only spaces and comments",
        )
        .with_hint("a scenario needs at least a `tank`, a `water` body and a `solver` block");
        return (document, vec![empty]);
    }
    let mut guard = NestingGuard::new(text);
    while pos < text.len() {
        let next = parse_item(text, pos, &mut guard, &mut document, &mut diagnostics);
        // Recovery always moves forward; should it not, step over one character.
        let next = if next > pos { next } else { pos + text[pos..].chars().next().map_or(1, char::len_utf8) };
        pos = skip_trivia(text, next.min(text.len()));
    }
    (document, diagnostics)
}

/// Parses the item at `pos` into `document`; returns where the next item may begin.
fn parse_item(
    text: &str,
    pos: usize,
    guard: &mut NestingGuard,
    document: &mut Document,
    diagnostics: &mut Vec<Diagnostic>,
) -> usize {
    let rule = match ident_at(text, pos) {
        Some("scenario") => Rule::title_item,
        Some("param") => Rule::param_item,
        Some("dimension") => Rule::dimension_item,
        Some(word) if TOP_LEVEL_KEYWORDS.contains(&word) => Rule::entity_item,
        Some(word) => {
            diagnostics.push(unknown_keyword(text, pos, word));
            return resume_point(text, pos, pos);
        }
        None => {
            diagnostics.push(stray_token(text, pos));
            return resume_point(text, pos, pos);
        }
    };
    let limit = guard.too_deep_from(pos).unwrap_or(text.len());
    match ScenarioGrammar::parse(rule, &text[pos..limit]) {
        Ok(mut pairs) => {
            let Some(pair) = pairs.next() else {
                return text.len();
            };
            let end = pos + pair.as_span().end();
            let mut lowering = Lowering { offset: pos, diagnostics };
            if let Some(item) = lowering.item(pair) {
                document.items.push(item);
            }
            end
        }
        Err(error) => {
            let error = syntax_error(text, pos, limit, &error);
            diagnostics.push(error.diagnostic);
            error.resume_at.unwrap_or_else(|| resume_point(text, pos, error.at))
        }
    }
}

/// Parses one value, as given on the command line (`--set dp=10mm`: the `10mm`). Spans are
/// relative to `text`.
pub fn parse_value(text: &str) -> Result<Value, Diagnostic> {
    if text.trim().is_empty() {
        let end = text.len();
        return Err(Diagnostic::error(
            DiagnosticKind::UnexpectedEnd,
            Span::new(end, end),
            "expected a value such as `12 mm`",
        ));
    }
    if let Some(at) = NestingGuard::new(text).too_deep_from(0) {
        return Err(too_deep(at));
    }
    let mut pairs = ScenarioGrammar::parse(Rule::value_only, text)
        .map_err(|error| syntax_error(text, 0, text.len(), &error).diagnostic)?;
    let mut diagnostics = Vec::new();
    let value = pairs
        .next()
        .and_then(|whole| whole.into_inner().find(|p| p.as_rule() == Rule::value))
        .and_then(|pair| Lowering { offset: 0, diagnostics: &mut diagnostics }.value(pair));
    match (value, diagnostics.into_iter().next()) {
        (Some(value), None) => Ok(value),
        (_, Some(problem)) => Err(problem),
        (None, None) => Err(Diagnostic::error(
            DiagnosticKind::UnexpectedToken,
            Span::new(0, text.len()),
            "expected a value such as `12 mm`",
        )),
    }
}
