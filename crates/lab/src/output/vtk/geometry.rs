//! The solids and the probe points as VTK PolyData: the tank's faces (the open top left out) and
//! each fixed obstacle's faces (a box's six, a cylinder's facets and ends, a prism's sides and
//! ends, a mesh's triangles), written once when the run starts; each moving gate's plate at
//! its current lift and each moving obstacle's faces where it stands, written with every frame;
//! each polygon carrying the index of its body; and the points where probes sample.

use vtkio::model::{Attribute, Attributes, ByteOrder, DataSet, PolyDataPiece, Version, VertexNumbers, Vtk};

use sphwave_core::math::{Aabb, Cylinder, Prism, Solid, Vec3};
use sphwave_core::probes::SurfaceGauge;
use sphwave_frontend::scene::{BodyKind, BodyPose, Gate, GateMotion, ProbeKind, Scene};

/// Polygons with their corners, and the body each belongs to.
#[derive(Default)]
struct Surfaces {
    points: Vec<Vec3>,
    /// Corner indices of each polygon.
    polygons: Vec<Vec<u64>>,
    body: Vec<i32>,
}

impl Surfaces {
    fn push(&mut self, corners: &[Vec3], body: usize) {
        let first = self.points.len() as u64;
        self.points.extend_from_slice(corners);
        self.polygons.push((first..first + corners.len() as u64).collect());
        self.body.push(body as i32);
    }
}

/// The fixed solids of `scene` (tank and obstacles at rest) as polygons with a cell field `body`
/// (the body's index). Gates and obstacles with a motion move: see [`moving_surfaces`].
pub fn solid_surfaces(scene: &Scene) -> Vtk {
    let mut s = Surfaces::default();
    for (index, body) in scene.bodies.iter().enumerate() {
        match &body.kind {
            BodyKind::Tank => box_faces(&mut s, &scene.tank.shape, index, scene.tank.open_top),
            BodyKind::Obstacle { shape } if body.motion.is_none() => solid_faces(&mut s, shape, index),
            BodyKind::Obstacle { .. } => {}
            BodyKind::Gate(_) => {}
        }
    }
    surfaces_data(s)
}

/// The plates of the gates that exist (an instant gate has none), each raised by its lift in
/// `lifts` (body index, lift [m]), and the moving obstacles, each where its pose in `poses`
/// (body index, pose) puts it; `None` when nothing in the scene moves.
pub fn moving_surfaces(scene: &Scene, lifts: &[(usize, f64)], poses: &[(usize, BodyPose)]) -> Option<Vtk> {
    let mut s = Surfaces::default();
    for (index, gate) in scene.gates().map(|(id, g)| (id.0, g)) {
        let lift = lifts.iter().find(|(b, _)| *b == index).map_or(0.0, |(_, l)| *l);
        gate_plate(&mut s, gate, &scene.tank.shape, index, lift);
    }
    for (index, shape) in scene.obstacles().map(|(id, shape)| (id.0, shape)) {
        if scene.bodies[index].motion.is_none() {
            continue;
        }
        match poses.iter().find(|(b, _)| *b == index).map(|(_, pose)| pose) {
            Some(BodyPose::Shifted { offset, .. }) => solid_faces(&mut s, &shape.translated(offset), index),
            Some(turned) => {
                // The rest shape's faces, their corners turned.
                let first = s.points.len();
                solid_faces(&mut s, shape, index);
                s.points[first..].iter_mut().for_each(|x| *x = turned.place(x));
            }
            None => solid_faces(&mut s, shape, index),
        }
    }
    (!s.polygons.is_empty()).then(|| surfaces_data(s))
}

fn surfaces_data(s: Surfaces) -> Vtk {
    let (connectivity, offsets) = vertex_numbers(&s.polygons);
    poly_data(PolyDataPiece {
        points: flatten(&s.points).into(),
        polys: Some(VertexNumbers::XML { connectivity, offsets }),
        data: Attributes { point: Vec::new(), cell: vec![Attribute::scalars("body", 1).with_data(s.body)] },
        ..Default::default()
    })
}

/// The points where velocity, pressure and surface probes sample, with a point field `probe`
/// (the probe's index in the scenario); a surface probe's point is the foot of the stretch it
/// measures in (the floor, or the top of the solid under it). `None`
/// when no probe has a location (force probes are about a body, drawn by `solid_surfaces`).
pub fn probe_points(scene: &Scene) -> Option<Vtk> {
    let located: Vec<(i32, Vec3)> = scene
        .probes
        .iter()
        .enumerate()
        .filter_map(|(i, p)| match p.kind {
            ProbeKind::Velocity { at } | ProbeKind::Pressure { at, .. } => Some((i as i32, at)),
            ProbeKind::SurfaceHeight { x, y } => {
                Some((i as i32, Vec3::new(x, y, SurfaceGauge::in_scene(scene, x, y).from)))
            }
            ProbeKind::Force { .. } | ProbeKind::Front => None,
        })
        .collect();
    if located.is_empty() {
        return None;
    }
    let points: Vec<Vec3> = located.iter().map(|(_, p)| *p).collect();
    let singles: Vec<Vec<u64>> = (0..points.len() as u64).map(|i| vec![i]).collect();
    let (connectivity, offsets) = vertex_numbers(&singles);
    Some(poly_data(PolyDataPiece {
        points: flatten(&points).into(),
        verts: Some(VertexNumbers::XML { connectivity, offsets }),
        data: Attributes {
            point: vec![Attribute::scalars("probe", 1).with_data(located.iter().map(|(i, _)| *i).collect::<Vec<_>>())],
            cell: Vec::new(),
        },
        ..Default::default()
    }))
}

fn solid_faces(s: &mut Surfaces, solid: &Solid, body: usize) {
    match solid {
        Solid::Box(b) => box_faces(s, b, body, false),
        Solid::Cylinder(c) => cylinder_faces(s, c, body),
        Solid::Prism(p) => prism_faces(s, p, body),
        Solid::Mesh(m) => m.triangles().for_each(|t| s.push(&t, body)),
    }
}

/// A prism's sides as quads, one per edge of its profile, and its two ends as polygons.
fn prism_faces(s: &mut Surfaces, p: &Prism, body: usize) {
    let (y0, y1) = p.y_extent();
    for (a, b) in p.edges() {
        s.push(
            &[
                Vec3::new(a[0], y0, a[1]),
                Vec3::new(b[0], y0, b[1]),
                Vec3::new(b[0], y1, b[1]),
                Vec3::new(a[0], y1, a[1]),
            ],
            body,
        );
    }
    for y in [y0, y1] {
        let end: Vec<Vec3> = p.corners().iter().map(|c| Vec3::new(c[0], y, c[1])).collect();
        s.push(&end, body);
    }
}

/// Facets of a cylinder drawn in ParaView: 64 around (a chord error of 0.12 % of the radius).
const CYLINDER_FACETS: usize = 64;

/// A cylinder's curved side as quads and its two ends as polygons.
fn cylinder_faces(s: &mut Surfaces, c: &Cylinder, body: usize) {
    let [u, v] = c.across();
    let (lo, hi) = c.ends();
    let rim = |along: f64| -> Vec<Vec3> {
        (0..CYLINDER_FACETS)
            .map(|i| {
                let (sin, cos) = (std::f64::consts::TAU * i as f64 / CYLINDER_FACETS as f64).sin_cos();
                let mut p = c.base;
                p[c.axis] = along;
                p[u] += c.radius * cos;
                p[v] += c.radius * sin;
                p
            })
            .collect()
    };
    let (low, high) = (rim(lo), rim(hi));
    for i in 0..CYLINDER_FACETS {
        let j = (i + 1) % CYLINDER_FACETS;
        s.push(&[low[i], low[j], high[j], high[i]], body);
    }
    s.push(&low, body);
    s.push(&high, body);
}

/// The six faces of `b` (five without the top), as quads.
fn box_faces(s: &mut Surfaces, b: &Aabb, body: usize, open_top: bool) {
    let corner =
        |i: usize, j: usize, k: usize| Vec3::new([b.min.x, b.max.x][i], [b.min.y, b.max.y][j], [b.min.z, b.max.z][k]);
    // Each face: the axis it is normal to and which side.
    for axis in 0..3 {
        for side in 0..2 {
            if open_top && axis == 2 && side == 1 {
                continue;
            }
            let at = |u: usize, v: usize| match axis {
                0 => corner(side, u, v),
                1 => corner(u, side, v),
                _ => corner(u, v, side),
            };
            s.push(&[at(0, 0), at(1, 0), at(1, 1), at(0, 1)], body);
        }
    }
}

/// A gate's plate: the tank's cross-section at the gate's position, from the floor to its top,
/// raised by `lift`. An instant gate is gone at t = 0 and has none.
fn gate_plate(s: &mut Surfaces, gate: &Gate, tank: &Aabb, body: usize, lift: f64) {
    if gate.motion == GateMotion::Instant {
        return;
    }
    let across = 1 - gate.axis; // the other horizontal axis
    let at = |u: f64, z: f64| {
        let mut p = Vec3::new(0.0, 0.0, z);
        p[gate.axis] = gate.position;
        p[across] = u;
        p
    };
    let (lo, hi) = (tank.min[across], tank.max[across]);
    let (bottom, top) = (tank.min.z + lift, gate.top + lift);
    s.push(&[at(lo, bottom), at(hi, bottom), at(hi, top), at(lo, top)], body);
}

/// XML topology: every cell's corners in a row, and the end of each cell in that row.
fn vertex_numbers(cells: &[Vec<u64>]) -> (Vec<u64>, Vec<u64>) {
    let connectivity: Vec<u64> = cells.iter().flatten().copied().collect();
    let offsets = cells
        .iter()
        .scan(0u64, |end, c| {
            *end += c.len() as u64;
            Some(*end)
        })
        .collect();
    (connectivity, offsets)
}

fn flatten(points: &[Vec3]) -> Vec<f64> {
    points.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
}

fn poly_data(piece: PolyDataPiece) -> Vtk {
    Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(piece),
    }
}
