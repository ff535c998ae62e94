//! The files the core itself writes, with no format library: atomic replacement (checkpoints),
//! the probes' CSV, the FNV-1a fingerprint and the error that names the path. VTK, plots and the
//! manifest are written above, by `sphwave::output`.

mod atomic;
pub mod csv;
mod error;
pub mod hash;

pub use atomic::{log_file, write_atomically};
pub use error::OutputError;
