//! A linear EOS, P = c² (ρ − ρ0), that behaves until it has been called `after` times and then
//! returns NaN at index 0 of every batch: a plugin that goes wrong in the middle of a run.

use std::sync::atomic::{AtomicU64, Ordering};

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

struct NanLater {
    rho0: f64,
    c2: f64,
    after: u64,
    calls: AtomicU64,
}

impl EquationOfState for NanLater {
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let after = settings.whole_number("after", 100, 0..=u32::MAX)? as u64;
        Ok(NanLater { rho0: env.density, c2: env.sound_speed * env.sound_speed, after, calls: AtomicU64::new(0) })
    }

    fn pressure(&self, density: f64) -> f64 {
        self.c2 * (density - self.rho0)
    }

    fn pressure_batch(&self, density: &[f64], out: &mut [f64]) {
        let call = self.calls.fetch_add(1, Ordering::SeqCst);
        for (i, p) in out.iter_mut().enumerate() {
            *p = if i == 0 && call >= self.after { f64::NAN } else { self.pressure(density[i]) };
        }
    }
}

sphwave_plugin_api::eos_plugin!(NanLater, name = "nan_later", keys = ["after"], description = "");
