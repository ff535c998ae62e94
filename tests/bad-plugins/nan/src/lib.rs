//! A well-formed EOS whose `pressure` returns NaN at index 2 of a batch.

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

struct Nothing;

impl EquationOfState for Nothing {
    fn new(_: &Settings, _: &Environment) -> Result<Self, Failure> {
        Ok(Nothing)
    }

    fn pressure(&self, density: f64) -> f64 {
        density - 1000.0
    }

    fn pressure_batch(&self, density: &[f64], out: &mut [f64]) {
        for (i, p) in out.iter_mut().enumerate() {
            *p = if i == 2 { f64::NAN } else { self.pressure(density[i]) };
        }
    }
}

sphwave_plugin_api::eos_plugin!(Nothing, name = "nan", keys = [], description = "");
