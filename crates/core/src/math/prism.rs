//! A prism: a polygon in the x–z plane (a slope, a seawall's profile, a 2D polygon) extruded
//! along y across the tank. Its ends lie on the tank's side walls (or a 2D scene's slab faces),
//! which no fluid reaches, so only the profile's sides are surface: every distance below is
//! measured in the x–z plane.
//!
//! The queries are exact 2D ones (crossing number, nearest edge), a few lines each: a triangle
//! mesh library would answer the same questions through an extruded mesh whose end caps it would
//! first have to triangulate.

use super::{Aabb, Real, Vec3};

#[derive(Debug, Clone, PartialEq)]
pub struct Prism {
    /// The profile's corners (x, z), counter-clockwise in the (x, z) plane (the inside on the
    /// left of each edge).
    corners: Vec<[Real; 2]>,
    /// Its extent along y.
    y: (Real, Real),
    /// The profile pushed out by this distance [m] (the fill's wall clearance).
    grown: Real,
}

/// Why a list of corners makes no prism.
#[derive(Debug, Clone, PartialEq)]
pub enum PrismError {
    TooFewCorners(usize),
    /// Two corners in a row coincide (corner index, from 0).
    RepeatedCorner(usize),
    /// Two edges cross (their first corners' indices).
    EdgesCross(usize, usize),
    /// The corners lie on a line.
    NoArea,
}

impl std::fmt::Display for PrismError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PrismError::TooFewCorners(n) => write!(f, "a polygon needs at least 3 corners, found {n}"),
            PrismError::RepeatedCorner(i) => write!(f, "corners {} and {} are the same point", i + 1, i + 2),
            PrismError::EdgesCross(i, j) => {
                write!(
                    f,
                    "the edge from corner {} crosses the edge from corner {}: the outline crosses itself",
                    i + 1,
                    j + 1
                )
            }
            PrismError::NoArea => write!(f, "the corners lie on one line: the polygon has no area"),
        }
    }
}

impl Prism {
    /// The prism of `corners` (x, z), in either turning sense, from `y.0` to `y.1`.
    pub fn new(mut corners: Vec<[Real; 2]>, y: (Real, Real)) -> Result<Prism, PrismError> {
        let n = corners.len();
        if n < 3 {
            return Err(PrismError::TooFewCorners(n));
        }
        if let Some(i) = (0..n).find(|&i| corners[i] == corners[(i + 1) % n]) {
            return Err(PrismError::RepeatedCorner(i));
        }
        for i in 0..n {
            // Edges that share a corner meet there; any other meeting is a crossing.
            for j in i + 2..n {
                if (j + 1) % n == i {
                    continue;
                }
                let (a, b) = (corners[i], corners[(i + 1) % n]);
                let (c, d) = (corners[j], corners[(j + 1) % n]);
                if segments_meet(a, b, c, d) {
                    return Err(PrismError::EdgesCross(i, j));
                }
            }
        }
        let area = signed_area(&corners);
        if area.abs() <= 1e-12 * bounding_extent(&corners).powi(2) {
            return Err(PrismError::NoArea);
        }
        if area < 0.0 {
            corners.reverse();
        }
        Ok(Prism { corners, y, grown: 0.0 })
    }

    /// The corners (x, z), counter-clockwise.
    pub fn corners(&self) -> &[[Real; 2]] {
        &self.corners
    }

    /// The edges (from, to), counter-clockwise: the solid lies on the left of each.
    pub fn edges(&self) -> impl Iterator<Item = ([Real; 2], [Real; 2])> + '_ {
        let n = self.corners.len();
        (0..n).map(move |i| (self.corners[i], self.corners[(i + 1) % n]))
    }

    /// The extent along y.
    pub fn y_extent(&self) -> (Real, Real) {
        self.y
    }

    pub fn bounds(&self) -> Aabb {
        let (mut lo, mut hi) = ([Real::INFINITY; 2], [Real::NEG_INFINITY; 2]);
        for c in &self.corners {
            for k in 0..2 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let g = self.grown;
        Aabb::new(Vec3::new(lo[0] - g, self.y.0, lo[1] - g), Vec3::new(hi[0] + g, self.y.1, hi[1] + g))
    }

    /// The profile's area times the width (the growth adds a band along the outline).
    pub fn volume(&self) -> Real {
        let perimeter: Real = self.edges().map(|(a, b)| length2(sub2(b, a))).sum();
        let g = self.grown;
        (signed_area(&self.corners) + perimeter * g + std::f64::consts::PI * g * g) * (self.y.1 - self.y.0)
    }

    pub fn translated(&self, d: &Vec3) -> Prism {
        let corners = self.corners.iter().map(|c| [c[0] + d.x, c[1] + d.z]).collect();
        Prism { corners, y: (self.y.0 + d.y, self.y.1 + d.y), grown: self.grown }
    }

    pub fn expanded(&self, d: Real) -> Prism {
        Prism { grown: self.grown + d, ..self.clone() }
    }

    /// The distance from (x, z) to the outline, negative inside, less the growth.
    pub fn signed_distance(&self, x: Real, z: Real) -> Real {
        let p = [x, z];
        let d =
            self.edges().map(|(a, b)| length2(sub2(p, nearest_on_segment(p, a, b)))).fold(Real::INFINITY, Real::min);
        let inside = self.profile_contains(p);
        (if inside { -d } else { d }) - self.grown
    }

    /// Inside the outline by the crossing number (a point on an edge may go either way).
    fn profile_contains(&self, p: [Real; 2]) -> bool {
        let mut inside = false;
        for (a, b) in self.edges() {
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    fn within_width(&self, y: Real) -> bool {
        y >= self.y.0 && y < self.y.1
    }

    pub fn contains(&self, p: &Vec3) -> bool {
        self.within_width(p.y) && self.signed_distance(p.x, p.z) < 0.0
    }

    pub fn inside_by(&self, p: &Vec3, d: Real) -> bool {
        self.within_width(p.y) && self.signed_distance(p.x, p.z) < -d
    }

    pub fn distance_outside(&self, p: &Vec3) -> Real {
        self.signed_distance(p.x, p.z).max(0.0)
    }

    /// The nearest point of the outline (the ungrown one) to `p`, at `p`'s y.
    pub fn nearest_surface_point(&self, p: &Vec3) -> Vec3 {
        let q = [p.x, p.z];
        let best = self
            .edges()
            .map(|(a, b)| nearest_on_segment(q, a, b))
            .min_by(|m, n| length2(sub2(q, *m)).total_cmp(&length2(sub2(q, *n))))
            .unwrap_or(q);
        Vec3::new(best[0], p.y, best[1])
    }

    /// The stretch of z the profile covers on the vertical line at x (lowest crossing to highest).
    pub fn vertical_span(&self, x: Real, y: Real) -> Option<(Real, Real)> {
        if !(y > self.y.0 && y < self.y.1) {
            return None;
        }
        let crossings = self.edges().filter(|(a, b)| (a[0] > x) != (b[0] > x)).map(|(a, b)| {
            let t = (x - a[0]) / (b[0] - a[0]);
            a[1] + t * (b[1] - a[1])
        });
        let (lo, hi) = crossings.fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), z| (lo.min(z), hi.max(z)));
        (lo < hi).then_some((lo - self.grown, hi + self.grown))
    }
}

/// a − b for points (x, z) of a profile.
pub(crate) fn sub2(a: [Real; 2], b: [Real; 2]) -> [Real; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// The length of an (x, z) vector.
pub(crate) fn length2(v: [Real; 2]) -> Real {
    v[0].hypot(v[1])
}

/// The point of segment a–b nearest to p.
pub(crate) fn nearest_on_segment(p: [Real; 2], a: [Real; 2], b: [Real; 2]) -> [Real; 2] {
    let (ab, ap) = (sub2(b, a), sub2(p, a));
    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if l2 > 0.0 { ((ap[0] * ab[0] + ap[1] * ab[1]) / l2).clamp(0.0, 1.0) } else { 0.0 };
    [a[0] + t * ab[0], a[1] + t * ab[1]]
}

fn cross(o: [Real; 2], a: [Real; 2], b: [Real; 2]) -> Real {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Whether segments a–b and c–d share a point.
fn segments_meet(a: [Real; 2], b: [Real; 2], c: [Real; 2], d: [Real; 2]) -> bool {
    let (d1, d2, d3, d4) = (cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d));
    if ((d1 > 0.0) != (d2 > 0.0) && d1 != 0.0 && d2 != 0.0) && ((d3 > 0.0) != (d4 > 0.0) && d3 != 0.0 && d4 != 0.0) {
        return true;
    }
    let on = |p: [Real; 2], a: [Real; 2], b: [Real; 2]| length2(sub2(p, nearest_on_segment(p, a, b))) == 0.0;
    on(a, c, d) || on(b, c, d) || on(c, a, b) || on(d, a, b)
}

fn signed_area(corners: &[[Real; 2]]) -> Real {
    let n = corners.len();
    0.5 * (0..n).map(|i| cross([0.0, 0.0], corners[i], corners[(i + 1) % n])).sum::<Real>()
}

fn bounding_extent(corners: &[[Real; 2]]) -> Real {
    let span = |k: usize| {
        let (lo, hi) =
            corners.iter().fold((Real::INFINITY, Real::NEG_INFINITY), |(l, h), c| (l.min(c[k]), h.max(c[k])));
        hi - lo
    };
    span(0).max(span(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 1:2 slope from x = 1 at the floor up to x = 1.5, z = 0.25, with a vertical back.
    fn slope() -> Prism {
        Prism::new(vec![[1.0, 0.0], [1.5, 0.0], [1.5, 0.25]], (0.0, 0.5)).unwrap()
    }

    #[test]
    fn a_slope_holds_the_points_under_it_and_measures_to_its_face() {
        let s = slope();
        assert!(s.contains(&Vec3::new(1.4, 0.2, 0.1)));
        assert!(!s.contains(&Vec3::new(1.2, 0.2, 0.2)));
        // 1:2: the face's normal is (-1, 2)/√5; a point 0.1 m above the face at x = 1.2.
        let d = s.signed_distance(1.2, 0.1 + 0.1);
        assert!((d - 0.1 * 2.0 / 5f64.sqrt()).abs() < 1e-12, "{d}");
        let (lo, hi) = s.vertical_span(1.2, 0.2).unwrap();
        assert!(lo == 0.0 && (hi - 0.1).abs() < 1e-15, "{lo} {hi}");
        assert!((s.volume() - 0.5 * 0.5 * 0.25 * 0.5).abs() < 1e-12);
        let on = s.nearest_surface_point(&Vec3::new(1.4, 0.3, 0.05));
        assert!((on - Vec3::new(1.4, 0.3, 0.0)).norm() < 1e-12, "{on:?}");
    }

    #[test]
    fn clockwise_corners_make_the_same_prism_and_a_crossed_outline_none() {
        let cw = Prism::new(vec![[1.5, 0.25], [1.5, 0.0], [1.0, 0.0]], (0.0, 0.5)).unwrap();
        assert!((cw.signed_distance(1.4, 0.1) - slope().signed_distance(1.4, 0.1)).abs() < 1e-15);
        let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        assert_eq!(Prism::new(bow, (0.0, 1.0)), Err(PrismError::EdgesCross(0, 2)));
        assert_eq!(Prism::new(vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], (0.0, 1.0)), Err(PrismError::NoArea));
    }
}
