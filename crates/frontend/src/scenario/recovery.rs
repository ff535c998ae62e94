//! Where to resume after a syntax error, and which brackets a truncated item left open.

use super::parser::TOP_LEVEL_KEYWORDS;
use super::text_walk::{ident_at, next_char_on_line, Mark, Walk};

/// Where parsing resumes after an error at `error_at` in the item that starts at `item_start`:
/// the first line at or after the error that begins with a top-level keyword, or just after the
/// `}` that balances the item's braces, whichever comes first; the end of the text if neither.
/// Always past `item_start`, so the parser makes progress.
pub(super) fn resume_point(text: &str, item_start: usize, error_at: usize) -> usize {
    let mut depth = 0usize;
    for mark in Walk::new(text, item_start) {
        match mark {
            Mark::Open(_, b'{') => depth += 1,
            Mark::Close(at, b'}') => {
                depth = depth.saturating_sub(1);
                if depth == 0 && at >= error_at {
                    return at + 1;
                }
            }
            Mark::LineStart(at) if at >= error_at && at > item_start && begins_item(text, at) => {
                return at;
            }
            _ => {}
        }
    }
    text.len()
}

/// Whether a top-level keyword at `at` looks like the start of an item: not `key = value`.
pub(super) fn begins_item(text: &str, at: usize) -> bool {
    match ident_at(text, at) {
        Some(word) if TOP_LEVEL_KEYWORDS.contains(&word) => next_char_on_line(text, at + word.len()) != Some('='),
        _ => false,
    }
}

/// Whether a top-level keyword at `at` is followed by a name or a title on its line, as in
/// `obstacle column {` or `param dp = ...`: a key inside a block never is, so such a line
/// inside an unfinished block means the block was never closed.
pub(super) fn begins_labelled_item(text: &str, at: usize) -> bool {
    let Some(word) = ident_at(text, at) else {
        return false;
    };
    if !TOP_LEVEL_KEYWORDS.contains(&word) {
        return false;
    }
    let after = at + word.len();
    let rest = &text[after..];
    let spaced = rest.starts_with([' ', '\t']);
    match next_char_on_line(text, after) {
        Some('"') => true,
        Some(c) => spaced && (c.is_ascii_alphabetic() || c == '_'),
        None => false,
    }
}

/// The brackets opened in `text[from..to]` and not closed there, innermost first.
pub(super) fn unclosed_brackets(text: &str, from: usize, to: usize) -> Vec<(usize, u8)> {
    let mut open: Vec<(usize, u8)> = Vec::new();
    for mark in Walk::new(text, from) {
        match mark {
            Mark::Open(at, _) | Mark::Close(at, _) if at >= to => break,
            Mark::Open(at, bracket) => open.push((at, bracket)),
            Mark::Close(_, bracket) => {
                if open.last().is_some_and(|&(_, o)| closes(o) == bracket) {
                    open.pop();
                }
            }
            Mark::LineStart(at) if at >= to => break,
            Mark::LineStart(_) => {}
        }
    }
    open.reverse();
    open
}

/// The closing bracket for an opening one.
pub(super) fn closes(open: u8) -> u8 {
    match open {
        b'{' => b'}',
        b'(' => b')',
        _ => b']',
    }
}

/// The last line start in `text[from..to]` that begins a labelled top-level item (see
/// [`begins_labelled_item`]) while a `{` opened after `from` is still open.
pub(super) fn item_inside_unclosed_block(text: &str, from: usize, to: usize) -> Option<usize> {
    let mut depth = 0usize;
    let mut found = None;
    for mark in Walk::new(text, from) {
        match mark {
            Mark::Open(at, _) | Mark::Close(at, _) | Mark::LineStart(at) if at > to => break,
            Mark::Open(_, b'{') => depth += 1,
            Mark::Close(_, b'}') => depth = depth.saturating_sub(1),
            Mark::LineStart(at) if depth > 0 && begins_labelled_item(text, at) => found = Some(at),
            _ => {}
        }
    }
    found
}
