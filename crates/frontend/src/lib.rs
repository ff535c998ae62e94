//! sphwave-frontend: the scenario language. Text → syntax tree with spans and diagnostics
//! (`scenario`, pest) → the checked, typed scene (`scene`, the model itself in `sphwave-core`),
//! and here the whole front end in one call (`check_scenario`), with the checks that need the
//! solver's own formulas (how many steps the scene takes, `step_count`), and a scenario file
//! read with the user's changes (`load`). It sees no particle and writes no file.

mod load;
pub mod scenario;
pub mod scene;
mod step_count;

pub use load::{load_scenario, Changes, LoadError, Loaded, Paths};
pub use step_count::MAX_STEPS;

use crate::scenario::{Diagnostic, SourceFile};
use crate::scene::{BoundaryLayout, BuildOptions, PluginCatalog, Scene};

/// What the front end made of one scenario.
pub struct Checked {
    pub source: SourceFile,
    /// The scene, when there is no error.
    pub scene: Option<Scene>,
    /// The particle layout its boundary model asks for, with the scene.
    pub layout: Option<BoundaryLayout>,
    /// Errors and warnings, in the order found.
    pub diagnostics: Vec<Diagnostic>,
    /// The files the scenario read (motion tables), with their bytes.
    pub inputs: Vec<scene::inputs::InputFile>,
}

/// Check a scenario given as raw bytes. Syntax errors stop before the meaning is checked, so a
/// broken item never reappears as a cascade of "missing" errors.
pub fn check_scenario(file_name: &str, bytes: &[u8], options: &BuildOptions, catalog: &dyn PluginCatalog) -> Checked {
    let (source, utf8_error) = SourceFile::from_bytes(file_name, bytes);
    let mut diagnostics: Vec<Diagnostic> = utf8_error.into_iter().collect();
    let (doc, syntax) = scenario::parse(&source);
    diagnostics.extend(syntax);
    if diagnostics.iter().any(Diagnostic::is_error) {
        return Checked { source, scene: None, layout: None, diagnostics, inputs: Vec::new() };
    }
    let mut outcome = scene::build(&doc, options, catalog);
    diagnostics.extend(outcome.diagnostics);
    if let Some(scene) = &outcome.scene {
        if let Some(d) = step_count::check(&doc, scene, options) {
            let refused = d.is_error();
            diagnostics.push(d);
            if refused {
                (outcome.scene, outcome.layout) = (None, None);
            }
        }
    }
    Checked { source, scene: outcome.scene, layout: outcome.layout, diagnostics, inputs: outcome.inputs }
}
