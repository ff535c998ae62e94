//! A scenario file read from disk and checked, with what the user changes in it (`--set`, a
//! variant): the one way every command and the lab get a scene. Nothing is printed here; the
//! diagnostics come back, rendered by `scenario::render` for whoever shows them.

use std::io;
use std::path::{Path, PathBuf};

use crate::check_scenario;
use crate::scenario::{render, Diagnostic, SourceFile};
use crate::scene::inputs::{InputFile, InputFiles, KEPT_FOLDER};
use crate::scene::{BoundaryLayout, BuildOptions, Override, Scene};
use sphwave_core::plugin::HostCatalog;

/// What a user changes in a scenario without editing it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Changes {
    /// Parameter overrides with units, as typed: `dp=10mm`.
    pub set: Vec<String>,
    /// One of the scenario's named variants, applied before any `set`.
    pub variant: Option<String>,
    /// Accept an end time that takes more than `MAX_STEPS` expected steps.
    pub no_step_limit: bool,
}

/// Where the scenario's relative paths (`output.experiment`) are looked up from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paths {
    /// Beside the scenario file.
    BesideFile,
    /// Nowhere: the file is the copy in a run folder, and its paths pointed from the original.
    NotLookedUp,
}

/// A scenario that passed every check.
pub struct Loaded {
    pub source: SourceFile,
    pub scene: Scene,
    pub layout: BoundaryLayout,
    /// The scenario's bytes as read (copied into a run folder, hashed in its manifest).
    pub bytes: Vec<u8>,
    /// The files it read (motion tables): a run folder keeps a copy in `inputs/`.
    pub inputs: Vec<InputFile>,
    /// Its warnings, rendered (each ends in a newline).
    pub warnings: Vec<String>,
}

/// Why a scenario gave no scene.
#[derive(Debug)]
pub enum LoadError {
    Unreadable {
        path: PathBuf,
        source: io::Error,
    },
    /// It has errors: every diagnostic rendered (warnings too), and the counts.
    Invalid {
        file: String,
        rendered: Vec<(Diagnostic, String)>,
        errors: usize,
        warnings: usize,
    },
}

impl LoadError {
    /// The errors rendered, then the `file: N errors, M warnings` line; warnings too when asked.
    pub fn report(&self, show_warnings: bool) -> String {
        match self {
            LoadError::Unreadable { path, source } => {
                format!("error: cannot read scenario `{}`: {source}\n", path.display())
            }
            LoadError::Invalid { file, rendered, errors, warnings } => {
                let mut out: String = rendered
                    .iter()
                    .filter(|(d, _)| show_warnings || d.is_error())
                    .map(|(_, text)| text.as_str())
                    .collect();
                out.push_str(&format!(
                    "{file}: {errors} error{}, {warnings} warning{}\n",
                    if *errors == 1 { "" } else { "s" },
                    if *warnings == 1 { "" } else { "s" }
                ));
                out
            }
        }
    }
}

/// Read, parse and check `file` with `changes`.
pub fn load_scenario(file: &Path, changes: &Changes, paths: Paths) -> Result<Loaded, LoadError> {
    let shown = file.display().to_string();
    let bytes = std::fs::read(file).map_err(|source| LoadError::Unreadable { path: file.to_path_buf(), source })?;
    let mut overrides = Vec::new();
    let mut bad = Vec::new();
    for (i, text) in changes.set.iter().enumerate() {
        match Override::parse(text, i) {
            Ok(o) => overrides.push(o),
            Err(d) => bad.push(d),
        }
    }
    let name = file.file_stem().map_or_else(|| "scenario".into(), |s| s.to_string_lossy().into_owned());
    let folder = file.parent().unwrap_or(Path::new("")).to_path_buf();
    let scenario_dir = (paths == Paths::BesideFile).then(|| folder.clone());
    // A run folder's copy reads the copies of its files, kept beside it.
    let inputs = match paths {
        Paths::BesideFile => InputFiles::Beside(folder),
        Paths::NotLookedUp => InputFiles::Kept(folder.join(KEPT_FOLDER)),
    };
    let options = BuildOptions {
        name,
        variant: changes.variant.clone(),
        overrides,
        scenario_dir,
        no_step_limit: changes.no_step_limit,
        inputs,
    };
    let checked = check_scenario(&shown, &bytes, &options, &HostCatalog::from_env());
    let rendered: Vec<(Diagnostic, String)> = bad
        .into_iter()
        .chain(checked.diagnostics)
        .map(|d| {
            let text = render(&d, &checked.source, &changes.set);
            (d, text)
        })
        .collect();
    let errors = rendered.iter().filter(|(d, _)| d.is_error()).count();
    let warnings = rendered.len() - errors;
    match (checked.scene, checked.layout) {
        (Some(scene), Some(layout)) if errors == 0 => Ok(Loaded {
            source: checked.source,
            scene,
            layout,
            bytes,
            inputs: checked.inputs,
            warnings: rendered.into_iter().map(|(_, text)| text).collect(),
        }),
        _ => Err(LoadError::Invalid { file: shown, rendered, errors, warnings }),
    }
}
