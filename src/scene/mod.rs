//! The checked, typed scene built from a scenario's syntax tree.

mod model;
pub use model::*;
