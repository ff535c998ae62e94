//! sphwave-core: the solver and everything it needs to step a scene, with no front end, no
//! writer of VTK or plots and no command line. It depends on none of pest, clap, plotters, vtkio
//! or indicatif, so a layer above that leaks down is a compile error.
//!
//! Layers, bottom to top (an arrow only points down): `math`, `units`, `text` → `scene` (the
//! typed scene) → `particles` (filling) → `kernel`, `neighbors` → `solver` (stepping, with
//! `plugin` filling its two slots) → `probes`, `signal`, `health`, `checkpoint`, `files` →
//! `session` (plugins, start, the one step loop). See `docs/ARCHITECTURE.md`.

pub mod checkpoint;
pub mod files;
pub mod health;
pub mod kernel;
pub mod math;
pub mod neighbors;
pub mod particles;
pub mod plugin;
pub mod probes;
pub mod scene;
pub mod session;
pub mod signal;
pub mod solver;
pub mod text;
pub mod units;
