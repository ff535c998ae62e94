//! Helpers shared by the integration tests: building the plugin crates that live outside the
//! workspace (deliberately broken ones, and the out-of-tree example) with the same cargo.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The repository root.
pub fn repo_root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Builds every package of the workspace at `manifest` (debug profile) into `target_dir` with the
/// cargo that runs the tests; returns the directory holding the built libraries.
pub fn cargo_build(manifest: &Path, target_dir: &Path) -> PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .args(["build", "--quiet", "--workspace", "--manifest-path"])
        .arg(manifest)
        .arg("--target-dir")
        .arg(target_dir)
        .output()
        .expect("cannot run cargo");
    assert!(
        out.status.success(),
        "cargo build of {} failed:\n{}",
        manifest.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    target_dir.join("debug")
}

/// Builds `tests/bad-plugins/` once per test binary; returns the directory of its libraries
/// (`libsphwave_eos_{wrong_abi,no_descriptor,panics,nan,nan_later}.so`).
#[allow(dead_code)] // not every test binary uses every helper
pub fn build_bad_plugins() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        cargo_build(
            &repo_root().join("tests/bad-plugins/Cargo.toml"),
            &Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad-plugins"),
        )
    })
    .clone()
}

/// Builds the out-of-tree example plugin `tests/out-of-tree-plugin/` (the EOS `stiffened`) once
/// per test binary; returns the directory holding `libsphwave_eos_stiffened.so`.
#[allow(dead_code)] // not every test binary uses every helper
pub fn build_out_of_tree_plugin() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        cargo_build(
            &repo_root().join("tests/out-of-tree-plugin/Cargo.toml"),
            &Path::new(env!("CARGO_TARGET_TMPDIR")).join("out-of-tree-plugin"),
        )
    })
    .clone()
}
/// Compiles the C plugins of `tests/c-plugin/` once per test binary with the system C compiler
/// (`$CC`, else `cc`) against the headers in `plugins/api/include/`; returns the directory of
/// the libraries, each named by the host's rule (`libsphwave_boundary_shepard.so`, ...). No C
/// compiler is a failure that says so, never a skip: CI has gcc.
#[allow(dead_code)] // not every test binary uses every helper
pub fn build_c_plugins() -> PathBuf {
    use sphwave::plugin::{library_file_name, Role};
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let out_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c-plugins");
        std::fs::create_dir_all(&out_dir).expect("cannot make the C plugins' folder");
        let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
        let sources = repo_root().join("tests/c-plugin");
        for (source, role, name) in [
            ("boundary_shepard.c", Role::Boundary, "shepard"),
            ("boundary_legacy_spring.c", Role::Boundary, "legacy_spring"),
            ("eos_offset_linear.c", Role::Eos, "offset_linear"),
        ] {
            let mut command = Command::new(&cc);
            command
                .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC", "-O2", "-I"])
                .arg(repo_root().join("plugins/api/include"))
                .arg("-o")
                .arg(out_dir.join(library_file_name(role, name)))
                .arg(sources.join(source));
            let out = command.output().unwrap_or_else(|e| {
                panic!(
                    "cannot run the C compiler `{}` ({e}): the C plugin tests need one; install gcc (or set CC)",
                    cc.to_string_lossy()
                )
            });
            assert!(out.status.success(), "{command:?} failed:\n{}", String::from_utf8_lossy(&out.stderr));
        }
        out_dir
    })
    .clone()
}

pub mod frames;
pub mod hydrostatic;
pub mod plugin_env;
pub mod scenes;

/// Run the `sphwave` binary of this build in the repository root and collect its output.
#[allow(dead_code)] // not every test binary uses every helper
pub fn sphwave(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}
