//! The health monitor: after every step, the state is checked for the ways weakly compressible
//! SPH fails (values that are not finite, density past the weakly compressible limit, particles
//! through walls or out of the domain, a collapsing time step, energy from nowhere), with the
//! scene's limits (`solver { health { ... } }`). It reads the solver's state and never changes
//! it; what to do about a warning or a failure is the caller's (`cli::run`).

mod bulk_density;
mod census;
mod hydrostatic;
mod monitor;
mod report;
mod snapshot;
mod verdict;
mod walls;

pub use census::Census;
pub use monitor::HealthMonitor;
pub use report::failure_text;
pub use verdict::{Failure, Monitor, NamedParticle, StepRecord, Warning};
pub use walls::{nearest_body, WallSurfaces};
