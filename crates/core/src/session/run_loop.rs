//! The one step loop: step a simulation to an end time (landing on it) or for a number of
//! steps, with the health monitor's verdict after every step, and hooks where a caller writes
//! frames and probes, records warnings, checkpoints and reports progress.

use crate::health::{Failure, HealthMonitor, Warning};
use crate::math::Real;
use crate::solver::Simulation;

/// Where a loop stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// At this simulated time [s]: the last step is shortened to land on it.
    Time(Real),
    /// After this many steps, past the scene's end time if need be (a benchmark times the
    /// solver, not the story).
    Steps(u64),
}

/// How a loop ended.
#[derive(Debug)]
pub enum RunEnd {
    /// It reached its end.
    Completed,
    /// A hook asked it to stop (Ctrl-C).
    Interrupted,
    /// A step or a hook failed; the message says what.
    Failed(String),
    /// The health monitor stopped it: the run went unstable.
    Unstable(Box<Failure>),
}

/// What a loop steps, and what a caller does around the steps. The hooks own the simulation
/// (and whatever they record), so a hook can read all of it; every hook but [`simulation`]
/// does nothing unless written, and one that returns an error ends the loop with
/// [`RunEnd::Failed`] and that message.
///
/// [`simulation`]: RunHooks::simulation
pub trait RunHooks {
    /// The simulation the loop steps, and the health monitor that judges each step (if any).
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>);

    /// Before each step, on the state it starts from; with [`End::Time`] also on the state the
    /// loop ends in (a run's VTK frames, written at their output times).
    fn before_step(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// Whether to stop before the next step.
    fn stop_requested(&self) -> bool {
        false
    }

    /// Just after each step, before the health verdict is acted on, so that a failing state is
    /// recorded too (probes, the health log).
    fn after_step(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// The warnings the health monitor gave for the step just taken.
    fn warned(&mut self, _warnings: Vec<Warning>) {}

    /// After a step the loop goes on from (checkpoints, progress).
    fn continuing(&mut self) -> Result<(), String> {
        Ok(())
    }
}

/// The bare solver: a simulation and its monitor, nothing recorded.
pub struct Bare<'a> {
    pub sim: &'a mut Simulation,
    pub health: Option<&'a mut HealthMonitor>,
}

impl RunHooks for Bare<'_> {
    fn simulation(&mut self) -> (&mut Simulation, Option<&mut HealthMonitor>) {
        (self.sim, self.health.as_deref_mut())
    }
}

/// Step the hooks' simulation to `end`, its health monitor (if any) judging every step.
pub fn drive(end: End, hooks: &mut dyn RunHooks) -> RunEnd {
    let mut taken = 0u64;
    loop {
        let reached = match end {
            End::Time(t) => hooks.simulation().0.time >= t - 1e-12,
            End::Steps(n) => taken >= n,
        };
        if !reached || matches!(end, End::Time(_)) {
            if let Err(e) = hooks.before_step() {
                return RunEnd::Failed(e);
            }
        }
        if reached {
            return RunEnd::Completed;
        }
        if hooks.stop_requested() {
            return RunEnd::Interrupted;
        }
        let (sim, health) = hooks.simulation();
        if let End::Time(t) = end {
            sim.land_on(t);
        }
        if let Err(e) = sim.step() {
            return RunEnd::Failed(e.to_string());
        }
        taken += 1;
        // A particle past the density limit leaves the run before the step is judged.
        let (excluded, verdict) = match health {
            Some(h) => (h.exclude_runaways(sim), Some(h.check(sim))),
            None => (Vec::new(), None),
        };
        if !excluded.is_empty() {
            hooks.warned(excluded);
        }
        if let Err(e) = hooks.after_step() {
            return RunEnd::Failed(e);
        }
        match verdict {
            Some(Ok(warnings)) => hooks.warned(warnings),
            Some(Err(failure)) => return RunEnd::Unstable(failure),
            None => {}
        }
        if let Err(e) = hooks.continuing() {
            return RunEnd::Failed(e);
        }
    }
}
