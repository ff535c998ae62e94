//! What a run holds while it steps, started fresh from a scenario or resumed from the
//! checkpoint in a run folder (`sphwave run --resume RUN_DIR`). A resumed session is built from
//! the run folder's own copy of the scenario with the changes the checkpoint recorded, then
//! takes the checkpoint's state; whatever does not match (another sphwave, a changed scenario
//! copy, other particle counts, a corrupt file) is refused with the reason.

use std::path::{Path, PathBuf};

use super::checkpoint::{read_parts, RestoredParts};
use crate::checkpoint::{file, Decoder, FILE_NAME};
use crate::cli::args::{RunArgs, ScenarioArgs, ScenarioChanges};
use crate::cli::load::{load, load_run_copy, Loaded};
use crate::cli::plot::experiment_for;
use crate::cli::setup::{load_plugins, start_simulation};
use crate::cli::summary::print_summary;
use crate::cli::Exit;
use crate::health::HealthMonitor;
use crate::output::csv::CsvWriter;
use crate::output::hash::fnv1a64_hex;
use crate::output::vtk::VtkWriter;
use crate::output::{Manifest, RunFolder, RunStatus};
use crate::particles::fill;
use crate::probes::ProbeSet;
use crate::scene::Scene;
use crate::solver::Simulation;

pub struct Session {
    pub scene: Scene,
    /// The scenario as given (its folder resolves `output.experiment`).
    pub scenario_path: PathBuf,
    /// The scenario copy's file name in the run folder, and its bytes.
    pub scenario_name: String,
    pub bytes: Vec<u8>,
    pub changes: ScenarioChanges,
    pub folder: RunFolder,
    pub manifest: Manifest,
    pub probes: ProbeSet,
    pub sim: Simulation,
    pub vtk: VtkWriter,
    pub health: HealthMonitor,
    pub health_log: Option<CsvWriter>,
    /// Wall time taken before this session (by the run this one resumes) [s].
    pub wall_before: f64,
    /// Where the run this one resumes was to stop, if it is a resumed one [s].
    pub resumed_end: Option<f64>,
}

fn fail(message: String, exit: Exit) -> Exit {
    eprintln!("error: {message}");
    exit
}

/// A new run of the scenario on the command line, into a new (or forced) run folder.
pub fn fresh(args: &RunArgs, file: &Path) -> Result<Session, Exit> {
    let scenario = ScenarioArgs { file: file.to_path_buf(), changes: args.changes.clone() };
    let loaded = load(&scenario)?;
    print_summary(&loaded.scene, &loaded.layout, &loaded.source.name);
    let dir = args.out.clone().unwrap_or_else(|| RunFolder::default_for(file));
    let folder = RunFolder::create(&dir, file, args.force).map_err(|e| fail(e.to_string(), Exit::Usage))?;
    let Loaded { scene, layout, bytes, .. } = loaded;
    let particles = fill(&scene, &layout);
    let plugins = load_plugins(&scene)?;
    let name = file.file_name().map_or_else(|| "scenario.wave".into(), |n| n.to_string_lossy().into_owned());
    let mut manifest = Manifest::new(&scene, &name, &bytes, args.changes.variant.as_deref(), &particles.report);
    // Absolute, so that `sphwave score` finds it from any working directory.
    manifest.experiment = experiment_for(args.experiment.as_deref(), &scene, file)
        .filter(|d| d.is_dir())
        .map(|d| std::fs::canonicalize(&d).unwrap_or(d).display().to_string());
    let probes = ProbeSet::new(&scene, folder.root())
        .map_err(|e| fail(format!("cannot create the probe files in {}: {e}", folder.root().display()), Exit::Usage))?;
    folder.write_manifest(&manifest).map_err(|e| fail(e.to_string(), Exit::Usage))?;
    let sim = start_simulation(&scene, particles, plugins)?;
    let vtk = VtkWriter::new(&scene, folder.root()).map_err(|e| fail(e.to_string(), Exit::Usage))?;
    let health = HealthMonitor::new(&scene, &layout, &sim);
    let health_log = health_log(&scene, folder.root(), None)
        .map_err(|e| fail(format!("cannot create health.csv in {}: {e}", folder.root().display()), Exit::Usage))?;
    Ok(Session {
        scene,
        scenario_path: file.to_path_buf(),
        scenario_name: name,
        bytes,
        changes: args.changes.clone(),
        folder,
        manifest,
        probes,
        sim,
        vtk,
        health,
        health_log,
        wall_before: 0.0,
        resumed_end: None,
    })
}

/// The run in `dir`, where its checkpoint left it.
pub fn resumed(dir: &Path) -> Result<Session, Exit> {
    let path = dir.join(FILE_NAME);
    if !path.is_file() {
        return Err(fail(
            format!(
                "nothing to resume in {}: no {FILE_NAME} (a run writes one every --checkpoint-every and when stopped with Ctrl-C; a completed run removes it)",
                dir.display()
            ),
            Exit::Usage,
        ));
    }
    let (header, payload) = file::read(&path).map_err(|e| fail(e, Exit::Usage))?;
    let ours = env!("CARGO_PKG_VERSION");
    if header.sphwave_version != ours {
        return Err(fail(
            format!(
                "{} was written by sphwave {}; this is sphwave {ours}: resume it with that version",
                path.display(),
                header.sphwave_version
            ),
            Exit::Usage,
        ));
    }
    let copy = dir.join(&header.scenario_file);
    let bytes = std::fs::read(&copy)
        .map_err(|e| fail(format!("cannot read the run's scenario {}: {e}", copy.display()), Exit::Usage))?;
    if fnv1a64_hex(&bytes) != header.scenario_fnv1a64 {
        return Err(fail(
            format!("{} changed since the checkpoint was written (its fingerprint differs): this checkpoint belongs to another scenario", copy.display()),
            Exit::Usage,
        ));
    }
    let manifest_text = std::fs::read_to_string(dir.join("manifest.json"))
        .map_err(|e| fail(format!("cannot read {}: {e}", dir.join("manifest.json").display()), Exit::Usage))?;
    let mut manifest = Manifest::from_json(&manifest_text)
        .map_err(|e| fail(format!("the run's manifest is unreadable: {e}"), Exit::Usage))?;
    // The run was started, so its step count was accepted then (with --no-step-limit if need be).
    let changes = ScenarioChanges { set: header.sets.clone(), variant: header.variant.clone(), no_step_limit: true };
    let loaded = load_run_copy(&ScenarioArgs { file: copy.clone(), changes: changes.clone() })?;
    eprintln!(
        "resume    {} from t = {:.6} s (step {}), checkpoint written after {:.1} s of wall time",
        dir.display(),
        header.time_s,
        header.steps,
        header.wall_s
    );
    let Loaded { scene, layout, .. } = loaded;
    let particles = fill(&scene, &layout);
    let plugins = load_plugins(&scene)?;
    let mut sim = start_simulation(&scene, particles, plugins)?;
    if (sim.fluid.len(), sim.boundary.len()) != (header.fluid, header.boundary) {
        return Err(fail(
            format!(
                "the checkpoint holds {} fluid and {} boundary particles, the scene fills {} and {}",
                header.fluid,
                header.boundary,
                sim.fluid.len(),
                sim.boundary.len()
            ),
            Exit::Usage,
        ));
    }
    let folder = RunFolder::existing(dir);
    let mut d = Decoder::new(&payload);
    let refuse = |e: String| fail(format!("{} cannot be resumed: {e}", path.display()), Exit::Usage);
    let RestoredParts { probes, vtk, health, health_log } =
        read_parts(&mut d, &scene, &layout, folder.root(), &mut sim).map_err(refuse)?;
    if !d.finished() {
        return Err(refuse("bytes are left over after the last part".into()));
    }
    manifest.run.status = RunStatus::Running;
    manifest.run.warnings = header.warnings.clone();
    folder.write_manifest(&manifest).map_err(|e| fail(e.to_string(), Exit::Usage))?;
    Ok(Session {
        scene,
        scenario_path: PathBuf::from(&header.scenario_path),
        scenario_name: header.scenario_file,
        bytes,
        changes,
        folder,
        manifest,
        probes,
        sim,
        vtk,
        health,
        health_log,
        wall_before: header.wall_s,
        resumed_end: Some(header.end_s),
    })
}

/// `health.csv` when the scene asks for it (`health { log = true }`): new, or cut back to the
/// length a checkpoint saw.
pub(super) fn health_log(scene: &Scene, root: &Path, resume_at: Option<u64>) -> std::io::Result<Option<CsvWriter>> {
    if !(scene.solver.health.enabled && scene.solver.health.log) {
        return Ok(None);
    }
    let path = root.join("health.csv");
    let header = ["t", "step", "dt", "density_error", "energy_drift", "crossed", "outside"];
    match resume_at {
        Some(len) if len != u64::MAX => CsvWriter::resume(&path, header.len(), len).map(Some),
        _ => CsvWriter::create(&path, &header).map(Some),
    }
}
