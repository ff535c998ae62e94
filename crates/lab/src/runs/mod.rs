//! The runs a study or a sweep plans (`plan`), made by child `sphwave run` processes up to
//! `jobs` at a time and kept or taken over when already made (`runner`, `reuse`).

pub mod plan;
pub mod reuse;
pub mod runner;
pub mod this_executable;
