//! A run telling how it goes: a plain line every few seconds (simulated time, step, dt and what
//! limits it, throughput, time left).

use crate::solver::StepLimit;
use std::time::{Duration, Instant};

pub struct Progress {
    end: f64,
    particles: usize,
    started: Instant,
    last: Instant,
    every: Duration,
}

impl Progress {
    pub fn new(end: f64, particles: usize) -> Self {
        let now = Instant::now();
        Progress { end, particles, started: now, last: now, every: Duration::from_secs(5) }
    }

    pub fn update(&mut self, time: f64, steps: u64, dt: f64, limit: StepLimit) {
        if self.last.elapsed() < self.every {
            return;
        }
        self.last = Instant::now();
        let wall = self.started.elapsed().as_secs_f64();
        let rate = self.particles as f64 * steps as f64 / wall.max(1e-9);
        let left = if time > 0.0 { wall * (self.end - time) / time } else { f64::NAN };
        let limit = match limit {
            StepLimit::Acoustic => "sound",
            StepLimit::Viscous => "viscosity",
            StepLimit::BodyForce => "acceleration",
        };
        eprintln!(
            "t = {time:.4} / {:.4} s  step {steps}  dt {dt:.3e} s ({limit})  {rate:.3e} particle-steps/s  about {left:.0} s left",
            self.end
        );
    }
}
