//! Checkpoints: everything a run needs to go on exactly where it was (the solver's state, the
//! probes' samples and files, the VTK collection, the health monitor's budget), written to
//! `checkpoint.bin` in the run folder. Each part saves and restores itself through the
//! `codec`; `file` frames them with a header and a fingerprint. A resumed run is the
//! uninterrupted one bit for bit (the solver's sums have a fixed order on any thread count).

pub mod codec;
pub mod file;

pub use codec::{Decoder, Encoder};
pub use file::{Header, FILE_NAME, FORMAT_VERSION};
