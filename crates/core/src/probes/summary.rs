//! The figures a probe reports when the run ends, for the console and the manifest.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::math::Real;

/// One probe's summary. Figure names carry their SI unit (`peak_force_N`, `impulse_Ns`); a figure
/// that is undefined (no samples, no filter) is left out rather than written as NaN.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbeSummary {
    pub name: String,
    /// `force`, `velocity`, `pressure` or `surface`, as in the scenario.
    pub kind: String,
    pub samples: usize,
    pub figures: BTreeMap<String, Real>,
}

impl ProbeSummary {
    pub fn figure(&self, name: &str) -> Option<Real> {
        self.figures.get(name).copied()
    }
}
