//! The state at t = 0 from the particle fill: at rest, with densities in hydrostatic balance so
//! the run does not start with a pressure shock.

use super::ghost_nodes::ghost_offsets;
use super::models::{EquationOfState, WallTraits};
use super::physics::Physics;
use super::state::{BoundaryState, FluidState, WallSite};
use crate::math::{narrow, Real, Solid, Stored, StoredVec3, SurfacePart, Vec3};
use crate::particles::{BoundarySet, FluidSet};
use crate::scene::{BodyId, BodyKind, MotionPath, Scene, ViscousTerm};

/// The hydrostatic pressure ρ0 |g| (H − z) at `p`, H the top of the tallest water volume whose
/// footprint covers p (0 where no water stands above).
fn hydrostatic_pressure(scene: &Scene, p: &Vec3, margin: Real) -> Real {
    let g = scene.solver.gravity.norm();
    let top = scene
        .water
        .iter()
        .filter(|w| {
            let r = &w.region;
            p.x >= r.min.x - margin && p.x <= r.max.x + margin && p.y >= r.min.y - margin && p.y <= r.max.y + margin
        })
        .map(|w| w.region.max.z)
        .fold(Real::NEG_INFINITY, Real::max);
    if top.is_finite() {
        (scene.fluid.density * g * (top - p.z)).max(0.0)
    } else {
        0.0
    }
}

/// Densities whose pressures are `targets`, by bisection on the equation of state (called in
/// batches, so it works for any plugin, not only those with a closed-form inverse). Batches of
/// a few thousand keep the scratch arrays small beside the particle state.
fn invert_eos(eos: &dyn EquationOfState, rho0: Real, targets: &[Real]) -> Result<Vec<Real>, String> {
    const BATCH: usize = 4096;
    let mut densities = Vec::with_capacity(targets.len());
    let (mut lo, mut hi, mut p) = (Vec::new(), Vec::new(), Vec::new());
    for batch in targets.chunks(BATCH) {
        lo.clear();
        lo.resize(batch.len(), 0.5 * rho0);
        hi.clear();
        hi.resize(batch.len(), 2.0 * rho0);
        let start = densities.len();
        densities.resize(start + batch.len(), rho0);
        let mid = &mut densities[start..];
        p.resize(batch.len(), 0.0);
        // 0.5 to 2 ρ0: room for a sound speed so low that water compresses by tens of percent
        // under its own weight (the health monitor then says so at the first step); 62 halvings
        // resolve it to a few 1e-16 ρ0.
        for _ in 0..62 {
            for i in 0..mid.len() {
                mid[i] = 0.5 * (lo[i] + hi[i]);
            }
            eos.pressure(mid, &mut p)?;
            for i in 0..mid.len() {
                if p[i] < batch[i] {
                    lo[i] = mid[i];
                } else {
                    hi[i] = mid[i];
                }
            }
        }
    }
    Ok(densities)
}

pub fn initial_fluid(scene: &Scene, filled: FluidSet, eos: &dyn EquationOfState) -> Result<FluidState, String> {
    let pos = filled.positions;
    let n = pos.len();
    let targets: Vec<Real> = pos.iter().map(|p| hydrostatic_pressure(scene, p, 0.0)).collect();
    let rho = invert_eos(eos, scene.fluid.density, &targets)?;
    drop(targets);
    Ok(FluidState {
        id: (0..n as u32).collect(),
        pos_pred: pos.iter().map(narrow).collect(),
        vel: vec![StoredVec3::zeros(); n],
        vel_pred: vec![StoredVec3::zeros(); n],
        rho_pred: rho.iter().map(|&r| r as Stored).collect(),
        rho,
        // Stored only for the output that reads it (`Scene::reads_fluid_pressure`).
        pressure: if scene.reads_fluid_pressure() { vec![0.0; n] } else { Vec::new() },
        pressure_term: vec![0.0; n],
        acc: vec![StoredVec3::zeros(); n],
        drho: vec![0.0; n],
        halo: Vec::new(),
        pos,
    })
}

pub fn initial_boundary(
    scene: &Scene,
    filled: BoundarySet,
    eos: &dyn EquationOfState,
    traits: WallTraits,
    ph: &Physics,
) -> Result<BoundaryState, String> {
    let b = &filled;
    let joins_sums = traits.joins_sums;
    // Densities only where the model evolves them; elsewhere every wall particle is at ρ0.
    let rho = if joins_sums {
        // Walls under water carry the pressure of the water above them.
        let margin = 4.0 * ph.spacing;
        let targets: Vec<Real> = b.positions.iter().map(|p| hydrostatic_pressure(scene, p, margin)).collect();
        invert_eos(eos, scene.fluid.density, &targets)?
    } else {
        Vec::new()
    };
    let pos: Vec<StoredVec3> = b.positions.iter().map(narrow).collect();
    let normal: Vec<StoredVec3> = b.normals.iter().map(narrow).collect();
    // A mesh body's surface off the tank walls, for the faces each of its particles stands by.
    let surfaces: Vec<Option<SurfacePart>> = scene
        .bodies
        .iter()
        .map(|body| match &body.kind {
            BodyKind::Obstacle { shape: Solid::Mesh(m) } => m.surface_off_walls(&scene.tank.shape, 1e-9 * ph.spacing),
            _ => None,
        })
        .collect();
    // Morris's viscous term takes a wall particle's depth behind the surface from its ghost
    // offset (its no-slip extrapolation, `rates.rs`).
    let ghost_offset = match traits.ghost_state || ph.viscous_term == ViscousTerm::Morris {
        true => ghost_offsets(scene, b, traits.first_layer_depth, ph.spacing),
        false => Vec::new(),
    };
    let turns = scene.bodies_turn();
    Ok(BoundaryState {
        rest: if scene.walls_move() { pos.clone() } else { Vec::new() },
        particle_vel: if turns { vec![StoredVec3::zeros(); pos.len()] } else { Vec::new() },
        rest_normal: if turns { normal.clone() } else { Vec::new() },
        rest_ghost_offset: if turns { ghost_offset.clone() } else { Vec::new() },
        pos,
        body_vel: vec![StoredVec3::zeros(); scene.bodies.len()],
        site: b
            .positions
            .iter()
            .zip(&normal)
            .zip(&b.body)
            .map(|((p, n), body)| turned_site(scene, *body, site_of(scene, *body, p, n, ph, &surfaces)))
            .collect(),
        normal,
        body: b.body.iter().map(|id| id.0 as u32).collect(),
        rho_pred: rho.iter().map(|&r| r as Stored).collect(),
        pressure: vec![0.0; rho.len()],
        drho: vec![0.0; rho.len()],
        rho,
        ghost_offset,
        rest_density: scene.fluid.density,
        pair_velocity: Vec::new(),
    })
}

/// The wall site of a boundary particle: from its normal, and one dimension up on a free top
/// edge (the rim of an open tank, the top of a solid that reaches it, a gate plate's top), where
/// fluid can pass over the wall. There a face particle is an edge along the rim and a corner
/// edge a vertex, so a particle flowing over the rim is pushed by its distance to the rim, not
/// by its (vanishing) distance to the wall's plane: the face distance of eq. (9) goes to zero
/// just above the rim, where S(q) is at its cap (10²⁴ for s = 8).
///
/// A cylinder's and a prism's particles are faces, whatever their normal: a curved or slanted
/// wall is, near each of its particles, the plane through it normal to its normal (rims and
/// corners are not treated as edges). A mesh's particle is a face unless it stands by two faces
/// that meet along a coordinate axis (an edge along that axis, as a box's corner particle) or by
/// three or more faces normal to the axes (a vertex).
fn site_of(
    scene: &Scene,
    body: BodyId,
    p: &Vec3,
    n: &StoredVec3,
    ph: &Physics,
    surfaces: &[Option<SurfacePart>],
) -> WallSite {
    if let BodyKind::Obstacle { shape } = &scene.body(body).kind {
        if let (Solid::Mesh(_), Some(surface)) = (shape, &surfaces[body.0]) {
            return mesh_site(surface, p, ph.spacing);
        }
        if shape.as_box().is_none() {
            return WallSite::Face;
        }
    }
    let site = WallSite::from_normal(n);
    let tol = 1e-6 * ph.spacing;
    let tank_top = scene.tank.shape.max.z;
    let open = scene.tank.open_top;
    let top = match &scene.body(body).kind {
        BodyKind::Tank if open => Some(tank_top),
        BodyKind::Obstacle { shape } if open && shape.bounds().max.z >= tank_top - tol => Some(shape.bounds().max.z),
        // A gate plate's top is free unless it meets a closed lid.
        BodyKind::Gate(g) if g.top < tank_top - tol || open => Some(g.top),
        _ => None,
    };
    if !top.is_some_and(|top| p.z >= top - tol) {
        return site;
    }
    match site {
        WallSite::Face if n.x.abs() > n.y.abs() => WallSite::Edge(1),
        WallSite::Face if n.y.abs() > 0.0 => WallSite::Edge(0),
        WallSite::Edge(2) => WallSite::Vertex,
        other => other,
    }
}

/// The site of a particle of a body that turns about a hinge: an edge along the hinge's axis
/// stays such an edge (the turn keeps its direction), an edge along another axis becomes a
/// vertex (its line no longer runs along a coordinate axis, which `WallSite::Edge` assumes; a
/// vertex's distance, to the particle itself, holds in any orientation). Faces are read from
/// the normal, which turns with the body.
fn turned_site(scene: &Scene, body: BodyId, site: WallSite) -> WallSite {
    let Some(MotionPath::About { axis, .. }) = scene.body(body).motion.as_ref().map(|m| m.path) else {
        return site;
    };
    match site {
        WallSite::Edge(along) if (axis[along as usize].abs() - 1.0).abs() > 1e-12 => WallSite::Vertex,
        other => other,
    }
}

/// The site of a mesh body's particle at `p` from the faces at its depth (see [`site_of`]).
fn mesh_site(surface: &SurfacePart, p: &Vec3, spacing: Real) -> WallSite {
    let (_, depth, _) = surface.nearest(p);
    let faces = surface.normals_within(p, depth + 1e-6 * spacing);
    let on_axis = |v: &Vec3| (0..3).find(|&a| v[a].abs() > 1.0 - 1e-9);
    match faces.as_slice() {
        [a, b] => match a.cross(b).try_normalize(1e-12).as_ref().and_then(on_axis) {
            Some(axis) => WallSite::Edge(axis as u8),
            None => WallSite::Face,
        },
        [_, _, _, ..] if faces.iter().all(|f| on_axis(f).is_some()) => WallSite::Vertex,
        _ => WallSite::Face,
    }
}
