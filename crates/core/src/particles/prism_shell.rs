//! One layer of boundary particles inside a prism: the profile's outline moved in by the
//! layer's depth `d`, walked at about the spacing, repeated along y on the spacing (one row in
//! a 2D scene).
//!
//! The outline at depth d is each edge moved in by d along its normal, cut where it comes
//! nearer than d to another edge (at a convex corner the two moved edges meet; at a thin wedge's
//! tip they stop), joined at a re-entrant corner by an arc of radius d about the corner. Edges
//! that lie on a tank wall are not surface (no fluid reaches them): the moved edges beside them
//! run on to the wall. Points are spaced evenly along each piece, half a step in from its ends,
//! so the slanted wall is as smooth as a flat one (a lattice cut to the shape would leave steps
//! of up to half a spacing).

use crate::math::{length2, nearest_on_segment, sub2, Aabb, Prism, Real, Vec3};

use super::axis_samples::AxisSamples;

#[derive(Debug, Clone)]
pub(crate) struct PrismShell {
    pub(crate) layer: u8,
    /// The points (x, z) of the outline at this depth, with their outward normals.
    pub(crate) outline: Vec<([Real; 2], [Real; 2])>,
    /// The rows along y.
    pub(crate) along: AxisSamples,
}

/// Scan steps per spacing along a moved edge before the ends of each kept piece are refined.
const SCAN_PER_SPACING: Real = 8.0;

impl PrismShell {
    /// The layer at `depth` inside `prism`, clipped to `tank`; `None` when the outline at that
    /// depth is empty (the prism is thinner than twice the depth everywhere).
    pub(crate) fn new(layer: u8, prism: &Prism, depth: Real, spacing: Real, tank: &Aabb) -> Option<Self> {
        let tol = 1e-9 * spacing;
        let on_wall = |a: [Real; 2], b: [Real; 2]| {
            let same = |u: Real, v: Real, w: Real| (u - w).abs() <= tol && (v - w).abs() <= tol;
            same(a[0], b[0], tank.min.x)
                || same(a[0], b[0], tank.max.x)
                || same(a[1], b[1], tank.min.z)
                || same(a[1], b[1], tank.max.z)
        };
        let edges: Vec<([Real; 2], [Real; 2], bool)> = prism.edges().map(|(a, b)| (a, b, on_wall(a, b))).collect();
        let n = edges.len();
        let surface: Vec<usize> = (0..n).filter(|&i| !edges[i].2).collect();
        // Distance from q to the surface edges other than `skip`.
        let clear_of = |q: [Real; 2], skip: &[usize]| {
            surface
                .iter()
                .filter(|i| !skip.contains(i))
                .map(|&i| length2(sub2(q, nearest_on_segment(q, edges[i].0, edges[i].1))))
                .fold(Real::INFINITY, Real::min)
        };
        let in_tank = |q: [Real; 2]| {
            q[0] >= tank.min.x - tol && q[0] <= tank.max.x + tol && q[1] >= tank.min.z - tol && q[1] <= tank.max.z + tol
        };
        let mut outline = Vec::new();
        for &i in &surface {
            let (a, b, _) = edges[i];
            let ab = sub2(b, a);
            let len = length2(ab);
            let t_hat = [ab[0] / len, ab[1] / len];
            // The solid is on the left of a counter-clockwise edge.
            let inward = [-t_hat[1], t_hat[0]];
            let start = [a[0] + depth * inward[0], a[1] + depth * inward[1]];
            let at = |s: Real| [start[0] + s * t_hat[0], start[1] + s * t_hat[1]];
            // Past an end the moved edge goes on only where the edge beyond is a tank wall.
            let before_free = edges[(i + n - 1) % n].2;
            let after_free = edges[(i + 1) % n].2;
            let reach = depth + spacing;
            let (s_lo, s_hi) = (if before_free { -reach } else { 0.0 }, if after_free { len + reach } else { len });
            let valid = |s: Real| {
                let q = at(s);
                in_tank(q) && clear_of(q, &[i]) >= depth - tol && prism.signed_distance(q[0], q[1]) < 0.0
            };
            for (lo, hi) in kept_pieces(s_lo, s_hi, spacing / SCAN_PER_SPACING, tol, valid) {
                let normal = [-inward[0], -inward[1]];
                place_evenly(lo, hi, spacing, |s| outline.push((at(s), normal)));
            }
        }
        // Arcs about the re-entrant corners between two surface edges.
        for i in 0..n {
            let (prev, next) = (edges[(i + n - 1) % n], edges[i]);
            if prev.2 || next.2 {
                continue;
            }
            let corner = next.0;
            let (u, v) = (sub2(prev.1, prev.0), sub2(next.1, next.0));
            // A right turn walking counter-clockwise is a re-entrant corner of the solid.
            if u[0] * v[1] - u[1] * v[0] >= 0.0 {
                continue;
            }
            let angle_of = |w: [Real; 2]| {
                let l = length2(w);
                // The inward normal's angle.
                (w[0] / l).atan2(-w[1] / l)
            };
            let (from, mut to) = (angle_of(u), angle_of(v));
            // The arc runs from the first edge's inward normal to the second's, turning right.
            while to > from {
                to -= 2.0 * std::f64::consts::PI;
            }
            let at = |phi: Real| [corner[0] + depth * phi.cos(), corner[1] + depth * phi.sin()];
            let prev_i = (i + n - 1) % n;
            let valid = |s: Real| {
                let q = at(from - s / depth);
                in_tank(q) && clear_of(q, &[prev_i, i]) >= depth - tol
            };
            for (lo, hi) in kept_pieces(0.0, (from - to) * depth, spacing / SCAN_PER_SPACING, tol, valid) {
                place_evenly(lo, hi, spacing, |s| {
                    let q = at(from - s / depth);
                    let out = sub2(corner, q);
                    let l = length2(out);
                    outline.push((q, [out[0] / l, out[1] / l]));
                });
            }
        }
        if outline.is_empty() {
            return None;
        }
        let (y0, y1) = prism.y_extent();
        let along = AxisSamples::spanning(y0.max(tank.min.y), y1.min(tank.max.y), spacing, false, false)
            .clipped(tank.min.y - tol, tank.max.y + tol);
        Some(PrismShell { layer, outline, along })
    }

    /// The same shell for a 2D scene: one row at y = 0.
    pub(crate) fn in_plane(mut self) -> Self {
        self.along = AxisSamples::in_plane(0.0);
        self
    }

    /// The same shell without its points outside `[min, max]` along `axis`.
    pub(crate) fn clipped_along(mut self, axis: usize, min: Real, max: Real) -> Self {
        match axis {
            1 => self.along = self.along.clipped(min, max),
            _ => self.outline.retain(|(q, _)| {
                let c = if axis == 0 { q[0] } else { q[1] };
                c >= min && c <= max
            }),
        }
        self
    }

    pub(crate) fn count(&self) -> u64 {
        self.outline.len() as u64 * self.along.kept().count() as u64
    }

    /// Calls `emit(position, unit normal)` for every point, normals pointing out of the solid.
    pub(crate) fn for_each(&self, mut emit: impl FnMut(Vec3, Vec3)) {
        for t in self.along.kept() {
            let y = self.along.coord(t);
            for (q, n) in &self.outline {
                emit(Vec3::new(q[0], y, q[1]), Vec3::new(n[0], 0.0, n[1]));
            }
        }
    }
}

/// The maximal stretches of [lo, hi] where `valid` holds, found by scanning at `step` and
/// bisecting each end to `tol`.
fn kept_pieces(lo: Real, hi: Real, step: Real, tol: Real, valid: impl Fn(Real) -> bool) -> Vec<(Real, Real)> {
    let steps = (((hi - lo) / step).ceil() as usize).max(1);
    let s_at = |k: usize| lo + (hi - lo) * k as Real / steps as Real;
    let refine = |mut good: Real, mut bad: Real| {
        while (good - bad).abs() > tol {
            let mid = 0.5 * (good + bad);
            if valid(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    };
    let mut pieces = Vec::new();
    let mut open: Option<Real> = None;
    let mut was = false;
    for k in 0..=steps {
        let s = s_at(k);
        let is = valid(s);
        match (was, is) {
            (false, true) => open = Some(if k == 0 { s } else { refine(s, s_at(k - 1)) }),
            (true, false) => {
                if let Some(start) = open.take() {
                    pieces.push((start, refine(s_at(k - 1), s)));
                }
            }
            _ => {}
        }
        was = is;
    }
    if let Some(start) = open {
        pieces.push((start, hi));
    }
    pieces
}

/// Calls `place(s)` at `max(1, round(L / spacing))` points spread evenly over [lo, hi], each
/// half a step in from the ends; none on a piece shorter than a quarter spacing.
fn place_evenly(lo: Real, hi: Real, spacing: Real, mut place: impl FnMut(Real)) {
    let length = hi - lo;
    if length < 0.25 * spacing {
        return;
    }
    let n = ((length / spacing).round() as usize).max(1);
    for k in 0..n {
        place(lo + (k as Real + 0.5) * length / n as Real);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tank() -> Aabb {
        Aabb::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 0.5, 1.0))
    }

    #[test]
    fn a_slope_on_the_floor_is_lined_at_the_spacing_at_each_depth_and_runs_to_the_floor() {
        // A 1:2 slope, toe at x = 1, crest 0.25 m up at x = 1.5, its back on the tank's end wall.
        let slope = Prism::new(vec![[1.0, 0.0], [2.0, 0.0], [2.0, 0.25], [1.5, 0.25]], (0.0, 0.5)).unwrap();
        // The surface: the slanted face and the crest (the floor and the end wall are tank walls).
        let surface = [([1.5, 0.25], [1.0, 0.0]), ([2.0, 0.25], [1.5, 0.25])];
        let depth_of = |p: &Vec3| {
            let q = [p.x, p.z];
            surface.iter().map(|(a, b)| length2(sub2(q, nearest_on_segment(q, *a, *b)))).fold(Real::INFINITY, Real::min)
        };
        let dp = 0.01;
        for depth in [0.005, 0.025] {
            let shell = PrismShell::new(0, &slope, depth, dp, &tank()).unwrap().in_plane();
            let mut points = Vec::new();
            shell.for_each(|p, n| points.push((p, n)));
            for (p, _) in &points {
                let d = depth_of(p);
                assert!((d - depth).abs() < 1e-9, "{p:?} lies {d} deep, not {depth}");
            }
            // Along the slanted face, neighbours stand about a spacing apart.
            let mut face: Vec<&Vec3> = points.iter().filter(|(_, n)| n.x < -0.1 && n.z > 0.1).map(|(p, _)| p).collect();
            face.sort_by(|a, b| a.x.total_cmp(&b.x));
            let gaps: Vec<Real> = face.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
            assert!(gaps.iter().all(|g| (g - dp).abs() < 0.05 * dp), "gaps {gaps:?}");
            // It runs down to the floor: its lowest point is within a spacing of z = 0.
            assert!(face[0].z < dp, "lowest {:?}", face[0]);
            let n = points.iter().find(|(_, n)| n.x < -0.1).unwrap().1;
            assert!((n - Vec3::new(-1.0, 0.0, 2.0) / 5f64.sqrt()).norm() < 1e-12, "{n:?}");
        }
    }

    #[test]
    fn a_re_entrant_corner_gets_an_arc_at_the_layers_depth() {
        // An L-shaped step standing free in the tank: the inner corner at (0.6, 0.3).
        let step = Prism::new(vec![[0.4, 0.2], [0.8, 0.2], [0.8, 0.3], [0.6, 0.3], [0.6, 0.5], [0.4, 0.5]], (0.0, 0.5))
            .unwrap();
        let depth = 0.035;
        let shell = PrismShell::new(3, &step, depth, 0.01, &tank()).unwrap().in_plane();
        let mut near_corner = 0;
        shell.for_each(|p, _| {
            let d = -step.signed_distance(p.x, p.z);
            assert!((d - depth).abs() < 1e-9, "{p:?} lies {d} deep");
            if ((p.x - 0.6).powi(2) + (p.z - 0.3).powi(2)).sqrt() < depth + 1e-9 {
                near_corner += 1;
            }
        });
        // A quarter circle of radius 3.5 spacings: about 5.5 spacings long.
        assert!((4..=7).contains(&near_corner), "{near_corner} points on the arc");
    }
}
