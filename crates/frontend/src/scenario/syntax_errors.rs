//! Turns a pest error into a Diagnostic that says, in words, what was expected and what was
//! found, with the kind tests assert on and hints for the usual slips.

use pest::error::{Error, ErrorVariant, InputLocation};

use super::diagnostic::{Diagnostic, DiagnosticKind, Span};
use super::grammar::Rule;
use super::nesting::MAX_NESTING;
use super::recovery::{item_inside_unclosed_block, unclosed_brackets};
use super::rule_names::expected_list;
use super::text_walk::{end_of_last_token, ident_at, skip_trivia};

/// A syntax error and where parsing should look for the next item.
pub(super) struct SyntaxError {
    pub diagnostic: Diagnostic,
    /// The offset the error is about; recovery resumes at or after it.
    pub at: usize,
    /// Set when the error is about an earlier line (an unclosed block): resume exactly there.
    pub resume_at: Option<usize>,
}

/// The diagnostic for pest's `error`, raised while parsing `text[start..limit]`; `limit` is
/// below `text.len()` only when the nesting guard cut the text there.
pub(super) fn syntax_error(text: &str, start: usize, limit: usize, error: &Error<Rule>) -> SyntaxError {
    let relative = match error.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let at = (start + relative).min(text.len());
    let expected: &[Rule] = match &error.variant {
        ErrorVariant::ParsingError { positives, .. } => positives,
        ErrorVariant::CustomError { .. } => &[],
    };
    let expected = expected_list(expected);

    if at >= limit && limit < text.len() {
        let diagnostic = too_deep(limit);
        return SyntaxError { diagnostic, at: limit, resume_at: None };
    }
    if skip_trivia(text, at) >= text.len() {
        let diagnostic = unexpected_end(text, start, &expected);
        return SyntaxError { diagnostic, at, resume_at: None };
    }
    if let Some(next_item) = item_inside_unclosed_block(text, start, at) {
        let diagnostic = block_not_closed_before(text, start, next_item);
        return SyntaxError { diagnostic, at: next_item, resume_at: Some(next_item) };
    }
    // `1000 kg / m^3` reads as arithmetic until its second operand: the slip is the unit's
    // spaces, so the error stands at the operator, where the hint about them applies.
    let at = unit_operator_before(text, at).unwrap_or(at);
    // `key =` at the end of a line: the value is missing there, not on the next line.
    let before = end_of_last_token(text, at);
    let (span, found) = if expected.contains("a value") && text[before..at].contains('\n') {
        (Span::new(before, before), "the end of the line".to_string())
    } else {
        (Span::new(at, at + token_len(text, at)), describe_found(text, at))
    };
    let mut diagnostic =
        Diagnostic::error(DiagnosticKind::UnexpectedToken, span, format!("expected {expected}, found {found}"));
    for hint in hints(text, at, &expected) {
        diagnostic = diagnostic.with_hint(hint);
    }
    SyntaxError { diagnostic, at, resume_at: None }
}

/// Brackets nested deeper than the parser allows, at the first bracket too many.
pub(super) fn too_deep(at: usize) -> Diagnostic {
    Diagnostic::error(
        DiagnosticKind::UnexpectedToken,
        Span::new(at, at + 1),
        format!("brackets nest deeper than {MAX_NESTING} levels here"),
    )
    .with_hint("no scenario needs this much nesting; is the file damaged?")
}

/// The text ends inside the item at `start`: point at the end, label what is left open.
fn unexpected_end(text: &str, start: usize, expected: &str) -> Diagnostic {
    let end = end_of_last_token(text, text.len());
    let open = unclosed_brackets(text, start, text.len());
    let inside = match open.first() {
        Some((_, b'{')) => "inside a block",
        Some((_, b'(')) => "inside a vector",
        Some(_) => "inside a list",
        None => "in the middle of an item",
    };
    let mut diagnostic = Diagnostic::error(
        DiagnosticKind::UnexpectedEnd,
        Span::new(end, end),
        format!("the file ends {inside}: expected {expected}"),
    );
    for &(at, bracket) in open.iter().take(4) {
        diagnostic = diagnostic.with_label(Span::new(at, at + 1), never_closed(bracket));
    }
    diagnostic.with_hint("is the file complete? it may have been cut short")
}

/// A labelled top-level item begins at `next_item` while the item at `start` is still open.
fn block_not_closed_before(text: &str, start: usize, next_item: usize) -> Diagnostic {
    let word = ident_at(text, next_item).unwrap_or("");
    let mut diagnostic = Diagnostic::error(
        DiagnosticKind::UnexpectedToken,
        Span::new(next_item, next_item + word.len()),
        format!("expected a closing `}}` before the next top-level item `{word}`"),
    );
    for (at, bracket) in unclosed_brackets(text, start, next_item).into_iter().take(4) {
        diagnostic = diagnostic.with_label(Span::new(at, at + 1), never_closed(bracket));
    }
    diagnostic.with_hint("add the missing `}` at the end of the block above")
}

fn never_closed(bracket: u8) -> &'static str {
    match bracket {
        b'{' => "this block is never closed",
        b'(' => "this vector is never closed",
        _ => "this list is never closed",
    }
}

/// "`word`", "`}`" or "the end of the file", for "found ..." in messages.
pub(super) fn describe_found(text: &str, at: usize) -> String {
    let len = token_len(text, at);
    if len == 0 {
        return "the end of the file".to_string();
    }
    let token = &text[at..at + len];
    match token.chars().next() {
        Some('\n') | Some('\r') => "the end of the line".to_string(),
        Some('`') => "a backquote".to_string(),
        _ => format!("`{token}`"),
    }
}

/// The length of the token at `at`: a word or number, or one character; at most 40 bytes.
pub(super) fn token_len(text: &str, at: usize) -> usize {
    let Some(rest) = text.get(at..) else { return 0 };
    let Some(first) = rest.chars().next() else {
        return 0;
    };
    if first.is_ascii_alphanumeric() || first == '_' || first == '.' {
        let word = rest
            .char_indices()
            .take_while(|(i, c)| *i < 40 && (c.is_ascii_alphanumeric() || matches!(c, '_' | '.')))
            .last()
            .map_or(0, |(i, c)| i + c.len_utf8());
        return word.max(first.len_utf8());
    }
    first.len_utf8()
}

/// Hints for the usual slips, keyed on what was expected and what was found.
fn hints(text: &str, at: usize, expected: &str) -> Vec<String> {
    let mut hints = Vec::new();
    let found = text[at..].chars().next();
    if expected.contains("`=`") {
        hints.push("write `key = value`".to_string());
    }
    if let Some(unit) = spaced_unit(text, at) {
        hints.push(format!("write units without spaces: `{unit}`"));
    }
    if expected.contains("closing `\"`") {
        hints.push("a string ends with `\"` on the same line".to_string());
    }
    if found == Some('}') && expected.contains("a value") {
        hints.push("every `key =` needs a value, such as `key = 12 mm`".to_string());
    }
    hints
}

/// For `kg / m^3` with the error at `/`: the unit as it should be written, `kg/m^3`.
/// The position of a unit operator (`/`, `*`, `·`, `^`) just before `at` (spaces between) when
/// what surrounds it is a unit written with spaces.
fn unit_operator_before(text: &str, at: usize) -> Option<usize> {
    let before = text[..at].trim_end_matches([' ', '\t']);
    let op = before.chars().last().filter(|c| matches!(c, '/' | '*' | '·' | '^'))?;
    let op_at = before.len() - op.len_utf8();
    spaced_unit(text, op_at).map(|_| op_at)
}

fn spaced_unit(text: &str, at: usize) -> Option<String> {
    if !text[at..].starts_with(['/', '*', '·', '^']) {
        return None;
    }
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let before = text[line_start..at].trim_end_matches([' ', '\t']);
    let atom_start = before
        .char_indices()
        .rev()
        .find(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '^' || c == '-'))
        .map_or(0, |(i, c)| i + c.len_utf8());
    let first_atom = &before[atom_start..];
    if !first_atom.starts_with(|c: char| c.is_ascii_alphabetic()) {
        return None;
    }
    let mut unit = first_atom.to_string();
    let mut rest = &text[at..];
    loop {
        let trimmed = rest.trim_start_matches([' ', '\t']);
        let op = trimmed.chars().next().filter(|c| matches!(c, '/' | '*' | '·' | '^'))?;
        let after_op = trimmed[op.len_utf8()..].trim_start_matches([' ', '\t']);
        let atom_len = after_op.find(|c: char| !(c.is_ascii_alphanumeric() || c == '-')).unwrap_or(after_op.len());
        if atom_len == 0 {
            return Some(unit);
        }
        unit.push(op);
        unit.push_str(&after_op[..atom_len]);
        rest = &after_op[atom_len..];
        if !rest.trim_start_matches([' ', '\t']).starts_with(['/', '*', '·', '^']) {
            return Some(unit);
        }
    }
}
