//! The checked, typed scene: what the solver, the probes and the health monitor read. It is built
//! from a scenario by the front end (`sphwave::scene::build`) or by hand through the library; the
//! core never sees syntax.

mod damping;
mod layout;
mod model;
mod motion;
mod space;
mod wave_maker;

pub use layout::{PluginCatalog, PluginRole, SettingsVerdict};
pub use model::*;
pub use motion::{table_at, DisplacementLaw};
pub use wave_maker::{Paddle, TargetWave, WaveMaker};
