//! Free-surface height at (x, y): the top of the highest fluid particle in the vertical cylinder
//! of radius one particle spacing around (x, y), i.e. its centre plus Δp/2 (a particle stands for
//! a cube of side Δp), measured from the tank floor. 0 when the cylinder holds no fluid.
//! A detached droplet above the point counts too: the probe reports where fluid is, not a
//! smoothed level.

use crate::math::Real;
use crate::solver::StepView;

/// Where a surface-height probe looks and how it measures.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceGauge {
    pub x: Real,
    pub y: Real,
    /// Initial particle spacing Δp [m]: the cylinder's radius and a particle's height.
    pub spacing: Real,
    /// Height of the tank floor [m].
    pub floor: Real,
}

impl SurfaceGauge {
    /// The surface height [m] above the floor.
    pub fn height(&self, view: &StepView) -> Real {
        let mut top = Real::NEG_INFINITY;
        view.grid.for_each_in_column(view.positions, self.x, self.y, self.spacing, |b, _| {
            top = top.max(view.positions[b].z as Real);
        });
        if top.is_finite() {
            (top + 0.5 * self.spacing - self.floor).max(0.0)
        } else {
            0.0
        }
    }
}
