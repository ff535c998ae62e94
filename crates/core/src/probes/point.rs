//! Fluid quantities at a fixed point by SPH interpolation normalised by the kernel sum
//! (Shepard): A(r) = Σ_b V_b A_b W(|r − r_b|) / Σ_b V_b W(|r − r_b|), V_b = m_b / ρ_b, over the
//! fluid particles within the kernel radius (the seed's eq. 1, divided by the interpolated 1).
//! The normalisation keeps a point near the free surface from reading low just because its
//! kernel is only partly filled.

use nalgebra::{Matrix4, Vector4};

use crate::math::{widen, Real, Vec3};
use crate::solver::StepView;

/// What the fluid looks like at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointSample {
    /// Shepard-interpolated velocity [m/s]; zero when the point is dry.
    pub velocity: Vec3,
    /// Shepard-interpolated pressure [Pa]; zero when the point is dry.
    pub pressure: Real,
    /// Σ_b V_b W: about 1 with the kernel full of fluid, below near the surface, 0 when no fluid
    /// particle is within reach (dry). Written next to the values so a reader can tell.
    pub kernel_sum: Real,
}

/// Interpolate velocity and pressure at `point`.
pub fn shepard_at(view: &StepView, point: &Vec3) -> PointSample {
    let kernel = view.kernel;
    let (mut u, mut p, mut sum): (Vec3, Real, Real) = (Vec3::zeros(), 0.0, 0.0);
    // A scene without pressure output stores no pressures (`Scene::reads_fluid_pressure`): the
    // pressure then reads 0 and only the velocity means anything.
    let pressures = view.pressures;
    view.grid.for_each_within(view.positions, point, kernel.radius(), |b, r2| {
        let vw = view.particle_mass / view.densities[b] as Real * kernel.w(r2.sqrt());
        u += widen(&view.velocities[b]) * vw;
        p += pressures.get(b).map_or(0.0, |&x| x as Real) * vw;
        sum += vw;
    });
    if sum > 0.0 {
        PointSample { velocity: u / sum, pressure: p / sum, kernel_sum: sum }
    } else {
        PointSample { velocity: Vec3::zeros(), pressure: 0.0, kernel_sum: 0.0 }
    }
}

/// Below this |det A| the first-order correction of `pressure_on_face` is not trusted (too few
/// neighbours, or all on a line) and the Shepard pressure is read instead.
const LEAST_DETERMINANT: Real = 1e-3;

/// The pressure at a point on a solid's face, where the fluid lies on one side only. Shepard's
/// mean at the face reads the pressure of the fluid's centroid, about half a kernel inside the
/// water (5 % low on a face under 0.1 m of water at 10 mm); extrapolating to the face itself
/// from the fluid around it takes in the first row's compression against the wall (5 % high
/// there with the dynamic wall). So the pressure and its gradient are found to first order at
/// `reach_in` from the face along its outward normal `normal`, where the kernel is nearly full,
/// from A [p, ∇p] = Σ_b V_b p_b [W, ∇W], A = Σ_b V_b [[W, W x_bᵀ], [∇W, ∇W ⊗ x_b]],
/// x_b = r_b − x (the kernel-gradient correction mDBC applies at its ghost nodes), and carried
/// to the face along the normal: p_face = p − reach_in (∇p · n). Measured in still water at
/// 10 mm (`tests/gauges_in_still_water.rs`), against ρ g (η − z) on a side face and a top face:
/// dynamic wall +0.6 / +1.9 %, mDBC −1.0 / +0.4 %; the repulsive wall's +102 / +111 % is the
/// pressure of its fluid near a wall, which its force field compresses. The velocity and kernel
/// sum are Shepard's at the face.
pub fn pressure_on_face(view: &StepView, point: &Vec3, normal: &Vec3, reach_in: Real) -> PointSample {
    let mut sample = shepard_at(view, point);
    if sample.kernel_sum == 0.0 || view.pressures.is_empty() {
        return sample;
    }
    let inside = point + normal * reach_in;
    let kernel = view.kernel;
    let (mut a, mut b) = (Matrix4::<Real>::zeros(), Vector4::<Real>::zeros());
    view.grid.for_each_within(view.positions, &inside, kernel.radius(), |j, r2| {
        let x = widen(&view.positions[j]) - inside;
        let r = r2.sqrt();
        let (w, grad) = (kernel.w(r), x * kernel.grad_over_r(r));
        let volume = view.particle_mass / view.densities[j] as Real;
        let weights = Vector4::new(w, grad.x, grad.y, grad.z);
        a += weights * Vector4::new(1.0, x.x, x.y, x.z).transpose() * volume;
        b += weights * (volume * view.pressures[j] as Real);
    });
    // A 2D scene's y row and column are empty: they stand as the identity.
    if a[(2, 2)] == 0.0 {
        a[(2, 2)] = 1.0;
    }
    if a.determinant().abs() >= LEAST_DETERMINANT {
        if let Some(x) = a.lu().solve(&b).filter(|x| x.iter().all(|v| v.is_finite())) {
            let gradient = Vec3::new(x[1], x[2], x[3]);
            sample.pressure = x[0] - reach_in * gradient.dot(normal);
        }
    }
    sample
}
