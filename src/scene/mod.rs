//! The checked, typed scene built from a scenario's syntax tree. The solver sees only this.

mod build;
mod checks;
mod context;
mod entities;
mod fields;
mod layout;
mod model;
mod params;
mod plugin_blocks;
mod space;
mod values;

pub use build::{build, BuildOptions, BuildOutcome};
pub use checks::MAX_PARTICLES;
pub use layout::{PluginCatalog, PluginRole, SettingsVerdict};
pub use model::*;
pub use params::Override;
