//! Replace a file so that a reader sees either the old or the new content, never half of one:
//! write a temporary file beside it, sync it, then rename it over the target.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use crate::files::OutputError;

pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let mut tmp_name = path.file_name().unwrap_or_default().to_os_string();
    tmp_name.push(".tmp");
    let tmp = path.with_file_name(tmp_name);
    let mut f = File::create(&tmp).map_err(OutputError::io("create", &tmp))?;
    f.write_all(bytes).and_then(|_| f.sync_all()).map_err(OutputError::io("write", &tmp))?;
    std::fs::rename(&tmp, path).map_err(OutputError::io("replace", path))
}

/// A log file for a child process's output, created (or emptied). Not atomic: a log is written
/// as it happens.
pub fn log_file(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::File::create(path)
}
