//! sphwave: wave impacts on structures by Smoothed Particle Hydrodynamics.
//!
//! Layers, bottom to top (an arrow only points down): `math`, `units` → `scenario` (text to
//! syntax tree and diagnostics) → `scene` (checked, typed scene) → `particles` (filling) →
//! `solver` (stepping, with `plugin` filling its two slots) → `probes`, `output`, `health` →
//! `session` (plugins, start, the one step loop) → `cli`. See `docs/ARCHITECTURE.md`.

pub mod checkpoint;
pub mod cli;
pub mod frontend;
pub mod health;
pub mod kernel;
pub mod math;
pub mod neighbors;
pub mod output;
pub mod particles;
pub mod plugin;
pub mod probes;
pub mod scenario;
pub mod scene;
pub mod session;
pub mod signal;
pub mod solver;
pub mod units;
pub mod validation;
