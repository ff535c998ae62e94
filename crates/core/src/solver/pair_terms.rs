//! The terms of one particle pair, the one place the pair formulas are written: the seed's
//! artificial viscosity Π_ab (eq. 6), continuity term (eq. 3) and momentum factor (eq. 5), and
//! the density diffusion of δ-SPH (`DiffusionTerm`: none, Molteni–Colagrossi, Fourtakas). The fluid pass (`fluid_pairs.rs`, in `Stored`), the wall pass (`rates.rs`) and the
//! image passes (`images.rs`, in `Real`) all call these, generic over the precision, so a scheme
//! changes them here once; each call is inlined, so nothing inside a pair loop asks "which
//! precision" or "which option" at run time.

use std::ops::{Add, Div, Mul, Neg, Sub};

use nalgebra::{Scalar, Vector3};

use super::physics::Physics;
use crate::math::Real;
use crate::scene::DensityDiffusion;

/// The float types the pair terms are taken in.
pub trait PairScalar:
    Scalar + Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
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
}

/// 2 δ h c0 m, the diffusion's coefficient for volumes m/ρ_b.
fn diffusion_coefficient(ph: &Physics, delta: Real) -> Real {
    2.0 * delta * ph.kernel.h() * ph.sound_speed * ph.mass
}

impl<T: PairScalar> MolteniDiffusion<T> {
    pub fn new(ph: &Physics, delta: Real) -> Self {
        MolteniDiffusion { coefficient: T::of(diffusion_coefficient(ph, delta)) }
    }
}

impl<T: PairScalar> FourtakasDiffusion<T> {
    pub fn new(ph: &Physics, delta: Real) -> Self {
        let k = ph.rho0 / (ph.sound_speed * ph.sound_speed);
        let g = ph.gravity;
        FourtakasDiffusion {
            coefficient: T::of(diffusion_coefficient(ph, delta)),
            hydrostatic: [T::of(k * g.x), T::of(k * g.y), T::of(k * g.z)],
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
}

impl<T: PairScalar + Send + Sync> DiffusionTerm<T> for FourtakasDiffusion<T> {
    #[inline(always)]
    fn add(&self, rho_a: T, rho_b: T, rab: &Vector3<T>, g: T, d_a: &mut T, d_b: &mut T) {
        let k = &self.hydrostatic;
        let hydrostatic = k[0] * rab[0] + k[1] * rab[1] + k[2] * rab[2];
        add_psi(self.coefficient, (rho_a - rho_b) - hydrostatic, rho_a, rho_b, g, d_a, d_b);
    }
}

/// Run `body` with the scene's diffusion model as a type: the one branch on the model, taken
/// once per pass.
pub fn with_diffusion<T: PairScalar + Send + Sync, R>(ph: &Physics, body: impl DiffusionVisitor<T, R>) -> R {
    match ph.diffusion {
        DensityDiffusion::None => body.visit(NoDiffusion),
        DensityDiffusion::Molteni { delta } => body.visit(MolteniDiffusion::<T>::new(ph, delta)),
        DensityDiffusion::Fourtakas { delta } => body.visit(FourtakasDiffusion::<T>::new(ph, delta)),
    }
}

/// A pass generic over the diffusion model (closures cannot be generic, so a trait).
pub trait DiffusionVisitor<T, R> {
    fn visit<D: DiffusionTerm<T>>(self, diffusion: D) -> R;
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
}
