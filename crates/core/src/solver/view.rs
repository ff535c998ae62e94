//! What the solver shows the probes and the output after each step: read-only slices of the
//! fluid state at the evaluated (predicted) state, the neighbour grid over it, and the forces
//! the fluid exerted on each body in that evaluation.

use crate::kernel::Kernel;
use crate::math::{Real, Stored, StoredVec3, Vec3};
use crate::neighbors::CellGrid;

/// One step as probes and output see it. All fluid slices are in the grid's sorted order.
pub struct StepView<'a> {
    /// Simulated time of this state [s].
    pub time: Real,
    /// Steps taken so far.
    pub step: u64,
    /// The step just taken [s].
    pub dt: Real,
    pub positions: &'a [StoredVec3],
    pub velocities: &'a [StoredVec3],
    pub densities: &'a [Stored],
    pub pressures: &'a [Stored],
    /// Mass of every fluid particle [kg].
    pub particle_mass: Real,
    pub kernel: &'a Kernel,
    /// The cell grid over `positions`; cells are at least the kernel radius wide.
    pub grid: &'a CellGrid,
    /// Net force [N] of the fluid on each body, indexed by `BodyId`.
    pub body_forces: &'a [Vec3],
    /// Boundary particles, for output.
    pub boundary_positions: &'a [StoredVec3],
}
