//! Surge-front position: how far along +x the fluid has run, the quantity the classic dam-break
//! experiments (Martin & Moyce 1952, Koshizuka & Oka 1996) plot against time.
//!
//! The front is the largest x of a fluid particle plus Δp/2 (a particle stands for a cell of
//! side Δp), among particles that have another fluid particle within 1.5 Δp: a lone droplet
//! thrown ahead is spray, not the front. Particles are visited from the foremost back, so a
//! sample costs one pass over the positions and a few neighbour queries.

use crate::math::{widen, Real};
use crate::solver::StepView;

/// Where a front probe measures from.
#[derive(Debug, Clone, Copy)]
pub struct FrontGauge {
    /// Initial particle spacing Δp [m].
    pub spacing: Real,
}

impl FrontGauge {
    /// The x of the front [m]; NaN when no particle has a neighbour.
    pub fn position(&self, view: &StepView) -> Real {
        let mut order: Vec<(Real, usize)> = view.positions.iter().enumerate().map(|(i, p)| (p.x as Real, i)).collect();
        order.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        let reach = 1.5 * self.spacing;
        for &(x, i) in &order {
            let at = widen(&view.positions[i]);
            let mut has_neighbour = false;
            view.grid.for_each_within(view.positions, &at, reach, |j, _| has_neighbour |= j != i);
            if has_neighbour {
                return x + 0.5 * self.spacing;
            }
        }
        Real::NAN
    }
}
