//! One output frame as a VTK UnstructuredGrid: every particle, fluid then boundary, as a
//! VTK_VERTEX cell, carrying only the fields the scene asked for.
//!
//! The fluid is written at the state the solver last evaluated (`Simulation::view`: predicted
//! positions, velocities and densities, with the pressures and accelerations computed there),
//! the state the probes sample, so a frame and a probe row at the same time agree. Values are
//! written as f32: ample for viewing, half the bytes of f64.

use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, UnstructuredGridPiece, Version, VertexNumbers, Vtk,
};

use sphwave_core::math::{Stored, StoredVec3};
use sphwave_core::solver::Simulation;
use sphwave_frontend::scene::Field;

/// `kind` of a fluid particle.
pub const KIND_FLUID: u8 = 0;
/// `kind` of a boundary particle.
pub const KIND_BOUNDARY: u8 = 1;
/// `body` of a fluid particle, which belongs to no body.
pub const NO_BODY: i32 = -1;

/// The particles of `sim` with `fields` (in the order given), ready to encode.
pub fn particle_frame(sim: &Simulation, fields: &[Field]) -> Vtk {
    let view = sim.view();
    let (fluid, boundary) = (&sim.fluid, &sim.boundary);
    let count = view.positions.len() + boundary.len();
    let points = vectors(view.positions, &boundary.pos);
    let point_data = fields
        .iter()
        .map(|field| match field {
            Field::Velocity => {
                let walls: Vec<StoredVec3> = (0..boundary.len()).map(|k| boundary.velocity(k)).collect();
                Attribute::vectors(name(*field)).with_data(vectors(view.velocities, &walls))
            }
            Field::Pressure => Attribute::scalars(name(*field), 1).with_data(scalars(
                view.pressures,
                &boundary.pressure,
                boundary.len(),
                0.0,
            )),
            Field::Density => {
                let rest = boundary.rest_density as Stored;
                Attribute::scalars(name(*field), 1).with_data(scalars(
                    view.densities,
                    &boundary.rho_pred,
                    boundary.len(),
                    rest,
                ))
            }
            Field::Kind => Attribute::scalars(name(*field), 1).with_data(per_kind(
                view.positions.len(),
                boundary.len(),
                |_| KIND_FLUID,
                |_| KIND_BOUNDARY,
            )),
            Field::Body => Attribute::scalars(name(*field), 1).with_data(per_kind(
                view.positions.len(),
                boundary.len(),
                |_| NO_BODY,
                |k| boundary.body[k] as i32,
            )),
            // Walls are not integrated: their acceleration is not computed, written as zero.
            Field::Acceleration => {
                Attribute::vectors(name(*field)).with_data(vectors_then_zeros(&fluid.acc, boundary.len()))
            }
            // The fluid has no normal; zero keeps one array for all points.
            Field::Normal => {
                Attribute::vectors(name(*field)).with_data(zeros_then_vectors(view.positions.len(), &boundary.normal))
            }
        })
        .collect();
    Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: points.into(),
            cells: vertex_cells(count),
            data: Attributes { point: point_data, cell: Vec::new() },
        }),
    }
}

/// The array name of `field`, as the scenario spells it.
fn name(field: Field) -> &'static str {
    Field::ALL.iter().find(|(f, _)| *f == field).map_or("unknown", |(_, n)| n)
}

/// One VTK_VERTEX cell per point, so ParaView draws every particle.
fn vertex_cells(count: usize) -> Cells {
    Cells {
        cell_verts: VertexNumbers::XML {
            connectivity: (0..count as u64).collect(),
            offsets: (1..=count as u64).collect(),
        },
        types: vec![CellType::Vertex; count],
    }
}

/// Fluid then boundary vectors, flattened x, y, z.
fn vectors(fluid: &[StoredVec3], boundary: &[StoredVec3]) -> Vec<f32> {
    fluid.iter().chain(boundary).flat_map(|v| [f32_of(v.x), f32_of(v.y), f32_of(v.z)]).collect()
}

/// Fluid then boundary scalars; `absent` for every boundary particle where the boundary model
/// does not evolve the quantity (its array is empty).
fn scalars(fluid: &[Stored], boundary: &[Stored], boundary_count: usize, absent: Stored) -> Vec<f32> {
    let walls = (0..boundary_count).map(|k| boundary.get(k).copied().unwrap_or(absent));
    fluid.iter().copied().chain(walls).map(f32_of).collect()
}

/// A value per fluid particle, then per boundary particle.
fn per_kind<T>(
    fluid: usize,
    boundary: usize,
    of_fluid: impl Fn(usize) -> T,
    of_boundary: impl Fn(usize) -> T,
) -> Vec<T> {
    (0..fluid).map(of_fluid).chain((0..boundary).map(of_boundary)).collect()
}

/// Fluid vectors, then a zero per boundary particle.
fn vectors_then_zeros(fluid: &[StoredVec3], boundary: usize) -> Vec<f32> {
    let zeros = std::iter::repeat_n(StoredVec3::zeros(), boundary);
    fluid.iter().copied().chain(zeros).flat_map(|v| [f32_of(v.x), f32_of(v.y), f32_of(v.z)]).collect()
}

/// A zero per fluid particle, then the boundary vectors.
fn zeros_then_vectors(fluid: usize, boundary: &[StoredVec3]) -> Vec<f32> {
    let zeros = std::iter::repeat_n(StoredVec3::zeros(), fluid);
    zeros.chain(boundary.iter().copied()).flat_map(|v| [f32_of(v.x), f32_of(v.y), f32_of(v.z)]).collect()
}

/// A stored value as VTK's f32 (a no-op unless fields are stored in f64).
#[allow(clippy::unnecessary_cast)]
#[inline(always)]
fn f32_of(x: Stored) -> f32 {
    x as f32
}
