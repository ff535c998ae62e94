//! The solver's part of a checkpoint: every per-particle array of the fluid and the walls in
//! their current order, the step's scalars, each moving gate's lift and each moving obstacle's
//! displacement. Arrays that the next
//! step recomputes are saved too, so a restored simulation answers `view()` exactly as the
//! saved one did.

use super::simulation::Simulation;
use super::state::WallSite;
use super::StepLimit;
use crate::checkpoint::{Decoder, Encoder};
use crate::math::{Stored, StoredVec3, Vec3};
use crate::scene::{BodyMotion, BodyPose, MotionPath, Turn};

impl Simulation {
    /// Append the state to `e`.
    pub fn save(&self, e: &mut Encoder) {
        let f = &self.fluid;
        e.u32s(&f.id);
        e.vec3s(&f.pos);
        e.stored_vec3s(&f.vel);
        e.reals(&f.rho);
        e.stored_vec3s(&f.pos_pred);
        e.stored_vec3s(&f.vel_pred);
        e.stored(&f.rho_pred);
        e.stored(&f.pressure);
        e.stored(&f.pressure_term);
        e.stored_vec3s(&f.acc);
        e.stored(&f.drho);
        let b = &self.boundary;
        e.stored_vec3s(&b.pos);
        e.stored(&rest_slot(&b.rest, !self.obstacles.is_empty()));
        e.stored_vec3s(&b.body_vel);
        e.stored_vec3s(&b.normal);
        e.u32s(&b.body);
        e.reals(&b.rho);
        e.stored(&b.rho_pred);
        e.stored(&b.pressure);
        e.stored(&b.drho);
        e.f64(self.time);
        e.u64(self.steps);
        e.f64(self.dt);
        e.f64(self.last_dt);
        e.u64(match self.dt_limit {
            StepLimit::Acoustic => 0,
            StepLimit::Viscous => 1,
            StepLimit::BodyForce => 2,
        });
        e.vec3s(&self.body_forces);
        e.u64(self.interactions);
        e.f64(self.max_acceleration);
        e.reals(&self.gates.iter().flat_map(|g| [g.lift, g.speed]).collect::<Vec<_>>());
        // Last, and only where kept (a wall-state model, Morris's viscous term), so that every
        // other checkpoint is as before.
        if !self.boundary.ghost_offset.is_empty() {
            e.stored_vec3s(&self.boundary.ghost_offset);
        }
        if !self.obstacles.is_empty() {
            e.vec3s(&self.obstacles.iter().flat_map(|o| pose_slots(&o.pose)).collect::<Vec<_>>());
        }
        // Only where a body turns: its particles' own velocities and their rest normals and
        // ghost offsets, which the turned ones are computed from.
        if !self.boundary.particle_vel.is_empty() {
            e.stored_vec3s(&self.boundary.particle_vel);
            e.stored_vec3s(&self.boundary.rest_normal);
            e.stored_vec3s(&self.boundary.rest_ghost_offset);
        }
        // Format 2: where walls move they are re-sorted, so their sites are in the order of
        // the save, not the fresh fill's.
        if !self.boundary.rest.is_empty() {
            e.u32s(&self.boundary.site.iter().map(|s| site_code(*s)).collect::<Vec<_>>());
        }
    }

    /// Take the state saved by [`Simulation::save`] of the same scene; the simulation must have
    /// been built from that scene (same particle counts, bodies and gates).
    pub fn restore(&mut self, d: &mut Decoder) -> Result<(), String> {
        let (fluid_count, boundary_count) = (self.fluid.len(), self.boundary.len());
        let same = |what: &str, n: usize, want: usize| {
            if n == want {
                Ok(())
            } else {
                Err(format!("the checkpoint holds {n} {what}, this scene has {want}"))
            }
        };
        let f = &mut self.fluid;
        f.id = d.u32s()?;
        // Fewer than the fill made when the health monitor excluded some (past the density
        // limit); never more.
        if f.id.len() > fluid_count {
            return Err(format!("the checkpoint holds {} fluid particles, this scene has {fluid_count}", f.id.len()));
        }
        let fluid_count = f.id.len();
        f.pos = d.vec3s()?;
        f.vel = d.stored_vec3s()?;
        f.rho = d.reals()?;
        f.pos_pred = d.stored_vec3s()?;
        f.vel_pred = d.stored_vec3s()?;
        f.rho_pred = d.stored()?;
        f.pressure = d.stored()?;
        f.pressure_term = d.stored()?;
        f.acc = d.stored_vec3s()?;
        f.drho = d.stored()?;
        for (what, n) in [("positions", f.pos.len()), ("velocities", f.vel.len()), ("densities", f.rho.len())] {
            same(&format!("fluid {what}"), n, fluid_count)?;
        }
        let b = &mut self.boundary;
        let rest_len = b.rest.len();
        let obstacles_move = !self.obstacles.is_empty();
        let rho_len = b.rho.len();
        b.pos = d.stored_vec3s()?;
        same("boundary particles", b.pos.len(), boundary_count)?;
        let rest = d.stored()?;
        b.body_vel = d.stored_vec3s()?;
        b.normal = d.stored_vec3s()?;
        b.body = d.u32s()?;
        b.rho = d.reals()?;
        b.rho_pred = d.stored()?;
        b.pressure = d.stored()?;
        b.drho = d.stored()?;
        b.rest = rest_from_slot(&rest, &b.pos, rest_len, obstacles_move)?;
        same("wall densities", b.rho.len(), rho_len)?;
        // The wall sites are the scene's geometry, set at the start (`setup::site_of`): kept
        // where the walls never move (the same particles in the same order), read back at the
        // end where they do; never read again from the normals, which cannot tell a rim's edge
        // or a cylinder's face.
        self.time = d.f64()?;
        self.steps = d.u64()?;
        self.dt = d.f64()?;
        self.last_dt = d.f64()?;
        self.dt_limit = match d.u64()? {
            0 => StepLimit::Acoustic,
            1 => StepLimit::Viscous,
            2 => StepLimit::BodyForce,
            other => return Err(format!("unknown time step limit {other}")),
        };
        self.body_forces = d.vec3s()?;
        same("bodies", self.body_forces.len(), self.body_count)?;
        self.interactions = d.u64()?;
        self.max_acceleration = d.f64()?;
        let lifts = d.reals()?;
        same("gate lifts", lifts.len(), 2 * self.gates.len())?;
        for (g, pair) in self.gates.iter_mut().zip(lifts.chunks_exact(2)) {
            (g.lift, g.speed) = (pair[0], pair[1]);
        }
        if !self.boundary.ghost_offset.is_empty() {
            self.boundary.ghost_offset = d.stored_vec3s()?;
            same("ghost offsets", self.boundary.ghost_offset.len(), boundary_count)?;
        }
        if !self.obstacles.is_empty() {
            let states = d.vec3s()?;
            same("moving obstacles' states", states.len(), 2 * self.obstacles.len())?;
            for (o, pair) in self.obstacles.iter_mut().zip(states.chunks_exact(2)) {
                o.pose = pose_from_slots(&o.motion, pair);
            }
        }
        if !self.boundary.particle_vel.is_empty() {
            let b = &mut self.boundary;
            b.particle_vel = d.stored_vec3s()?;
            same("wall velocities", b.particle_vel.len(), boundary_count)?;
            b.rest_normal = d.stored_vec3s()?;
            same("wall rest normals", b.rest_normal.len(), boundary_count)?;
            let ghosts = b.ghost_offset.len();
            b.rest_ghost_offset = d.stored_vec3s()?;
            same("wall rest ghost offsets", b.rest_ghost_offset.len(), ghosts)?;
        }
        // A format-1 checkpoint has no sites: its walls keep the fresh fill's (as that format's
        // resume did, exact unless a repulsive wall moved).
        if !self.boundary.rest.is_empty() && d.format() >= 2 {
            let codes = d.u32s()?;
            same("wall sites", codes.len(), boundary_count)?;
            self.boundary.site = codes.into_iter().map(site_from_code).collect::<Result<_, _>>()?;
        }
        // The grids index the arrays as they now stand (both already in cell order).
        self.sort_boundary();
        self.sort_fluid();
        Ok(())
    }
}

/// The rest positions as a checkpoint holds them: where only gates move (they move along z),
/// the heights alone, as checkpoints have held them from the start; where an obstacle moves,
/// x, y, z of every particle.
/// A wall site as a number: a face 0, an edge along axis a 1 + a, a vertex 4.
fn site_code(site: WallSite) -> u32 {
    match site {
        WallSite::Face => 0,
        WallSite::Edge(axis) => 1 + axis as u32,
        WallSite::Vertex => 4,
    }
}

fn site_from_code(code: u32) -> Result<WallSite, String> {
    match code {
        0 => Ok(WallSite::Face),
        1..=3 => Ok(WallSite::Edge((code - 1) as u8)),
        4 => Ok(WallSite::Vertex),
        other => Err(format!("unknown wall site {other}")),
    }
}

/// A moving obstacle's pose as two vectors: a shifted one's offset and velocity (as checkpoints
/// have held them since obstacles first moved), a turned one's (angle, rate, 0) and zeros.
fn pose_slots(pose: &BodyPose) -> [Vec3; 2] {
    match pose {
        BodyPose::Shifted { offset, velocity } => [*offset, *velocity],
        BodyPose::Turned(turn) => [Vec3::new(turn.angle, turn.rate, 0.0), Vec3::zeros()],
    }
}

/// [`pose_slots`] read back for an obstacle moved by `motion`.
fn pose_from_slots(motion: &BodyMotion, slots: &[Vec3]) -> BodyPose {
    match motion.path {
        MotionPath::Along(_) => BodyPose::Shifted { offset: slots[0], velocity: slots[1] },
        MotionPath::About { hinge, axis } => BodyPose::Turned(Turn::new(hinge, axis, slots[0].x, slots[0].y)),
    }
}

fn rest_slot(rest: &[StoredVec3], obstacles_move: bool) -> Vec<Stored> {
    match obstacles_move {
        true => rest.iter().flat_map(|p| [p.x, p.y, p.z]).collect(),
        false => rest.iter().map(|p| p.z).collect(),
    }
}

/// [`rest_slot`] read back: heights alone take x and y from the particles' positions (a gate's
/// particles never leave their rest x and y).
fn rest_from_slot(
    slot: &[Stored],
    pos: &[StoredVec3],
    want: usize,
    obstacles_move: bool,
) -> Result<Vec<StoredVec3>, String> {
    let rest: Vec<StoredVec3> = match obstacles_move {
        true => slot.chunks_exact(3).map(|c| StoredVec3::new(c[0], c[1], c[2])).collect(),
        false => slot.iter().zip(pos).map(|(&z, p)| StoredVec3::new(p.x, p.y, z)).collect(),
    };
    let held = if obstacles_move { slot.len() / 3 } else { slot.len() };
    if held != want || (obstacles_move && slot.len() % 3 != 0) {
        return Err(format!("the checkpoint holds {held} wall rest positions, this scene has {want}"));
    }
    Ok(rest)
}
