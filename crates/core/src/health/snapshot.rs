//! The health monitor's part of a checkpoint: its energy budget, the warnings it has given and
//! its recent history, so a resumed run warns and reports as the uninterrupted one would.

use super::monitor::HealthMonitor;
use super::verdict::{StepRecord, ALL};
use crate::checkpoint::{Decoder, Encoder};
use crate::math::Real;

/// Numbers per [`StepRecord`] in the saved history.
const RECORD_LEN: usize = 7;

impl HealthMonitor {
    /// Append the monitor's budget, warnings given and history to `e`.
    pub fn save(&self, e: &mut Encoder) {
        e.reals(&[
            self.first_dt,
            self.energy0,
            self.energy_scale,
            self.work_in,
            self.excluded as Real,
            self.excluded_energy,
        ]);
        let warned: Vec<u32> =
            self.warned.iter().map(|m| ALL.iter().position(|a| a == m).unwrap_or(0) as u32).collect();
        e.u32s(&warned);
        let flat: Vec<Real> = self
            .history
            .iter()
            .flat_map(|h| {
                [
                    h.step as Real,
                    h.time_s,
                    h.dt_s,
                    h.density_error,
                    h.energy_drift,
                    h.crossed as Real,
                    h.outside as Real,
                ]
            })
            .collect();
        e.reals(&flat);
    }

    /// Take what [`HealthMonitor::save`] wrote, in place of what `new` measured.
    pub fn restore(&mut self, d: &mut Decoder) -> Result<(), String> {
        let budget = d.reals()?;
        // Four numbers in a checkpoint written before particles could be excluded: none was.
        let (first_dt, energy0, energy_scale, work_in, excluded, excluded_energy) = match budget[..] {
            [a, b, c, d] => (a, b, c, d, 0.0, 0.0),
            [a, b, c, d, e, f] => (a, b, c, d, e, f),
            _ => return Err("the health monitor's budget is malformed".into()),
        };
        (self.first_dt, self.energy0, self.energy_scale, self.work_in) = (first_dt, energy0, energy_scale, work_in);
        (self.excluded, self.excluded_energy) = (excluded as usize, excluded_energy);
        // `new` counted the restored simulation's fluid, which lacks the excluded particles;
        // shares are of the fluid the run started with.
        self.fluid_count += self.excluded;
        self.warned = d
            .u32s()?
            .iter()
            .map(|&i| ALL.get(i as usize).copied().ok_or("unknown monitor"))
            .collect::<Result<_, _>>()?;
        let flat = d.reals()?;
        if flat.len() % RECORD_LEN != 0 {
            return Err("the health monitor's history is malformed".into());
        }
        self.history = flat
            .chunks_exact(RECORD_LEN)
            .map(|h| StepRecord {
                step: h[0] as u64,
                time_s: h[1],
                dt_s: h[2],
                density_error: h[3],
                energy_drift: h[4],
                crossed: h[5] as usize,
                outside: h[6] as usize,
            })
            .collect();
        Ok(())
    }
}
