//! The path to start this same executable again, for commands that run their work in child
//! processes (`scaling`, `study`).

use std::path::PathBuf;

/// This executable. On Linux `/proc/self/exe` itself: it starts the very binary that is running
/// even after the file was replaced (a rebuild during a long study), where the path
/// `current_exe` reads from it names a deleted file.
pub fn this_executable() -> std::io::Result<PathBuf> {
    let proc_self = PathBuf::from("/proc/self/exe");
    if cfg!(target_os = "linux") && proc_self.exists() {
        return Ok(proc_self);
    }
    std::env::current_exe()
}
