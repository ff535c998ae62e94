//! A solid bounded by a closed triangle mesh (a body read from an STL file): the queries every
//! layer asks of a solid, answered by parry's `TriMesh`, whose bounding-volume tree finds the
//! nearest surface point and whose pseudo-normals (angle-weighted at edges and vertices) tell
//! inside from outside at any point, also next to an edge or a corner.

use std::sync::Arc;

use parry3d_f64::math::Point;
use parry3d_f64::query::{PointQuery, PointQueryWithLocation, Ray, RayCast};
use parry3d_f64::shape::{TriMesh, TriMeshFlags};

use super::{Aabb, Real, Vec3};

#[derive(Clone)]
pub struct MeshSolid {
    mesh: Arc<TriMesh>,
    /// Where it stands: the mesh's vertices moved by this [m] (a moving body's displacement).
    offset: Vec3,
    /// The surface pushed out by this distance [m] (the fill's wall clearance).
    grown: Real,
    volume: Real,
}

/// Why a list of triangles makes no solid.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshError {
    NoTriangles,
    /// A triangle names a vertex that is not in the list (triangle index).
    BadIndex(usize),
    /// An edge (its two vertex indices) is not shared by exactly two triangles going opposite
    /// ways: the surface has a hole there, or a fold, or inconsistent facing.
    OpenEdge(u32, u32),
    /// The surface encloses no volume.
    NoVolume,
    /// The mesh library refused it (its message).
    Rejected(String),
}

impl std::fmt::Display for MeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshError::NoTriangles => write!(f, "it has no triangles"),
            MeshError::BadIndex(t) => write!(f, "triangle {} names a vertex it does not have", t + 1),
            MeshError::OpenEdge(a, b) => write!(
                f,
                "it is not watertight: the edge from vertex {} to vertex {} is not shared by two triangles \
                 facing the same way (a hole, a fold or a flipped triangle)",
                a + 1,
                b + 1
            ),
            MeshError::NoVolume => write!(f, "it encloses no volume"),
            MeshError::Rejected(why) => write!(f, "{why}"),
        }
    }
}

impl MeshSolid {
    /// The solid inside the closed surface of `triangles` (indices into `vertices`), facing
    /// either way consistently. Every edge must be shared by exactly two triangles that run
    /// along it in opposite directions.
    pub fn new(vertices: Vec<Vec3>, mut triangles: Vec<[u32; 3]>) -> Result<MeshSolid, MeshError> {
        if triangles.is_empty() {
            return Err(MeshError::NoTriangles);
        }
        if let Some(t) = triangles.iter().position(|t| t.iter().any(|&i| i as usize >= vertices.len())) {
            return Err(MeshError::BadIndex(t));
        }
        check_closed(&triangles)?;
        // The divergence theorem: positive when the triangles face outwards.
        let volume: Real = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| vertices[i as usize]);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum();
        let extent = bounds_of(&vertices).size().max();
        if volume.abs() <= 1e-12 * extent.powi(3) {
            return Err(MeshError::NoVolume);
        }
        if volume < 0.0 {
            for t in &mut triangles {
                t.swap(1, 2);
            }
        }
        let points = vertices.iter().map(|v| Point::from(*v)).collect();
        let mesh = TriMesh::with_flags(points, triangles, TriMeshFlags::ORIENTED)
            .map_err(|e| MeshError::Rejected(format!("{e:?}")))?;
        Ok(MeshSolid { mesh: Arc::new(mesh), offset: Vec3::zeros(), grown: 0.0, volume: volume.abs() })
    }

    pub fn triangle_count(&self) -> usize {
        self.mesh.indices().len()
    }

    /// Every triangle's corners where the solid stands (facing outwards), the growth left out.
    pub fn triangles(&self) -> impl Iterator<Item = [Vec3; 3]> + '_ {
        self.mesh.triangles().map(|t| [t.a, t.b, t.c].map(|p| p.coords + self.offset))
    }

    pub fn bounds(&self) -> Aabb {
        let b = self.mesh.local_aabb();
        Aabb::new(b.mins.coords + self.offset, b.maxs.coords + self.offset).expanded(self.grown)
    }

    /// The enclosed volume (the growth adds about area × growth, left out: it is a fill's
    /// quarter spacing).
    pub fn volume(&self) -> Real {
        self.volume
    }

    pub fn translated(&self, d: &Vec3) -> MeshSolid {
        MeshSolid { offset: self.offset + d, ..self.clone() }
    }

    pub fn expanded(&self, d: Real) -> MeshSolid {
        MeshSolid { grown: self.grown + d, ..self.clone() }
    }

    /// The nearest point of the (ungrown) surface, and the distance to it, negative inside.
    fn probe(&self, p: &Vec3) -> (Vec3, Real) {
        let local = Point::from(p - self.offset);
        let (projection, _) = self.mesh.project_local_point_and_get_location(&local, false);
        let nearest = projection.point.coords + self.offset;
        let d = (nearest - p).norm();
        (nearest, if projection.is_inside { -d } else { d })
    }

    /// The distance from `p` to the surface, negative inside, less the growth.
    pub fn signed_distance(&self, p: &Vec3) -> Real {
        self.probe(p).1 - self.grown
    }

    pub fn contains(&self, p: &Vec3) -> bool {
        self.signed_distance(p) < 0.0
    }

    pub fn inside_by(&self, p: &Vec3, d: Real) -> bool {
        self.signed_distance(p) < -d
    }

    pub fn distance_outside(&self, p: &Vec3) -> Real {
        self.signed_distance(p).max(0.0)
    }

    /// The nearest point of the ungrown surface.
    pub fn nearest_surface_point(&self, p: &Vec3) -> Vec3 {
        self.probe(p).0
    }

    /// The stretch of z between the lowest and the highest crossing of the vertical line
    /// through (x, y) with the surface.
    pub fn vertical_span(&self, x: Real, y: Real) -> Option<(Real, Real)> {
        let b = self.mesh.local_aabb();
        let below = b.mins.z - 1.0;
        let ray = Ray::new(Point::new(x - self.offset.x, y - self.offset.y, below), Vec3::z());
        let reach = b.maxs.z - below + 1.0;
        let (lo, hi) = self
            .mesh
            .triangles()
            .filter_map(|t| t.cast_local_ray(&ray, reach, false))
            .fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), toi| (lo.min(toi), hi.max(toi)));
        let z = |toi: Real| below + toi + self.offset.z;
        (lo < hi).then(|| (z(lo) - self.grown, z(hi) + self.grown))
    }
}

/// A part of a mesh's surface (open), for the distance to it alone.
pub struct SurfacePart {
    mesh: TriMesh,
    offset: Vec3,
}

impl SurfacePart {
    /// The nearest point of the part to `p`, the distance to it, and the outward unit normal of
    /// the triangle it lies on.
    pub fn nearest(&self, p: &Vec3) -> (Vec3, Real, Vec3) {
        let local = Point::from(p - self.offset);
        let (projection, (triangle, _)) = self.mesh.project_local_point_and_get_location(&local, false);
        let nearest = projection.point.coords + self.offset;
        let normal = self.mesh.triangle(triangle).normal().map_or_else(Vec3::zeros, |n| n.into_inner());
        (nearest, (nearest - p).norm(), normal)
    }

    /// The distinct outward unit normals of the triangles within `reach` of `p`: one for a point
    /// before a face, two by an edge, three or more by a corner.
    pub fn normals_within(&self, p: &Vec3, reach: Real) -> Vec<Vec3> {
        let local = Point::from(p - self.offset);
        let around = parry3d_f64::bounding_volume::Aabb::new(local - Vec3::repeat(reach), local + Vec3::repeat(reach));
        let mut normals: Vec<Vec3> = Vec::new();
        for id in self.mesh.bvh().intersect_aabb(&around) {
            let triangle = self.mesh.triangle(id);
            if triangle.distance_to_local_point(&local, true) > reach {
                continue;
            }
            let Some(n) = triangle.normal().map(|n| n.into_inner()) else { continue };
            if !normals.iter().any(|m| m.dot(&n) > 1.0 - 1e-9) {
                normals.push(n);
            }
        }
        normals
    }
}

impl MeshSolid {
    /// The surface without the triangles that lie in the plane of a face of `tank` (within
    /// `tol`): the part fluid can reach. `None` when nothing is left.
    pub fn surface_off_walls(&self, tank: &Aabb, tol: Real) -> Option<SurfacePart> {
        let on_wall = |t: &[Vec3; 3]| {
            (0..3)
                .any(|k| [tank.min[k], tank.max[k]].iter().any(|&plane| t.iter().all(|v| (v[k] - plane).abs() <= tol)))
        };
        let kept: Vec<[Vec3; 3]> = self.triangles().filter(|t| !on_wall(t)).collect();
        if kept.is_empty() {
            return None;
        }
        let points = kept.iter().flat_map(|t| t.map(|v| Point::from(v - self.offset))).collect();
        let indices = (0..kept.len() as u32).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect();
        let mesh = TriMesh::new(points, indices).ok()?;
        Some(SurfacePart { mesh, offset: self.offset })
    }
}

impl PartialEq for MeshSolid {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.mesh, &other.mesh) && self.offset == other.offset && self.grown == other.grown
    }
}

impl std::fmt::Debug for MeshSolid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshSolid")
            .field("triangles", &self.triangle_count())
            .field("bounds", &self.bounds())
            .field("volume", &self.volume)
            .field("offset", &self.offset)
            .field("grown", &self.grown)
            .finish()
    }
}

/// Every directed edge must be met once by its reverse.
fn check_closed(triangles: &[[u32; 3]]) -> Result<(), MeshError> {
    let mut edges: std::collections::HashMap<(u32, u32), i32> = std::collections::HashMap::new();
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            // +1 for a → b with a < b, −1 for the reverse; a closed, consistently facing surface
            // sums every edge to 0 and meets it exactly twice.
            let (key, sign) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
            *edges.entry(key).or_insert(0) += sign * 16 + 1;
        }
    }
    let mut open: Vec<(u32, u32)> = edges.into_iter().filter(|&(_, v)| v != 2).map(|(k, _)| k).collect();
    open.sort_unstable();
    match open.first() {
        Some(&(a, b)) => Err(MeshError::OpenEdge(a, b)),
        None => Ok(()),
    }
}

fn bounds_of(vertices: &[Vec3]) -> Aabb {
    let first = vertices.first().copied().unwrap_or_else(Vec3::zeros);
    let (lo, hi) = vertices.iter().fold((first, first), |(lo, hi), v| (lo.inf(v), hi.sup(v)));
    Aabb::new(lo, hi)
}

/// The closed surface of the box `b`: 8 corners, 12 triangles facing outwards.
pub fn box_mesh(b: &Aabb) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let vertices = b.corners().to_vec();
    // Each face as two triangles, counter-clockwise seen from outside.
    let faces: [[u32; 4]; 6] = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let triangles = faces.iter().flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]]).collect();
    (vertices, triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> MeshSolid {
        let (v, t) = box_mesh(&Aabb::new(Vec3::new(1.0, 2.0, 0.0), Vec3::new(2.0, 3.0, 0.5)));
        MeshSolid::new(v, t).unwrap()
    }

    #[test]
    fn a_box_mesh_answers_as_the_box() {
        let m = unit_box();
        assert!((m.volume() - 0.5).abs() < 1e-12);
        assert!(m.contains(&Vec3::new(1.5, 2.5, 0.25)));
        assert!(!m.contains(&Vec3::new(0.9, 2.5, 0.25)));
        // Inside near an edge and outside past a corner.
        assert!((m.signed_distance(&Vec3::new(1.1, 2.05, 0.25)) + 0.05).abs() < 1e-12);
        assert!((m.signed_distance(&Vec3::new(2.3, 3.4, 0.25)) - 0.5).abs() < 1e-12);
        let (lo, hi) = m.vertical_span(1.5, 2.5).unwrap();
        assert!(lo.abs() < 1e-12 && (hi - 0.5).abs() < 1e-12, "{lo} {hi}");
        let moved = m.translated(&Vec3::new(0.0, 0.0, 1.0)).expanded(0.1);
        assert!(moved.contains(&Vec3::new(1.5, 2.5, 0.95)));
        assert!((moved.bounds().min - Vec3::new(0.9, 1.9, 0.9)).norm() < 1e-12);
    }

    #[test]
    fn inward_facing_triangles_are_turned_and_a_hole_is_named() {
        let (v, mut t) = box_mesh(&Aabb::new(Vec3::zeros(), Vec3::repeat(1.0)));
        let flipped: Vec<[u32; 3]> = t.iter().map(|x| [x[0], x[2], x[1]]).collect();
        let m = MeshSolid::new(v.clone(), flipped).unwrap();
        assert!(m.contains(&Vec3::repeat(0.5)) && (m.volume() - 1.0).abs() < 1e-12);
        t.pop();
        assert!(matches!(MeshSolid::new(v.clone(), t.clone()), Err(MeshError::OpenEdge(..))));
        // One triangle turned the other way: its edges run the same way as their neighbours'.
        let (v, mut t) = box_mesh(&Aabb::new(Vec3::zeros(), Vec3::repeat(1.0)));
        t[0].swap(1, 2);
        assert!(matches!(MeshSolid::new(v, t), Err(MeshError::OpenEdge(..))));
    }
}
