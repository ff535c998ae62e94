//! The health monitor: after every step, one census of the fluid (`census.rs`) judged against
//! the scene's limits (`HealthLimits`). Each kind of trouble is warned of once, when first
//! seen; past a hard limit the run must stop, and the monitor says what failed, when, where,
//! which particles, and how the time step and the density error went over the last steps.

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use super::bulk_density::bulk_density_error;
use super::census::{self, Bounds, Census};
use super::hydrostatic::WaterColumns;
use super::verdict::{Failure, Monitor, NamedParticle, StepRecord, Warning};
use super::walls::{nearest_body, WallSurfaces};
use crate::math::{widen, Aabb, Real, Vec3};
use crate::scene::{BoundaryLayout, HealthLimits, Scene};
use crate::solver::{expected_time_step, grid_domain, Simulation};

/// Steps of history a failure report shows.
const HISTORY: usize = 12;
/// Particles a failure report names.
const NAMED: usize = 8;

pub struct HealthMonitor {
    limits: HealthLimits,
    scene: Scene,
    walls: WallSurfaces,
    domain: Aabb,
    rho0: Real,
    mass: Real,
    gravity: Vec3,
    pub(super) fluid_count: usize,
    pub(super) first_dt: Real,
    /// The water columns whose depth gives each particle's density at rest.
    columns: WaterColumns,
    /// The step the scene is expected to take (`solver::expected_time_step`) [s].
    expected_dt: Real,
    /// Mechanical energy at t = 0 and the potential energy above the floor it is measured by [J].
    pub(super) energy0: Real,
    pub(super) energy_scale: Real,
    /// Work done on the fluid by moving bodies so far [J].
    pub(super) work_in: Real,
    /// Fluid particles excluded from the run past the density limit so far, and the mechanical
    /// energy they took with them [J] (kept in the budget, so excluding one is not a loss).
    pub(super) excluded: usize,
    pub(super) excluded_energy: Real,
    pub(super) history: VecDeque<StepRecord>,
    pub(super) warned: Vec<Monitor>,
    /// The bulk density error of the last step checked (`bulk_density.rs`); measured only when
    /// the scene logs its health, which is the one place that reads it.
    bulk_density_error: Option<Real>,
    /// Scratch space of that measure, kept so a step allocates nothing.
    errors: Vec<Real>,
    spent: Duration,
}

impl HealthMonitor {
    /// A monitor for `sim` at its start (t = 0, before the first step).
    pub fn new(scene: &Scene, layout: &BoundaryLayout, sim: &Simulation) -> Self {
        let walls = WallSurfaces::new(scene, layout);
        let domain = grid_domain(scene, scene.solver.spacing);
        let mut monitor = HealthMonitor {
            limits: scene.solver.health,
            scene: scene.clone(),
            walls,
            domain,
            rho0: sim.physics.rho0,
            mass: sim.physics.mass,
            gravity: sim.physics.gravity,
            fluid_count: sim.fluid.len(),
            first_dt: sim.dt,
            expected_dt: expected_time_step(scene).0,
            columns: WaterColumns::new(scene),
            energy0: 0.0,
            energy_scale: 0.0,
            work_in: 0.0,
            excluded: 0,
            excluded_energy: 0.0,
            history: VecDeque::with_capacity(HISTORY + 1),
            warned: Vec::new(),
            bulk_density_error: None,
            errors: Vec::new(),
            spent: Duration::ZERO,
        };
        let c = monitor.census(sim);
        monitor.energy0 = monitor.mass * (c.kinetic + c.potential);
        let floor = scene.tank.shape.min.z;
        let g = monitor.gravity.norm();
        monitor.energy_scale = monitor.mass * g * sim.fluid.pos.iter().map(|p| p.z - floor).sum::<Real>();
        monitor
    }

    /// The figures of the last step checked.
    pub fn last_record(&self) -> Option<&StepRecord> {
        self.history.back()
    }

    /// The 99.9th percentile of |ρ/ρ_h − 1| over the fluid at the last step checked
    /// (`bulk_density.rs`); `None` unless the scene logs its health (`health { log = true }`).
    pub fn bulk_density_error(&self) -> Option<Real> {
        self.bulk_density_error
    }

    /// Time spent checking so far.
    pub fn time_spent(&self) -> Duration {
        self.spent
    }

    /// The census of `sim`'s end-of-step state as this monitor takes it (its own particles: a
    /// subdomain's census, combined with the others' by `Census::combine`).
    pub fn census(&self, sim: &Simulation) -> Census {
        let surface = if self.watches_departure() { self.columns.surface(&sim.fluid.pos) } else { Vec::new() };
        self.census_on(sim, &surface)
    }

    /// The density at rest at each depth serves the density warning, which is given once: after
    /// it the free surface is read only for the bulk density error of a health log.
    fn watches_departure(&self) -> bool {
        !self.warned.contains(&Monitor::Density)
    }

    /// The census with the columns' free surface already read (empty: the departure from rest
    /// is not watched).
    fn census_on(&self, sim: &Simulation, surface: &[Real]) -> Census {
        let bounds = Bounds {
            rho0: self.rho0,
            density_limit: self.limits.density_limit,
            columns: &self.columns,
            surface,
            departure_floor: self.limits.density_warning,
            gravity: self.gravity,
            domain: &self.domain,
            walls: &self.walls,
            halo: &sim.fluid.halo,
        };
        census::take(&sim.fluid, &bounds)
    }

    /// Judge the state `sim` reached with its last step: new warnings, or why it must stop.
    pub fn check(&mut self, sim: &Simulation) -> Result<Vec<Warning>, Box<Failure>> {
        if !self.limits.enabled {
            return Ok(Vec::new());
        }
        let started = Instant::now();
        let verdict = self.judge(sim);
        self.spent += started.elapsed();
        verdict
    }

    /// Take out of the run every fluid particle past the density limit (|ρ/ρ0 − 1| >
    /// `health.density_limit`), as DualSPHysics excludes particles outside its density range:
    /// one such particle is a fault of its own (a particle forced into a solid, a tensile
    /// clump), not of the flow, and kept it would blow up and stop the run. Their count and
    /// energy go into the budget; the first is warned of once, and `check` stops the run when
    /// more than `health.density_share` of the fluid is or was past the limit (particles that
    /// would take the count past it are left in, so the failure shows them). Call it after each step,
    /// before `check`; one pass over the densities, none when the monitor is off.
    pub fn exclude_runaways(&mut self, sim: &mut Simulation) -> Vec<Warning> {
        if !self.limits.enabled {
            return Vec::new();
        }
        let started = Instant::now();
        let (rho0, limit) = (self.rho0, self.limits.density_limit);
        let f = &sim.fluid;
        let doomed: Vec<usize> = (0..f.len())
            .filter(|&i| f.owns(i) && f.rho[i].is_finite() && (f.rho[i] / rho0 - 1.0).abs() > limit)
            .collect();
        let mut warnings = Vec::new();
        // Past the share the run stops: those are left in, for `check` to report the state as
        // it failed (a fluid no longer weakly compressible is not a few runaways).
        let past_share = (self.excluded + doomed.len()) as Real > self.limits.density_share * self.fluid_count as Real;
        if let (Some(&first), false) = (doomed.first(), past_share) {
            let energy = |i: usize| 0.5 * widen(&f.vel[i]).norm_squared() - self.gravity.dot(&f.pos[i]);
            self.excluded_energy += self.mass * doomed.iter().map(|&i| energy(i)).sum::<Real>();
            self.excluded += doomed.len();
            if !self.warned.contains(&Monitor::DensityLimit) {
                self.warned.push(Monitor::DensityLimit);
                let p = f.pos[first];
                let message = format!(
                    "particle {} at ({:.4}, {:.4}, {:.4}) m is past the density limit {:.2} % ({:+.2} %): excluded from the run (the run stops past {:.2} % of the fluid excluded, health.density_share)",
                    f.id[first],
                    p.x,
                    p.y,
                    p.z,
                    100.0 * limit,
                    100.0 * (f.rho[first] / rho0 - 1.0),
                    100.0 * self.limits.density_share
                );
                warnings.push(Warning { monitor: Monitor::DensityLimit, message, step: sim.steps, time_s: sim.time });
            }
            sim.remove_fluid(&doomed);
        }
        self.spent += started.elapsed();
        warnings
    }

    /// Fluid particles excluded from the run so far (`exclude_runaways`).
    pub fn excluded(&self) -> usize {
        self.excluded
    }

    fn judge(&mut self, sim: &Simulation) -> Result<Vec<Warning>, Box<Failure>> {
        self.walls.follow(&sim.obstacle_poses());
        let (watching, logging) = (self.watches_departure(), self.limits.log);
        let surface = if watching || logging { self.columns.surface(&sim.fluid.pos) } else { Vec::new() };
        let c = self.census_on(sim, if watching { &surface } else { &[] });
        if logging {
            self.bulk_density_error =
                Some(bulk_density_error(&sim.fluid, &self.columns, &surface, self.rho0, &mut self.errors));
        }
        // Power the moving bodies put into the fluid: −(force of the fluid on the body) · v. A
        // body that turns has no one velocity (its `body_vel` is zero) and its torque is not
        // summed, so its work is left out: the flap's wave energy counts as drift.
        let power: Real = sim.moving_bodies().map(|b| -sim.body_forces[b].dot(&widen(&sim.boundary.body_vel[b]))).sum();
        self.work_in += power * sim.last_dt();
        let energy = self.mass * (c.kinetic + c.potential) + self.excluded_energy;
        let drift =
            if self.energy_scale > 0.0 { (energy - self.energy0 - self.work_in) / self.energy_scale } else { 0.0 };
        let record = StepRecord {
            step: sim.steps,
            time_s: sim.time,
            dt_s: sim.last_dt(),
            density_error: c.density_error.0,
            energy_drift: drift,
            crossed: c.crossed.0,
            outside: c.outside.0,
        };
        self.history.push_back(record);
        if self.history.len() > HISTORY {
            self.history.pop_front();
        }
        let l = self.limits;
        let n = self.fluid_count.max(1) as Real;
        let share = |count: usize| count as Real / n;
        let pct = |x: Real| format!("{:.2} %", 100.0 * x);

        // Fatal, in the order a blow-up shows them.
        if let Some(i) = c.non_finite {
            return Err(self.failure(
                sim,
                Monitor::NonFinite,
                "a fluid particle's position, velocity or density is not finite".into(),
                &[i],
            ));
        }
        // One particle past the limit is a splash or a tensile clump, warned of; the fluid is
        // no longer weakly compressible when a share of it is.
        let beyond = c.beyond_density_limit + self.excluded;
        if share(beyond) > l.density_share {
            let worst = self.worst_density(sim, l.density_limit);
            let message = format!(
                "the density error reached {} and {} particles ({}) are or were past the limit {} ({} of them excluded; health.density_limit, health.density_share {}): the fluid is no longer weakly compressible; raise the sound speed or lower the CFL factor",
                pct(c.density_error.0),
                beyond,
                pct(share(beyond)),
                pct(l.density_limit),
                self.excluded,
                pct(l.density_share)
            );
            return Err(self.failure(sim, Monitor::Density, message, &worst));
        }
        if share(c.crossed.0) > l.crossing_limit {
            let (first, body) = c.crossed.1.unwrap_or((0, 0));
            let message = format!(
                "{} fluid particles ({}) are through the walls, first through `{}` (limit {}, health.crossing_limit): the boundary leaks",
                c.crossed.0,
                pct(share(c.crossed.0)),
                self.scene.bodies[body as usize].name,
                pct(l.crossing_limit)
            );
            let through = self.matching(sim, |p| self.walls.crossed(p).is_some());
            return Err(self.failure(sim, Monitor::WallCrossing, message, &[vec![first], through].concat()));
        }
        if share(c.outside.0) > l.leaving_limit {
            let message = format!(
                "{} fluid particles ({}) left the domain (limit {}, health.leaving_limit)",
                c.outside.0,
                pct(share(c.outside.0)),
                pct(l.leaving_limit)
            );
            let out = self.matching(sim, |p| !self.domain.contains_closed(p, 0.0));
            return Err(self.failure(sim, Monitor::LeftDomain, message, &out));
        }
        // Against the first step, and against the step the scene is expected to take (what
        // `check` prints): a step that is already tiny at the start collapsed too.
        let (reference, which) = if self.expected_dt > self.first_dt {
            (self.expected_dt, "the scene's expected step")
        } else {
            (self.first_dt, "the first step")
        };
        if sim.steps > 0 && sim.dt < l.dt_collapse * reference {
            let message = format!(
                "the time step collapsed to {:.3e} s, {} of {which} ({reference:.3e} s; limit {}, health.dt_collapse), limited by {:?}",
                sim.dt,
                pct(sim.dt / reference),
                pct(l.dt_collapse),
                sim.dt_limit
            );
            let fastest = self.fastest(sim);
            return Err(self.failure(sim, Monitor::TimeStepCollapse, message, &fastest));
        }
        if drift > l.energy_limit {
            let message = format!(
                "the fluid gained {} of its initial potential energy beyond the work of moving bodies (limit {}, health.energy_limit): the run is unstable",
                pct(drift),
                pct(l.energy_limit)
            );
            let fastest = self.fastest(sim);
            return Err(self.failure(sim, Monitor::EnergyGrowth, message, &fastest));
        }

        // Warnings, each once.
        let mut warnings = Vec::new();
        let mut warn = |monitor: Monitor, seen: bool, message: String| {
            if seen && !self.warned.contains(&monitor) {
                self.warned.push(monitor);
                warnings.push(Warning { monitor, message, step: sim.steps, time_s: sim.time });
            }
        };
        let at = |i: usize| {
            let p = sim.fluid.pos[i];
            format!("particle {} at ({:.4}, {:.4}, {:.4}) m", sim.fluid.id[i], p.x, p.y, p.z)
        };
        warn(
            Monitor::Density,
            c.departure_from_rest.0 > l.density_warning,
            format!(
                "the density error passed {} (health.density_warning; |rho/rho_h - 1|, rho_h the density at rest at the particle's depth): {} at {}",
                pct(l.density_warning),
                pct(c.departure_from_rest.0),
                at(c.departure_from_rest.1)
            ),
        );
        warn(
            Monitor::WallCrossing,
            c.crossed.0 > 0,
            c.crossed.1.map_or(String::new(), |(i, body)| {
                format!(
                    "{} is through the wall of `{}` (the run stops past {} of the fluid)",
                    at(i),
                    self.scene.bodies[body as usize].name,
                    pct(l.crossing_limit)
                )
            }),
        );
        warn(
            Monitor::LeftDomain,
            c.outside.0 > 0,
            c.outside.1.map_or(String::new(), |i| {
                format!("{} left the domain (the run stops past {} of the fluid)", at(i), pct(l.leaving_limit))
            }),
        );
        warn(
            Monitor::DensityLimit,
            c.beyond_density_limit > 0,
            format!(
                "{} is past the density limit {} ({}; the run stops past {} of the fluid)",
                at(c.density_error.1),
                pct(l.density_limit),
                pct(c.density_error.0),
                pct(l.density_share)
            ),
        );
        warn(
            Monitor::EnergyGrowth,
            drift > l.energy_warning,
            format!(
                "the fluid gained {} of its initial potential energy beyond the work of moving bodies (health.energy_warning {})",
                pct(drift),
                pct(l.energy_warning)
            ),
        );
        Ok(warnings)
    }

    fn failure(&self, sim: &Simulation, monitor: Monitor, message: String, indices: &[usize]) -> Box<Failure> {
        let mut named: Vec<usize> = Vec::new();
        for &i in indices {
            if i < sim.fluid.len() && !named.contains(&i) && named.len() < NAMED {
                named.push(i);
            }
        }
        let particles = named
            .iter()
            .map(|&i| {
                let p = sim.fluid.pos[i];
                let error = (sim.fluid.rho[i] / self.rho0 - 1.0) * 100.0;
                let v = widen(&sim.fluid.vel[i]).norm();
                NamedParticle {
                    id: sim.fluid.id[i],
                    position_m: [p.x, p.y, p.z],
                    detail: format!("rho/rho0 - 1 {error:+.2} %, speed {v:.3} m/s"),
                }
            })
            .collect::<Vec<_>>();
        let nearest = named.first().map(|&i| {
            let p = sim.fluid.pos[i];
            let finite = if p.iter().all(|x| x.is_finite()) { p } else { Vec3::zeros() };
            nearest_body(&self.scene, &sim.gate_lifts(), &sim.obstacle_poses(), &finite)
        });
        Box::new(Failure {
            monitor,
            message,
            step: sim.steps,
            time_s: sim.time,
            nearest_body: nearest,
            particles,
            history: self.history.iter().copied().collect(),
        })
    }

    /// The particles past `limit`, worst first.
    fn worst_density(&self, sim: &Simulation, limit: Real) -> Vec<usize> {
        let mut over: Vec<(Real, usize)> = sim
            .fluid
            .rho
            .iter()
            .enumerate()
            .map(|(i, r)| ((r / self.rho0 - 1.0).abs(), i))
            .filter(|(e, _)| *e > limit)
            .collect();
        over.sort_by(|a, b| b.0.total_cmp(&a.0));
        over.into_iter().take(NAMED).map(|(_, i)| i).collect()
    }

    /// The first particles whose position satisfies `bad`.
    fn matching(&self, sim: &Simulation, bad: impl Fn(&Vec3) -> bool) -> Vec<usize> {
        sim.fluid.pos.iter().enumerate().filter(|(_, p)| bad(p)).map(|(i, _)| i).take(NAMED).collect()
    }

    /// The fastest particles, fastest first.
    fn fastest(&self, sim: &Simulation) -> Vec<usize> {
        let mut speeds: Vec<(Real, usize)> =
            sim.fluid.vel.iter().enumerate().map(|(i, v)| (widen(v).norm(), i)).collect();
        speeds.sort_by(|a, b| b.0.total_cmp(&a.0));
        speeds.into_iter().take(NAMED).map(|(_, i)| i).collect()
    }
}
