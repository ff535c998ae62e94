//! The constants of the equations, resolved once from the scene.

use crate::kernel::{CubicSpline, Kernel, WendlandC2};
use crate::math::{Real, Vec3};
use crate::scene::Scene;
use crate::scene::{DensityDiffusion, KernelChoice, ViscousTerm};

#[derive(Debug, Clone, Copy)]
pub struct Physics {
    /// Mass of every particle, ρ0 Δp³ [kg].
    pub mass: Real,
    pub rho0: Real,
    pub sound_speed: Real,
    pub spacing: Real,
    pub kernel: Kernel,
    /// Density diffusion in the continuity equation (none in the seed's scheme).
    pub diffusion: DensityDiffusion,
    pub gravity: Vec3,
    /// The form of the laminar viscous term.
    pub viscous_term: ViscousTerm,
    /// ξ · 4 μa μb / (μa + μb) of eq. (6), one fluid, so 2 ξ μ; Morris's μ_a + μ_b = 2 μ.
    pub viscous_coefficient: Real,
    /// η² of eq. (6): 0.01 h², removing the singularity at r = 0.
    pub eta2: Real,
    /// α c0 h of Monaghan's artificial viscosity (0 without it, as in the seed's scheme).
    pub artificial_viscosity: Real,
    pub viscosity: Real,
    pub dimension: u32,
}

/// ξ of eq. (6). The projected form (v_ab · r_ab) ∇W reproduces the shear viscosity μ when
/// ξ = d + 2 (Español & Revenga 2003; Monaghan 2005, §8); Cleary (1998) calibrated 4.963 in 2D.
pub fn xi(dimension: u32) -> Real {
    dimension as Real + 2.0
}

impl Physics {
    /// α c0 h of the artificial viscosity in the pairs of fluid and each body's wall particles,
    /// by body: the body's own α where its block writes one, else the solver's.
    pub fn wall_artificial_viscosity(scene: &Scene) -> Vec<Real> {
        let (c0, h) = (scene.fluid.sound_speed, scene.solver.smoothing_length);
        let default = scene.solver.wall_artificial_viscosity;
        // α c0 h in that order: the fluid's α c0 h is rounded so, and the same α must give the
        // same coefficient to the last bit.
        scene.bodies.iter().map(|b| b.wall_artificial_viscosity.unwrap_or(default) * c0 * h).collect()
    }

    pub fn from_scene(scene: &Scene, dimension: u32) -> Self {
        let h = scene.solver.smoothing_length;
        let dp = scene.solver.spacing;
        let mu = scene.fluid.viscosity;
        Physics {
            mass: scene.fluid.density * dp.powi(dimension as i32),
            rho0: scene.fluid.density,
            sound_speed: scene.fluid.sound_speed,
            spacing: dp,
            kernel: match scene.solver.kernel {
                KernelChoice::CubicSpline => Kernel::CubicSpline(CubicSpline::new(h, dimension)),
                KernelChoice::WendlandC2 => Kernel::WendlandC2(WendlandC2::new(h, dimension)),
            },
            diffusion: scene.solver.diffusion,
            gravity: scene.solver.gravity,
            viscous_term: scene.solver.viscous_term,
            viscous_coefficient: match scene.solver.viscous_term {
                ViscousTerm::Cleary => xi(dimension) * 2.0 * mu,
                ViscousTerm::Morris => 2.0 * mu,
            },
            eta2: 0.01 * h * h,
            artificial_viscosity: scene.solver.artificial_viscosity * scene.fluid.sound_speed * h,
            viscosity: mu,
            dimension,
        }
    }
}
