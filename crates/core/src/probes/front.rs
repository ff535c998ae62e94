//! Surge-front position: how far along +x the fluid has run, the quantity the classic dam-break
//! experiments (Martin & Moyce 1952, Koshizuka & Oka 1996) plot against time.
//!
//! The front is the largest x of a fluid particle plus Δp/2 (a particle stands for a cell of
//! side Δp), among particles that have another fluid particle within 1.5 Δp: a lone droplet
//! thrown ahead is spray, not the front. Particles are visited from the foremost back; only the
//! 64 foremost are put in order unless all of them are spray, so a sample costs a pass over the
//! positions and a few neighbour queries.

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
        let foremost_first = |a: &(Real, usize), b: &(Real, usize)| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1));
        // The front is almost always among the few foremost particles: order only those, and the
        // rest only when every one of them is spray.
        let head = LOOKED_AT_FIRST.min(order.len());
        if head < order.len() {
            order.select_nth_unstable_by(head, foremost_first);
        }
        order[..head].sort_unstable_by(foremost_first);
        if let Some(x) = self.first_with_neighbour(view, &order[..head]) {
            return x;
        }
        order[head..].sort_unstable_by(foremost_first);
        self.first_with_neighbour(view, &order[head..]).unwrap_or(Real::NAN)
    }

    /// The front of the first of `candidates` (foremost first) that has a neighbour.
    fn first_with_neighbour(&self, view: &StepView, candidates: &[(Real, usize)]) -> Option<Real> {
        let reach = 1.5 * self.spacing;
        candidates.iter().find_map(|&(x, i)| {
            let at = widen(&view.positions[i]);
            let mut has_neighbour = false;
            view.grid.for_each_within(view.positions, &at, reach, |j, _| has_neighbour |= j != i);
            has_neighbour.then_some(x + 0.5 * self.spacing)
        })
    }
}

/// Candidates ordered before the rest: more than the spray ahead of a front usually holds.
const LOOKED_AT_FIRST: usize = 64;
