//! Diagnostics as a person reads them: `file:line:column`, the line, a caret, the hints.

use crate::scenario::{Diagnostic, DiagnosticKind, Origin, Severity, SourceFile};
use std::fmt::Write;

/// Render one diagnostic against its source (`overrides` are the `--set` texts).
pub fn render(d: &Diagnostic, source: &SourceFile, overrides: &[String]) -> String {
    let mut out = String::new();
    let severity = match d.severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    };
    let _ = writeln!(out, "{severity}[{}]: {}", kind_name(d.kind), d.message);
    let override_src;
    let src = match d.origin {
        Origin::Scenario => Some(source),
        Origin::Override(i) => {
            override_src = SourceFile::new(format!("--set #{}", i + 1), overrides.get(i).cloned().unwrap_or_default());
            Some(&override_src)
        }
        Origin::Argument => None,
    };
    if let Some(src) = src {
        // A missing entity has no place in the text: name the file alone.
        if d.kind == DiagnosticKind::MissingEntity {
            let _ = writeln!(out, "  --> {}", src.name);
        } else {
            snippet(&mut out, src, d.span.start, d.span.end, "");
            for label in &d.labels {
                snippet(&mut out, src, label.span.start, label.span.end, &label.message);
            }
        }
    }
    for hint in &d.hints {
        let _ = writeln!(out, "   = hint: {hint}");
    }
    out
}

fn snippet(out: &mut String, src: &SourceFile, start: usize, end: usize, note: &str) {
    let (line, col) = src.line_col(start);
    let text = src.line_text(line);
    let _ = writeln!(out, "  --> {}:{line}:{col}", src.name);
    let width = line.to_string().len();
    let _ = writeln!(out, "{:width$} |", "");
    let _ = writeln!(out, "{line} | {}", text.replace('\t', " "));
    let (end_line, end_col) = src.line_col(end);
    let len = if end_line == line {
        end_col.saturating_sub(col).max(1)
    } else {
        text.chars().count().saturating_sub(col - 1).max(1)
    };
    let pad = " ".repeat(col - 1);
    let _ = writeln!(out, "{:width$} | {pad}{}{}{note}", "", "^".repeat(len), if note.is_empty() { "" } else { " " });
}

/// The kind in words, stable for scripts: `UnitMismatch` → `unit-mismatch`.
pub fn kind_name(kind: DiagnosticKind) -> String {
    let debug = format!("{kind:?}");
    let mut out = String::new();
    for (i, c) in debug.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('-');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}
