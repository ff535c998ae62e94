//! Where a step's time goes: one named counter per stage, added to by `Simulation::step` with a
//! handful of clock reads per step (never per particle).

use std::time::Duration;

/// Accumulated wall time of each stage of the step, and the neighbour work done, since the
/// simulation started or since the last [`StageTimes::reset`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StageTimes {
    /// Sorting the fluid by cell (the neighbour search's only setup; queries happen in `rates`).
    pub neighbour_search: Duration,
    /// Pressure from density: the EOS plugin's batches, fluid and (when it joins the sums) boundary.
    pub pressure: Duration,
    /// The fluid–fluid sums of eqs. 3, 5, 6, each pair once (`fluid_pairs.rs`).
    pub fluid_pairs: Duration,
    /// The wall terms, the wall plugin's batches, gravity and body forces (`rates.rs`).
    pub rates: Duration,
    /// Density rates of boundary particles that join the sums (dynamic boundaries).
    pub boundary_density: Duration,
    /// Predictor (eq. 11) and corrector (eq. 12).
    pub integration: Duration,
    /// Moving gates to their prescribed lift, and re-sorting the boundary.
    pub gates: Duration,
    /// Choosing the next time step (CFL and force limits).
    pub time_step: Duration,
    /// Force evaluations (one per step, and one at t = 0).
    pub evaluations: u64,
    /// Neighbour interactions summed over all evaluations (each fluid particle counts its fluid and
    /// boundary neighbours inside the kernel support, so a fluid–fluid pair counts twice).
    pub interactions: u64,
}

impl StageTimes {
    /// Every stage with its name, in the order of the step.
    pub fn stages(&self) -> [(&'static str, Duration); 8] {
        [
            ("integration", self.integration),
            ("gates", self.gates),
            ("neighbour search", self.neighbour_search),
            ("pressure (EOS)", self.pressure),
            ("fluid pairs", self.fluid_pairs),
            ("walls, gravity, forces", self.rates),
            ("boundary density", self.boundary_density),
            ("time step", self.time_step),
        ]
    }

    /// The time of all stages together.
    pub fn total(&self) -> Duration {
        self.stages().iter().map(|(_, d)| *d).sum()
    }

    /// Set every counter back to zero (e.g. after warm-up steps).
    pub fn reset(&mut self) {
        *self = StageTimes::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_sums_every_stage_and_reset_clears_them() {
        let mut t = StageTimes {
            pressure: Duration::from_millis(2),
            rates: Duration::from_millis(5),
            time_step: Duration::from_millis(1),
            evaluations: 3,
            interactions: 99,
            ..StageTimes::default()
        };
        assert_eq!(t.total(), Duration::from_millis(8));
        t.reset();
        assert_eq!(t, StageTimes::default());
    }
}
