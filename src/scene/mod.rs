//! The checked, typed scene built from a scenario's syntax tree. The solver sees only this.

mod build;
mod checks;
mod context;
mod entities;
mod estimates;
mod fields;
mod layout;
mod model;
mod params;
mod plugin_blocks;
mod space;
mod values;

pub use build::{build, BuildOptions, BuildOutcome};
pub use checks::MAX_PARTICLES;
pub use estimates::{expected_time_step, StepLimit, BYTES_PER_BOUNDARY_PARTICLE, BYTES_PER_FLUID_PARTICLE};
pub use layout::{PluginCatalog, PluginRole, SettingsVerdict};
pub use model::*;
pub use params::Override;
