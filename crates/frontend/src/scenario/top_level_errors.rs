//! Diagnostics for a top-level item that does not begin with a keyword: a misspelt keyword, an
//! entity named without its kind (`column { }`), a bare `key = value`, or a stray character.

use super::diagnostic::{Diagnostic, DiagnosticKind, Span};
use super::parser::TOP_LEVEL_KEYWORDS;
use super::syntax_errors::{describe_found, token_len};
use super::text_walk::next_char_on_line;
use sphwave_core::text::did_you_mean;

/// Names people give an entity, with the keyword that declares it.
const KINDS_OF_ENTITY: &[(&str, &str)] = &[
    ("column", "obstacle"),
    ("box", "obstacle"),
    ("cylinder", "obstacle"),
    ("wall", "obstacle"),
    ("structure", "obstacle"),
    ("reservoir", "water"),
    ("bed", "water"),
    ("dam", "water"),
    ("force", "probe"),
    ("velocity", "probe"),
    ("pressure", "probe"),
    ("vtk", "output"),
    ("csv", "output"),
    ("tait", "plugin"),
    ("repulsive", "plugin"),
    ("dynamic", "plugin"),
    ("title", "scenario"),
];

/// `word` at `at` begins a top-level item but is no top-level keyword.
pub(super) fn unknown_keyword(text: &str, at: usize, word: &str) -> Diagnostic {
    let span = Span::new(at, at + word.len());
    let mut diagnostic =
        Diagnostic::error(DiagnosticKind::UnknownKeyword, span, format!("`{word}` is not a top-level keyword"));
    let after = next_char_on_line(text, at + word.len());
    if let Some(hint) = did_you_mean(word, TOP_LEVEL_KEYWORDS.iter().copied()) {
        diagnostic = diagnostic.with_hint(hint);
    } else if after == Some('=') {
        diagnostic =
            diagnostic.with_hint(format!("entries belong inside a block; for a parameter, write `param {word} = ...`"));
    } else if let Some((_, keyword)) = KINDS_OF_ENTITY.iter().find(|(kind, _)| *kind == word) {
        let article = if keyword.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
        diagnostic =
            diagnostic.with_hint(format!("`{word}` is {article} {keyword}: write `{keyword} {word} {{ ... }}`"));
    }
    diagnostic.with_hint(format!("top-level items begin with one of: {}", keyword_list()))
}

/// A character that cannot begin a top-level item, such as a stray `}`.
pub(super) fn stray_token(text: &str, at: usize) -> Diagnostic {
    let span = Span::new(at, at + token_len(text, at));
    let diagnostic = Diagnostic::error(
        DiagnosticKind::UnexpectedToken,
        span,
        format!("expected a top-level keyword such as `tank` or `water`, found {}", describe_found(text, at)),
    );
    if text[at..].starts_with('}') {
        diagnostic.with_hint("this `}` closes no block: remove it, or look for a `}` too many above")
    } else {
        diagnostic.with_hint(format!("top-level items begin with one of: {}", keyword_list()))
    }
}

fn keyword_list() -> String {
    TOP_LEVEL_KEYWORDS.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
}
