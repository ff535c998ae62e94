//! Everything a run writes to disk: the run folder, its manifest, the CSV writer the probes use,
//! the VTK files for ParaView (`vtk/`) and the PNG plots of the probes (`plots/`). No other module
//! creates files.

mod atomic;
pub mod csv;
mod error;
pub mod hash;
mod manifest;
pub mod plots;
mod run_folder;
pub mod vtk;

pub use atomic::{log_file, write_atomically};
pub use error::OutputError;
pub use manifest::{
    param_record, BodyParticles, Manifest, ParamRecord, ParticleRecord, PluginRecord, RecordedValue, RunRecord,
    RunStatus, ScenarioRecord,
};
pub use run_folder::RunFolder;
