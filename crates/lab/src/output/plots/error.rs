//! What can go wrong when drawing plots, always with the file concerned.

use std::fmt;
use std::io;
use std::path::PathBuf;

#[derive(Debug)]
pub enum PlotError {
    /// A file or folder that cannot be read.
    Io { path: PathBuf, source: io::Error },
    /// A CSV or data file whose content is not what it should be (`line` counts from 1).
    Format { path: PathBuf, line: usize, message: String },
    /// The drawing backend failed (writing or encoding the PNG, or the font).
    Draw { path: PathBuf, message: String },
}

impl PlotError {
    pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(io::Error) -> PlotError {
        let path = path.into();
        move |source| PlotError::Io { path, source }
    }
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::Io { path, source } => write!(f, "cannot read {}: {source}", path.display()),
            PlotError::Format { path, line, message } => write!(f, "{}:{line}: {message}", path.display()),
            PlotError::Draw { path, message } => write!(f, "cannot draw {}: {message}", path.display()),
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
