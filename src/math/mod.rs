//! Scalar and vector aliases, so the rest of the code never names the float type.

/// The scalar type of scene geometry and physical settings.
pub type Real = f64;
/// A point or direction in 3D space.
pub type Vec3 = nalgebra::Vector3<Real>;

mod aabb;
pub use aabb::Aabb;
