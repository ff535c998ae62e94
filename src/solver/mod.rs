//! The weakly compressible SPH solver of the seed paper: stages of a step, time step, integrator.

mod view;
pub use view::StepView;
