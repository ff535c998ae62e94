//! PLACEHOLDER until the pest parser lands (being written now).
use super::diagnostic::Diagnostic;
use super::source::SourceFile;
use super::syntax::{Document, Value};

pub const TOP_LEVEL_KEYWORDS: &[&str] = &[
    "scenario", "param", "fluid", "plugin", "tank", "obstacle", "water", "gate", "solver", "probe", "output", "variant",
];

pub fn parse(_source: &SourceFile) -> (Document, Vec<Diagnostic>) {
    (Document::default(), Vec::new())
}

pub fn parse_value(_text: &str) -> Result<Value, Diagnostic> {
    unimplemented!()
}
