//! Circular cylinders along a coordinate axis: a vertical pile (axis z), a horizontal pipe
//! (axis x or y), and in a 2D scene (the x–z plane) a circle, a cylinder along y.

use super::{Aabb, Real, Vec3};

/// A solid circular cylinder whose axis runs along coordinate axis `axis`, from `base` (the
/// centre of its low end) for `length`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// 0, 1 or 2: the axis the cylinder runs along.
    pub axis: usize,
    /// The centre of the end at the smaller coordinate along `axis`.
    pub base: Vec3,
    pub radius: Real,
    pub length: Real,
}

impl Cylinder {
    /// The two axes across the cylinder, in increasing order.
    pub fn across(&self) -> [usize; 2] {
        match self.axis {
            0 => [1, 2],
            1 => [0, 2],
            _ => [0, 1],
        }
    }

    /// The coordinates of the ends along the axis, low then high.
    pub fn ends(&self) -> (Real, Real) {
        (self.base[self.axis], self.base[self.axis] + self.length)
    }

    /// The box that just holds the cylinder.
    pub fn bounds(&self) -> Aabb {
        let mut min = self.base;
        let mut max = self.base;
        for a in self.across() {
            min[a] -= self.radius;
            max[a] += self.radius;
        }
        max[self.axis] += self.length;
        Aabb { min, max }
    }

    pub fn volume(&self) -> Real {
        std::f64::consts::PI * self.radius * self.radius * self.length
    }

    /// The same cylinder moved by `d`.
    pub fn translated(&self, d: &Vec3) -> Cylinder {
        Cylinder { base: self.base + d, ..*self }
    }

    /// The same cylinder grown by `d` on its curved side and at both ends (shrunk when negative).
    pub fn expanded(&self, d: Real) -> Cylinder {
        let mut base = self.base;
        base[self.axis] -= d;
        Cylinder { base, radius: self.radius + d, length: self.length + 2.0 * d, ..*self }
    }

    /// The vector from the axis to `p`, across the axis (its component along the axis is 0).
    pub fn from_axis(&self, p: &Vec3) -> Vec3 {
        let mut r = p - self.base;
        r[self.axis] = 0.0;
        r
    }

    /// True when `p` lies inside: nearer the axis than the radius and between the ends, the low
    /// end included (half-open along the axis, as boxes are).
    pub fn contains(&self, p: &Vec3) -> bool {
        let (lo, hi) = self.ends();
        let along = p[self.axis];
        along >= lo && along < hi && self.from_axis(p).norm_squared() < self.radius * self.radius
    }

    /// True when `p` lies inside by more than `d`: farther than `d` from the curved side and
    /// from both ends.
    pub fn inside_by(&self, p: &Vec3, d: Real) -> bool {
        let (lo, hi) = self.ends();
        let along = p[self.axis];
        along > lo + d && along < hi - d && self.from_axis(p).norm() < self.radius - d
    }

    /// The distance from `p` to the cylinder, 0 inside.
    pub fn distance_outside(&self, p: &Vec3) -> Real {
        let (lo, hi) = self.ends();
        let along = p[self.axis];
        let axial = (lo - along).max(along - hi).max(0.0);
        let radial = (self.from_axis(p).norm() - self.radius).max(0.0);
        axial.hypot(radial)
    }

    /// The stretch (low, high) of z the cylinder covers on the vertical line through (x, y), if
    /// it crosses it inside (not on its surface).
    pub fn vertical_span(&self, x: Real, y: Real) -> Option<(Real, Real)> {
        let (lo, hi) = self.ends();
        let r2 = self.radius * self.radius;
        match self.axis {
            2 => {
                let (dx, dy) = (x - self.base.x, y - self.base.y);
                (dx * dx + dy * dy < r2).then_some((lo, hi))
            }
            along => {
                let (coord, across) = if along == 0 { (x, y - self.base.y) } else { (y, x - self.base.x) };
                let half = (r2 - across * across).max(0.0).sqrt();
                (coord > lo && coord < hi && half > 0.0).then_some((self.base.z - half, self.base.z + half))
            }
        }
    }

    /// The nearest point of the cylinder's surface to a point `p` inside it (or on its surface):
    /// across the curved side, or across an end when that is nearer, or, where `p` lies as deep
    /// behind an end as behind the side (the rim's layers), across both.
    pub fn nearest_surface_point_from_inside(&self, p: &Vec3, tol: Real) -> Vec3 {
        let (lo, hi) = self.ends();
        let along = p[self.axis];
        let r = self.from_axis(p);
        let radial_depth = self.radius - r.norm();
        let (end_depth, end) = if along - lo < hi - along { (along - lo, lo) } else { (hi - along, hi) };
        let mut q = *p;
        if radial_depth <= end_depth + tol {
            let rn = r.norm();
            if rn > 0.0 {
                q += r * (self.radius / rn - 1.0);
            }
        }
        if end_depth <= radial_depth + tol {
            q[self.axis] = end;
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pile() -> Cylinder {
        Cylinder { axis: 2, base: Vec3::new(1.0, 0.5, 0.0), radius: 0.1, length: 0.6 }
    }

    #[test]
    fn a_pile_holds_its_axis_and_not_the_corners_of_its_box() {
        let c = pile();
        assert!(c.contains(&Vec3::new(1.0, 0.5, 0.3)));
        assert!(c.contains(&Vec3::new(1.0 + 0.0999, 0.5, 0.0)));
        assert!(!c.contains(&Vec3::new(1.0, 0.5, 0.6)), "the top is half-open");
        let corner = Vec3::new(1.09, 0.59, 0.3);
        assert!(c.bounds().contains_closed(&corner, 0.0) && !c.contains(&corner));
        assert!((c.distance_outside(&corner) - (0.09f64.hypot(0.09) - 0.1)).abs() < 1e-12);
    }

    #[test]
    fn the_nearest_surface_point_mirrors_across_the_side_the_end_or_both() {
        let c = pile();
        let side = c.nearest_surface_point_from_inside(&Vec3::new(1.08, 0.5, 0.3), 1e-12);
        assert!((side - Vec3::new(1.1, 0.5, 0.3)).norm() < 1e-12, "{side}");
        let top = c.nearest_surface_point_from_inside(&Vec3::new(1.0, 0.5, 0.59), 1e-12);
        assert!((top - Vec3::new(1.0, 0.5, 0.6)).norm() < 1e-12, "{top}");
        let rim = c.nearest_surface_point_from_inside(&Vec3::new(1.09, 0.5, 0.59), 1e-9);
        assert!((rim - Vec3::new(1.1, 0.5, 0.6)).norm() < 1e-12, "{rim}");
    }
}
