//! One simulation: the state, the grids, the plugins chosen for the scene, and the step.
//!
//! A step, as data flowing through stages:
//! predict (eq. 11) → move gates → sort by cell → pressure from density (EOS plugin, batches)
//! → rates at the predicted state (eqs. 3, 5, 6; wall plugin, batches; body forces)
//! → correct (eq. 12) → next time step. Each stage's wall time is added to a named counter
//! ([`StageTimes`]).

use super::domain::{fluid_grid_domain, grid_domain};
use super::gate_motion::lift_at;
use super::ghost_nodes::{set_wall_densities, GhostInputs};
use super::halo::Halo;
use super::images::{add_boundary_image_terms, add_fluid_image_terms, return_crossed, ImagePlane};
use super::integrate::{halves, Half};
use super::models::{EquationOfState, WallModel, WallTraits};
use super::pair_terms::ArtificialViscosity;
use super::periodic::PeriodicAxis;
use super::physics::Physics;
use super::rates::{boundary_continuity, fluid_rates, RateInputs, RateSummary, WallContinuity};
use super::setup::{initial_boundary, initial_fluid};
use super::stage_times::StageTimes;
use super::state::{BoundaryState, FluidState};
use super::timestep::{time_step, StepLimit};
use super::{SolverError, StepView};
use crate::math::{narrow, widen, Real, Stored, StoredVec3, Vec3};
use crate::neighbors::CellGrid;
use crate::particles::FilledParticles;
use crate::scene::{BodyMotion, BodyPose, DampingZone, GateMotion, Integrator, Scene};
use rayon::prelude::*;
use std::time::Instant;

/// A gate body and its prescribed motion.
pub(super) struct MovingGate {
    body: u32,
    motion: GateMotion,
    /// Lift at which the gate has cleared the tank and stops.
    max_lift: Real,
    /// Lift [m] and vertical speed [m/s] at the boundary particles' current positions.
    pub(super) lift: Real,
    pub(super) speed: Real,
}

/// An obstacle and its prescribed motion.
pub(super) struct MovingObstacle {
    body: u32,
    pub(super) motion: BodyMotion,
    /// The pose the boundary particles now stand at.
    pub(super) pose: BodyPose,
}

pub struct Simulation {
    pub physics: Physics,
    pub fluid: FluidState,
    pub boundary: BoundaryState,
    fluid_grid: CellGrid,
    boundary_grid: CellGrid,
    eos: Box<dyn EquationOfState>,
    wall: Box<dyn WallModel>,
    pub(super) wall_traits: WallTraits,
    integrator: Integrator,
    /// Symmetry planes and their image models (none unless the scene declares one).
    planes: Vec<ImagePlane>,
    /// The periodic x axis, if the tank declares one.
    periodic: Option<PeriodicAxis>,
    pub(super) gates: Vec<MovingGate>,
    pub(super) obstacles: Vec<MovingObstacle>,
    /// The scene's damping zones (none unless declared: the step then skips the pass).
    damping: Vec<DampingZone>,
    cfl: Real,
    pub(super) body_count: usize,
    /// The artificial viscosity of the fluid pairs with each body's wall particles, by body.
    wall_friction: Vec<ArtificialViscosity<Real>>,
    /// Simulated time of the end-of-step state.
    pub time: Real,
    pub steps: u64,
    /// The step the next `step()` will take, and what limited it.
    pub dt: Real,
    /// The step the last `step()` took (0 before the first).
    pub(super) last_dt: Real,
    pub dt_limit: StepLimit,
    /// Net force of the fluid on each body in the last evaluation.
    pub body_forces: Vec<Vec3>,
    /// Neighbour interactions counted in the last evaluation.
    pub interactions: u64,
    /// Largest |Dv/Dt| of a fluid particle in the last evaluation (for the next time step).
    pub(super) max_acceleration: Real,
    /// The wall pass's continuity terms for a wall that joins the sums, a list per chunk of
    /// fluid: scratch, kept so that the lists keep their room from one step to the next.
    wall_continuity: Vec<WallContinuity>,
    times: StageTimes,
}

impl Simulation {
    pub fn new(
        scene: &Scene,
        filled: FilledParticles,
        eos: Box<dyn EquationOfState>,
        wall: Box<dyn WallModel>,
    ) -> Result<Self, SolverError> {
        let at_start = |message: String| SolverError { message, step: 0, time: 0.0, particle: None };
        let planes = scene.symmetry.iter().map(ImagePlane::new).collect();
        let physics = Physics::from_scene(scene, scene.dimension.count());
        let wall_traits = wall.traits();
        // The fill is used up here: its arrays become the state or are freed before the first
        // evaluation, so the fill and the state never both stand at full size.
        let FilledParticles { fluid, boundary, .. } = filled;
        let boundary = initial_boundary(scene, boundary, eos.as_ref(), wall_traits, &physics);
        let boundary = boundary.map_err(at_start)?;
        let fluid = initial_fluid(scene, fluid, eos.as_ref()).map_err(at_start)?;
        let domain = grid_domain(scene, physics.spacing);
        let cell = physics.kernel.radius();
        let tank = scene.tank.shape;
        let gates = scene
            .gates()
            .filter(|(_, g)| g.motion != GateMotion::Instant)
            .map(|(id, g)| MovingGate {
                body: id.0 as u32,
                motion: g.motion.clone(),
                max_lift: (tank.max.z - tank.min.z) + 2.0 * cell,
                lift: 0.0,
                speed: 0.0,
            })
            .collect();
        let obstacles = scene
            .bodies
            .iter()
            .enumerate()
            .filter_map(|(i, b)| Some((i, b.motion.clone()?)))
            .map(|(i, motion)| MovingObstacle { body: i as u32, pose: motion.rest(), motion })
            .collect();
        let wall_friction = Physics::wall_artificial_viscosity(scene)
            .into_iter()
            .map(|alpha_c0_h| ArtificialViscosity::for_walls(alpha_c0_h, &physics))
            .collect();
        let mut sim = Simulation {
            fluid_grid: CellGrid::new(&fluid_grid_domain(scene, &domain, cell), cell),
            boundary_grid: CellGrid::new(&domain, cell),
            physics,
            fluid,
            boundary,
            eos,
            wall,
            wall_traits,
            integrator: scene.solver.integrator,
            planes,
            periodic: PeriodicAxis::of(scene),
            gates,
            obstacles,
            damping: scene.damping.clone(),
            cfl: scene.solver.cfl,
            body_count: scene.bodies.len(),
            wall_friction,
            time: 0.0,
            steps: 0,
            dt: 0.0,
            last_dt: 0.0,
            dt_limit: StepLimit::Acoustic,
            body_forces: vec![Vec3::zeros(); scene.bodies.len()],
            interactions: 0,
            max_acceleration: 0.0,
            wall_continuity: Vec::new(),
            times: StageTimes::default(),
        };
        sim.sort_boundary();
        // The rates at t = 0 feed the first predictor (with the periodic images in the sums).
        sim.take_periodic_images();
        let first = sim.refresh();
        sim.drop_periodic_images();
        first?;
        Ok(sim)
    }

    /// Advance by `self.dt`: the predictor half, then the rest. Between the two, a simulation
    /// that is one subdomain of several takes its halo (`solver/halo.rs`), and one with a
    /// periodic axis the images of its own particles near the faces (`solver/periodic.rs`).
    pub fn step(&mut self) -> Result<(), SolverError> {
        self.predict_half();
        self.take_periodic_images();
        let finished = self.finish_step();
        self.drop_periodic_images();
        finished
    }

    /// The periodic images of the particles near the x faces as halo, at the predicted state.
    fn take_periodic_images(&mut self) {
        if let Some(axis) = self.periodic {
            let images = axis.images(&self.fluid, self.physics.kernel.radius());
            self.set_halo(images);
        }
    }

    /// The images dropped and every particle that crossed a face put back inside.
    fn drop_periodic_images(&mut self) {
        if let Some(axis) = self.periodic {
            self.set_halo(Halo::default());
            axis.wrap(&mut self.fluid);
        }
    }

    /// The predictor (eq. 11, or the first kick and the drift) over `self.dt`, and the gates
    /// moved to the end of the step.
    pub fn predict_half(&mut self) {
        let dt = self.dt;
        let t = Instant::now();
        self.advance(halves(self.integrator).0, dt);
        self.times.integration += t.elapsed();
        let t = Instant::now();
        self.move_walls(self.time + dt);
        self.times.gates += t.elapsed();
    }

    /// The rates at the predicted state, the corrector (eq. 12, or the second kick) and the next
    /// time step.
    pub fn finish_step(&mut self) -> Result<(), SolverError> {
        let dt = self.dt;
        self.evaluate()?;
        let t = Instant::now();
        self.advance(halves(self.integrator).1, dt);
        return_crossed(&mut self.fluid, &self.planes);
        if !self.damping.is_empty() {
            self.damp(dt);
        }
        self.times.integration += t.elapsed();
        self.time += dt;
        self.last_dt = dt;
        self.steps += 1;
        self.choose_dt();
        Ok(())
    }

    /// The damping zones' relaxation of the end-of-step velocities over `dt`.
    fn damp(&mut self, dt: Real) {
        let zones = &self.damping;
        self.fluid.vel.par_iter_mut().zip(self.fluid.pos.par_iter()).for_each(|(v, p)| {
            let factor: Real = zones.iter().map(|z| z.factor(p.x, dt)).product();
            if factor < 1.0 {
                *v *= factor as Stored;
            }
        });
    }

    /// One half of the integrator's step over `dt`, on the fluid and the walls whose density
    /// evolves (those that join the sums, unless a wall-state model sets it from ghost nodes).
    fn advance(&mut self, half: Half, dt: Real) {
        (half.fluid)(&mut self.fluid, dt);
        if self.evolves_wall_density() {
            (half.boundary)(&mut self.boundary, dt);
        }
    }

    /// Shorten the next step, if need be, so that it ends exactly at `end` instead of past it
    /// (a run's last state and frame are then at its end time).
    pub fn land_on(&mut self, end: Real) {
        let left = end - self.time;
        if left > 0.0 && left < self.dt {
            self.dt = left;
        }
    }

    /// Sort the fluid by its predicted positions (after a restore: an already sorted state
    /// keeps its order, the sort is stable) so the grid answers queries on it.
    pub(super) fn sort_fluid(&mut self) {
        let order = self.fluid_grid.sort(&self.fluid.pos_pred);
        self.fluid.permute(order);
    }

    /// Whether the walls' density is evolved by continuity (the dynamic wall) rather than set
    /// from ghost nodes (mDBC) or fixed at ρ0 (the repulsive wall).
    fn evolves_wall_density(&self) -> bool {
        self.wall_traits.joins_sums && !self.wall_traits.ghost_state
    }

    /// Sort by the predicted positions, then (for a wall-state model) the walls' densities from
    /// their ghost nodes, pressures and rates at the predicted state.
    pub(super) fn evaluate(&mut self) -> Result<(), SolverError> {
        let t = Instant::now();
        let order = self.fluid_grid.sort(&self.fluid.pos_pred);
        self.fluid.permute(order);
        self.times.neighbour_search += t.elapsed();
        if self.wall_traits.ghost_state {
            let t = Instant::now();
            let inputs = GhostInputs {
                fluid: &self.fluid,
                fluid_grid: &self.fluid_grid,
                physics: &self.physics,
                planes: &self.planes,
                wall: self.wall.as_ref(),
                approach_mirror: self.wall_traits.approach_mirror,
            };
            let set = set_wall_densities(&mut self.boundary, &inputs);
            set.map_err(|m| self.error(m, None))?;
            self.times.boundary_density += t.elapsed();
        }
        let t = Instant::now();
        self.pressures()?;
        self.times.pressure += t.elapsed();
        let t = Instant::now();
        let inputs = RateInputs {
            physics: &self.physics,
            fluid_grid: &self.fluid_grid,
            boundary: &self.boundary,
            boundary_grid: &self.boundary_grid,
            wall: self.wall.as_ref(),
            wall_traits: self.wall_traits,
            body_count: self.body_count,
            wall_friction: &self.wall_friction,
        };
        let summary = fluid_rates(&mut self.fluid, &inputs, &mut self.wall_continuity);
        let summary = summary.map(|s| self.add_image_terms(s));
        let elapsed = t.elapsed();
        let summary = summary.map_err(|m| self.error(m, None))?;
        self.times.fluid_pairs += summary.fluid_pairs_time;
        self.times.rates += elapsed.saturating_sub(summary.fluid_pairs_time);
        if self.evolves_wall_density() {
            let t = Instant::now();
            boundary_continuity(&mut self.boundary, &self.wall_continuity);
            add_boundary_image_terms(&mut self.boundary, &self.fluid, &self.fluid_grid, &self.physics, &self.planes);
            self.times.boundary_density += t.elapsed();
        }
        self.body_forces = summary.body_forces;
        self.interactions = summary.interactions;
        self.max_acceleration = summary.max_acceleration;
        self.times.evaluations += 1;
        self.times.interactions += summary.interactions;
        if !summary.max_acceleration.is_finite() {
            let bad = self.fluid.acc.iter().position(|a| !widen(a).norm().is_finite()).unwrap_or(0);
            let who = (self.fluid.id[bad], widen(&self.fluid.pos_pred[bad]));
            return Err(self.error("the acceleration of a particle is not finite".into(), Some(who)));
        }
        Ok(())
    }

    /// The symmetry planes' image terms on top of the fluid rates; the largest acceleration
    /// again, since the images changed some.
    fn add_image_terms(&mut self, mut summary: RateSummary) -> RateSummary {
        if self.planes.is_empty() {
            return summary;
        }
        summary.interactions += add_fluid_image_terms(&mut self.fluid, &self.fluid_grid, &self.physics, &self.planes);
        summary.max_acceleration = self.largest_own(&self.fluid.acc);
        summary
    }

    /// The largest |x| of this simulation's own particles (halo copies left out).
    fn largest_own(&self, x: &[StoredVec3]) -> Real {
        let halo = &self.fluid.halo;
        match halo.is_empty() {
            true => x.par_iter().map(|v| widen(v).norm()).reduce(|| 0.0, Real::max),
            false => {
                x.par_iter().zip(halo).filter(|(_, h)| !**h).map(|(v, _)| widen(v).norm()).reduce(|| 0.0, Real::max)
            }
        }
    }

    /// The EOS plugin on the predicted densities, in parallel chunks; for the fluid also P/ρ².
    fn pressures(&mut self) -> Result<(), SolverError> {
        const CHUNK: usize = 4096;
        let eos = self.eos.as_ref();
        let fluid = &mut self.fluid;
        // P itself is kept only when the scene's output reads it; P/ρ² always.
        let keep = !fluid.pressure.is_empty();
        let pressure_terms = |rho: &[Stored], p: &mut [Stored], term: &mut [Stored]| -> Result<(), String> {
            pressures_of(eos, rho, p)?;
            for ((t, &p), &rho) in term.iter_mut().zip(p.iter()).zip(rho) {
                let rho = rho as Real;
                *t = (p as Real / (rho * rho)) as Stored;
            }
            Ok(())
        };
        let r: Result<(), String> = if keep {
            fluid
                .rho_pred
                .par_chunks(CHUNK)
                .zip(fluid.pressure.par_chunks_mut(CHUNK))
                .zip(fluid.pressure_term.par_chunks_mut(CHUNK))
                .try_for_each(|((rho, p), term)| pressure_terms(rho, p, term))
        } else {
            fluid
                .rho_pred
                .par_chunks(CHUNK)
                .zip(fluid.pressure_term.par_chunks_mut(CHUNK))
                .try_for_each(|(rho, term)| pressure_terms(rho, &mut vec![0.0; rho.len()], term))
        };
        r.map_err(|m| self.error(m, None))?;
        if self.wall_traits.joins_sums {
            let b = &mut self.boundary;
            let r: Result<(), String> = b
                .rho_pred
                .par_chunks(CHUNK)
                .zip(b.pressure.par_chunks_mut(CHUNK))
                .try_for_each(|(rho, p)| pressures_of(eos, rho, p));
            r.map_err(|m| self.error(m, None))?;
        }
        Ok(())
    }

    pub(super) fn choose_dt(&mut self) {
        let t = Instant::now();
        let max_speed = self.largest_own(&self.fluid.vel);
        // The rates already found the largest acceleration; only the speed is new.
        let (dt, limit) = time_step(&self.physics, self.cfl, max_speed, self.max_acceleration);
        self.dt = dt;
        self.dt_limit = limit;
        self.times.time_step += t.elapsed();
    }

    /// Put every moving body's particles where its motion says at time `t`.
    fn move_walls(&mut self, t: Real) {
        if self.gates.is_empty() && self.obstacles.is_empty() {
            return;
        }
        let b = &mut self.boundary;
        let mut moved = false;
        for obstacle in &mut self.obstacles {
            let pose = obstacle.motion.at(t);
            if pose == obstacle.pose {
                continue;
            }
            (obstacle.pose, moved) = (pose, true);
            place_body(b, obstacle.body, &pose);
        }
        for gate in &mut self.gates {
            let (lift, speed) = lift_at(&gate.motion, t, gate.max_lift);
            // A gate at rest (before its start, or cleared and stopped) leaves the walls as
            // they are: no update, no re-sort.
            if (lift, speed) == (gate.lift, gate.speed) {
                continue;
            }
            (gate.lift, gate.speed, moved) = (lift, speed, true);
            let velocity = StoredVec3::new(0.0, 0.0, speed as Stored);
            b.body_vel[gate.body as usize] = velocity;
            for k in 0..b.pos.len() {
                if b.body[k] == gate.body {
                    b.pos[k].z = (b.rest[k].z as Real + lift) as Stored;
                    if let Some(v) = b.particle_vel.get_mut(k) {
                        *v = velocity;
                    }
                }
            }
        }
        if moved {
            self.sort_boundary();
        }
    }

    pub(super) fn sort_boundary(&mut self) {
        let order = self.boundary_grid.sort(&self.boundary.pos);
        self.boundary.permute(order);
        self.boundary_grid.release_scratch();
    }

    fn error(&self, message: String, particle: Option<(u32, Vec3)>) -> SolverError {
        SolverError { message, step: self.steps, time: self.time, particle }
    }

    /// The last evaluated (predicted) state, for probes and output.
    pub fn view(&self) -> StepView<'_> {
        StepView {
            time: self.time,
            step: self.steps,
            dt: self.last_dt,
            positions: &self.fluid.pos_pred,
            velocities: &self.fluid.vel_pred,
            densities: &self.fluid.rho_pred,
            pressures: &self.fluid.pressure,
            particle_mass: self.physics.mass,
            kernel: &self.physics.kernel,
            grid: &self.fluid_grid,
            body_forces: &self.body_forces,
            boundary_positions: &self.boundary.pos,
        }
    }

    /// Wall time spent in each stage, and the neighbour work done, since the start or the last
    /// [`Simulation::reset_stage_times`].
    pub fn stage_times(&self) -> &StageTimes {
        &self.times
    }

    /// The step the last `step()` took [s] (0 before the first): the dt its corrector used.
    pub fn last_dt(&self) -> Real {
        self.last_dt
    }

    /// Zero the stage counters, e.g. after warm-up steps.
    pub fn reset_stage_times(&mut self) {
        self.times.reset();
    }

    /// (body index, lift [m]) of every gate that moves, where its particles now stand.
    pub fn gate_lifts(&self) -> Vec<(usize, Real)> {
        self.gates.iter().map(|g| (g.body as usize, g.lift)).collect()
    }

    /// Take the fluid particles at `doomed` (indices into `fluid`) out of the run, between
    /// steps: what the health monitor does with a particle past the density limit (see
    /// `HealthMonitor::exclude_runaways`). Nothing else holds per-particle fluid state across
    /// steps: the cell grid and the pair lists are rebuilt from the positions every step.
    pub fn remove_fluid(&mut self, doomed: &[usize]) {
        self.fluid.remove(doomed);
    }

    /// (body index, pose) of every obstacle that moves, where its particles now stand.
    pub fn obstacle_poses(&self) -> Vec<(usize, BodyPose)> {
        self.obstacles.iter().map(|o| (o.body as usize, o.pose)).collect()
    }

    /// The body index of every body that moves: the moving gates, then the moving obstacles.
    pub fn moving_bodies(&self) -> impl Iterator<Item = usize> + '_ {
        self.gates.iter().map(|g| g.body as usize).chain(self.obstacles.iter().map(|o| o.body as usize))
    }

    /// Total mass of the fluid [kg].
    pub fn fluid_mass(&self) -> Real {
        self.physics.mass * self.fluid.len() as Real
    }

    /// Total momentum of the fluid [kg m/s] at the end-of-step state.
    pub fn fluid_momentum(&self) -> Vec3 {
        self.fluid.vel.iter().fold(Vec3::zeros(), |s, v| s + widen(v)) * self.physics.mass
    }
}

/// Put the particles of `body` where `pose` puts them, from their rest positions: shifted, each
/// at rest + offset, all at the body's velocity; turned, each at hinge + R (rest − hinge) with its
/// normal (and ghost offset) turned by R from its rest one and its own velocity ω × (x − hinge),
/// every one computed in `Real` from the rest pose and rounded once to `Stored`.
pub(super) fn place_body(b: &mut BoundaryState, body: u32, pose: &BodyPose) {
    match pose {
        BodyPose::Shifted { offset, velocity } => {
            b.body_vel[body as usize] = narrow(velocity);
            for k in 0..b.pos.len() {
                if b.body[k] == body {
                    b.pos[k] = narrow(&(widen(&b.rest[k]) + offset));
                    if let Some(v) = b.particle_vel.get_mut(k) {
                        *v = narrow(velocity);
                    }
                }
            }
        }
        BodyPose::Turned(turn) => {
            // No single velocity: the energy budget's power of this body is left out (see
            // `HealthMonitor::judge`).
            b.body_vel[body as usize] = StoredVec3::zeros();
            let ghosts = !b.rest_ghost_offset.is_empty();
            for k in 0..b.pos.len() {
                if b.body[k] == body {
                    let x = turn.place(&widen(&b.rest[k]));
                    b.pos[k] = narrow(&x);
                    b.particle_vel[k] = narrow(&turn.velocity_at(&x));
                    b.normal[k] = narrow(&turn.turn(&widen(&b.rest_normal[k])));
                    if ghosts {
                        b.ghost_offset[k] = narrow(&turn.turn(&widen(&b.rest_ghost_offset[k])));
                    }
                }
            }
        }
    }
}

/// The plugin's pressures for one chunk of stored densities: the plugin ABI is f64.
fn pressures_of(eos: &dyn EquationOfState, rho: &[Stored], p: &mut [Stored]) -> Result<(), String> {
    let density: Vec<Real> = rho.iter().map(|&r| r as Real).collect();
    let mut pressure = vec![0.0; rho.len()];
    eos.pressure(&density, &mut pressure)?;
    for (out, value) in p.iter_mut().zip(pressure) {
        *out = value as Stored;
    }
    Ok(())
}
