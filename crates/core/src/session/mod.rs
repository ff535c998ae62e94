//! Running a simulation as an application does, without the command line: the scene's plugins
//! found and created, the simulation started, and one loop that steps it to an end with hooks
//! for what the caller records. `sphwave run`, `bench` and `bench --share` all step through
//! [`drive`]; so can any library caller (`tests/session_api.rs` runs a scene this way).

mod run_loop;
mod start;

pub use run_loop::{drive, Bare, End, RunEnd, RunHooks};
pub use start::{load_plugins, start_simulation, ScenePlugins, StartError};
