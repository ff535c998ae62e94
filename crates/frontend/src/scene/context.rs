//! What every lowering step shares: the parameters in force and the list of findings.

use super::inputs::{InputFile, InputFiles};
use super::params::ParamTable;
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::Dimension;

/// Lowering context: parameters to resolve `$refs` against, diagnostics collected so far.
pub struct Cx<'a> {
    pub params: &'a ParamTable,
    pub diags: Vec<Diagnostic>,
    /// The scene's dimension: in 2D, points are written `(x, z)`.
    pub dimension: Dimension,
    /// Half the thickness of a 2D scene's slab (half the particle spacing); unused in 3D.
    pub slab_half_width: f64,
    /// |g| of the solver (9.81 m/s^2 until the solver is read): a wave maker's stroke needs it.
    pub gravity: f64,
    /// Where the files the scenario names are read from, and those read so far.
    pub inputs: InputFiles,
    pub inputs_read: Vec<InputFile>,
}

impl<'a> Cx<'a> {
    pub fn new(params: &'a ParamTable) -> Self {
        Cx {
            params,
            diags: Vec::new(),
            dimension: Dimension::Three,
            slab_half_width: 0.5,
            gravity: 9.81,
            inputs: InputFiles::Unavailable,
            inputs_read: Vec::new(),
        }
    }

    /// Record a diagnostic and return `None`, so readers can write `return cx.fail(...)`.
    pub fn fail<T>(&mut self, diag: Diagnostic) -> Option<T> {
        self.diags.push(diag);
        None
    }

    pub fn error(&mut self, kind: DiagnosticKind, span: Span, message: impl Into<String>) {
        self.diags.push(Diagnostic::error(kind, span, message));
    }

    pub fn warn(&mut self, kind: DiagnosticKind, span: Span, message: impl Into<String>) {
        self.diags.push(Diagnostic::warning(kind, span, message));
    }

    /// The bytes of the file the scenario names as `written` (at `span`), recorded among the
    /// files read so that a run folder keeps a copy; `None`, with the reason reported, when it
    /// cannot be read.
    pub fn read_input(&mut self, written: &str, span: Span) -> Option<Vec<u8>> {
        match self.inputs.read(written) {
            Ok(bytes) => {
                if !self.inputs_read.iter().any(|i| i.written == written) {
                    self.inputs_read.push(InputFile { written: written.to_string(), bytes: bytes.clone() });
                }
                Some(bytes)
            }
            Err(why) => self.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, span, format!("cannot use `{written}`: {why}"))
                    .with_hint("the file's name is relative to the scenario's folder"),
            ),
        }
    }

    /// An example point for a hint, in the scene's dimension: `(x, z) m` in 2D.
    pub fn example_point(&self, p: [f64; 3]) -> String {
        self.dimension.write_point(p)
    }

    pub fn has_errors(&self) -> bool {
        self.diags.iter().any(Diagnostic::is_error)
    }
}
