//! Scalar and vector aliases, so the rest of the code never names the float type.

/// The scalar type of scene geometry and physical settings.
pub type Real = f64;
/// A point or direction in 3D space.
pub type Vec3 = nalgebra::Vector3<Real>;

/// The storage type of the per-particle fields that f64 buys no accuracy for: the predicted
/// state the rates are evaluated at, velocities, rates, pressures, boundary geometry. f32 halves
/// their memory and the bandwidth of the pair loop; positions and densities at the start of the
/// step stay f64, because they accumulate increments far below their own size over 10⁵ steps.
/// Build with `--features f64-fields` to store every field in f64 (the accuracy check of
/// docs/performance.md compares the two). The fluid pair loop computes in `Stored`; the wall
/// pass, the integrator and every accumulated sum in `Real`.
#[cfg(not(feature = "f64-fields"))]
pub type Stored = f32;
#[cfg(feature = "f64-fields")]
pub type Stored = f64;
/// A vector field value (see [`Stored`]).
pub type StoredVec3 = nalgebra::Vector3<Stored>;

/// A stored vector in the arithmetic type.
#[inline(always)]
pub fn widen(v: &StoredVec3) -> Vec3 {
    Vec3::new(v.x as Real, v.y as Real, v.z as Real)
}

/// A vector rounded to the storage type.
#[inline(always)]
pub fn narrow(v: &Vec3) -> StoredVec3 {
    StoredVec3::new(v.x as Stored, v.y as Stored, v.z as Stored)
}

mod aabb;
pub use aabb::Aabb;
mod cylinder;
pub use cylinder::Cylinder;
mod mesh_solid;
pub use mesh_solid::{box_mesh, MeshError, MeshSolid, SurfacePart};
mod prism;
pub(crate) use prism::{length2, nearest_on_segment, sub2};
pub use prism::{Prism, PrismError};
mod solid;
pub use solid::Solid;
