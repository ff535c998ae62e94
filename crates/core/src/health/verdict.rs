//! What the health monitor says: the kinds of trouble it watches for, the warnings and the
//! failure it reports, and the per-step record a report's history shows.

use serde::Serialize;

use crate::math::Real;

/// The monitors, each a way weakly compressible SPH is known to fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Monitor {
    NonFinite,
    Density,
    /// A particle past the hard density limit (a warning; the run stops on [`Monitor::Density`]
    /// when a share of the fluid is).
    DensityLimit,
    WallCrossing,
    LeftDomain,
    TimeStepCollapse,
    EnergyGrowth,
}

/// Every monitor, in a fixed order (a checkpoint stores their positions).
pub(super) const ALL: [Monitor; 7] = [
    Monitor::NonFinite,
    Monitor::Density,
    Monitor::DensityLimit,
    Monitor::WallCrossing,
    Monitor::LeftDomain,
    Monitor::TimeStepCollapse,
    Monitor::EnergyGrowth,
];

impl Monitor {
    pub fn name(self) -> &'static str {
        match self {
            Monitor::NonFinite => "non-finite values",
            Monitor::Density => "density error",
            Monitor::DensityLimit => "density limit",
            Monitor::WallCrossing => "wall crossing",
            Monitor::LeftDomain => "particles out of the domain",
            Monitor::TimeStepCollapse => "time step collapse",
            Monitor::EnergyGrowth => "energy growth",
        }
    }
}

/// A step as the history of a report shows it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepRecord {
    pub step: u64,
    pub time_s: Real,
    pub dt_s: Real,
    pub density_error: Real,
    /// Energy gained beyond the work of moving bodies, as a share of the initial potential
    /// energy above the floor (negative: dissipated).
    pub energy_drift: Real,
    /// Fluid particles through a wall, and outside the domain.
    pub crossed: usize,
    pub outside: usize,
}

/// A particle a report names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NamedParticle {
    /// Its stable id (index in the initial fill).
    pub id: u32,
    pub position_m: [Real; 3],
    /// What about it is wrong, e.g. `density error 7.2 %`.
    pub detail: String,
}

/// Something seen that is not yet fatal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Warning {
    pub monitor: Monitor,
    pub message: String,
    pub step: u64,
    pub time_s: Real,
}

/// Why the run must stop.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Failure {
    pub monitor: Monitor,
    pub message: String,
    pub step: u64,
    pub time_s: Real,
    /// The body nearest to the first named particle and the distance to it [m].
    pub nearest_body: Option<(String, Real)>,
    pub particles: Vec<NamedParticle>,
    /// The last steps, oldest first, the failing one last.
    pub history: Vec<StepRecord>,
}
