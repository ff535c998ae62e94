//! One layer of one body's boundary particles, whatever the body's shape: the shell of a box
//! (the tank, a box obstacle, a gate plate), the tube and discs of a cylinder, a prism's
//! outline moved in, or a mesh's lattice points set to their layer's depth.

use crate::math::{Real, Vec3};

use super::cylinder_shell::CylinderShell;
use super::mesh_shell::MeshShell;
use super::prism_shell::PrismShell;
use super::shell::LayerShell;

#[derive(Debug, Clone)]
pub(crate) enum BodyLayer {
    Box(LayerShell),
    Cylinder(CylinderShell),
    Prism(PrismShell),
    Mesh(MeshShell),
}

impl BodyLayer {
    /// The layer's tag: 0 for the one nearest the wall surface.
    pub(crate) fn layer(&self) -> u8 {
        match self {
            BodyLayer::Box(s) => s.layer,
            BodyLayer::Cylinder(s) => s.layer,
            BodyLayer::Prism(s) => s.layer,
            BodyLayer::Mesh(s) => s.layer,
        }
    }

    pub(crate) fn count(&self) -> u64 {
        match self {
            BodyLayer::Box(s) => s.count(),
            BodyLayer::Cylinder(s) => s.count(),
            BodyLayer::Prism(s) => s.count(),
            BodyLayer::Mesh(s) => s.count(),
        }
    }

    /// Calls `emit(position, unit normal)` for every point of the layer.
    pub(crate) fn for_each(&self, emit: impl FnMut(Vec3, Vec3)) {
        match self {
            BodyLayer::Box(s) => s.for_each(emit),
            BodyLayer::Cylinder(s) => s.for_each(emit),
            BodyLayer::Prism(s) => s.for_each(emit),
            BodyLayer::Mesh(s) => s.for_each(emit),
        }
    }

    /// The same layer for a 2D scene: its points in the plane y = 0.
    pub(crate) fn in_plane(self) -> Self {
        match self {
            BodyLayer::Box(s) => BodyLayer::Box(s.in_plane()),
            BodyLayer::Cylinder(s) => BodyLayer::Cylinder(s.in_plane()),
            BodyLayer::Prism(s) => BodyLayer::Prism(s.in_plane()),
            // A mesh is a 3D body: the language refuses one in a 2D scene.
            BodyLayer::Mesh(s) => BodyLayer::Mesh(s),
        }
    }

    /// The same layer without its points outside `[min, max]` along `axis`.
    pub(crate) fn clipped_along(self, axis: usize, min: Real, max: Real) -> Self {
        match self {
            BodyLayer::Box(s) => BodyLayer::Box(s.clipped_along(axis, min, max)),
            BodyLayer::Cylinder(s) => BodyLayer::Cylinder(s.clipped_along(axis, min, max)),
            BodyLayer::Prism(s) => BodyLayer::Prism(s.clipped_along(axis, min, max)),
            BodyLayer::Mesh(s) => BodyLayer::Mesh(s.clipped_along(axis, min, max)),
        }
    }
}
