//! A recorded run's checkpoint: its parts written and read back in one order, [`PARTS`]
//! (the solver; the probes, their CSVs flushed first so the lengths recorded are on disk; the
//! VTK writer; the health monitor; the length of its log); the manifest rewritten beside it
//! with the wall time so far.

use std::path::Path;

use super::open::{health_log, RecordedRun};
use crate::output::csv::CsvWriter;
use crate::output::hash::fnv1a64_hex;
use crate::output::vtk::VtkWriter;
use sphwave_core::checkpoint::{file, Decoder, Encoder, Header, FILE_NAME};
use sphwave_core::health::HealthMonitor;
use sphwave_core::probes::ProbeSet;
use sphwave_core::solver::Simulation;
use sphwave_frontend::scene::{BoundaryLayout, Scene};

/// One part of a checkpoint's payload.
#[derive(Debug, Clone, Copy)]
enum Part {
    Simulation,
    Probes,
    Vtk,
    Health,
    HealthLog,
}

/// The parts in the order they are written and read: the one place that order is kept.
const PARTS: [Part; 5] = [Part::Simulation, Part::Probes, Part::Vtk, Part::Health, Part::HealthLog];

/// What a resumed session gets back besides its simulation (restored in place).
pub struct RestoredParts {
    pub probes: ProbeSet,
    pub vtk: VtkWriter,
    pub health: HealthMonitor,
    pub health_log: Option<CsvWriter>,
}

/// Read every part after the simulation's start at t = 0: `sim` restored in place, the others
/// made from the run folder `root` as the checkpoint left them.
pub fn read_parts(
    d: &mut Decoder,
    scene: &Scene,
    layout: &BoundaryLayout,
    root: &Path,
    sim: &mut Simulation,
) -> Result<RestoredParts, String> {
    let (mut probes, mut vtk, mut health, mut health_log) = (None, None, None, None);
    for part in PARTS {
        match part {
            Part::Simulation => sim.restore(d)?,
            Part::Probes => probes = Some(ProbeSet::resume(scene, root, d)?),
            Part::Vtk => vtk = Some(VtkWriter::resume(scene, root, d)?),
            Part::Health => {
                let mut monitor = HealthMonitor::new(scene, layout, sim);
                monitor.restore(d)?;
                health = Some(monitor);
            }
            Part::HealthLog => {
                let len = d.u64()?;
                health_log = Some(health_log_at(scene, root, len)?);
            }
        }
    }
    match (probes, vtk, health, health_log) {
        (Some(probes), Some(vtk), Some(health), Some(health_log)) => {
            Ok(RestoredParts { probes, vtk, health, health_log })
        }
        _ => Err("a part is missing from the list of checkpoint parts".into()),
    }
}

fn health_log_at(scene: &Scene, root: &Path, len: u64) -> Result<Option<CsvWriter>, String> {
    health_log(scene, root, Some(len)).map_err(|e| e.to_string())
}

pub fn write_checkpoint(s: &mut RecordedRun, wall_s: f64, end_s: f64) -> Result<(), String> {
    let mut e = Encoder::default();
    for part in PARTS {
        match part {
            Part::Simulation => s.sim.save(&mut e),
            Part::Probes => s.probes.save(&mut e).map_err(|e| e.to_string())?,
            Part::Vtk => s.vtk.save(&mut e),
            Part::Health => s.health.save(&mut e),
            // u64::MAX: no log.
            Part::HealthLog => e.u64(match s.health_log.as_mut() {
                Some(log) => log.flushed_len().map_err(|e| e.to_string())?,
                None => u64::MAX,
            }),
        }
    }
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
