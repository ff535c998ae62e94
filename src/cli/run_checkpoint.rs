//! Writing a running session's checkpoint: the solver, the probes (their CSVs flushed first,
//! so the lengths recorded are on disk), the VTK writer, the health monitor and its log, in
//! that order (`run_session::resumed` reads them back in the same order); the manifest is
//! rewritten beside it with the wall time so far.

use super::run_session::Session;
use crate::checkpoint::{file, Encoder, Header, FILE_NAME};
use crate::output::hash::fnv1a64_hex;

pub fn write_checkpoint(s: &mut Session, wall_s: f64, end_s: f64) -> Result<(), String> {
    let mut e = Encoder::default();
    s.sim.save(&mut e);
    s.probes.save(&mut e).map_err(|e| e.to_string())?;
    s.vtk.save(&mut e);
    s.health.save(&mut e);
    let log_len = match s.health_log.as_mut() {
        Some(log) => log.flushed_len().map_err(|e| e.to_string())?,
        None => u64::MAX,
    };
    e.u64(log_len);
    let header = Header {
        sphwave_version: env!("CARGO_PKG_VERSION").to_string(),
        scenario_file: s.scenario_name.clone(),
        scenario_path: s.scenario_path.display().to_string(),
        scenario_fnv1a64: fnv1a64_hex(&s.bytes),
        variant: s.changes.variant.clone(),
        sets: s.changes.set.clone(),
        fluid: s.sim.fluid.len(),
        boundary: s.sim.boundary.len(),
        time_s: s.sim.time,
        steps: s.sim.steps,
        end_s,
        wall_s,
        warnings: s.manifest.run.warnings.clone(),
    };
    file::write(&s.folder.root().join(FILE_NAME), &header, &e.into_bytes())?;
    s.manifest.run.wall_time_s = wall_s;
    s.manifest.run.steps = s.sim.steps;
    s.manifest.run.simulated_time_s = s.sim.time;
    s.folder.write_manifest(&s.manifest).map_err(|e| e.to_string())
}

/// A completed run needs no checkpoint: remove it (it can be large) if there is one.
pub fn remove_checkpoint(root: &std::path::Path) {
    let _ = std::fs::remove_file(root.join(FILE_NAME));
}
