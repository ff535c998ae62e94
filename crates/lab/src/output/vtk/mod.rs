//! VTK files for ParaView: a `.vtu` of the particles per frame, the `.pvd` collection that
//! lists the frames with their times, and the solids and probe points as `.vtp` PolyData.

mod collection;
mod frames;
mod geometry;
mod writer;
mod xml_file;

pub use collection::Collection;
pub use frames::particle_frame;
pub use geometry::{probe_points, solid_surfaces};
pub use writer::VtkWriter;
