//! sphwave: wave impacts on structures by Smoothed Particle Hydrodynamics.
//!
//! The solver is the `sphwave-core` crate (re-exported here module by module); this crate adds
//! what reads and writes for people: `scenario` (text to syntax tree and diagnostics, pest) →
//! `scene` (the typed scene built from it) → `frontend` (a checked scene ready to run), `output`
//! (run folder, manifest, VTK, plots), `recording` (a run stepping into its folder,
//! fresh or from a checkpoint), `validation` (scores against the experiment), `lab` (studies, sweeps, benches, the performance
//! page) and `cli`.
//! An arrow only points down. See `docs/ARCHITECTURE.md`.

pub use sphwave_core::{
    checkpoint, files, health, kernel, math, neighbors, particles, plugin, probes, session, signal, solver, text, units,
};

pub mod cli;
pub mod frontend;
pub mod lab;
pub mod output;
pub mod recording;
pub mod scenario;
pub mod scene;
pub mod validation;
