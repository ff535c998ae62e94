//! Fluid quantities at a fixed point by SPH interpolation normalised by the kernel sum
//! (Shepard): A(r) = Σ_b V_b A_b W(|r − r_b|) / Σ_b V_b W(|r − r_b|), V_b = m_b / ρ_b, over the
//! fluid particles within the kernel radius (the seed's eq. 1, divided by the interpolated 1).
//! The normalisation keeps a point near the free surface from reading low just because its
//! kernel is only partly filled.

use crate::math::{widen, Real, Vec3};
use crate::solver::StepView;

/// What the fluid looks like at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointSample {
    /// Shepard-interpolated velocity [m/s]; zero when the point is dry.
    pub velocity: Vec3,
    /// Shepard-interpolated pressure [Pa]; zero when the point is dry.
    pub pressure: Real,
    /// Σ_b V_b W: about 1 with the kernel full of fluid, below near the surface, 0 when no fluid
    /// particle is within reach (dry). Written next to the values so a reader can tell.
    pub kernel_sum: Real,
}

/// Interpolate velocity and pressure at `point`.
pub fn shepard_at(view: &StepView, point: &Vec3) -> PointSample {
    let kernel = view.kernel;
    let (mut u, mut p, mut sum): (Vec3, Real, Real) = (Vec3::zeros(), 0.0, 0.0);
    // A scene without pressure output stores no pressures (`Scene::reads_fluid_pressure`): the
    // pressure then reads 0 and only the velocity means anything.
    let pressures = view.pressures;
    view.grid.for_each_within(view.positions, point, kernel.radius(), |b, r2| {
        let vw = view.particle_mass / view.densities[b] as Real * kernel.w(r2.sqrt());
        u += widen(&view.velocities[b]) * vw;
        p += pressures.get(b).map_or(0.0, |&x| x as Real) * vw;
        sum += vw;
    });
    if sum > 0.0 {
        PointSample { velocity: u / sum, pressure: p / sum, kernel_sum: sum }
    } else {
        PointSample { velocity: Vec3::zeros(), pressure: 0.0, kernel_sum: 0.0 }
    }
}
