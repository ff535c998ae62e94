//! Scenario text → syntax tree with spans → diagnostics. Knows nothing of scenes or particles.

mod diagnostic;
mod grammar;
mod lower_pairs;
mod nesting;
mod parser;
mod recovery;
mod rule_names;
mod source;
pub mod syntax;
mod syntax_errors;
mod text_walk;
mod top_level_errors;

pub use diagnostic::{did_you_mean, Diagnostic, DiagnosticKind, Label, Origin, Severity, Span};
pub use parser::{parse, parse_value, TOP_LEVEL_KEYWORDS};
pub use source::SourceFile;
