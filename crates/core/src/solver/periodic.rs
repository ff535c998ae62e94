//! A periodic x axis (`tank { periodic = x }`): the fluid that leaves through one x face comes
//! back through the other, and the fluid near one face sees the fluid near the other. Built on
//! the halo seam (`halo.rs`): at the predicted state of every step the own particles within the
//! kernel's reach of a face are copied, moved by ∓L, as halo particles (neighbours in the sums,
//! nothing else); after the step the own particles that crossed a face are moved back by ±L and
//! the copies dropped, so between steps (checkpoints, probes, the health census) the state holds
//! only its own particles, inside the tank. The walls along x run past both faces (their layers
//! `particles/wall_shells.rs` lays out), so no wall needs an image.

use super::halo::Halo;
use super::state::FluidState;
use crate::math::{Real, Stored};
use crate::scene::Scene;

/// The tank's x extent when its x axis is periodic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PeriodicAxis {
    min: Real,
    max: Real,
}

impl PeriodicAxis {
    pub(super) fn of(scene: &Scene) -> Option<Self> {
        let shape = scene.tank.shape;
        scene.tank.periodic_x.then_some(PeriodicAxis { min: shape.min.x, max: shape.max.x })
    }

    fn length(&self) -> Real {
        self.max - self.min
    }

    /// Copies of the own particles whose predicted position lies within `reach` of a face,
    /// moved by the period towards the other side.
    pub(super) fn images(&self, fluid: &FluidState, reach: Real) -> Halo {
        let mut halo = Halo::default();
        let length = self.length();
        for a in (0..fluid.len()).filter(|&a| fluid.owns(a)) {
            let x = fluid.pos_pred[a].x as Real;
            let shift = if x < self.min + reach {
                length
            } else if x > self.max - reach {
                -length
            } else {
                continue;
            };
            let mut at = fluid.pos_pred[a];
            at.x = (x + shift) as Stored;
            halo.id.push(fluid.id[a]);
            halo.pos.push(at);
            halo.vel.push(fluid.vel_pred[a]);
            halo.rho.push(fluid.rho_pred[a]);
        }
        halo
    }

    /// Put every own particle that ended the step past a face back inside, by one period.
    pub(super) fn wrap(&self, fluid: &mut FluidState) -> usize {
        let length = self.length();
        let mut moved = 0;
        for x in fluid.pos.iter_mut().map(|p| &mut p.x) {
            if *x < self.min {
                *x += length;
                moved += 1;
            } else if *x >= self.max {
                *x -= length;
                moved += 1;
            }
        }
        moved
    }
}
