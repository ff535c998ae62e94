//! A cheap walk over scenario text that sees brackets and line starts but skips comments and
//! strings, the way the grammar does. Recovery and the nesting guard use it without running pest.

/// Something the walk found, with its byte offset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Mark {
    Open(usize, u8),
    Close(usize, u8),
    /// The first character of a line that is not a space or tab.
    LineStart(usize),
}

/// Iterates over the marks of `text` from a byte offset that is not inside a string or comment.
pub(super) struct Walk<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Walk<'a> {
    pub(super) fn new(text: &'a str, from: usize) -> Self {
        Walk { bytes: text.as_bytes(), pos: from.min(text.len()) }
    }

    fn skip_to_line_end(&mut self) {
        while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
            self.pos += 1;
        }
    }

    /// Past a string's closing quote; a string never spans lines, as in the grammar.
    fn skip_string(&mut self) {
        while self.pos < self.bytes.len() {
            match self.bytes[self.pos] {
                b'"' => {
                    self.pos += 1;
                    return;
                }
                b'\n' => return,
                b'\\' if self.bytes.get(self.pos + 1).is_some_and(|&b| b != b'\n') => self.pos += 2,
                _ => self.pos += 1,
            }
        }
    }
}

impl Iterator for Walk<'_> {
    type Item = Mark;

    fn next(&mut self) -> Option<Mark> {
        while self.pos < self.bytes.len() {
            let at = self.pos;
            self.pos += 1;
            match self.bytes[at] {
                b'#' => self.skip_to_line_end(),
                b'"' => self.skip_string(),
                b @ (b'{' | b'(' | b'[') => return Some(Mark::Open(at, b)),
                b @ (b'}' | b')' | b']') => return Some(Mark::Close(at, b)),
                b'\n' => {
                    while self.pos < self.bytes.len() && matches!(self.bytes[self.pos], b' ' | b'\t') {
                        self.pos += 1;
                    }
                    return Some(Mark::LineStart(self.pos));
                }
                _ => {}
            }
        }
        None
    }
}

/// The offset of the first character at or after `pos` that is not a space or a comment.
pub(super) fn skip_trivia(text: &str, mut pos: usize) -> usize {
    let bytes = text.as_bytes();
    while pos < bytes.len() {
        match bytes[pos] {
            b' ' | b'\t' | b'\r' | b'\n' => pos += 1,
            b'#' => {
                while pos < bytes.len() && bytes[pos] != b'\n' {
                    pos += 1;
                }
            }
            _ => break,
        }
    }
    pos.min(text.len())
}

/// The identifier that starts at `pos`, if one does.
pub(super) fn ident_at(text: &str, pos: usize) -> Option<&str> {
    let rest = text.get(pos..)?;
    let first = rest.bytes().next()?;
    if !(first.is_ascii_alphabetic() || first == b'_') {
        return None;
    }
    let len = rest.bytes().take_while(|b| b.is_ascii_alphanumeric() || *b == b'_').count();
    Some(&rest[..len])
}

/// The next character after `pos`, skipping spaces and tabs only.
pub(super) fn next_char_on_line(text: &str, pos: usize) -> Option<char> {
    text.get(pos..)?.chars().find(|c| *c != ' ' && *c != '\t')
}

/// The last offset before `pos` whose character is not whitespace, plus one (0 if none).
pub(super) fn end_of_last_token(text: &str, pos: usize) -> usize {
    let before = text.get(..pos.min(text.len())).unwrap_or(text);
    before.trim_end().len()
}
