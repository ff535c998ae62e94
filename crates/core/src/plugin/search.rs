//! Where plugin libraries are looked for, and how a role and a name become a file name. Nothing
//! here loads a library.

use std::env::consts::{DLL_PREFIX, DLL_SUFFIX};
use std::fmt;
use std::path::{Path, PathBuf};

use super::error::{PluginError, PluginErrorKind};

/// Environment variable holding extra plugin directories, searched first (`:`-separated on Unix).
pub const PLUGIN_PATH_VAR: &str = "SPHWAVE_PLUGIN_PATH";

/// What a plugin does for the solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    Boundary,
    Eos,
}

impl Role {
    /// The word in file names: `boundary` or `eos`.
    pub fn word(self) -> &'static str {
        match self {
            Role::Boundary => "boundary",
            Role::Eos => "eos",
        }
    }

    /// The role code in the ABI descriptor.
    pub(crate) fn code(self) -> u32 {
        match self {
            Role::Boundary => sphwave_plugin_api::ROLE_BOUNDARY,
            Role::Eos => sphwave_plugin_api::ROLE_EOS,
        }
    }
}

impl fmt::Display for Role {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Role::Boundary => "boundary model",
            Role::Eos => "equation of state",
        })
    }
}

/// The ordered directories searched for plugin libraries.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PluginSearch {
    dirs: Vec<PathBuf>,
}

impl PluginSearch {
    /// The directories in `SPHWAVE_PLUGIN_PATH`, then the running executable's directory, then
    /// its parent when that directory is `deps` (so test binaries find `target/<profile>/*.so`),
    /// else its `deps/` (where cargo puts plugins built as dependencies of the tests).
    pub fn from_env() -> Self {
        Self::from_parts(std::env::var_os(PLUGIN_PATH_VAR), std::env::current_exe().ok())
    }

    /// [`from_env`](Self::from_env) given the variable's value and the executable's path.
    fn from_parts(plugin_path: Option<std::ffi::OsString>, exe: Option<PathBuf>) -> Self {
        let mut dirs: Vec<PathBuf> = plugin_path
            .map(|v| std::env::split_paths(&v).filter(|p| !p.as_os_str().is_empty()).collect())
            .unwrap_or_default();
        if let Some(exe_dir) = exe.as_deref().and_then(Path::parent) {
            dirs.push(exe_dir.to_path_buf());
            if exe_dir.file_name() == Some("deps".as_ref()) {
                dirs.extend(exe_dir.parent().map(Path::to_path_buf));
            } else {
                dirs.push(exe_dir.join("deps"));
            }
        }
        PluginSearch { dirs }
    }

    /// Exactly these directories, in this order.
    pub fn with_dirs(dirs: Vec<PathBuf>) -> Self {
        PluginSearch { dirs }
    }

    /// The directories, in search order.
    pub fn dirs(&self) -> &[PathBuf] {
        &self.dirs
    }

    /// The first existing library for `role` and `name`.
    pub(crate) fn locate(&self, role: Role, name: &str) -> Result<PathBuf, PluginError> {
        check_name(name)?;
        let file = library_file_name(role, name);
        if let Some(path) = self.dirs.iter().map(|d| d.join(&file)).find(|p| p.is_file()) {
            return Ok(path);
        }
        let looked: Vec<String> = self.dirs.iter().map(|d| d.display().to_string()).collect();
        let found = available(self, role);
        Err(PluginError::new(
            name,
            PluginErrorKind::NotFound,
            format!(
                "no {role} called `{name}`: looked for {file} in {}; available: {}",
                if looked.is_empty() { "no directories".to_string() } else { looked.join(", ") },
                if found.is_empty() { "none".to_string() } else { found.join(", ") }
            ),
        ))
    }
}

/// `{DLL_PREFIX}sphwave_{role}_{name}{DLL_SUFFIX}`, e.g. `libsphwave_eos_tait.so`.
pub fn library_file_name(role: Role, name: &str) -> String {
    format!("{DLL_PREFIX}sphwave_{}_{name}{DLL_SUFFIX}", role.word())
}

/// The names of the `role` plugins in the search directories, sorted, from file names alone:
/// nothing is loaded.
pub fn available(search: &PluginSearch, role: Role) -> Vec<String> {
    let prefix = format!("{DLL_PREFIX}sphwave_{}_", role.word());
    let mut names: Vec<String> = search
        .dirs
        .iter()
        .filter_map(|d| std::fs::read_dir(d).ok())
        .flatten()
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter_map(|file| Some(file.strip_prefix(&prefix)?.strip_suffix(DLL_SUFFIX)?.to_string()))
        .filter(|name| valid_name(name))
        .collect();
    names.sort();
    names.dedup();
    names
}

fn valid_name(name: &str) -> bool {
    !name.is_empty() && name.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_')
}

fn check_name(name: &str) -> Result<(), PluginError> {
    if valid_name(name) {
        Ok(())
    } else {
        Err(PluginError::new(
            name,
            PluginErrorKind::InvalidName,
            format!("`{name}` is not a plugin name: use only a-z, 0-9 and _ (a plugin is named, never a path)"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_words_not_paths() {
        assert!(valid_name("tait") && valid_name("eos_2"));
        for bad in ["", "../x", "a/b", "Tait", "a.so", "a-b", "a b"] {
            assert!(!valid_name(bad), "{bad:?}");
        }
    }

    #[test]
    fn the_plugin_path_comes_first_then_the_executable_then_above_or_below_deps() {
        let search = PluginSearch::from_parts(Some("/a:/b::".into()), Some("/t/debug/deps/plugins-1234".into()));
        let want: Vec<PathBuf> = ["/a", "/b", "/t/debug/deps", "/t/debug"].iter().map(PathBuf::from).collect();
        assert_eq!(search.dirs(), want);
        let search = PluginSearch::from_parts(None, Some("/opt/sphwave/bin/sphwave".into()));
        assert_eq!(search.dirs(), [PathBuf::from("/opt/sphwave/bin"), PathBuf::from("/opt/sphwave/bin/deps")]);
    }

    #[test]
    fn file_names_follow_role_and_name() {
        assert_eq!(library_file_name(Role::Eos, "tait"), format!("{DLL_PREFIX}sphwave_eos_tait{DLL_SUFFIX}"));
    }
}
