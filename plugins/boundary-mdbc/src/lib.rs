//! The modified dynamic boundary condition (mDBC) of English et al. (2022): layers of boundary
//! particles that join the continuity and pressure sums like the dynamic boundary's, but whose
//! density is not evolved. Each force evaluation the host samples the fluid at each boundary
//! particle's ghost node x_g (x_k mirrored across the wall surface into the fluid), and the
//! boundary particle takes the density extrapolated from there:
//!
//! ρ_k = ρ_g + (x_k − x_g) · ∇ρ_g                  where the correction matrix is well conditioned,
//! ρ_k = ρ_s (1 + g · (x_k − x_g) / c²)            where it is not (ρ_s the Shepard density),
//! ρ_k = ρ0                                        where the ghost's kernel support holds no fluid,
//!
//! with [ρ_g, ∇ρ_g] = A⁻¹ b the first-order kernel-corrected density and gradient at x_g and
//! ρ_s = Σ m_j W_gj / Σ V_j W_gj (see docs/plugins.md, "Writing a wall-state model of the mDBC
//! family"). Finally ρ_k is clamped below at `minimum_density` · ρ0.
//!
//! Why the gravity term in the fallback: A is singular where the fluid near the ghost has no
//! extent along the normal, above all a bed one particle row deep (Test 1's 10 mm bed at 12 and
//! 16 mm spacing), where every ghost of the floor sits in the row's plane. English et al. then
//! take ρ_s alone: the wall's pressure equals the row's (about zero at a free surface), nothing
//! carries the row's weight, and it sinks into the floor (measured: particles 1–3 cm below the
//! floor of a still one-row bed within 0.15 s, `tests/thin_bed.rs`). Continuing the pressure
//! hydrostatically from x_g to x_k, dp = ρ g · (x_k − x_g) with dρ = dp / c² (the equation of
//! state's slope at ρ0), is the term Adami et al. (2012) put in their wall pressure; where A is
//! well conditioned ∇ρ_g already holds it. `hydrostatic = 0` gives English et al.'s fallback.
//!
//! Settings: `layers` (default 3, a whole number from 1 to 8: the wall must fill the kernel
//! support of a fluid particle at the wall, 2h for the Wendland kernel at h/Δp ≈ 1.3),
//! `determinant_limit` (default 1e-3, DualSPHysics's default: below it |det A| is too small for
//! A⁻¹ to be trusted), `minimum_density` (default 1, as a fraction of ρ0; 0 disables) and
//! `hydrostatic` (default 1; 0 drops the gravity term of the fallback) and `approach_mirror`
//! (default 0, a share from 0 to 1; see below).
//!
//! `approach_mirror`: in its pairs with the fluid a boundary particle moves at its wall's
//! velocity, so a wall holds the fluid back only through the fluid's own compression. mDBC's
//! wall pressure is the fluid's (extrapolated), so a fluid particle driven into the wall at
//! impact meets no pressure above its neighbours' and can pass the first layer, after which
//! the wall pushes it on as much as back (measured: Test 1 at 16 mm leaked through the column's
//! vertical edges at 0.483 s). With `approach_mirror = s` the host gives each boundary particle,
//! where the fluid at its ghost node approaches the wall, the normal velocity of that approach
//! reversed (times s) in its fluid pairs: the fluid closes in on the wall as on its own mirror
//! image, as with Adami et al.'s (2012) or Marrone et al.'s (2011) mirrored velocities, which
//! this takes for the normal part only.
//!
//! Why clamp at ρ0 by default: a wall density below ρ0 gives a negative wall pressure, which
//! pulls fluid particles onto the wall (the "sticking" of near-dry and separating flows). A
//! value below 1 lets the wall pull, 0 never clamps.

use sphwave_plugin_api::{BoundaryLayoutC, BoundaryModel, Environment, Failure, GhostView, Settings};

/// Below this kernel sum Σ_j V_j W_gj, the ghost node is dry: no fluid particle lies within its
/// kernel support beyond round-off. The sum is dimensionless and 1 for a full support, so the
/// limit is 1e-9 of a full support; there the Shepard density would be 0/0.
pub const DRY_KERNEL_SUM: f64 = 1e-9;

/// The mDBC wall-state model with its settings resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mdbc {
    /// Layers of boundary particles behind every wall surface.
    pub layers: u32,
    /// Reference density ρ0 [kg/m³]: a dry ghost's density and the clamp's scale.
    pub density: f64,
    /// The smallest |det A| at which the first-order extrapolation is used.
    pub determinant_limit: f64,
    /// The smallest wall density as a fraction of ρ0 (0: no clamp).
    pub minimum_density: f64,
    /// g / c² [1/m]: the relative density increase per metre along gravity that continues the
    /// pressure hydrostatically in the Shepard fallback; zero without `hydrostatic`.
    pub hydrostatic_slope: [f64; 3],
    /// The share of the fluid's approach the boundary particles take, mirrored (the layout's
    /// `approach_mirror`).
    pub approach_mirror: f64,
}

impl Mdbc {
    /// The density [kg/m³] of boundary particle `i` of the batch.
    pub fn wall_density_of(&self, ghosts: &GhostView, i: usize) -> f64 {
        let rho = if ghosts.kernel_sum[i] < DRY_KERNEL_SUM {
            self.density
        } else if ghosts.determinant[i].abs() >= self.determinant_limit {
            let (offset, gradient) = (ghosts.wall_offset[i], ghosts.density_gradient[i]);
            let along: f64 = (0..3).map(|c| offset[c] * gradient[c]).sum();
            ghosts.corrected_density[i] + along
        } else {
            let offset = ghosts.wall_offset[i];
            let along: f64 = (0..3).map(|c| offset[c] * self.hydrostatic_slope[c]).sum();
            ghosts.shepard_density[i] * (1.0 + along)
        };
        rho.max(self.minimum_density * self.density)
    }
}

/// Sets wall densities from ghost nodes; no pair force.
impl BoundaryModel for Mdbc {
    const GHOST_STATE: bool = true;

    /// From the settings and the host's reference density.
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let layers = settings.whole_number("layers", 3, 1..=8)?;
        let determinant_limit = settings.number("determinant_limit", 1e-3)?;
        if determinant_limit < 0.0 {
            return Err(settings.error(format!("`determinant_limit` must be at least 0, got {determinant_limit}")));
        }
        let minimum_density = settings.number("minimum_density", 1.0)?;
        if !(0.0..=1.0).contains(&minimum_density) {
            return Err(settings.error(format!(
                "`minimum_density` must be from 0 to 1 (a fraction of ρ0; 0 disables the clamp, above 1 the walls \
                 would push on still water), got {minimum_density}"
            )));
        }
        if !(env.density > 0.0 && env.density.is_finite()) {
            return Err(Failure::failed(format!("needs a positive reference density, got ρ0 = {}", env.density)));
        }
        let hydrostatic = settings.whole_number("hydrostatic", 1, 0..=1)? == 1;
        let hydrostatic_slope = if hydrostatic {
            let (g, c) = (env.gravity, env.sound_speed);
            if !(g.iter().all(|x| x.is_finite()) && c > 0.0 && c.is_finite()) {
                return Err(Failure::failed(format!(
                    "`hydrostatic = 1` needs gravity and a positive sound speed from the host, got g = {g:?}, \
                     c = {c} (a host older than this plugin gives none: set `hydrostatic = 0`)"
                )));
            }
            g.map(|x| x / (c * c))
        } else {
            [0.0; 3]
        };
        let approach_mirror = settings.number("approach_mirror", 0.0)?;
        if !(0.0..=1.0).contains(&approach_mirror) {
            return Err(settings.error(format!(
                "`approach_mirror` must be from 0 (the wall's own velocity) to 1 (the approach mirrored), got \
                 {approach_mirror}"
            )));
        }
        Ok(Mdbc {
            layers,
            density: env.density,
            determinant_limit,
            minimum_density,
            hydrostatic_slope,
            approach_mirror,
        })
    }

    fn layout(&self) -> BoundaryLayoutC {
        BoundaryLayoutC {
            layers: self.layers,
            first_layer_depth: 0.5,
            joins_sums: 1,
            pair_forces: 0,
            force_range: 0.0,
            ghost_state: 1,
            approach_mirror: self.approach_mirror,
            ..BoundaryLayoutC::EMPTY
        }
    }

    fn wall_density(&self, ghosts: &GhostView, out: &mut [f64]) -> Result<(), Failure> {
        for (i, rho) in out.iter_mut().enumerate() {
            *rho = self.wall_density_of(ghosts, i);
        }
        Ok(())
    }
}

sphwave_plugin_api::boundary_plugin!(
    Mdbc,
    name = "mdbc",
    keys = ["layers", "determinant_limit", "minimum_density", "hydrostatic", "approach_mirror"],
    description = "Modified dynamic boundary (English et al. 2022): wall densities extrapolated from ghost nodes",
);

#[cfg(test)]
mod tests {
    use super::*;

    const RHO0: f64 = 1000.0;

    fn model(minimum_density: f64) -> Mdbc {
        Mdbc {
            layers: 3,
            density: RHO0,
            determinant_limit: 1e-3,
            minimum_density,
            hydrostatic_slope: [0.0; 3],
            approach_mirror: 0.0,
        }
    }

    /// With gravity 9.81 m/s² down z and c = 20 m/s.
    fn with_gravity(minimum_density: f64) -> Mdbc {
        Mdbc { hydrostatic_slope: [0.0, 0.0, -9.81 / 400.0], ..model(minimum_density) }
    }

    /// One ghost sample; the arrays that do not steer the branches are zero.
    struct Ghost {
        shepard: f64,
        corrected: f64,
        gradient: [f64; 3],
        kernel_sum: f64,
        determinant: f64,
        offset: [f64; 3],
    }

    fn density(model: &Mdbc, g: &Ghost) -> f64 {
        let zero = [[0.0; 3]];
        let view = GhostView {
            shepard_density: &[g.shepard],
            corrected_density: &[g.corrected],
            density_gradient: &[g.gradient],
            kernel_sum: &[g.kernel_sum],
            determinant: &[g.determinant],
            wall_offset: &[g.offset],
            ghost_position: &zero,
            normal: &zero,
            wall_velocity: &zero,
        };
        let mut out = [f64::NAN];
        model.wall_density(&view, &mut out).unwrap();
        out[0]
    }

    /// A ghost 1.5 Δp (Δp = 1 cm) above a wall at rest under hydrostatic water: the density
    /// rises by 0.7 kg/m³ per metre downwards, and x_k lies 1.5 cm below x_g.
    fn hydrostatic() -> Ghost {
        Ghost {
            shepard: 1000.9,
            corrected: 1001.0,
            gradient: [0.0, 0.0, -0.7],
            kernel_sum: 0.98,
            determinant: 0.5,
            offset: [0.0, 0.0, -0.015],
        }
    }

    #[test]
    fn a_well_conditioned_ghost_extrapolates_to_the_boundary_particle() {
        // ρ_k = 1001 + (−0.015)(−0.7) = 1001.0105.
        let rho = density(&model(1.0), &hydrostatic());
        assert!((rho - 1001.0105).abs() < 1e-12, "{rho}");
        // The whole offset counts, not only its normal part: x and y components add too.
        let slanted = Ghost { gradient: [2.0, -1.0, -0.7], offset: [0.01, 0.02, -0.015], ..hydrostatic() };
        let rho = density(&model(1.0), &slanted);
        assert!((rho - (1001.0 + 0.02 - 0.02 + 0.0105)).abs() < 1e-12, "{rho}");
    }

    #[test]
    fn a_determinant_below_the_limit_falls_back_to_shepard() {
        let thin = Ghost { determinant: 9.9e-4, ..hydrostatic() };
        assert_eq!(density(&model(1.0), &thin), 1000.9);
        // The limit is on |det A|: a negative determinant of large magnitude extrapolates.
        let flipped = Ghost { determinant: -0.5, ..hydrostatic() };
        assert!((density(&model(1.0), &flipped) - 1001.0105).abs() < 1e-12);
        // Exactly at the limit the extrapolation is used.
        let at_limit = Ghost { determinant: 1e-3, ..hydrostatic() };
        assert!((density(&model(1.0), &at_limit) - 1001.0105).abs() < 1e-12);
    }

    #[test]
    fn the_fallback_continues_the_pressure_hydrostatically() {
        // 1.5 cm below a ghost of Shepard density 1000.9: ρ_k = 1000.9 (1 + 9.81 × 0.015 / 400).
        let thin = Ghost { determinant: 0.0, ..hydrostatic() };
        let rho = density(&with_gravity(1.0), &thin);
        assert!((rho - 1000.9 * (1.0 + 9.81 * 0.015 / 400.0)).abs() < 1e-9, "{rho}");
        // Its pressure rise, c² (ρ_k − ρ_s), is the hydrostatic ρ g Δz within the density ratio.
        let rise = 400.0 * (rho - 1000.9);
        assert!((rise / (1000.9 * 9.81 * 0.015) - 1.0).abs() < 1e-12, "{rise}");
        // A well-conditioned ghost has the gradient already: no second gravity term.
        assert!((density(&with_gravity(1.0), &hydrostatic()) - 1001.0105).abs() < 1e-12);
        // Sideways offsets (a wall's ghost along x) feel no gravity.
        let side = Ghost { offset: [-0.015, 0.0, 0.0], ..thin };
        assert_eq!(density(&with_gravity(1.0), &side), 1000.9);
    }

    #[test]
    fn a_dry_ghost_takes_the_reference_density() {
        let dry = Ghost { kernel_sum: 0.0, shepard: f64::NAN, corrected: f64::NAN, ..hydrostatic() };
        assert_eq!(density(&model(1.0), &dry), RHO0);
        assert_eq!(density(&model(0.0), &dry), RHO0, "not only through the clamp");
        let barely_wet = Ghost { kernel_sum: 2e-9, determinant: 0.0, shepard: 999.0, ..hydrostatic() };
        assert_eq!(density(&model(0.0), &barely_wet), 999.0);
    }

    #[test]
    fn the_wall_density_is_clamped_below_at_the_minimum() {
        // Fluid pulling away from the wall: the extrapolation gives 995 kg/m³.
        let tension =
            Ghost { corrected: 996.0, gradient: [0.0, 0.0, 100.0], offset: [0.0, 0.0, -0.01], ..hydrostatic() };
        assert_eq!(density(&model(1.0), &tension), RHO0);
        assert_eq!(density(&model(0.998), &tension), 998.0);
        assert!((density(&model(0.0), &tension) - 995.0).abs() < 1e-12, "0 disables the clamp");
        // The Shepard branch is clamped too.
        let thin = Ghost { determinant: 0.0, shepard: 990.0, ..hydrostatic() };
        assert_eq!(density(&model(1.0), &thin), RHO0);
    }

    #[test]
    fn the_layout_declares_ghost_state_and_the_sums() {
        let l = model(1.0).layout();
        assert_eq!((l.layers, l.first_layer_depth, l.joins_sums, l.pair_forces, l.ghost_state), (3, 0.5, 1, 0, 1));
        assert!(DESCRIPTOR.wall_density.is_some() && DESCRIPTOR.wall_acceleration.is_none());
        assert_eq!(l.approach_mirror, 0.0);
        assert_eq!(Mdbc { approach_mirror: 1.0, ..model(1.0) }.layout().approach_mirror, 1.0);
    }
}
