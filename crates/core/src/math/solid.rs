//! The shape of an obstacle: a box or a cylinder, and the queries every layer asks of it
//! whatever its shape (its bounds, inside or not, how far, moved), so that only the code that
//! lays particles on a surface has to know which shape it is.

use super::{Aabb, Cylinder, Real, Vec3};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solid {
    Box(Aabb),
    Cylinder(Cylinder),
}

impl Solid {
    /// The box that just holds the solid.
    pub fn bounds(&self) -> Aabb {
        match self {
            Solid::Box(b) => *b,
            Solid::Cylinder(c) => c.bounds(),
        }
    }

    /// The box, when the solid is one.
    pub fn as_box(&self) -> Option<&Aabb> {
        match self {
            Solid::Box(b) => Some(b),
            Solid::Cylinder(_) => None,
        }
    }

    /// A word for messages: "box" or "cylinder".
    pub fn kind(&self) -> &'static str {
        match self {
            Solid::Box(_) => "box",
            Solid::Cylinder(_) => "cylinder",
        }
    }

    pub fn volume(&self) -> Real {
        match self {
            Solid::Box(b) => b.volume(),
            Solid::Cylinder(c) => c.volume(),
        }
    }

    /// The same solid moved by `d`.
    pub fn translated(&self, d: &Vec3) -> Solid {
        match self {
            Solid::Box(b) => Solid::Box(Aabb { min: b.min + d, max: b.max + d }),
            Solid::Cylinder(c) => Solid::Cylinder(c.translated(d)),
        }
    }

    /// The solid grown by `d` on every face.
    pub fn expanded(&self, d: Real) -> Solid {
        match self {
            Solid::Box(b) => Solid::Box(b.expanded(d)),
            Solid::Cylinder(c) => Solid::Cylinder(c.expanded(d)),
        }
    }

    /// True when `p` lies inside (half-open: a box's high faces and a cylinder's high end are
    /// outside).
    pub fn contains(&self, p: &Vec3) -> bool {
        match self {
            Solid::Box(b) => b.contains_half_open(p),
            Solid::Cylinder(c) => c.contains(p),
        }
    }

    /// True when `p` lies inside by more than `d` from every part of the surface.
    pub fn inside_by(&self, p: &Vec3, d: Real) -> bool {
        match self {
            Solid::Box(b) => (0..3).all(|i| p[i] > b.min[i] + d && p[i] < b.max[i] - d),
            Solid::Cylinder(c) => c.inside_by(p, d),
        }
    }

    /// The stretch (low, high) of z the solid covers on the vertical line through (x, y), if it
    /// crosses it inside (a line along a face does not count).
    pub fn vertical_span(&self, x: Real, y: Real) -> Option<(Real, Real)> {
        match self {
            Solid::Box(o) => (x > o.min.x && x < o.max.x && y > o.min.y && y < o.max.y).then_some((o.min.z, o.max.z)),
            Solid::Cylinder(c) => c.vertical_span(x, y),
        }
    }

    /// Whether two solids share a volume (touching faces do not). Exact for boxes and for
    /// cylinders against boxes and parallel cylinders; two crossing cylinders are taken to
    /// overlap where their boxes do.
    pub fn overlaps(&self, other: &Solid) -> bool {
        if self.bounds().intersection(&other.bounds()).is_none() {
            return false;
        }
        match (self, other) {
            (Solid::Box(_), Solid::Box(_)) => true,
            (Solid::Cylinder(c), Solid::Box(b)) | (Solid::Box(b), Solid::Cylinder(c)) => {
                // The box's nearest point to the axis, across it, within the radius.
                let nearest = Vec3::from_fn(|k, _| c.base[k].clamp(b.min[k], b.max[k]));
                c.from_axis(&nearest).norm() < c.radius
            }
            (Solid::Cylinder(a), Solid::Cylinder(b)) if a.axis == b.axis => {
                a.from_axis(&b.base).norm() < a.radius + b.radius
            }
            (Solid::Cylinder(_), Solid::Cylinder(_)) => true,
        }
    }

    /// The distance from `p` to the solid, 0 inside.
    pub fn distance_outside(&self, p: &Vec3) -> Real {
        match self {
            Solid::Box(b) => Vec3::from_fn(|k, _| (b.min[k] - p[k]).max(p[k] - b.max[k]).max(0.0)).norm(),
            Solid::Cylinder(c) => c.distance_outside(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pile_beside_a_box_overlaps_it_only_where_the_circle_reaches_in() {
        let pile = Solid::Cylinder(Cylinder { axis: 2, base: Vec3::new(0.0, 0.0, 0.0), radius: 0.1, length: 1.0 });
        // A box by the pile's box corner: the boxes overlap, the circle does not reach it.
        let corner = Solid::Box(Aabb::new(Vec3::new(0.08, 0.08, 0.0), Vec3::new(0.2, 0.2, 1.0)));
        assert!(pile.bounds().intersection(&corner.bounds()).is_some());
        assert!(!pile.overlaps(&corner) && !corner.overlaps(&pile));
        let side = Solid::Box(Aabb::new(Vec3::new(0.09, -0.01, 0.0), Vec3::new(0.2, 0.01, 1.0)));
        assert!(pile.overlaps(&side));
        let next = Solid::Cylinder(Cylinder { axis: 2, base: Vec3::new(0.25, 0.0, 0.0), radius: 0.1, length: 1.0 });
        assert!(!pile.overlaps(&next));
    }
}
