//! The Wendland C2 kernel (Wendland 1995), radius 2h, the kernel most modern WCSPH codes use:
//! smoother than the cubic spline, and free of the pairing instability at large neighbour counts.
//!
//! W(q) = α_d (1 − q/2)⁴ (2q + 1) for 0 ≤ q < 2, 0 beyond, q = r / h, with α = 21/(16π h³) in 3D
//! and 7/(4π h²) in 2D, so that ∫ W dV = 1. dW/dr / r = −5 α (1 − q/2)³ / h², finite at r = 0.

use crate::math::Real;

/// The Wendland C2 kernel for one smoothing length, with its constants folded in once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WendlandC2 {
    h: Real,
    inv_h: Real,
    /// α_d.
    norm: Real,
}

impl WendlandC2 {
    /// The kernel in `dimension` (2 or 3) dimensions for smoothing length `h`.
    pub fn new(h: Real, dimension: u32) -> Self {
        let pi = std::f64::consts::PI;
        let norm = if dimension == 2 { 7.0 / (4.0 * pi * h * h) } else { 21.0 / (16.0 * pi * h * h * h) };
        WendlandC2 { h, inv_h: 1.0 / h, norm }
    }

    pub fn h(&self) -> Real {
        self.h
    }

    /// Support radius 2h.
    pub fn radius(&self) -> Real {
        2.0 * self.h
    }

    /// W(r).
    #[inline(always)]
    pub fn w(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            self.norm * t * t * t * t * (2.0 * q + 1.0)
        } else {
            0.0
        }
    }

    /// dW/dr divided by r, so that ∇_a W_ab = r_ab · `grad_over_r(|r_ab|)`.
    #[inline(always)]
    pub fn grad_over_r(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            -5.0 * self.norm * self.inv_h * self.inv_h * t * t * t
        } else {
            0.0
        }
    }
}
