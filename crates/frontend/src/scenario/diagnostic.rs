//! The one diagnostic type of the scenario front end: severity, kind, span, message, hints.
//! Rendering with carets happens only at the command line (`cli::render`).

/// A byte range in a scenario's text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end: end.max(start) }
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    Error,
    Warning,
}

/// What went wrong, as tests assert it. Names are stable; messages may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DiagnosticKind {
    // Text and syntax.
    NotUtf8,
    EmptyFile,
    UnexpectedToken,
    UnexpectedEnd,
    UnknownKeyword,
    InvalidNumber,
    // Names.
    UnknownKey,
    DuplicateKey,
    DuplicateName,
    UnknownParam,
    UnknownName,
    UnknownPlugin,
    // Values and units.
    UnknownUnit,
    UnitMismatch,
    WrongValueType,
    InvalidValue,
    // Scene as a whole.
    MissingEntity,
    MissingKey,
    OutsideTank,
    Overlap,
    ProbeOutside,
    GateHoldsNoWater,
    TooCoarse,
    TooManyParticles,
    TooManySteps,
}

/// Where the offending text lives: the scenario file, the n-th `--set` on the command line, or
/// another command-line argument (such as `--variant`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Origin {
    #[default]
    Scenario,
    Override(usize),
    Argument,
}

/// A secondary span with its own message ("first declared here").
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

/// One finding about a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub kind: DiagnosticKind,
    pub origin: Origin,
    pub span: Span,
    pub message: String,
    pub labels: Vec<Label>,
    pub hints: Vec<String>,
}

impl Diagnostic {
    pub fn error(kind: DiagnosticKind, span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            kind,
            origin: Origin::Scenario,
            span,
            message: message.into(),
            labels: Vec::new(),
            hints: Vec::new(),
        }
    }

    pub fn warning(kind: DiagnosticKind, span: Span, message: impl Into<String>) -> Self {
        Diagnostic { severity: Severity::Warning, ..Diagnostic::error(kind, span, message) }
    }

    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hints.push(hint.into());
        self
    }

    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label { span, message: message.into() });
        self
    }

    pub fn with_origin(mut self, origin: Origin) -> Self {
        self.origin = origin;
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}
