//! A damping zone (`damping NAME { from  to  time }`): passive absorption at a flume's end.

use crate::math::Real;

/// A stretch of x where the fluid's velocity is relaxed towards rest, to absorb the waves that
/// reach the end of a flume (passive absorption, as Altomare et al. 2017 describe DualSPHysics's):
/// each step v ← v (1 − dt s² / time), s the share of the way from `from` to `to` (0 at `from`,
/// 1 at `to` and beyond), so the damping grows smoothly from nothing and a wave is not reflected
/// by the zone's start.
#[derive(Debug, Clone, PartialEq)]
pub struct DampingZone {
    pub name: String,
    /// Where the damping starts and where it is strongest [m, along x]; `to` may lie below `from`.
    pub from: Real,
    pub to: Real,
    /// The relaxation time at full strength [s].
    pub time: Real,
}

impl DampingZone {
    /// The factor a velocity is multiplied by over a step `dt` at `x`.
    pub fn factor(&self, x: Real, dt: Real) -> Real {
        let s = ((x - self.from) / (self.to - self.from)).clamp(0.0, 1.0);
        (1.0 - dt * s * s / self.time).max(0.0)
    }
}
