//! The shape of an obstacle: a box, a cylinder, a prism (an extruded polygon) or a closed
//! triangle mesh, and the queries every layer asks of it
//! whatever its shape (its bounds, inside or not, how far, moved), so that only the code that
//! lays particles on a surface has to know which shape it is.

use super::{Aabb, Cylinder, MeshSolid, Prism, Real, Vec3};

#[derive(Debug, Clone, PartialEq)]
pub enum Solid {
    Box(Aabb),
    Cylinder(Cylinder),
    Prism(Prism),
    Mesh(MeshSolid),
}

impl Solid {
    /// The box that just holds the solid.
    pub fn bounds(&self) -> Aabb {
        match self {
            Solid::Box(b) => *b,
            Solid::Cylinder(c) => c.bounds(),
            Solid::Prism(p) => p.bounds(),
            Solid::Mesh(m) => m.bounds(),
        }
    }

    /// The box, when the solid is one.
    pub fn as_box(&self) -> Option<&Aabb> {
        match self {
            Solid::Box(b) => Some(b),
            Solid::Cylinder(_) | Solid::Prism(_) | Solid::Mesh(_) => None,
        }
    }

    /// A word for messages: "box" or "cylinder".
    pub fn kind(&self) -> &'static str {
        match self {
            Solid::Box(_) => "box",
            Solid::Cylinder(_) => "cylinder",
            Solid::Prism(_) => "polygon",
            Solid::Mesh(_) => "mesh",
        }
    }

    pub fn volume(&self) -> Real {
        match self {
            Solid::Box(b) => b.volume(),
            Solid::Cylinder(c) => c.volume(),
            Solid::Prism(p) => p.volume(),
            Solid::Mesh(m) => m.volume(),
        }
    }

    /// The same solid moved by `d`.
    pub fn translated(&self, d: &Vec3) -> Solid {
        match self {
            Solid::Box(b) => Solid::Box(Aabb { min: b.min + d, max: b.max + d }),
            Solid::Cylinder(c) => Solid::Cylinder(c.translated(d)),
            Solid::Prism(p) => Solid::Prism(p.translated(d)),
            Solid::Mesh(m) => Solid::Mesh(m.translated(d)),
        }
    }

    /// The solid grown by `d` on every face.
    pub fn expanded(&self, d: Real) -> Solid {
        match self {
            Solid::Box(b) => Solid::Box(b.expanded(d)),
            Solid::Cylinder(c) => Solid::Cylinder(c.expanded(d)),
            Solid::Prism(p) => Solid::Prism(p.expanded(d)),
            Solid::Mesh(m) => Solid::Mesh(m.expanded(d)),
        }
    }

    /// True when `p` lies inside (half-open: a box's high faces and a cylinder's high end are
    /// outside; a point on a prism's side is outside).
    pub fn contains(&self, p: &Vec3) -> bool {
        match self {
            Solid::Box(b) => b.contains_half_open(p),
            Solid::Cylinder(c) => c.contains(p),
            Solid::Prism(s) => s.contains(p),
            Solid::Mesh(m) => m.contains(p),
        }
    }

    /// True when `p` lies inside by more than `d` from every part of the surface.
    pub fn inside_by(&self, p: &Vec3, d: Real) -> bool {
        match self {
            Solid::Box(b) => (0..3).all(|i| p[i] > b.min[i] + d && p[i] < b.max[i] - d),
            Solid::Cylinder(c) => c.inside_by(p, d),
            Solid::Prism(s) => s.inside_by(p, d),
            Solid::Mesh(m) => m.inside_by(p, d),
        }
    }

    /// The stretch (low, high) of z the solid covers on the vertical line through (x, y), if it
    /// crosses it inside (a line along a face does not count).
    pub fn vertical_span(&self, x: Real, y: Real) -> Option<(Real, Real)> {
        match self {
            Solid::Box(o) => (x > o.min.x && x < o.max.x && y > o.min.y && y < o.max.y).then_some((o.min.z, o.max.z)),
            Solid::Cylinder(c) => c.vertical_span(x, y),
            Solid::Prism(p) => p.vertical_span(x, y),
            Solid::Mesh(m) => m.vertical_span(x, y),
        }
    }

    /// Whether two solids share a volume (touching faces do not). Exact for boxes and for
    /// cylinders against boxes and parallel cylinders; two crossing cylinders are taken to
    /// overlap where their boxes do; a prism or a mesh against any solid is judged on a 24³ sample of
    /// the boxes' common part (a shared volume thinner than 1/24 of it may pass unseen).
    pub fn overlaps(&self, other: &Solid) -> bool {
        let Some(common) = self.bounds().intersection(&other.bounds()) else {
            return false;
        };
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
            (Solid::Prism(_) | Solid::Mesh(_), _) | (_, Solid::Prism(_) | Solid::Mesh(_)) => {
                const N: usize = 24;
                let cell = common.size() / N as Real;
                (0..N * N * N).any(|i| {
                    let at = Vec3::new((i % N) as Real, ((i / N) % N) as Real, (i / (N * N)) as Real);
                    let p = common.min + (at + Vec3::repeat(0.5)).component_mul(&cell);
                    self.contains(&p) && other.contains(&p)
                })
            }
        }
    }

    /// The point of the surface nearest to `p`, for a point inside or on the surface (a boundary
    /// particle): an mDBC ghost node mirrors the particle through it. A box's is its nearest
    /// face's; a cylinder's the side's or an end's; a prism's the outline's at `p`'s y; a mesh's its
    /// nearest triangle's.
    pub fn nearest_surface_point(&self, p: &Vec3, tolerance: Real) -> Vec3 {
        match self {
            Solid::Box(b) => {
                let gaps = [0, 1, 2].map(|k| [(p[k] - b.min[k]).abs(), (b.max[k] - p[k]).abs()]);
                let (k, side) = (0..6)
                    .map(|i| (i / 2, i % 2))
                    .min_by(|x, y| gaps[x.0][x.1].total_cmp(&gaps[y.0][y.1]))
                    .unwrap_or((0, 0));
                let mut q = *p;
                q[k] = if side == 0 { b.min[k] } else { b.max[k] };
                q
            }
            Solid::Cylinder(c) => c.nearest_surface_point_from_inside(p, tolerance),
            Solid::Prism(s) => s.nearest_surface_point(p),
            Solid::Mesh(m) => m.nearest_surface_point(p),
        }
    }

    /// The distance from `p` to the solid, 0 inside.
    pub fn distance_outside(&self, p: &Vec3) -> Real {
        match self {
            Solid::Box(b) => Vec3::from_fn(|k, _| (b.min[k] - p[k]).max(p[k] - b.max[k]).max(0.0)).norm(),
            Solid::Cylinder(c) => c.distance_outside(p),
            Solid::Prism(s) => s.distance_outside(p),
            Solid::Mesh(m) => m.distance_outside(p),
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
