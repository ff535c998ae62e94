//! Read a scenario named on the command line and check it, printing every diagnostic.

use super::args::ScenarioArgs;
use super::render::render;
use super::Exit;
use crate::frontend::check_scenario;
use crate::plugin::HostCatalog;
use crate::scenario::{Diagnostic, SourceFile};
use crate::scene::BoundaryLayout;
use crate::scene::{BuildOptions, Override, Scene};

/// A scenario that passed every check, with its source and the number of warnings printed.
pub struct Loaded {
    pub source: SourceFile,
    pub scene: Scene,
    pub layout: BoundaryLayout,
    /// The scenario's bytes as read (copied into a run folder, hashed in its manifest).
    pub bytes: Vec<u8>,
    pub warnings: usize,
}

/// Load, parse and check; diagnostics go to stderr. Errors give exit 1, an unreadable file 2.
pub fn load(args: &ScenarioArgs) -> Result<Loaded, Exit> {
    load_with(args, true, true)
}

/// As [`load`], printing warnings only if `show_warnings` (errors always): a study checks each of
/// its points, and the scenario's warnings were shown once already.
pub fn load_showing(args: &ScenarioArgs, show_warnings: bool) -> Result<Loaded, Exit> {
    load_with(args, show_warnings, true)
}

/// As [`load`] for the copy of a scenario in a run folder, whose relative paths (the experiment
/// folder) pointed from where the original was and are not looked up from the copy.
pub fn load_run_copy(args: &ScenarioArgs) -> Result<Loaded, Exit> {
    load_with(args, true, false)
}

fn load_with(args: &ScenarioArgs, show_warnings: bool, look_up_paths: bool) -> Result<Loaded, Exit> {
    let shown = args.file.display().to_string();
    let bytes = std::fs::read(&args.file).map_err(|e| {
        eprintln!("error: cannot read scenario `{shown}`: {e}");
        Exit::Usage
    })?;
    let mut overrides = Vec::new();
    let mut bad = Vec::new();
    for (i, text) in args.changes.set.iter().enumerate() {
        match Override::parse(text, i) {
            Ok(o) => overrides.push(o),
            Err(d) => bad.push(d),
        }
    }
    let name = args.file.file_stem().map_or_else(|| "scenario".into(), |s| s.to_string_lossy().into_owned());
    let scenario_dir = look_up_paths.then(|| args.file.parent().unwrap_or(std::path::Path::new("")).to_path_buf());
    let options = BuildOptions {
        name,
        variant: args.changes.variant.clone(),
        overrides,
        scenario_dir,
        no_step_limit: args.changes.no_step_limit,
    };
    let checked = check_scenario(&shown, &bytes, &options, &HostCatalog::from_env());
    let diagnostics: Vec<&Diagnostic> = bad.iter().chain(&checked.diagnostics).collect();
    for d in diagnostics.iter().filter(|d| show_warnings || d.is_error()) {
        eprint!("{}", render(d, &checked.source, &args.changes.set));
    }
    let errors = diagnostics.iter().filter(|d| d.is_error()).count();
    let warnings = diagnostics.len() - errors;
    match (checked.scene, checked.layout) {
        (Some(scene), Some(layout)) if errors == 0 => {
            Ok(Loaded { source: checked.source, scene, layout, bytes, warnings })
        }
        _ => {
            eprintln!(
                "{shown}: {errors} error{}, {warnings} warning{}",
                if errors == 1 { "" } else { "s" },
                if warnings == 1 { "" } else { "s" }
            );
            Err(Exit::ScenarioErrors)
        }
    }
}
