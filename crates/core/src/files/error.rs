//! What can go wrong when writing a run's files, always with the path concerned.

use std::fmt;
use std::io;
use std::path::PathBuf;

#[derive(Debug)]
pub enum OutputError {
    /// The run folder exists and holds files; `--force` writes into it anyway.
    NotEmpty {
        path: PathBuf,
    },
    /// Something other than a folder is in the way.
    NotAFolder {
        path: PathBuf,
    },
    Io {
        action: &'static str,
        path: PathBuf,
        source: io::Error,
    },
}

impl OutputError {
    pub fn io(action: &'static str, path: impl Into<PathBuf>) -> impl FnOnce(io::Error) -> OutputError {
        let path = path.into();
        move |source| OutputError::Io { action, path, source }
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutputError::NotEmpty { path } => write!(
                f,
                "the run folder {} already exists and is not empty; nothing was changed \
                 (choose another folder, or pass --force to write into it)",
                path.display()
            ),
            OutputError::NotAFolder { path } => write!(f, "{} exists and is not a folder", path.display()),
            OutputError::Io { action, path, source } => write!(f, "cannot {action} {}: {source}", path.display()),
        }
    }
}

impl std::error::Error for OutputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            OutputError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
