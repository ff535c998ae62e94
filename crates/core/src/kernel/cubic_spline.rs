//! The cubic spline of Monaghan & Lattanzio (1985), radius 2h, as used by the seed paper.
//!
//! W(q) = σ / h^d · { 1 - 3/2 q² + 3/4 q³ (0 ≤ q < 1); 1/4 (2 - q)³ (1 ≤ q < 2); 0 }, q = r / h,
//! with σ = 1/π in 3D and 10/(7π) in 2D, so that ∫ W dV = 1.

use crate::math::Real;

/// The cubic spline for one smoothing length, with its constants folded in once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicSpline {
    h: Real,
    inv_h: Real,
    /// σ / h^d.
    norm: Real,
}

impl CubicSpline {
    /// The kernel in `dimension` (2 or 3) dimensions for smoothing length `h`.
    pub fn new(h: Real, dimension: u32) -> Self {
        let sigma = if dimension == 2 { 10.0 / (7.0 * std::f64::consts::PI) } else { 1.0 / std::f64::consts::PI };
        CubicSpline { h, inv_h: 1.0 / h, norm: sigma / h.powi(dimension as i32) }
    }

    pub fn h(&self) -> Real {
        self.h
    }

    /// Support radius 2h: W and its gradient vanish beyond it.
    pub fn radius(&self) -> Real {
        2.0 * self.h
    }

    /// W(r).
    #[inline(always)]
    pub fn w(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            self.norm * 0.25 * t * t * t
        } else {
            0.0
        }
    }

    /// dW/dr divided by r, so that ∇_a W_ab = r_ab · `grad_over_r(|r_ab|)`. Finite at r = 0.
    #[inline(always)]
    pub fn grad_over_r(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        let scale = self.norm * self.inv_h * self.inv_h;
        if q < 1.0 {
            // dW/dq / q = -3 + 9/4 q.
            scale * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            scale * (-0.75 * t * t / q)
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_is_continuous_at_q_equal_one_and_vanishes_at_two() {
        let k = CubicSpline::new(0.5, 3);
        let (below, above) = (k.w(0.5 - 1e-12), k.w(0.5 + 1e-12));
        assert!((below - above).abs() < 1e-9);
        assert_eq!(k.w(1.0), 0.0);
        assert!(k.grad_over_r(0.999_999_999).abs() < 1e-6);
    }
}
