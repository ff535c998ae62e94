//! sphwave: wave impacts on structures by Smoothed Particle Hydrodynamics, and its command line.
//!
//! Four crates, an arrow only pointing down, each a compile error when broken:
//! `sphwave-core` (the solver: scene model, particles, kernel, neighbours, step, plugins, probes,
//! health, checkpoints, the run loop) ← `sphwave-frontend` (the scenario language, pest) ←
//! `sphwave-lab` (output writers, recorded runs, validation, studies) ← `sphwave` (this crate:
//! the command line, clap and indicatif). Their modules are re-exported here under one name, so
//! a library user writes `sphwave::solver`, `sphwave::scene` or `sphwave::lab::study`. See
//! `docs/ARCHITECTURE.md`.

pub use sphwave_core::{
    checkpoint, files, health, kernel, math, neighbors, particles, plugin, probes, session, signal, solver, text, units,
};
pub use sphwave_frontend as frontend;
pub use sphwave_frontend::{scenario, scene};
pub use sphwave_lab as lab;
pub use sphwave_lab::{output, recording, validation};

pub mod cli;
