//! One lowering function per kind of top-level entity.

pub mod bodies;
pub mod damping;
pub mod dimension;
pub mod fluid;
pub mod gate;
pub mod motion;
pub mod output;
pub mod plugin;
pub mod probe;
pub mod scheme;
pub mod shapes;
pub mod solver;
pub mod symmetry;
pub mod table;
pub mod tank;
