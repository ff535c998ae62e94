//! The weakly compressible SPH solver of the seed paper: stages of a step, time step, integrator.

mod domain;
mod error;
mod fluid_pairs;
mod gate_motion;
mod ghost_nodes;
mod halo;
mod images;
mod integrate;
mod models;
mod pair_terms;
mod periodic;
mod physics;
mod rates;
mod setup;
mod simulation;
mod snapshot;
mod stage_times;
mod state;
mod timestep;
mod view;

pub use domain::grid_domain;
pub use error::SolverError;
pub use halo::{Halo, StepReductions};
pub use models::{EquationOfState, GhostSamples, WallModel, WallTraits};
pub use pair_terms::{PairScalar, PairTerms};
pub use physics::{xi, Physics};
pub use rates::RateSummary;
pub use simulation::Simulation;
pub use stage_times::StageTimes;
pub use state::{is_own, BoundaryState, FluidState, WallSite};
pub use timestep::{expected_time_step, time_step, StepLimit};
pub use view::StepView;
