//! The terms of one particle pair, the one place the pair formulas are written: the seed's
//! continuity term (eq. 3) and momentum factor (eq. 5), the laminar viscous term
//! (`LaminarTerm`: the seed's Π_ab of eq. 6, or Morris et al.'s form), and the density diffusion
//! of δ-SPH (`DiffusionTerm`: none, Molteni–Colagrossi, Fourtakas). The fluid pass (`fluid_pairs.rs`, in `Stored`), the wall pass (`rates.rs`) and the
//! image passes (`images.rs`, in `Real`) all call these, generic over the precision, so a scheme
//! changes them here once; each call is inlined, so nothing inside a pair loop asks "which
//! precision" or "which option" at run time.

use std::ops::{Add, Div, Mul, Neg, Sub};

use nalgebra::{Scalar, Vector3};

use super::physics::Physics;
use crate::math::Real;
use crate::scene::{DensityDiffusion, ViscousTerm};

/// The float types the pair terms are taken in.
pub trait PairScalar:
    Scalar
    + Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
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

/// The laminar viscous term of one pair, in the scene's form (`ViscousTerm`), compiled into the
/// pair loop per form.
pub trait LaminarTerm<T>: Copy + Send + Sync {
    /// Its part along r_ab, a Π_ab added to the pressure terms (0 for a form along v_ab).
    fn along_r(&self, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T;

    /// Its part along v_ab = v_a − v_b: what particle a loses (b gains it); `None` for a form
    /// along r_ab alone, so the seed's loop is left as it was. `g` = ∇W/r of the pair.
    fn along_v(&self, vab: &Vector3<T>, rho_a: T, rho_b: T, r2: T, g: T) -> Option<Vector3<T>>;
}

/// The seed's eq. (6): Π_ab = −ξ 2μ (v_ab·r_ab) / (ρ_a ρ_b (r² + η²)).
#[derive(Debug, Clone, Copy)]
pub struct ClearyViscosity<T>(PairTerms<T>);

impl<T: PairScalar> ClearyViscosity<T> {
    pub fn new(ph: &Physics) -> Self {
        ClearyViscosity(PairTerms::new(ph))
    }
}

impl<T: PairScalar + Send + Sync> LaminarTerm<T> for ClearyViscosity<T> {
    #[inline(always)]
    fn along_r(&self, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        self.0.viscosity(v_dot_r, rho_a, rho_b, r2)
    }

    #[inline(always)]
    fn along_v(&self, _: &Vector3<T>, _: T, _: T, _: T, _: T) -> Option<Vector3<T>> {
        None
    }
}

/// Morris et al. (1997): dv_a/dt gains Σ_b m (μ_a + μ_b)/(ρ_a ρ_b) (r_ab·∇W)/(r² + η²) v_ab,
/// the SPH Laplacian of the velocity (a finite-difference second derivative along r_ab, summed
/// over the support). r_ab·∇W = r² ∇W/r < 0: a particle faster than its neighbour slows down.
/// The pair's forces are equal and opposite (momentum is kept) but not central (angular
/// momentum is not, to the order of the term).
#[derive(Debug, Clone, Copy)]
pub struct MorrisViscosity<T> {
    /// m (μ_a + μ_b) = 2 m μ.
    coefficient: T,
    eta2: T,
}

impl<T: PairScalar> MorrisViscosity<T> {
    pub fn new(ph: &Physics) -> Self {
        MorrisViscosity { coefficient: T::of(ph.mass * ph.viscous_coefficient), eta2: T::of(ph.eta2) }
    }
}

impl<T: PairScalar + Send + Sync> LaminarTerm<T> for MorrisViscosity<T> {
    #[inline(always)]
    fn along_r(&self, _: T, _: T, _: T, _: T) -> T {
        T::of(0.0)
    }

    #[inline(always)]
    fn along_v(&self, vab: &Vector3<T>, rho_a: T, rho_b: T, r2: T, g: T) -> Option<Vector3<T>> {
        let k = -self.coefficient * r2 * g / (rho_a * rho_b * (r2 + self.eta2));
        Some(Vector3::new(vab[0] * k, vab[1] * k, vab[2] * k))
    }
}

/// The scene's laminar form chosen per pair, for the passes where a branch per pair costs
/// nothing that matters (the wall pass, the images).
#[derive(Debug, Clone, Copy)]
pub enum SceneLaminar<T> {
    Cleary(ClearyViscosity<T>),
    Morris(MorrisViscosity<T>),
}

impl<T: PairScalar> SceneLaminar<T> {
    pub fn new(ph: &Physics) -> Self {
        match ph.viscous_term {
            ViscousTerm::Cleary => SceneLaminar::Cleary(ClearyViscosity::new(ph)),
            ViscousTerm::Morris => SceneLaminar::Morris(MorrisViscosity::new(ph)),
        }
    }
}

impl<T> SceneLaminar<T> {
    /// Whether the term acts along v_ab (Morris's), whose wall pairs take a no-slip factor.
    pub fn is_along_v(&self) -> bool {
        matches!(self, SceneLaminar::Morris(_))
    }
}

impl<T: PairScalar + Send + Sync> LaminarTerm<T> for SceneLaminar<T> {
    #[inline(always)]
    fn along_r(&self, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        match self {
            SceneLaminar::Cleary(c) => c.along_r(v_dot_r, rho_a, rho_b, r2),
            SceneLaminar::Morris(m) => m.along_r(v_dot_r, rho_a, rho_b, r2),
        }
    }

    #[inline(always)]
    fn along_v(&self, vab: &Vector3<T>, rho_a: T, rho_b: T, r2: T, g: T) -> Option<Vector3<T>> {
        match self {
            SceneLaminar::Cleary(c) => c.along_v(vab, rho_a, rho_b, r2, g),
            SceneLaminar::Morris(m) => m.along_v(vab, rho_a, rho_b, r2, g),
        }
    }
}

/// The density diffusion of one pair, added to the continuity sums of both particles: the SPH
/// form of δ h c0 ∇²ρ, 2 δ h c0 Σ_b ψ_ab (∇W/r) m/ρ_b with ψ_ab = ρ_a − ρ_b (Molteni &
/// Colagrossi 2009), or less its hydrostatic part (Fourtakas et al. 2019). ∇W/r < 0, so a
/// particle less dense than its neighbours gains density. For a pair ψ_ba = −ψ_ab, and the two
/// terms weighted by the volumes m/ρ cancel: the diffusion moves density, it creates no volume.
/// Implemented per model so the pair loop is compiled once per model and asks nothing per pair.
pub trait DiffusionTerm<T>: Copy + Send + Sync {
    /// Add the pair's diffusion to dρ_a/dt (`d_a`) and dρ_b/dt (`d_b`); `rab` = r_a − r_b and
    /// `g` = ∇W/r of the pair.
    fn add(&self, rho_a: T, rho_b: T, rab: &Vector3<T>, g: T, d_a: &mut T, d_b: &mut T);

    /// The pair's Π with the scheme's artificial viscosity added to the laminar `pi`: δ-SPH
    /// damps the velocity beside the density (Marrone et al. 2011), so the term is carried by
    /// the diffusion models; without diffusion (the seed's scheme) `pi` is returned untouched.
    #[inline(always)]
    fn viscosity(&self, pi: T, _v_dot_r: T, _rho_a: T, _rho_b: T, _r2: T) -> T {
        pi
    }
}

/// Monaghan's artificial viscosity, Π_ab = −α c0 h (v_ab·r_ab) / (ρ̄_ab (r² + η²)) for
/// approaching particles (v_ab·r_ab < 0), 0 for receding ones; ρ̄_ab = (ρ_a + ρ_b) / 2.
#[derive(Debug, Clone, Copy)]
pub struct ArtificialViscosity<T> {
    /// 2 α c0 h (the 2 of 1/ρ̄ = 2/(ρ_a + ρ_b)); 0 turns the term off.
    coefficient: T,
    /// η² = 0.01 h².
    eta2: T,
}

impl<T: PairScalar> ArtificialViscosity<T> {
    pub fn new(ph: &Physics) -> Self {
        ArtificialViscosity { coefficient: T::of(2.0 * ph.artificial_viscosity), eta2: T::of(ph.eta2) }
    }

    /// The term of the pairs of fluid and one body's wall particles, with that body's α c0 h.
    pub fn for_walls(alpha_c0_h: Real, ph: &Physics) -> Self {
        ArtificialViscosity { coefficient: T::of(2.0 * alpha_c0_h), eta2: T::of(ph.eta2) }
    }

    /// `pi` plus the pair's artificial viscosity.
    #[inline(always)]
    pub fn add(&self, pi: T, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        let zero = T::of(0.0);
        if self.coefficient > zero && v_dot_r < zero {
            pi - self.coefficient * v_dot_r / ((rho_a + rho_b) * (r2 + self.eta2))
        } else {
            pi
        }
    }
}

/// The seed's continuity equation: nothing added.
#[derive(Debug, Clone, Copy)]
pub struct NoDiffusion;

impl<T> DiffusionTerm<T> for NoDiffusion {
    #[inline(always)]
    fn add(&self, _: T, _: T, _: &Vector3<T>, _: T, _: &mut T, _: &mut T) {}
}

/// Molteni & Colagrossi (2009): ψ_ab = ρ_a − ρ_b.
#[derive(Debug, Clone, Copy)]
pub struct MolteniDiffusion<T> {
    /// 2 δ h c0 m.
    coefficient: T,
    artificial: ArtificialViscosity<T>,
}

/// Fourtakas et al. (2019): ψ_ab = (ρ_a − ρ_b) − (ρ^H_a − ρ^H_b), the hydrostatic density
/// difference of the pair taken to first order, ρ0 g·r_ab / c0² (p_a − p_b = ρ0 g·r_ab at rest,
/// dρ/dp = 1/c0²): whatever the equation of state, the same to O(|r_ab|²) as their Tait form,
/// and zero for water at rest, which the Molteni form pushes off rest.
#[derive(Debug, Clone, Copy)]
pub struct FourtakasDiffusion<T> {
    /// 2 δ h c0 m.
    coefficient: T,
    /// ρ0 g / c0².
    hydrostatic: [T; 3],
    artificial: ArtificialViscosity<T>,
}

/// 2 δ h c0 m, the diffusion's coefficient for volumes m/ρ_b.
fn diffusion_coefficient(ph: &Physics, delta: Real) -> Real {
    2.0 * delta * ph.kernel.h() * ph.sound_speed * ph.mass
}

impl<T: PairScalar> MolteniDiffusion<T> {
    pub fn new(ph: &Physics, delta: Real) -> Self {
        MolteniDiffusion {
            coefficient: T::of(diffusion_coefficient(ph, delta)),
            artificial: ArtificialViscosity::new(ph),
        }
    }
}

impl<T: PairScalar> FourtakasDiffusion<T> {
    pub fn new(ph: &Physics, delta: Real) -> Self {
        let k = ph.rho0 / (ph.sound_speed * ph.sound_speed);
        let g = ph.gravity;
        FourtakasDiffusion {
            coefficient: T::of(diffusion_coefficient(ph, delta)),
            hydrostatic: [T::of(k * g.x), T::of(k * g.y), T::of(k * g.z)],
            artificial: ArtificialViscosity::new(ph),
        }
    }
}

/// ψ_ab's share of both continuity sums.
#[inline(always)]
fn add_psi<T: PairScalar>(coefficient: T, psi: T, rho_a: T, rho_b: T, g: T, d_a: &mut T, d_b: &mut T) {
    let c = coefficient * psi * g;
    *d_a = *d_a + c / rho_b;
    *d_b = *d_b - c / rho_a;
}

impl<T: PairScalar + Send + Sync> DiffusionTerm<T> for MolteniDiffusion<T> {
    #[inline(always)]
    fn add(&self, rho_a: T, rho_b: T, _: &Vector3<T>, g: T, d_a: &mut T, d_b: &mut T) {
        add_psi(self.coefficient, rho_a - rho_b, rho_a, rho_b, g, d_a, d_b);
    }

    #[inline(always)]
    fn viscosity(&self, pi: T, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        self.artificial.add(pi, v_dot_r, rho_a, rho_b, r2)
    }
}

impl<T: PairScalar + Send + Sync> DiffusionTerm<T> for FourtakasDiffusion<T> {
    #[inline(always)]
    fn add(&self, rho_a: T, rho_b: T, rab: &Vector3<T>, g: T, d_a: &mut T, d_b: &mut T) {
        let k = &self.hydrostatic;
        let hydrostatic = k[0] * rab[0] + k[1] * rab[1] + k[2] * rab[2];
        add_psi(self.coefficient, (rho_a - rho_b) - hydrostatic, rho_a, rho_b, g, d_a, d_b);
    }

    #[inline(always)]
    fn viscosity(&self, pi: T, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        self.artificial.add(pi, v_dot_r, rho_a, rho_b, r2)
    }
}

/// Run `body` with the scene's diffusion model and laminar form as types: the one branch on
/// each, taken once per pass.
pub fn with_pair_models<T: PairScalar + Send + Sync, R>(ph: &Physics, body: impl PairModelVisitor<T, R>) -> R {
    match ph.viscous_term {
        ViscousTerm::Cleary => with_diffusion(ph, ClearyViscosity::<T>::new(ph), body),
        ViscousTerm::Morris => with_diffusion(ph, MorrisViscosity::<T>::new(ph), body),
    }
}

fn with_diffusion<T: PairScalar + Send + Sync, L: LaminarTerm<T>, R>(
    ph: &Physics,
    laminar: L,
    body: impl PairModelVisitor<T, R>,
) -> R {
    match ph.diffusion {
        DensityDiffusion::None => body.visit(NoDiffusion, laminar),
        DensityDiffusion::Molteni { delta } => body.visit(MolteniDiffusion::<T>::new(ph, delta), laminar),
        DensityDiffusion::Fourtakas { delta } => body.visit(FourtakasDiffusion::<T>::new(ph, delta), laminar),
    }
}

/// A pass generic over the diffusion model and the laminar form (closures cannot be generic,
/// so a trait).
pub trait PairModelVisitor<T, R> {
    fn visit<D: DiffusionTerm<T>, L: LaminarTerm<T>>(self, diffusion: D, laminar: L) -> R;
}

/// The scene's diffusion model chosen per call, for passes where a branch per pair costs
/// nothing that matters (the images near a symmetry plane).
#[derive(Debug, Clone, Copy)]
pub enum SceneDiffusion<T> {
    None,
    Molteni(MolteniDiffusion<T>),
    Fourtakas(FourtakasDiffusion<T>),
}

impl<T: PairScalar> SceneDiffusion<T> {
    pub fn new(ph: &Physics) -> Self {
        match ph.diffusion {
            DensityDiffusion::None => SceneDiffusion::None,
            DensityDiffusion::Molteni { delta } => SceneDiffusion::Molteni(MolteniDiffusion::new(ph, delta)),
            DensityDiffusion::Fourtakas { delta } => SceneDiffusion::Fourtakas(FourtakasDiffusion::new(ph, delta)),
        }
    }
}

impl<T: PairScalar + Send + Sync> DiffusionTerm<T> for SceneDiffusion<T> {
    #[inline(always)]
    fn add(&self, rho_a: T, rho_b: T, rab: &Vector3<T>, g: T, d_a: &mut T, d_b: &mut T) {
        match self {
            SceneDiffusion::None => {}
            SceneDiffusion::Molteni(m) => m.add(rho_a, rho_b, rab, g, d_a, d_b),
            SceneDiffusion::Fourtakas(f) => f.add(rho_a, rho_b, rab, g, d_a, d_b),
        }
    }

    #[inline(always)]
    fn viscosity(&self, pi: T, v_dot_r: T, rho_a: T, rho_b: T, r2: T) -> T {
        match self {
            SceneDiffusion::None => pi,
            SceneDiffusion::Molteni(m) => m.viscosity(pi, v_dot_r, rho_a, rho_b, r2),
            SceneDiffusion::Fourtakas(f) => f.viscosity(pi, v_dot_r, rho_a, rho_b, r2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alpha(coefficient: f64) -> ArtificialViscosity<f64> {
        ArtificialViscosity { coefficient, eta2: 1e-6 }
    }

    #[test]
    fn artificial_viscosity_damps_approaching_pairs_only() {
        // 2 α c h with α c h = 0.01 × 20 m/s × 0.02 m; v·r = −1e-3 m²/s at r² = 1e-4 m², ρ = 1000 kg/m³.
        let a = alpha(2.0 * 0.01 * 20.0 * 0.02);
        let pi = a.add(0.0, -1e-3, 1000.0, 1000.0, 1e-4);
        let expected = 0.004 * 1e-3 / (1000.0 * (1e-4 + 1e-6));
        assert!((pi - expected).abs() < 1e-15 * expected.abs().max(1.0) && pi > 0.0, "{pi} against {expected}");
        // Receding pairs and a zero coefficient leave the laminar Π exactly as it was.
        for (coefficient, v_dot_r) in [(0.008, 1e-3), (0.008, 0.0), (0.0, -1e-3)] {
            let laminar = -0.0_f64;
            let out = alpha(coefficient).add(laminar, v_dot_r, 1000.0, 1000.0, 1e-4);
            assert_eq!(out.to_bits(), laminar.to_bits(), "α c h = {coefficient}, v·r = {v_dot_r}");
        }
        // The mean density ρ̄ = (ρ_a + ρ_b)/2 divides it: symmetric in a and b.
        let ab = a.add(0.0, -1e-3, 990.0, 1010.0, 1e-4);
        let ba = a.add(0.0, -1e-3, 1010.0, 990.0, 1e-4);
        assert_eq!(ab, ba);
        assert!((ab - expected).abs() < 1e-12 * expected, "{ab}");
    }

    #[test]
    fn without_diffusion_the_laminar_term_is_returned_untouched() {
        let pi = 1.25e-3_f64;
        assert_eq!(NoDiffusion.viscosity(pi, -1.0, 1000.0, 1000.0, 1e-4).to_bits(), pi.to_bits());
    }
}
