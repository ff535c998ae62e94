//! Particle storage and the filling of a scene with particles.

mod axis_samples;
mod cylinder_shell;
mod fill;
mod filled;
mod lattice;
mod layer;
mod mesh_shell;
mod monotone;
mod prism_shell;
mod shell;
mod symmetry_walls;
mod wall_shells;
mod water_volume;

pub use fill::{estimate_counts, fill};
pub use filled::{BodyCount, BoundarySet, FillReport, FillWarning, FilledParticles, FluidSet};
pub use water_volume::exact_water_volume;
