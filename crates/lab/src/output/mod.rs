//! Everything a run writes to disk: the run folder, its manifest, the VTK files for ParaView
//! (`vtk/`) and the PNG plots (`plots/`); the plain files the core writes itself (CSV, atomic
//! replacement, fingerprints: `sphwave_core::files`) are re-exported here.

mod manifest;
pub mod plots;
mod run_folder;
pub mod vtk;

pub use manifest::{
    param_record, BodyParticles, Manifest, ParamRecord, ParticleRecord, PluginRecord, RecordedValue, RunRecord,
    RunStatus, ScenarioRecord,
};
pub use run_folder::RunFolder;
pub use sphwave_core::files::{csv, hash, log_file, write_atomically, OutputError};
