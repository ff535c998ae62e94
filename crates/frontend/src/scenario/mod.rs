//! Scenario text → syntax tree with spans → diagnostics. Knows nothing of scenes or particles.

mod diagnostic;
mod grammar;
mod lower_pairs;
mod nesting;
mod parser;
mod recovery;
mod render;
mod rule_names;
mod source;
pub mod syntax;
mod syntax_errors;
mod text_walk;
mod top_level_errors;

pub use diagnostic::{Diagnostic, DiagnosticKind, Label, Origin, Severity, Span};
pub use parser::{parse, parse_value, TOP_LEVEL_KEYWORDS};
pub use render::{kind_name, render};
pub use source::SourceFile;
pub use sphwave_core::text::did_you_mean;
