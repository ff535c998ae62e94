//! Building the scene: a scenario's syntax tree checked and turned into the typed
//! `sphwave_core::scene::Scene` (re-exported here), with a diagnostic for everything wrong.
//! The model itself lives in the core; this layer is the only one that reads syntax.

mod build;
mod checks;
mod context;
mod entities;
mod fields;
pub mod inputs;
mod params;
mod plugin_blocks;
mod stl;
mod values;

pub use build::{build, BuildOptions, BuildOutcome};
pub use checks::MAX_PARTICLES;
pub use params::Override;
pub use sphwave_core::scene::*;
