//! The one error type of the plugin host: which plugin, what kind of failure, and a message.

use std::fmt;

/// What went wrong with a plugin; tests assert on this.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PluginErrorKind {
    /// No library of that role and name in any searched directory.
    NotFound,
    /// The name is not `[a-z0-9_]+` (a scenario never gives a path).
    InvalidName,
    /// The plugin was built against another ABI version.
    AbiMismatch,
    /// A required symbol or descriptor function is missing.
    MissingSymbol,
    /// The plugin refused its settings.
    BadSettings,
    /// A batch call returned NaN or infinity.
    NonFiniteOutput,
    /// The plugin panicked (caught inside the plugin, reported by status).
    Panicked,
    /// Any other failure: the library would not load, a bad descriptor, a failed call.
    Failed,
}

impl PluginErrorKind {
    fn describe(self) -> &'static str {
        match self {
            PluginErrorKind::NotFound => "not found",
            PluginErrorKind::InvalidName => "invalid name",
            PluginErrorKind::AbiMismatch => "ABI version mismatch",
            PluginErrorKind::MissingSymbol => "missing symbol",
            PluginErrorKind::BadSettings => "bad settings",
            PluginErrorKind::NonFiniteOutput => "non-finite output",
            PluginErrorKind::Panicked => "panicked",
            PluginErrorKind::Failed => "failed",
        }
    }
}

/// A failure of the plugin `plugin` (its name as the scenario gives it).
#[derive(Debug, Clone, PartialEq)]
pub struct PluginError {
    pub plugin: String,
    pub kind: PluginErrorKind,
    pub message: String,
}

impl PluginError {
    /// An error of `kind` for `plugin`.
    pub fn new(plugin: &str, kind: PluginErrorKind, message: impl Into<String>) -> Self {
        PluginError { plugin: plugin.to_string(), kind, message: message.into() }
    }
}

impl fmt::Display for PluginError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "plugin `{}`: {}: {}", self.plugin, self.kind.describe(), self.message)
    }
}

impl std::error::Error for PluginError {}

/// `Ok` when every value is finite; else a [`PluginErrorKind::NonFiniteOutput`] naming the
/// first bad index and value of the batch `what`.
pub(crate) fn check_finite(plugin: &str, what: &str, values: &[f64]) -> Result<(), PluginError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(PluginError::new(
            plugin,
            PluginErrorKind::NonFiniteOutput,
            format!("{what}[{i}] = {} (first non-finite value of a batch of {})", values[i], values.len()),
        )),
    }
}
