//! The two slots a plugin fills, as the solver sees them. The plugin host adapts loaded plugins
//! to these traits; the solver names no plugin. Calls are by batch, once per chunk of particles
//! or pairs, never once per pair, so dynamic dispatch here costs nothing measurable.

use crate::math::Real;

/// An equation of state: pressure from density, for a whole batch.
pub trait EquationOfState: Send + Sync {
    fn name(&self) -> &str;
    /// `pressure[i] = P(density[i])`. Must be safe to call from several threads at once.
    fn pressure(&self, density: &[Real], pressure: &mut [Real]) -> Result<(), String>;
}

/// What a boundary model asks of the solver, decided once before the first step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallTraits {
    /// Boundary particles take part in the continuity and pressure sums and have their density
    /// evolved (the seed's "press./cont.").
    pub joins_sums: bool,
    /// The model applies a force per fluid–boundary pair along the wall normal (the seed's
    /// "repulsive", eq. 8).
    pub pair_forces: bool,
    /// Largest perpendicular distance, in units of h, at which the pair force acts.
    pub force_range: Real,
    /// Depth of the first boundary layer behind the wall surface, in units of Δp: where the
    /// wall surface lies in front of the particles.
    pub first_layer_depth: Real,
    /// The model sets each boundary particle's density from what the host samples at its ghost
    /// node ([`WallModel::wall_density`], the mDBC family) instead of evolving it by continuity.
    /// Implies `joins_sums`.
    pub ghost_state: bool,
    /// With `ghost_state`: the share s of the fluid's approach to the wall that the boundary
    /// particles take, mirrored, in their pairs with the fluid (0: the wall's own velocity).
    /// Where u = v_g − v_wall at the ghost node has u·n < 0, a boundary particle moves at
    /// v_wall − s (u·n) n in those pairs (`solver/ghost_nodes.rs`).
    pub approach_mirror: Real,
}

/// What the host sampled at the ghost node of each of `len()` boundary particles, structure of
/// arrays. The ghost node x_g is the boundary particle's position x_k mirrored across the wall
/// surface into the fluid. Vectors are `[x, y, z]` (y = 0 in 2D, whose scenes lie in the x–z plane).
#[derive(Debug, Clone, Copy)]
pub struct GhostSamples<'a> {
    /// Shepard (zeroth-order) density Σ m_j W_gj / Σ V_j W_gj [kg/m³]; ρ0 where no fluid is near.
    pub shepard_density: &'a [Real],
    /// First-order kernel-corrected density ρ_g [kg/m³] (English et al. 2022, eq. 11); equal
    /// to the Shepard density where the correction matrix is singular.
    pub corrected_density: &'a [Real],
    /// First-order kernel-corrected density gradient ∇ρ_g [kg/m⁴]; zero where singular.
    pub density_gradient: &'a [[Real; 3]],
    /// Σ_j V_j W_gj: how complete the ghost's kernel support is (≈ 1 inside the fluid, 0 dry).
    pub kernel_sum: &'a [Real],
    /// Determinant of the (dim+1)×(dim+1) correction matrix (dimensionless: its first row is
    /// [Σ V W, Σ V (x_j − x_g) W], the rest [Σ V ∇W, Σ V ∇W ⊗ (x_j − x_g)]); with ∇ taken at x_j, A ≈
    /// diag(1, −1, −1, −1) inside the fluid, so |det A| ≈ 1 there (det A ≈ −1 in 3D, +1 in 2D), small where the support is too incomplete for the first-order correction.
    pub determinant: &'a [Real],
    /// x_k − x_g [m]: from the ghost node back to the boundary particle.
    pub wall_offset: &'a [[Real; 3]],
    /// x_g [m].
    pub ghost_position: &'a [[Real; 3]],
    /// Unit wall normal at the boundary particle, into the fluid.
    pub normal: &'a [[Real; 3]],
    /// Velocity of the wall at the boundary particle [m/s].
    pub wall_velocity: &'a [[Real; 3]],
}

impl GhostSamples<'_> {
    /// The number of boundary particles sampled.
    pub fn len(&self) -> usize {
        self.shepard_density.len()
    }

    /// Whether no boundary particle is sampled.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A boundary model.
pub trait WallModel: Send + Sync {
    fn name(&self) -> &str;
    fn traits(&self) -> WallTraits;
    /// For pairs at perpendicular distance `perpendicular[i]` and tangential distance
    /// `tangential[i]`, the acceleration of the fluid particle along the wall normal.
    fn wall_acceleration(&self, perpendicular: &[Real], tangential: &[Real], accel: &mut [Real]) -> Result<(), String>;
    /// For a model with [`WallTraits::ghost_state`], each boundary particle's density [kg/m³]
    /// from its ghost samples: `density[i]` for sample `i`. Called once per chunk per force
    /// evaluation, from several threads at once.
    fn wall_density(&self, ghosts: &GhostSamples, density: &mut [Real]) -> Result<(), String>;
}
