//! The terms of one particle pair, the one place the seed's pair formulas are written: the
//! artificial viscosity Π_ab (eq. 6), the continuity term (eq. 3) and the momentum factor
//! (eq. 5). The fluid pass (`fluid_pairs.rs`, in `Stored`), the wall pass (`rates.rs`) and the
//! image passes (`images.rs`, in `Real`) all call these, generic over the precision, so a scheme
//! changes them here once; each call is inlined, so nothing inside a pair loop asks "which
//! precision" or "which option" at run time.

use std::ops::{Add, Div, Mul, Neg};

use super::physics::Physics;
use crate::math::Real;

/// The float types the pair terms are taken in.
pub trait PairScalar: Copy + Add<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self> {
    /// `x` rounded to this type.
    fn of(x: Real) -> Self;
}

impl PairScalar for f32 {
    fn of(x: Real) -> Self {
        x as f32
    }
}

impl PairScalar for f64 {
    fn of(x: Real) -> Self {
        x
    }
}

/// The constants of the pair terms in the precision of the pass that takes them.
#[derive(Debug, Clone, Copy)]
pub struct PairTerms<T> {
    /// The particle mass m.
    pub mass: T,
    /// ξ 2 μ: Π's coefficient (`Physics::viscous_coefficient`).
    pub viscous: T,
    /// η² = 0.01 h², which keeps Π finite as r → 0.
    pub eta2: T,
}

impl<T: PairScalar> PairTerms<T> {
    pub fn new(ph: &Physics) -> Self {
        PairTerms { mass: T::of(ph.mass), viscous: T::of(ph.viscous_coefficient), eta2: T::of(ph.eta2) }
    }

    /// Π_ab = −ξ 2μ (v_ab·r_ab) / (ρ_a ρ_b (r² + η²)): ≥ 0 for approaching particles
    /// (v·r < 0), so the term dissipates.
    #[inline(always)]
    pub fn viscosity(&self, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        -self.viscous * v_dot_r / (rho_a * rho_b * (r2 + self.eta2))
    }

    /// The continuity term m (v_a − v_b)·r_ab ∇W/r of a pair, the same for both particles.
    #[inline(always)]
    pub fn continuity(&self, v_dot_r: T, g: T) -> T {
        self.mass * v_dot_r * g
    }

    /// m · coefficient · ∇W/r, the coefficient P_a/ρ_a² + P_b/ρ_b² + Π_ab summed by the caller in
    /// its own order: times r_ab it is what particle a loses (−) and b gains (+).
    #[inline(always)]
    pub fn momentum(&self, coefficient: T, g: T) -> T {
        self.mass * coefficient * g
    }
}
