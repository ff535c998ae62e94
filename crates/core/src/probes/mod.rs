//! Probes: force on a body, velocity and pressure at a point, free-surface height, surge front, sampled after
//! every step; the seed's triangular filter and cumulative impulse (`crate::signal`) applied to
//! force histories.

pub mod force;
mod front;
mod point;
mod probe_set;
mod schedule;
mod summary;
mod surface;
mod table;

pub use front::FrontGauge;
pub use point::{pressure_on_face, shepard_at, PointSample};
pub use probe_set::ProbeSet;
pub use schedule::SampleClock;
pub use summary::ProbeSummary;
pub use surface::{solids_over, still_water_level, stretch_at, SurfaceGauge};
pub use table::SampleTable;
