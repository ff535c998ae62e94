//! A scenario's text, with the byte-offset to line:column map every diagnostic needs.

use super::diagnostic::{Diagnostic, DiagnosticKind, Span};

/// The text of one scenario file and its name as the user wrote it.
#[derive(Debug, Clone)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    line_starts: Vec<usize>,
}

impl SourceFile {
    /// A source from text already known to be valid UTF-8.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        let text = text.into();
        let line_starts = std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect();
        SourceFile { name: name.into(), text, line_starts }
    }

    /// A source from raw bytes. Invalid UTF-8 is replaced for display and reported as an error
    /// at the line and column of the first bad byte.
    pub fn from_bytes(name: impl Into<String>, bytes: &[u8]) -> (Self, Option<Diagnostic>) {
        match std::str::from_utf8(bytes) {
            Ok(text) => (SourceFile::new(name, text), None),
            Err(err) => {
                let good = err.valid_up_to();
                let text = String::from_utf8_lossy(bytes).into_owned();
                let bad_len = err.error_len().unwrap_or(bytes.len() - good);
                let shown: Vec<String> = bytes[good..good + bad_len].iter().map(|b| format!("0x{b:02x}")).collect();
                let diag = Diagnostic::error(
                    DiagnosticKind::NotUtf8,
                    // The lossy text keeps the valid prefix byte for byte, so `good` is the
                    // offset of the replacement character there too.
                    Span::new(good, good + '\u{fffd}'.len_utf8().min(text.len() - good)),
                    format!("the file is not valid UTF-8: byte {} here", shown.join(" ")),
                )
                .with_hint("scenario files are plain text in UTF-8; was a binary file passed?");
                (SourceFile::new(name, text), Some(diag))
            }
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line];
        let col = self.text.get(start..offset).map_or(offset - start, |s| s.chars().count());
        (line + 1, col + 1)
    }

    /// The text of a 1-based line, without its line break.
    pub fn line_text(&self, line: usize) -> &str {
        let start = self.line_starts.get(line - 1).copied().unwrap_or(self.text.len());
        let end = self.line_starts.get(line).map_or(self.text.len(), |&e| e);
        self.text[start..end].trim_end_matches(['\n', '\r'])
    }

    /// The text under a span.
    pub fn slice(&self, span: Span) -> &str {
        self.text.get(span.start..span.end.min(self.text.len())).unwrap_or("")
    }
}
