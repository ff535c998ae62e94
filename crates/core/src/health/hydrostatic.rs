//! The density a particle has at rest at its depth, ρ_h = ρ0 (1 + g d / c²), which the monitor
//! measures the density error against: still water is compressed by its own weight (0.5 % at
//! the bottom of the seed's 0.3 m column at c = 10 √(2 g H)), so |ρ/ρ0 − 1| would put every deep
//! particle at rest near the 1 % warning by design. The depth d is taken below the free surface
//! of the particle's column: the highest fluid particle in a square of side 2h around it, each
//! step. Spray over a column would make it look deeper, so d is capped at the deepest water of
//! the initial state. First order in g d / c², the same for every equation of state with sound
//! speed c at ρ0.

use rayon::prelude::*;

use crate::math::{Real, Vec3};
use crate::scene::Scene;

/// Particles per chunk of the parallel pass.
const CHUNK: usize = 4096;

/// The columns the free surface is read in, and what turns a depth into a density.
#[derive(Debug, Clone)]
pub struct WaterColumns {
    min: (Real, Real),
    /// 1 / the columns' width [1/m].
    per_width: Real,
    counts: (usize, usize),
    /// g / c² [1/m]; 0 when gravity does not point down (no hydrostatic part then).
    g_over_c2: Real,
    /// The deepest water of the initial state [m].
    deepest: Real,
}

impl WaterColumns {
    pub fn new(scene: &Scene) -> Self {
        let tank = &scene.tank.shape;
        let width = 2.0 * scene.solver.smoothing_length;
        let count = |lo: Real, hi: Real| (((hi - lo) / width).ceil() as usize).max(1);
        let g = scene.solver.gravity;
        // Down along z only: every scene so far has gravity there; any other makes no column.
        let down = g.z < 0.0 && g.x.abs() + g.y.abs() <= 1e-9 * g.norm();
        let floor = tank.min.z;
        WaterColumns {
            min: (tank.min.x, tank.min.y),
            per_width: 1.0 / width,
            counts: (count(tank.min.x, tank.max.x), count(tank.min.y, tank.max.y)),
            g_over_c2: if down { -g.z / (scene.fluid.sound_speed * scene.fluid.sound_speed) } else { 0.0 },
            deepest: scene.water.iter().map(|w| w.region.max.z - floor).fold(0.0, Real::max),
        }
    }

    fn column(&self, p: &Vec3) -> usize {
        let index = |x: Real, lo: Real, n: usize| (((x - lo) * self.per_width).max(0.0) as usize).min(n - 1);
        index(p.x, self.min.0, self.counts.0) * self.counts.1 + index(p.y, self.min.1, self.counts.1)
    }

    /// The height of the highest fluid particle in each column (−∞ in an empty one); empty when
    /// gravity does not point down. A maximum, so the same on any number of threads.
    pub fn surface(&self, pos: &[Vec3]) -> Vec<Real> {
        if self.g_over_c2 == 0.0 {
            return Vec::new();
        }
        let n = self.counts.0 * self.counts.1;
        pos.par_chunks(CHUNK)
            .fold(
                || vec![Real::NEG_INFINITY; n],
                |mut top, chunk| {
                    for p in chunk.iter().filter(|p| p.iter().all(|x| x.is_finite())) {
                        let c = self.column(p);
                        top[c] = top[c].max(p.z);
                    }
                    top
                },
            )
            .reduce(
                || vec![Real::NEG_INFINITY; n],
                |mut a, b| {
                    a.iter_mut().zip(b).for_each(|(x, y)| *x = x.max(y));
                    a
                },
            )
    }

    /// The largest ρ_h / ρ0 any particle can have: at the deepest water's depth.
    pub fn largest_factor(&self) -> Real {
        1.0 + self.g_over_c2 * self.deepest
    }

    /// ρ_h / ρ0 at `p`, given the columns' `surface` (as [`surface`](Self::surface) made it,
    /// not empty).
    #[inline]
    pub fn rest_density_factor(&self, surface: &[Real], p: &Vec3) -> Real {
        let depth = (surface[self.column(p)] - p.z).clamp(0.0, self.deepest);
        1.0 + self.g_over_c2 * depth
    }
}
