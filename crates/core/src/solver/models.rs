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
}

/// A boundary model.
pub trait WallModel: Send + Sync {
    fn name(&self) -> &str;
    fn traits(&self) -> WallTraits;
    /// For pairs at perpendicular distance `perpendicular[i]` and tangential distance
    /// `tangential[i]`, the acceleration of the fluid particle along the wall normal.
    fn wall_acceleration(&self, perpendicular: &[Real], tangential: &[Real], accel: &mut [Real]) -> Result<(), String>;
}
