//! The state at t = 0 from the particle fill: at rest, with densities in hydrostatic balance so
//! the run does not start with a pressure shock.

use super::models::EquationOfState;
use super::physics::Physics;
use super::state::{BoundaryState, FluidState, WallSite};
use crate::math::{Real, Vec3};
use crate::particles::FilledParticles;
use crate::scene::Scene;

/// The hydrostatic pressure ρ0 |g| (H − z) at `p`, H the top of the tallest water volume whose
/// footprint covers p (0 where no water stands above).
fn hydrostatic_pressure(scene: &Scene, p: &Vec3, margin: Real) -> Real {
    let g = scene.solver.gravity.norm();
    let top = scene
        .water
        .iter()
        .filter(|w| {
            let r = &w.region;
            p.x >= r.min.x - margin && p.x <= r.max.x + margin && p.y >= r.min.y - margin && p.y <= r.max.y + margin
        })
        .map(|w| w.region.max.z)
        .fold(Real::NEG_INFINITY, Real::max);
    if top.is_finite() {
        (scene.fluid.density * g * (top - p.z)).max(0.0)
    } else {
        0.0
    }
}

/// Densities whose pressures are `targets`, by bisection on the equation of state (called in
/// batches, so it works for any plugin, not only those with a closed-form inverse).
fn invert_eos(eos: &dyn EquationOfState, rho0: Real, targets: &[Real]) -> Result<Vec<Real>, String> {
    let mut lo = vec![0.8 * rho0; targets.len()];
    let mut hi = vec![1.2 * rho0; targets.len()];
    let mut mid = vec![rho0; targets.len()];
    let mut p = vec![0.0; targets.len()];
    for _ in 0..60 {
        for i in 0..mid.len() {
            mid[i] = 0.5 * (lo[i] + hi[i]);
        }
        eos.pressure(&mid, &mut p)?;
        for i in 0..mid.len() {
            if p[i] < targets[i] {
                lo[i] = mid[i];
            } else {
                hi[i] = mid[i];
            }
        }
    }
    Ok(mid)
}

pub fn initial_fluid(scene: &Scene, filled: &FilledParticles, eos: &dyn EquationOfState) -> Result<FluidState, String> {
    let pos = filled.fluid.positions.clone();
    let n = pos.len();
    let targets: Vec<Real> = pos.iter().map(|p| hydrostatic_pressure(scene, p, 0.0)).collect();
    let rho = invert_eos(eos, scene.fluid.density, &targets)?;
    Ok(FluidState {
        id: (0..n as u32).collect(),
        pos_pred: pos.clone(),
        vel: vec![Vec3::zeros(); n],
        vel_pred: vec![Vec3::zeros(); n],
        rho_pred: rho.clone(),
        rho,
        pressure: vec![0.0; n],
        pressure_term: vec![0.0; n],
        acc: vec![Vec3::zeros(); n],
        drho: vec![0.0; n],
        pos,
    })
}

pub fn initial_boundary(
    scene: &Scene,
    filled: &FilledParticles,
    eos: &dyn EquationOfState,
    joins_sums: bool,
    ph: &Physics,
) -> Result<BoundaryState, String> {
    let b = &filled.boundary;
    let n = b.len();
    let rho = if joins_sums {
        // Walls under water carry the pressure of the water above them.
        let margin = 4.0 * ph.spacing;
        let targets: Vec<Real> = b.positions.iter().map(|p| hydrostatic_pressure(scene, p, margin)).collect();
        invert_eos(eos, scene.fluid.density, &targets)?
    } else {
        vec![scene.fluid.density; n]
    };
    Ok(BoundaryState {
        pos0: b.positions.clone(),
        pos: b.positions.clone(),
        vel: vec![Vec3::zeros(); n],
        normal: b.normals.clone(),
        body: b.body.iter().map(|id| id.0 as u32).collect(),
        site: b.normals.iter().map(WallSite::from_normal).collect(),
        rho_pred: rho.clone(),
        rho,
        pressure: vec![0.0; n],
        drho: vec![0.0; n],
    })
}
