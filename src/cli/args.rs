//! The command-line grammar (clap). Every command has `--help`.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(name = "sphwave", version, about = "Wave impacts on structures by Smoothed Particle Hydrodynamics")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Validate a scenario and print what it would simulate: particles per set, memory, time step.
    Check(ScenarioArgs),
    /// Run a scenario: step it to its end time, writing probes and a manifest into a run folder.
    Run(RunArgs),
    /// Redraw a run folder's plots (`probes/*.png`) from its probe CSV files.
    Plot(PlotArgs),
    /// Score a run's column force against the experiment (SPHERIC Test 1's figures: arrival,
    /// peak, plateau, trough, impulses, nrmse), as the independent checker `test1_force.py`
    /// scores it, with the same table and, with --json, the same keys.
    Score(ScoreArgs),
    /// Score a wave flume run against linear theory: each surface gauge's mean wave height over
    /// its clean window (train arrived, no reflection back yet) against the wave maker's target,
    /// the celerity from the phase lag between gauges against the dispersion relation, the mean
    /// level's change, and the reflection coefficient (Goda and Suzuki's two-gauge method).
    Waves(WavesArgs),
    /// Compare probe histories with tolerances: a run folder's probe CSVs (or one CSV file)
    /// against a reference's, row by row, each column within abs + rel · |reference|. Exit 0
    /// when every value is within, 6 when one is not.
    Compare(CompareArgs),
    /// Time the solver on a scenario: a fixed number of steps, no output, time per stage.
    Bench(BenchArgs),
    /// Time the solver at several spacings, on 1 thread and on all threads: cost against size.
    ///
    /// Each spacing runs `sphwave bench --json` in a fresh process of this executable, once per
    /// thread count, so its peak memory and thread pool are its own. Prints the table and writes
    /// scaling.json, scaling.md and scaling.png (cost per particle-step and per interaction
    /// against particles) into --out, with the spread of the cost per particle-step over the sweep.
    Scaling(ScalingArgs),
    /// Run a scenario's variants (`variant NAME { ... }`), each into its own run folder, skipping
    /// those already completed, then score each against the experiment and write a report
    Study(StudyArgs),
    /// Sweep the settings that break methods (CFL factor, sound speed, spacing, boundary
    /// model, viscosity) over short runs, class each run by how it ended (stable, warned,
    /// stopped by which health monitor), and map the classes.
    Stability(StabilityArgs),
}

/// A scenario file and what the command line changes in it.
#[derive(Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// The scenario file (`*.wave`).
    pub file: PathBuf,
    #[command(flatten)]
    pub changes: ScenarioChanges,
}

/// What the command line changes in a scenario.
#[derive(Args, Debug, Clone)]
pub struct ScenarioChanges {
    /// Override a declared parameter, with units: `--set dp=10mm`. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Apply one of the scenario's named variants (`variant A { ... }`) before any `--set`.
    #[arg(long, value_name = "NAME")]
    pub variant: Option<String>,
    /// Accept a scene whose end time takes more than 10^8 steps of its expected time step
    /// (refused otherwise: such a count is nearly always a unit slip).
    #[arg(long)]
    pub no_step_limit: bool,
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// The scenario file (`*.wave`); not with `--resume`.
    #[arg(required_unless_present = "resume", conflicts_with = "resume")]
    pub file: Option<PathBuf>,
    #[command(flatten)]
    pub changes: ScenarioChanges,
    /// Output folder (default `runs/<scenario file stem>/`).
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    pub out: Option<PathBuf>,
    /// Write into an existing, non-empty output folder (files of the same name are replaced).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// Worker threads for the particle loops (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Stop at this simulated time instead of the scenario's end time (e.g. `0.5s`).
    #[arg(long, value_name = "TIME")]
    pub until: Option<String>,
    /// Experimental data to draw next to the probes (a folder like `data/spheric-test1/`).
    /// Default: `data/spheric-test1/` when the scenario file name starts with `spheric_test1`.
    #[arg(long, value_name = "DIR")]
    pub experiment: Option<PathBuf>,
    /// Go on with the run in RUN_DIR from its checkpoint (`checkpoint.bin`): the result is the
    /// run that was never stopped, bit for bit, on any number of threads.
    #[arg(long, value_name = "RUN_DIR")]
    pub resume: Option<PathBuf>,
    /// Wall time between checkpoints (`30s`, `10min`), or `off`. One is also written when the
    /// run is stopped with Ctrl-C; a completed run removes its checkpoint.
    #[arg(long, value_name = "TIME", default_value = "10min")]
    pub checkpoint_every: String,
}

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// The scenario file (`*.wave`).
    #[arg(default_value = "scenarios/spheric_test1.wave")]
    pub file: PathBuf,
    #[command(flatten)]
    pub changes: ScenarioChanges,
    /// Steps to time, after the warm-up.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub steps: u64,
    /// Steps taken before the counters start (caches, thread pool, first-touch memory).
    #[arg(long, value_name = "N", default_value_t = 20)]
    pub warmup: u64,
    /// Worker threads for the particle loops (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Print the results as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Time the same steps five times (the solver alone; with the scene's probes; with its VTK
    /// output; with the health monitor; with all three) and print what each part costs.
    #[arg(long, conflicts_with = "json")]
    pub share: bool,
    /// With --share: rounds through the five runs; each keeps its fastest.
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub rounds: u32,
}

impl BenchArgs {
    /// The scenario part, as `check` and `run` take it.
    pub fn scenario(&self) -> ScenarioArgs {
        ScenarioArgs { file: self.file.clone(), changes: self.changes.clone() }
    }
}

#[derive(Args, Debug)]
pub struct ScalingArgs {
    /// The scenario file (`*.wave`).
    #[arg(default_value = "scenarios/spheric_test1.wave")]
    pub file: PathBuf,
    #[command(flatten)]
    pub changes: ScenarioChanges,
    /// The spacings to time, comma separated, with units (the default spans about 20 k to 1 M
    /// particles in SPHERIC Test 1).
    #[arg(long, value_name = "LIST", value_delimiter = ',', default_value = "20mm,16mm,12mm,10mm,8mm,6.5mm,5mm,4.6mm")]
    pub spacings: Vec<String>,
    /// The scenario parameter each spacing is given to (`--set NAME=SPACING`).
    #[arg(long, value_name = "NAME", default_value = "dp")]
    pub param: String,
    /// Steps to time at each spacing, after the warm-up.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub steps: u64,
    /// Steps taken at each spacing before the counters start.
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub warmup: u64,
    /// The thread count timed beside 1 thread (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Runs per spacing and thread count, the thread counts taking turns; the fastest is kept
    /// (on a shared machine the slower runs measure the neighbours, not the code).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub repeat: u64,
    /// Folder for scaling.json, scaling.md and scaling.png (created if need be).
    #[arg(long, value_name = "DIR", default_value = "docs/performance")]
    pub out: PathBuf,
}

#[derive(Args, Debug)]
pub struct StudyArgs {
    /// The scenario file (`*.wave`) whose variants make the study.
    pub file: PathBuf,
    /// Only these variants, comma separated (default: all, in the scenario's order).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub only: Vec<String>,
    /// Instead of the variants, run every combination of these parameter values, the last
    /// `--grid` varying fastest: `--grid boundary=repulsive,dynamic --grid dp=20mm,12mm`.
    /// Repeatable, one parameter each.
    #[arg(long, value_name = "NAME=V1,V2,...")]
    pub grid: Vec<String>,
    /// A named set of parameter values run at every grid point (or alone), for values that go
    /// together: `--case "modern: scheme=delta_sph boundary=mdbc wall_layers=4"`. Its runs are
    /// named `case=NAME,...`. Repeatable; the cases vary slowest.
    #[arg(long = "case", value_name = "\"NAME: A=V1 B=V2\"")]
    pub cases: Vec<String>,
    /// Scores of another code to set beside the runs in the speed–accuracy table and chart: a
    /// CSV `label,wall_s,peak,plateau,impulse_0_6,impulse_1_2,impulse_2_0,nrmse` (relative
    /// errors with arrivals aligned; `#` lines are comments).
    #[arg(long, value_name = "CSV")]
    pub reference: Option<PathBuf>,
    /// Variants run at the same time, each with cores / JOBS threads.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub jobs: u64,
    /// Override a declared parameter in every variant, after the variant's own values
    /// (`--set sound_factor=20`). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// The study's folder: one run folder per variant, `study.md`, `study.json` (default
    /// `runs/<scenario file stem>-study/`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Take over a completed run from this other study folder instead of running it again, when
    /// it is the same run (same scenario bytes, every parameter at the same value). Repeatable.
    #[arg(long, value_name = "DIR")]
    pub reuse: Vec<PathBuf>,
    /// Run again even the variants whose run completed.
    #[arg(long, conflicts_with = "no_run")]
    pub rerun: bool,
    /// Run nothing: score what the folder holds and write the report (a run not completed is
    /// listed as it stands).
    #[arg(long)]
    pub no_run: bool,
    /// The experiment's data folder (default: the scenario's `output.experiment`).
    #[arg(long, value_name = "DIR")]
    pub experiment: Option<PathBuf>,
    /// Also write the report here (e.g. `docs/validation/spheric-test1.md`), its figures beside
    /// it as `<name>.force.png` and `<name>.impulse.png`, for committing.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct StabilityArgs {
    /// The scenario file (`*.wave`) whose parameters are swept.
    pub file: PathBuf,
    /// Settings to sweep together, every combination: `--sweep "cfl=0.2,0.4 sound_factor=5,10"`.
    /// The last two make each map's rows and columns, the others one map per value.
    /// Repeatable, one grid each.
    #[arg(long, value_name = "\"A=V1,V2 B=...\"", required = true)]
    pub sweep: Vec<String>,
    /// Cut every run at this simulated time (`0.6s`); default: the scenario's end time.
    #[arg(long, value_name = "TIME")]
    pub until: Option<String>,
    /// Set a declared parameter in every run (`--set dp=20mm`). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// The sweep's folder (default `runs/<scenario file stem>-stability/`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Runs at the same time, each with cores / JOBS threads.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub jobs: u64,
    /// Run again even the runs that finished.
    #[arg(long)]
    pub rerun: bool,
    /// Also write the report here (e.g. `docs/validation/stability.md`), its maps beside it.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct ScoreArgs {
    /// The run folder (it holds `manifest.json` and `probes/`).
    pub run_dir: PathBuf,
    /// The force probe to score (default: the run's only force probe).
    #[arg(long, value_name = "NAME")]
    pub probe: Option<String>,
    /// Time added to the simulation before comparing: `auto` lines up the arrivals (the first
    /// time the filtered force passes 5 N), a number is seconds (`0`: as simulated).
    #[arg(long, value_name = "auto|SECONDS", default_value = "auto", allow_hyphen_values = true)]
    pub shift: String,
    /// The measured data (default: the folder the run compared with, as its manifest records).
    #[arg(long, value_name = "DIR")]
    pub experiment: Option<PathBuf>,
    /// Print the result as JSON, with the independent checker's keys.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct WavesArgs {
    /// The run folder of a scenario with a wave maker (`motion = wave { .. }`) and surface gauges.
    pub run_dir: PathBuf,
}

#[derive(Args, Debug)]
pub struct PlotArgs {
    /// The run folder (it holds `probes/`).
    pub run_dir: PathBuf,
    /// Experimental data to draw next to the probes (a folder like `data/spheric-test1/`).
    /// Default: `data/spheric-test1/` when the run folder holds a `spheric_test1*.wave` scenario.
    #[arg(long, value_name = "DIR")]
    pub experiment: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The reference: a run folder (its `probes/*.csv`) or a CSV file.
    pub reference: PathBuf,
    /// The run folder (or CSV file) compared with it.
    pub candidate: PathBuf,
    /// Relative tolerance of every column.
    #[arg(long, value_name = "REL", default_value_t = 0.0)]
    pub rtol: f64,
    /// Absolute tolerance of every column, in its own unit.
    #[arg(long, value_name = "ABS", default_value_t = 0.0)]
    pub atol: f64,
    /// One column's tolerances, relative then absolute: `--tolerance fx=1e-6,1e-3`. Repeatable.
    #[arg(long = "tolerance", value_name = "NAME=REL,ABS")]
    pub tolerance: Vec<String>,
}
