//! A well-formed EOS whose `pressure` panics: the guard must turn that into a status.

use sphwave_plugin_api::{Environment, EquationOfState, Failure, Settings};

struct Nothing;

impl EquationOfState for Nothing {
    fn new(_: &Settings, _: &Environment) -> Result<Self, Failure> {
        Ok(Nothing)
    }

    fn pressure(&self, _density: f64) -> f64 {
        0.0
    }

    fn pressure_batch(&self, density: &[f64], out: &mut [f64]) {
        for (i, p) in out.iter_mut().enumerate() {
            if density[i] > 0.0 {
                panic!("deliberate panic at index {i}");
            }
            *p = self.pressure(density[i]);
        }
    }
}

sphwave_plugin_api::eos_plugin!(Nothing, name = "panics", keys = [], description = "");
