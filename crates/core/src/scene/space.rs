//! The scene's space: how many dimensions it has, and the faces of its tank that are planes of
//! symmetry rather than walls.

use crate::math::{Aabb, Real, Vec3};

/// How many space dimensions a scene has.
///
/// A 2D scene lies in the x-z plane. Its boxes are stored as slabs one particle spacing thick
/// (y from -dp/2 to dp/2), so the fluid lattice holds one row at y = 0, a volume divided by dp³
/// counts particles as in 3D, and ParaView draws the solids as thin plates around the particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    Two,
    Three,
}

impl Dimension {
    pub fn count(self) -> u32 {
        match self {
            Dimension::Two => 2,
            Dimension::Three => 3,
        }
    }

    pub fn is_plane(self) -> bool {
        self == Dimension::Two
    }

    /// A point as a scenario writes it: `(x, z) m` in 2D, `(x, y, z) m` in 3D.
    pub fn write_point(self, p: [Real; 3]) -> String {
        match self {
            Dimension::Two => format!("({}, {}) m", p[0], p[2]),
            Dimension::Three => format!("({}, {}, {}) m", p[0], p[1], p[2]),
        }
    }

    /// Where a surface gauge stands, as a scenario writes it: `x m` in 2D, `(x, y) m` in 3D.
    pub fn write_gauge(self, x: Real, y: Real) -> String {
        match self {
            Dimension::Two => format!("x = {x} m"),
            Dimension::Three => format!("({x}, {y}) m"),
        }
    }
}

/// A face of the tank that is a plane of symmetry (`symmetry NAME { normal = y  at = 0.305 m
/// model = mirror }`): the scene is half of a symmetric whole, the face has no wall particles,
/// and the fluid near it sees its images across it, made by the boundary plugin `model`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetryPlane {
    pub name: String,
    /// The axis the plane is normal to: 0 (x) or 1 (y).
    pub axis: usize,
    /// Where the plane crosses that axis [m]: the tank's face there.
    pub at: Real,
    /// +1 when the fluid lies on the side of greater coordinates (the plane is the tank's low
    /// face), -1 when it is the high face.
    pub inward: Real,
}

impl SymmetryPlane {
    /// A point of the plane and its unit normal into the fluid.
    pub fn point_and_normal(&self) -> (Vec3, Vec3) {
        let (mut point, mut normal) = (Vec3::zeros(), Vec3::zeros());
        point[self.axis] = self.at;
        normal[self.axis] = self.inward;
        (point, normal)
    }

    /// `shape` and its mirror image across the plane, together.
    pub fn mirrored_union(&self, shape: &Aabb) -> Aabb {
        let a = self.axis;
        let mut whole = *shape;
        whole.min[a] = whole.min[a].min(2.0 * self.at - shape.max[a]);
        whole.max[a] = whole.max[a].max(2.0 * self.at - shape.min[a]);
        whole
    }

    /// Signed distance of `p` from the plane, positive on the fluid's side.
    pub fn distance(&self, p: &Vec3) -> Real {
        (p[self.axis] - self.at) * self.inward
    }
}
