//! `manifest.json`: everything needed to tell what a run was and how it went. Written when the
//! run starts (status `running`) and replaced atomically when it ends, so an interrupted run is
//! still described, and a crash mid-write never leaves half a manifest.

use serde::{Deserialize, Serialize};

use crate::output::hash::fnv1a64_hex;
use sphwave_core::math::Real;
use sphwave_core::particles::FillReport;
use sphwave_core::probes::ProbeSummary;
use sphwave_frontend::scene::{ParamSource, ParamValue, PluginChoice, PluginValue, Scene};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub sphwave_version: String,
    pub scenario: ScenarioRecord,
    /// The variant applied (`--variant`), if any.
    pub variant: Option<String>,
    /// Every declared parameter with the value in force.
    pub parameters: Vec<ParamRecord>,
    pub particles: ParticleRecord,
    pub spacing_m: Real,
    pub smoothing_length_m: Real,
    /// The smoothing kernel (`cubic_spline`, `wendland`); a manifest from before the choice
    /// existed ran the cubic spline.
    #[serde(default = "seed_kernel")]
    pub kernel: String,
    /// The density diffusion (`none`, `molteni`, `fourtakas`) and its δ; none before the choice existed.
    #[serde(default = "no_diffusion")]
    pub density_diffusion: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diffusion_delta: Option<Real>,
    /// α of the artificial viscosity, when the scheme has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub artificial_viscosity: Option<Real>,
    /// α of the artificial viscosity in fluid–wall pairs, when it differs from the fluid's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_artificial_viscosity: Option<Real>,
    /// The integrator (`predictor_corrector`, `symplectic`); the seed's before the choice existed.
    #[serde(default = "seed_integrator")]
    pub integrator: String,
    /// The laminar viscous term (`cleary`, `morris`); the seed's before the choice existed.
    #[serde(default = "seed_viscous_term")]
    pub viscous_term: String,
    pub sound_speed_m_per_s: Real,
    pub boundary: PluginRecord,
    pub eos: PluginRecord,
    pub run: RunRecord,
    /// Filled at the end.
    pub probes: Vec<ProbeSummary>,
    /// The folder of measured data the run's probes are compared with (`sphwave score` reads
    /// it), absolute; absent when there is none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub experiment: Option<String>,
    /// The files the scenario read (motion tables) as written in it, with their FNV-1a; the run
    /// folder keeps a copy of each in `inputs/`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<ScenarioRecord>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioRecord {
    pub file: String,
    /// FNV-1a 64 of the file's bytes, hex.
    pub fnv1a64: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamRecord {
    pub name: String,
    pub value: RecordedValue,
    /// SI unit symbol of a number ("" for a plain number); absent for a word.
    pub unit: Option<String>,
    /// `scenario`, `variant` or `command line`.
    pub source: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RecordedValue {
    Number(Real),
    Word(String),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParticleRecord {
    pub fluid: usize,
    /// Boundary particles per body, in body order.
    pub boundary: Vec<BodyParticles>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyParticles {
    pub body: String,
    pub count: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PluginRecord {
    pub name: String,
    pub settings: Vec<(String, RecordedValue)>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub status: RunStatus,
    pub wall_time_s: Real,
    pub steps: u64,
    pub simulated_time_s: Real,
    /// All particles (fluid and boundary) × steps / wall time: the throughput figure of SPH
    /// codes, defined as `sphwave bench` and the run summary define it.
    pub particle_steps_per_s: Real,
    /// What the health monitor warned of, each `t = ... s: monitor: message`.
    #[serde(default)]
    pub warnings: Vec<String>,
}

/// How the run ended; written as `running`, `completed`, `interrupted` or `failed: <reason>`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum RunStatus {
    Running,
    Completed,
    Interrupted,
    Failed(String),
}

impl From<RunStatus> for String {
    fn from(s: RunStatus) -> String {
        match s {
            RunStatus::Running => "running".into(),
            RunStatus::Completed => "completed".into(),
            RunStatus::Interrupted => "interrupted".into(),
            RunStatus::Failed(why) => format!("failed: {why}"),
        }
    }
}

impl TryFrom<String> for RunStatus {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        match s.as_str() {
            "running" => Ok(RunStatus::Running),
            "completed" => Ok(RunStatus::Completed),
            "interrupted" => Ok(RunStatus::Interrupted),
            _ => match s.strip_prefix("failed: ") {
                Some(why) => Ok(RunStatus::Failed(why.to_string())),
                None => Err(format!("unknown run status `{s}`")),
            },
        }
    }
}

impl Manifest {
    /// The manifest of a run about to start: status `running`, no figures yet.
    pub fn new(
        scene: &Scene,
        scenario_file: &str,
        scenario_bytes: &[u8],
        variant: Option<&str>,
        fill: &FillReport,
    ) -> Self {
        Manifest {
            sphwave_version: env!("CARGO_PKG_VERSION").to_string(),
            scenario: ScenarioRecord { file: scenario_file.to_string(), fnv1a64: fnv1a64_hex(scenario_bytes) },
            variant: variant.map(str::to_string),
            parameters: scene.params.iter().map(param_record).collect(),
            particles: ParticleRecord {
                fluid: fill.fluid_count,
                boundary: fill
                    .boundary_counts
                    .iter()
                    .map(|c| BodyParticles { body: scene.body(c.body).name.clone(), count: c.count })
                    .collect(),
            },
            spacing_m: scene.solver.spacing,
            smoothing_length_m: scene.solver.smoothing_length,
            kernel: scene.solver.kernel.word().to_string(),
            density_diffusion: scene.solver.diffusion.word().to_string(),
            diffusion_delta: scene.solver.diffusion.delta(),
            artificial_viscosity: Some(scene.solver.artificial_viscosity).filter(|&alpha| alpha > 0.0),
            wall_artificial_viscosity: Some(scene.solver.wall_artificial_viscosity)
                .filter(|&alpha| alpha != scene.solver.artificial_viscosity),
            integrator: scene.solver.integrator.word().to_string(),
            viscous_term: scene.solver.viscous_term.word().to_string(),
            sound_speed_m_per_s: scene.fluid.sound_speed,
            boundary: plugin_record(&scene.solver.boundary),
            eos: plugin_record(&scene.fluid.eos),
            run: RunRecord {
                status: RunStatus::Running,
                wall_time_s: 0.0,
                steps: 0,
                simulated_time_s: 0.0,
                particle_steps_per_s: 0.0,
                warnings: Vec::new(),
            },
            probes: Vec::new(),
            experiment: None,
            inputs: Vec::new(),
        }
    }

    /// Record how the run went.
    pub fn finish(&mut self, status: RunStatus, wall_time_s: Real, steps: u64, simulated_time_s: Real) {
        let particles = self.particles.fluid + self.particles.boundary.iter().map(|b| b.count).sum::<usize>();
        let throughput = if wall_time_s > 0.0 { particles as Real * steps as Real / wall_time_s } else { 0.0 };
        let warnings = std::mem::take(&mut self.run.warnings);
        self.run =
            RunRecord { status, wall_time_s, steps, simulated_time_s, particle_steps_per_s: throughput, warnings };
    }

    pub fn to_json(&self) -> String {
        // Plain data with string keys: serialising cannot fail.
        serde_json::to_string_pretty(self).expect("a manifest is plain data") + "\n"
    }

    pub fn from_json(text: &str) -> serde_json::Result<Self> {
        serde_json::from_str(text)
    }

    /// The manifest of the run folder `dir`; the error says why it cannot be read.
    pub fn read_from(dir: &std::path::Path) -> Result<Self, String> {
        std::fs::read_to_string(dir.join("manifest.json"))
            .map_err(|e| e.to_string())
            .and_then(|t| Manifest::from_json(&t).map_err(|e| format!("manifest.json: {e}")))
    }
}

/// How a run records a parameter in force (also what a study compares runs by).
pub fn param_record(p: &sphwave_frontend::scene::ResolvedParam) -> ParamRecord {
    let (value, unit) = match &p.value {
        ParamValue::Quantity(q) => (RecordedValue::Number(q.value), Some(q.dim.si_symbol().to_string())),
        ParamValue::Word(w) => (RecordedValue::Word(w.clone()), None),
    };
    let source = match p.source {
        ParamSource::Scenario => "scenario",
        ParamSource::Variant => "variant",
        ParamSource::CommandLine => "command line",
    };
    ParamRecord { name: p.name.clone(), value, unit, source: source.into() }
}

fn plugin_record(p: &PluginChoice) -> PluginRecord {
    let settings = p
        .settings
        .iter()
        .map(|s| {
            let v = match &s.value {
                PluginValue::Number(x) => RecordedValue::Number(*x),
                PluginValue::Word(w) => RecordedValue::Word(w.clone()),
            };
            (s.key.clone(), v)
        })
        .collect();
    PluginRecord { name: p.name.clone(), settings }
}

/// The kernel of a run whose manifest does not name one.
fn seed_kernel() -> String {
    "cubic_spline".to_string()
}

/// The density diffusion of a run whose manifest does not name one.
fn no_diffusion() -> String {
    "none".to_string()
}

/// The viscous term of a run whose manifest does not name one.
fn seed_viscous_term() -> String {
    "cleary".to_string()
}

/// The integrator of a run whose manifest does not name one.
fn seed_integrator() -> String {
    "predictor_corrector".to_string()
}
