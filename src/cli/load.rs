//! A scenario named on the command line, loaded by the front end with its diagnostics printed
//! to stderr: errors give exit 1, an unreadable file 2.

use super::args::ScenarioArgs;
use super::Exit;
use crate::frontend::{load_scenario, Changes, LoadError, Paths};

pub use crate::frontend::Loaded;

impl super::args::ScenarioChanges {
    /// The front end's plain form of these flags.
    pub fn to_changes(&self) -> Changes {
        Changes { set: self.set.clone(), variant: self.variant.clone(), no_step_limit: self.no_step_limit }
    }
}

/// Load, parse and check, printing every diagnostic.
pub fn load(args: &ScenarioArgs) -> Result<Loaded, Exit> {
    match load_scenario(&args.file, &args.changes.to_changes(), Paths::BesideFile) {
        Ok(loaded) => {
            loaded.warnings.iter().for_each(|w| eprint!("{w}"));
            Ok(loaded)
        }
        Err(e) => {
            eprint!("{}", e.report(true));
            Err(exit_for(&e))
        }
    }
}

/// The exit status of a scenario that gave no scene.
pub fn exit_for(e: &LoadError) -> Exit {
    match e {
        LoadError::Unreadable { .. } => Exit::Usage,
        LoadError::Invalid { .. } => Exit::ScenarioErrors,
    }
}
