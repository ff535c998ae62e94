//! Free-surface height at (x, y), measured from the tank floor: the interpolated free surface,
//! where the fluid fraction φ(z) = Σ_b V_b W(|r − r_b|) (V_b = m_b / ρ_b; about 1 inside the
//! water, 0 outside) along the gauge's vertical line first falls below one half, going up from
//! the water's underside (where φ first reaches one half, within a kernel's reach above the
//! floor or the solid under the line: wall models hold the first row of particles up to a
//! spacing or two off the wall). A droplet, or spray, above the water fills at most a fraction
//! of a kernel (a lone particle gives φ ≈ 0.15–0.3) and is not read as the level; going up from
//! the bottom, the first water met is the water measured. A layer too thin to fill half a kernel
//! (one or two rows of particles) reads as dry.
//!
//! The line is cut by solids: the gauge measures in one open stretch of it (`stretch_at`), the
//! lowest that rises above the still-water level, so a gauge over a submerged beach measures
//! from the beach and one under a deck measures up to the deck's underside. Where no water fills
//! half a kernel at the stretch's foot the gauge is dry and reads the foot's height (the ground).

use crate::math::Real;
use crate::scene::Scene;
use crate::solver::StepView;

/// Where a surface-height probe looks and how it measures.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceGauge {
    pub x: Real,
    pub y: Real,
    /// Initial particle spacing Δp [m]: the resolution the line is sampled at (Δp / 4).
    pub spacing: Real,
    /// Height of the tank floor [m]: what the level is measured from.
    pub floor: Real,
    /// The open stretch of the line it measures in [m, absolute z]: from the floor or the top
    /// of a solid to the bottom of the solid above or the tank's top.
    pub from: Real,
    pub to: Real,
}

/// Fluid fraction at which the free surface is read.
const SURFACE_FRACTION: Real = 0.5;

impl SurfaceGauge {
    /// The gauge at (x, y) of `scene`, in the stretch `stretch_at` picks (the whole line if
    /// solids cover it everywhere above the still-water level, which the frontend refuses).
    pub fn in_scene(scene: &Scene, x: Real, y: Real) -> SurfaceGauge {
        let tank = &scene.tank.shape;
        let (from, to) = stretch_at(scene, x, y).unwrap_or((tank.min.z, tank.max.z));
        SurfaceGauge { x, y, spacing: scene.solver.spacing, floor: tank.min.z, from, to }
    }

    /// The level [m] above the floor: the interpolated free surface, or the stretch's foot
    /// when dry.
    pub fn height(&self, view: &StepView) -> Real {
        let kernel = view.kernel;
        let reach = kernel.radius();
        // The fluid within the kernel's reach of the line, by height.
        let mut near: Vec<(Real, Real, Real)> = Vec::new(); // (z, horizontal d², volume)
        view.grid.for_each_in_column(view.positions, self.x, self.y, reach, |b, d2| {
            let z = view.positions[b].z as Real;
            if z > self.from - reach && z < self.to + reach {
                near.push((z, d2, view.particle_mass / view.densities[b] as Real));
            }
        });
        near.sort_by(|a, b| a.0.total_cmp(&b.0));
        let step = 0.25 * self.spacing;
        let mut first = 0; // the first particle of `near` within reach of the sample
        let mut fraction_at = |z: Real| {
            while first < near.len() && near[first].0 <= z - reach {
                first += 1;
            }
            near[first..]
                .iter()
                .take_while(|p| p.0 < z + reach)
                .map(|&(zb, d2, volume)| volume * kernel.w((d2 + (zb - z) * (zb - z)).sqrt()))
                .sum::<Real>()
        };
        // The water's underside first: the fluid fraction reaches one half within a kernel's
        // reach above the foot (a wall model may hold the first row of particles up to a spacing
        // or two off its surface, where a kernel cut by the wall holds less than half).
        let mut z = self.from;
        let bottom_limit = (self.from + reach + self.spacing).min(self.to);
        let mut phi = fraction_at(z);
        while phi < SURFACE_FRACTION {
            if z >= bottom_limit {
                return self.from - self.floor; // dry
            }
            z = (z + step).min(bottom_limit);
            phi = fraction_at(z);
        }
        // Then up through the water to where the fraction falls below one half again.
        let mut below = (z, phi);
        while z < self.to {
            z = (z + step).min(self.to);
            let phi = fraction_at(z);
            if phi < SURFACE_FRACTION {
                let s = (below.1 - SURFACE_FRACTION) / (below.1 - phi);
                return below.0 + s * (z - below.0) - self.floor;
            }
            below = (z, phi);
        }
        self.to - self.floor
    }

    /// The top of the highest fluid particle (its centre plus Δp / 2) within one spacing of the
    /// line, at any height, spray included: the gauge of sphwave before the interpolated one,
    /// kept where a test wants where the fluid's particles are rather than the water level.
    pub fn highest_particle(&self, view: &StepView) -> Real {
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

/// The still-water level: the highest top of the scene's water at t = 0.
pub fn still_water_level(scene: &Scene) -> Real {
    scene.water.iter().map(|w| w.region.max.z).fold(scene.tank.shape.min.z, Real::max)
}

/// The solids that cover the vertical line through (x, y), with the stretch (low, high) of z
/// each covers: the obstacles the line passes through (gates move, so a gate is not taken as
/// cutting the line).
pub fn solids_over(scene: &Scene, x: Real, y: Real) -> Vec<(usize, (Real, Real))> {
    scene.obstacles().filter_map(|(id, o)| o.vertical_span(x, y).map(|span| (id.0, span))).collect()
}

/// The open stretch (from, to) of the line through (x, y) a gauge measures in: the line from
/// the floor to the tank's top less the solids over it, and of its stretches the lowest whose
/// top rises above the still-water level; `None` when there is none.
pub fn stretch_at(scene: &Scene, x: Real, y: Real) -> Option<(Real, Real)> {
    let tank = &scene.tank.shape;
    let mut solids: Vec<(Real, Real)> = solids_over(scene, x, y).into_iter().map(|(_, span)| span).collect();
    solids.sort_by(|a, b| a.0.total_cmp(&b.0));
    let level = still_water_level(scene);
    let mut from = tank.min.z;
    for &(low, high) in &solids {
        if low > from && low > level {
            return Some((from, low));
        }
        from = from.max(high);
    }
    (tank.max.z > from).then_some((from, tank.max.z))
}
