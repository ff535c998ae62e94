//! The particles a scene is filled with, stored as structures of arrays, and the fill's report.

use std::fmt;

use crate::math::{Real, Vec3};
use crate::scene::BodyId;

/// Fluid particles at t = 0 (at rest: only positions).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FluidSet {
    pub positions: Vec<Vec3>,
}

/// Boundary particles: one entry per particle in every array.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoundarySet {
    pub positions: Vec<Vec3>,
    /// Unit normal of the wall, pointing from the wall into the fluid.
    pub normals: Vec<Vec3>,
    /// The solid the particle belongs to (forces on a body sum over its particles).
    pub body: Vec<BodyId>,
    /// 0 for the layer nearest the wall surface, counting away from the fluid.
    pub layer: Vec<u8>,
}

impl BoundarySet {
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }
}

/// Everything `fill` produced.
#[derive(Debug, Clone, Default)]
pub struct FilledParticles {
    pub fluid: FluidSet,
    pub boundary: BoundarySet,
    pub report: FillReport,
}

/// How many boundary particles one body carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BodyCount {
    pub body: BodyId,
    pub count: usize,
}

/// Counts and volumes that let a user judge the fill before running it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FillReport {
    pub fluid_count: usize,
    /// One entry per body, in body order (gates that are gone at t = 0 count 0).
    pub boundary_counts: Vec<BodyCount>,
    /// Exact volume of the water at t = 0: the union of the water regions, minus every solid,
    /// inside the tank [m^3].
    pub water_volume: Real,
    /// `water_volume / dp^3`: the count a perfect lattice would give.
    pub expected_fluid_count: Real,
    /// `(fluid_count - expected) / expected`; 0 when nothing was expected.
    pub fluid_count_relative_difference: Real,
    pub warnings: Vec<FillWarning>,
}

/// Something the fill had to leave out or adjust; the fill still succeeded.
#[derive(Debug, Clone, PartialEq)]
pub enum FillWarning {
    /// The spacing is not a positive finite length: nothing was filled.
    InvalidSpacing(Real),
    /// An obstacle is too thin for all the layers: only the outer `placed` were laid.
    ObstacleTooThin { body: BodyId, name: String, placed: usize, wanted: usize },
    /// More layers were asked than a layer tag can hold; only `placed` were laid.
    TooManyLayers { wanted: usize, placed: usize },
}

impl fmt::Display for FillWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FillWarning::InvalidSpacing(dp) => {
                write!(f, "particle spacing {dp} m is not a positive length; nothing filled")
            }
            FillWarning::ObstacleTooThin { name, placed, wanted, .. } => {
                write!(f, "obstacle `{name}` is too thin for {wanted} boundary layers; only {placed} laid")
            }
            FillWarning::TooManyLayers { wanted, placed } => {
                write!(f, "{wanted} boundary layers asked; only {placed} laid")
            }
        }
    }
}
