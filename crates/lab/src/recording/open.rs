//! Opening a run: what it holds while it steps, started fresh from a scenario or resumed from
//! the checkpoint in a run folder (`sphwave run --resume RUN_DIR`). A resumed session is built from
//! the run folder's own copy of the scenario with the changes the checkpoint recorded, then
//! takes the checkpoint's state; whatever does not match (another sphwave, a changed scenario
//! copy, other particle counts, a corrupt file) is refused with the reason.

use std::fmt;
use std::path::{Path, PathBuf};

use super::checkpoint::{read_parts, RestoredParts};
use super::experiment_for;
use crate::output::csv::CsvWriter;
use crate::output::hash::fnv1a64_hex;
use crate::output::vtk::VtkWriter;
use crate::output::{Manifest, RunFolder, RunStatus, ScenarioRecord};
use sphwave_core::checkpoint::{file, Decoder, FILE_NAME};
use sphwave_core::health::HealthMonitor;
use sphwave_core::particles::fill;
use sphwave_core::probes::ProbeSet;
use sphwave_core::session::{load_plugins, start_simulation, StartError};
use sphwave_core::solver::Simulation;
use sphwave_frontend::scene::Scene;
use sphwave_frontend::{load_scenario, Changes, LoadError, Loaded, Paths};

/// A run in the making: its scene, its simulation and everything it writes into its folder.
pub struct RecordedRun {
    pub scene: Scene,
    /// The scenario as given (its folder resolves `output.experiment`).
    pub scenario_path: PathBuf,
    /// The scenario copy's file name in the run folder, and its bytes.
    pub scenario_name: String,
    pub bytes: Vec<u8>,
    pub changes: Changes,
    pub folder: RunFolder,
    pub manifest: Manifest,
    pub probes: ProbeSet,
    pub sim: Simulation,
    pub vtk: VtkWriter,
    pub health: HealthMonitor,
    pub health_log: Option<CsvWriter>,
    /// Wall time taken before this session (by the run this one resumes) [s].
    pub wall_before: f64,
    /// Where the run this one resumes stood and was to stop, if it is a resumed one.
    pub resumed: Option<ResumePoint>,
}

impl RecordedRun {
    /// Where this run stops: `until` if given, else where the run it resumes was to stop, else
    /// the scene's end; never past the scene's end.
    pub fn end(&self, until: Option<f64>) -> f64 {
        let scene_end = self.scene.solver.end_time;
        until.or(self.resumed.as_ref().map(|r| r.end_s)).unwrap_or(scene_end).min(scene_end)
    }

    /// Fluid and boundary particles together.
    pub fn particle_count(&self) -> usize {
        self.sim.fluid.len() + self.sim.boundary.len()
    }
}

/// Where a checkpoint left the run that is resumed.
#[derive(Debug, Clone)]
pub struct ResumePoint {
    pub time_s: f64,
    pub steps: u64,
    /// Wall time when the checkpoint was written [s].
    pub wall_s: f64,
    /// Where the run was to stop [s].
    pub end_s: f64,
    /// The warnings of the run folder's scenario copy, rendered.
    pub warnings: Vec<String>,
}

/// Why a run did not start.
#[derive(Debug)]
pub enum OpenError {
    /// The run's scenario (for a resumed run: its copy in the folder) gives no scene.
    Scenario(LoadError),
    /// The run folder or one of its files cannot be made or read.
    Folder(String),
    /// The checkpoint cannot be resumed (missing, corrupt, another version or scene).
    Refused(String),
    /// The plugins or the simulation did not start.
    Start(StartError),
}

impl fmt::Display for OpenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OpenError::Scenario(e) => write!(f, "{}", e.report(false).trim_end()),
            OpenError::Folder(m) | OpenError::Refused(m) => write!(f, "{m}"),
            OpenError::Start(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for OpenError {}

/// What a fresh run is asked for besides its checked scenario.
pub struct FreshRun<'a> {
    /// The scenario file as given.
    pub file: &'a Path,
    pub changes: &'a Changes,
    /// The run folder (default `runs/<stem>/`).
    pub out: Option<PathBuf>,
    /// Write into a non-empty folder.
    pub force: bool,
    /// The experiment to compare with (default: the scenario's, or the SPHERIC data).
    pub experiment: Option<&'a Path>,
}

/// A new run of a loaded scenario, into a new (or forced) run folder.
pub fn fresh(request: &FreshRun, loaded: Loaded) -> Result<RecordedRun, OpenError> {
    let file = request.file;
    let dir = request.out.clone().unwrap_or_else(|| RunFolder::default_for(file));
    let folder = RunFolder::create(&dir, file, request.force).map_err(|e| OpenError::Folder(e.to_string()))?;
    let Loaded { scene, layout, bytes, inputs, .. } = loaded;
    folder.keep_inputs(&inputs).map_err(|e| OpenError::Folder(e.to_string()))?;
    let particles = fill(&scene, &layout);
    let plugins = load_plugins(&scene).map_err(OpenError::Start)?;
    let name = file.file_name().map_or_else(|| "scenario.wave".into(), |n| n.to_string_lossy().into_owned());
    let mut manifest = Manifest::new(&scene, &name, &bytes, request.changes.variant.as_deref(), &particles.report);
    manifest.inputs =
        inputs.iter().map(|i| ScenarioRecord { file: i.written.clone(), fnv1a64: fnv1a64_hex(&i.bytes) }).collect();
    // Absolute, so that `sphwave score` finds it from any working directory.
    manifest.experiment = experiment_for(request.experiment, &scene, file)
        .filter(|d| d.is_dir())
        .map(|d| std::fs::canonicalize(&d).unwrap_or(d).display().to_string());
    let probes = ProbeSet::new(&scene, folder.root())
        .map_err(|e| OpenError::Folder(format!("cannot create the probe files in {}: {e}", folder.root().display())))?;
    folder.write_manifest(&manifest).map_err(|e| OpenError::Folder(e.to_string()))?;
    let sim = start_simulation(&scene, particles, plugins).map_err(OpenError::Start)?;
    let vtk = VtkWriter::new(&scene, folder.root()).map_err(|e| OpenError::Folder(e.to_string()))?;
    let health = HealthMonitor::new(&scene, &layout, &sim);
    let health_log = health_log(&scene, folder.root(), None)
        .map_err(|e| OpenError::Folder(format!("cannot create health.csv in {}: {e}", folder.root().display())))?;
    Ok(RecordedRun {
        scene,
        scenario_path: file.to_path_buf(),
        scenario_name: name,
        bytes,
        changes: request.changes.clone(),
        folder,
        manifest,
        probes,
        sim,
        vtk,
        health,
        health_log,
        wall_before: 0.0,
        resumed: None,
    })
}

/// The run in `dir`, where its checkpoint left it.
pub fn resumed(dir: &Path) -> Result<RecordedRun, OpenError> {
    let path = dir.join(FILE_NAME);
    if !path.is_file() {
        return Err(OpenError::Refused(format!(
            "nothing to resume in {}: no {FILE_NAME} (a run writes one every --checkpoint-every and when stopped with Ctrl-C; a completed run removes it)",
            dir.display()
        )));
    }
    let (header, payload, format) = file::read_with_format(&path).map_err(OpenError::Refused)?;
    let ours = env!("CARGO_PKG_VERSION");
    if header.sphwave_version != ours {
        return Err(OpenError::Refused(format!(
            "{} was written by sphwave {}; this is sphwave {ours}: resume it with that version",
            path.display(),
            header.sphwave_version
        )));
    }
    let copy = dir.join(&header.scenario_file);
    let bytes = std::fs::read(&copy)
        .map_err(|e| OpenError::Refused(format!("cannot read the run's scenario {}: {e}", copy.display())))?;
    if fnv1a64_hex(&bytes) != header.scenario_fnv1a64 {
        return Err(OpenError::Refused(format!(
            "{} changed since the checkpoint was written (its fingerprint differs): this checkpoint belongs to another scenario",
            copy.display()
        )));
    }
    let manifest_path = dir.join("manifest.json");
    let manifest_text = std::fs::read_to_string(&manifest_path)
        .map_err(|e| OpenError::Refused(format!("cannot read {}: {e}", manifest_path.display())))?;
    let mut manifest = Manifest::from_json(&manifest_text)
        .map_err(|e| OpenError::Refused(format!("the run's manifest is unreadable: {e}")))?;
    // The run was started, so its step count was accepted then (with --no-step-limit if need be).
    let changes = Changes { set: header.sets.clone(), variant: header.variant.clone(), no_step_limit: true };
    let loaded = load_scenario(&copy, &changes, Paths::NotLookedUp).map_err(OpenError::Scenario)?;
    let Loaded { scene, layout, warnings, .. } = loaded;
    let particles = fill(&scene, &layout);
    let plugins = load_plugins(&scene).map_err(OpenError::Start)?;
    let mut sim = start_simulation(&scene, particles, plugins).map_err(OpenError::Start)?;
    // Fewer fluid particles than the fill when some were excluded past the density limit.
    if header.fluid > sim.fluid.len() || sim.boundary.len() != header.boundary {
        return Err(OpenError::Refused(format!(
            "the checkpoint holds {} fluid and {} boundary particles, the scene fills {} and {}",
            header.fluid,
            header.boundary,
            sim.fluid.len(),
            sim.boundary.len()
        )));
    }
    let folder = RunFolder::existing(dir);
    let mut d = Decoder::of_format(&payload, format);
    let refuse = |e: String| OpenError::Refused(format!("{} cannot be resumed: {e}", path.display()));
    let RestoredParts { probes, vtk, health, health_log } =
        read_parts(&mut d, &scene, &layout, folder.root(), &mut sim).map_err(refuse)?;
    if !d.finished() {
        return Err(refuse("bytes are left over after the last part".into()));
    }
    manifest.run.status = RunStatus::Running;
    manifest.run.warnings = header.warnings.clone();
    folder.write_manifest(&manifest).map_err(|e| OpenError::Folder(e.to_string()))?;
    let resumed = ResumePoint {
        time_s: header.time_s,
        steps: header.steps,
        wall_s: header.wall_s,
        end_s: header.end_s,
        warnings,
    };
    Ok(RecordedRun {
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
        resumed: Some(resumed),
    })
}

/// `health.csv` when the scene asks for it (`health { log = true }`): new, or cut back to the
/// length a checkpoint saw.
pub(crate) fn health_log(scene: &Scene, root: &Path, resume_at: Option<u64>) -> std::io::Result<Option<CsvWriter>> {
    if !(scene.solver.health.enabled && scene.solver.health.log) {
        return Ok(None);
    }
    let path = root.join("health.csv");
    // density_error: the largest |ρ/ρ0 − 1|; density_error_p999: the 99.9th percentile of
    // |ρ/ρ_h − 1| (ρ_h the density at rest at the particle's depth), the bulk of the fluid.
    let header = ["t", "step", "dt", "density_error", "density_error_p999", "energy_drift", "crossed", "outside"];
    match resume_at {
        Some(len) if len != u64::MAX => CsvWriter::resume(&path, header.len(), len).map(Some),
        _ => CsvWriter::create(&path, &header).map(Some),
    }
}
