//! A body from an STL file (binary or ASCII, read with the `stl_io` crate): its triangles
//! checked to close a volume, scaled to metres, turned and placed.

use nalgebra::Rotation3;
use sphwave_core::math::{MeshSolid, Real, Vec3};

/// Where a mesh read from a file stands: its coordinates times `unit` [m], turned by `rotate`
/// (about x, then y, then z, through the file's origin) [rad], then moved by `translate` [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub unit: Real,
    pub rotate: Vec3,
    pub translate: Vec3,
}

/// The solid the STL `bytes` enclose, placed; or what is wrong with the file.
pub fn read_stl_solid(bytes: &[u8], placement: &Placement) -> Result<MeshSolid, String> {
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(bytes)).map_err(|e| format!("it is not an STL file: {e}"))?;
    // stl_io's own check: no triangle without area, every edge met by its reverse.
    mesh.validate().map_err(|e| format!("it does not enclose a volume: {e}"))?;
    let turn = Rotation3::from_euler_angles(placement.rotate.x, placement.rotate.y, placement.rotate.z);
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| turn * Vec3::new(decimal(v[0]), decimal(v[1]), decimal(v[2])) * placement.unit + placement.translate)
        .collect();
    let triangles = mesh.faces.iter().map(|f| f.vertices.map(|i| u32::try_from(i).unwrap_or(u32::MAX))).collect();
    MeshSolid::new(vertices, triangles).map_err(|e| e.to_string())
}

/// An STL coordinate (an f32) as the shortest decimal that reads back as it: the value the file
/// was written with. `0.3` is stored as 0.300000011920929, which widened as it stands would put a
/// body's face 1.2·10⁻⁸ m past a tank wall at 0.3 m.
fn decimal(v: f32) -> Real {
    v.to_string().parse().unwrap_or(v as Real)
}
