//! The checked, typed scene: what the solver consumes. Every quantity is in SI units; every
//! reference between entities is an index, never a name looked up later.

use crate::math::{Aabb, Real, Solid, Vec3};

pub use super::damping::DampingZone;
pub use super::motion::{table_top_speed, BodyMotion, BodyPose, MotionPath, Turn};
pub use super::space::{Dimension, SymmetryPlane};

/// Index of a solid body (tank, obstacle or gate) in [`Scene::bodies`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BodyId(pub usize);

/// A whole checked scenario.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scenario's name (its file stem unless a `scenario` title is given).
    pub name: String,
    /// Every declared parameter with the value in force (after `--set` / variant overrides).
    pub params: Vec<ResolvedParam>,
    /// 3, or 2 for a scene in the x-z plane (`dimension 2`).
    pub dimension: Dimension,
    pub fluid: Fluid,
    pub tank: Tank,
    /// Solids in order: the tank is body 0, then obstacles, then gates, as declared.
    pub bodies: Vec<Body>,
    pub water: Vec<WaterVolume>,
    /// Faces of the tank that are symmetry planes instead of walls (none unless declared).
    pub symmetry: Vec<SymmetryPlane>,
    /// Damping zones (`damping NAME { .. }`): where the fluid's velocity is relaxed to rest.
    pub damping: Vec<DampingZone>,
    pub boundary: PluginChoice,
    pub solver: SolverSettings,
    pub probes: Vec<Probe>,
    pub output: OutputSettings,
    /// Named parameter sets (`variant A { ... }`) for studies; not applied unless chosen.
    pub variants: Vec<Variant>,
}

/// A parameter and the value in force, with where that value came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedParam {
    pub name: String,
    pub value: ParamValue,
    pub source: ParamSource,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// A number in SI units with its dimension.
    Quantity(crate::units::Quantity),
    /// A bare word, e.g. a plugin name.
    Word(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamSource {
    Scenario,
    Variant,
    CommandLine,
}

#[derive(Debug, Clone)]
pub struct Variant {
    pub name: String,
    /// (parameter name, value) pairs, already checked against the declared parameters.
    pub assignments: Vec<(String, ParamValue)>,
}

#[derive(Debug, Clone)]
pub struct Fluid {
    pub name: String,
    /// Reference density ρ0 [kg/m^3].
    pub density: Real,
    /// Dynamic viscosity μ [Pa s].
    pub viscosity: Real,
    /// Numerical sound speed c_s [m/s], resolved.
    pub sound_speed: Real,
    /// How `sound_speed` was set, for the record.
    pub sound_speed_rule: SoundSpeedRule,
    /// Expected maximum flow speed [m/s]: given, or sqrt(2 g H) of the tallest water column.
    pub max_speed: Real,
    pub eos: PluginChoice,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SoundSpeedRule {
    Given,
    /// `factor x max_speed`, as the seed's 10x.
    FactorOfMaxSpeed(Real),
}

/// A plugin picked by name, with the settings the scenario gave it (`plugin NAME { ... }`).
#[derive(Debug, Clone, PartialEq)]
pub struct PluginChoice {
    pub name: String,
    pub settings: Vec<PluginSetting>,
}

/// One plugin setting; numbers are in SI units. The plugin validates its own settings.
#[derive(Debug, Clone, PartialEq)]
pub struct PluginSetting {
    pub key: String,
    pub value: PluginValue,
}

#[derive(Debug, Clone, PartialEq)]
pub enum PluginValue {
    Number(Real),
    Word(String),
}

impl PluginChoice {
    /// The numeric setting `key`, if given.
    pub fn number(&self, key: &str) -> Option<Real> {
        self.settings.iter().find(|s| s.key == key).and_then(|s| match s.value {
            PluginValue::Number(v) => Some(v),
            PluginValue::Word(_) => None,
        })
    }
}

#[derive(Debug, Clone)]
pub struct Tank {
    pub body: BodyId,
    pub shape: Aabb,
    pub open_top: bool,
    /// The fluid leaving through one x face comes back through the other (`periodic = x`): no
    /// walls on the x faces, the walls along x run on past them, and the fluid near one face sees
    /// the fluid near the other.
    pub periodic_x: bool,
}

/// A rigid solid that carries boundary particles and may be the target of a force probe.
#[derive(Debug, Clone)]
pub struct Body {
    pub name: String,
    pub kind: BodyKind,
    /// An obstacle's prescribed motion (`motion = sine { .. }`); `None` for a body at rest. A
    /// gate's lift is its own (`Gate::motion`).
    pub motion: Option<BodyMotion>,
    /// α of the artificial viscosity in the pairs of fluid and this body's wall particles
    /// (`wall_artificial_viscosity` in its block); `None`: the solver's
    /// (`Solver::wall_artificial_viscosity`). Friction where a structure meets the flow, without
    /// the same friction on every wall.
    pub wall_artificial_viscosity: Option<Real>,
}

impl Body {
    /// A body whose wall pairs take the solver's α.
    pub fn new(name: impl Into<String>, kind: BodyKind, motion: Option<BodyMotion>) -> Self {
        Body { name: name.into(), kind, motion, wall_artificial_viscosity: None }
    }
}

#[derive(Debug, Clone)]
pub enum BodyKind {
    /// The tank: fluid inside, boundary layers outside its faces.
    Tank,
    /// An obstacle such as the column (a box) or a pile (a cylinder): fluid outside, boundary
    /// layers inside its surface.
    Obstacle {
        shape: Solid,
    },
    Gate(Gate),
}

/// A gate: a plate normal to x (or y), spanning the tank across, from the floor up to `top`.
#[derive(Debug, Clone)]
pub struct Gate {
    /// 0 for a plate normal to x, 1 for y.
    pub axis: usize,
    /// Position of the plate along `axis` [m].
    pub position: Real,
    /// Height of the plate's top edge [m].
    pub top: Real,
    /// +1 when the layers lie on the side of larger coordinate (the water is on the smaller side).
    pub layer_side: Real,
    pub motion: GateMotion,
}

#[derive(Debug, Clone, PartialEq)]
pub enum GateMotion {
    /// Gone at t = 0: the gate has no particles at all.
    Instant,
    /// Lifted vertically at a constant speed [m/s] from `start` [s]. An opening time T maps to
    /// speed = H / T, H the height of the water the gate holds back.
    Lift { speed: Real, start: Real },
    /// Lift height [m] against time [s], linear in between, constant after the last row.
    Table(Vec<(Real, Real)>),
}

impl GateMotion {
    /// The fastest the plate moves [m/s]: its lift speed, or the steepest row of its table.
    pub fn top_speed(&self) -> Real {
        match self {
            GateMotion::Instant => 0.0,
            GateMotion::Lift { speed, .. } => *speed,
            GateMotion::Table(rows) => table_top_speed(rows),
        }
    }
}

/// A volume filled with fluid particles at t = 0.
#[derive(Debug, Clone)]
pub struct WaterVolume {
    pub name: String,
    /// The region, already clipped to the tank. A bed is the floor layer of its depth.
    pub region: Aabb,
    pub is_bed: bool,
}

#[derive(Debug, Clone)]
pub struct SolverSettings {
    /// Initial particle spacing Δp [m].
    pub spacing: Real,
    /// Smoothing length h [m] (kernel radius 2h).
    pub smoothing_length: Real,
    /// The smoothing kernel (`kernel = cubic_spline | wendland`; the seed's cubic spline unless
    /// written).
    pub kernel: KernelChoice,
    /// Density diffusion in the continuity equation (`density_diffusion`, `delta`; none in the
    /// seed's scheme).
    pub diffusion: DensityDiffusion,
    /// α of Monaghan's artificial viscosity in the momentum equation, δ-SPH's dissipation of
    /// the velocity beside the density diffusion (`artificial_viscosity`; 0, none, unless written).
    pub artificial_viscosity: Real,
    /// α of the same term in the pairs of fluid and wall particles (`wall_artificial_viscosity`;
    /// the fluid's α unless written): a wall friction, which slows the water's foot on the bed
    /// and makes a dam-break front lean forward instead of meeting a column as a vertical face
    /// (docs/validation/impact-peak.md).
    pub wall_artificial_viscosity: Real,
    /// The time integrator (`integrator`; the seed's predictor–corrector unless written).
    pub integrator: Integrator,
    /// The form of the laminar viscous term (`viscous_term`; the seed's eq. (6) unless written).
    pub viscous_term: ViscousTerm,
    /// Courant factor of the time step.
    pub cfl: Real,
    pub end_time: Real,
    pub gravity: Vec3,
    /// Boundary model plugin.
    pub boundary: PluginChoice,
    /// What the health monitor watches for (`solver { health { ... } }`).
    pub health: HealthLimits,
}

/// Which smoothing kernel a scene uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KernelChoice {
    /// Monaghan & Lattanzio (1985), the seed's.
    #[default]
    CubicSpline,
    /// Wendland C2.
    WendlandC2,
}

impl KernelChoice {
    /// The word a scenario writes for it.
    pub fn word(self) -> &'static str {
        match self {
            KernelChoice::CubicSpline => "cubic_spline",
            KernelChoice::WendlandC2 => "wendland",
        }
    }

    /// h / Δp where a scenario does not write `smoothing`: the seed's 1.3 for the cubic spline;
    /// 2 for Wendland C2, about DualSPHysics's h = 1.2 √3 Δp, since at 1.3 Δp its fewer
    /// neighbours leave a still tank never settling (|v|rms 1.4 -> 19 mm/s over 1 s, measured).
    pub fn usual_smoothing(self) -> Real {
        match self {
            KernelChoice::CubicSpline => 1.3,
            KernelChoice::WendlandC2 => 2.0,
        }
    }
}

/// Density diffusion (δ-SPH): a term δ h c0 ∇²ρ added to the continuity equation, which damps
/// the density (and so pressure) noise of weakly compressible SPH.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum DensityDiffusion {
    /// The seed's continuity equation, eq. (3), alone.
    #[default]
    None,
    /// Molteni & Colagrossi (2009): diffusion towards a uniform density. In water at rest it
    /// fights the hydrostatic density gradient.
    Molteni { delta: Real },
    /// Fourtakas et al. (2019): the same, less the hydrostatic part of each pair's density
    /// difference, so water at rest is left at rest.
    Fourtakas { delta: Real },
}

impl DensityDiffusion {
    /// The coefficient δ of the diffusion commonly used (Antuono et al. 2010; DualSPHysics's default).
    pub const USUAL_DELTA: Real = 0.1;

    /// The word a scenario writes for it.
    pub fn word(self) -> &'static str {
        match self {
            DensityDiffusion::None => "none",
            DensityDiffusion::Molteni { .. } => "molteni",
            DensityDiffusion::Fourtakas { .. } => "fourtakas",
        }
    }

    /// δ, or `None` without diffusion.
    pub fn delta(self) -> Option<Real> {
        match self {
            DensityDiffusion::None => None,
            DensityDiffusion::Molteni { delta } | DensityDiffusion::Fourtakas { delta } => Some(delta),
        }
    }
}

/// How a step advances the state; both take one evaluation of the rates per step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// The seed's eqs. (11) and (12): an Euler predictor over the whole step, then the rates at
    /// the predicted state from the start of the step.
    #[default]
    PredictorCorrector,
    /// Kick–drift–kick (velocity Verlet): half a kick with the last rates, a drift with the half-step
    /// velocity, the rates at the new positions, the second half kick. Symplectic for forces of
    /// position alone.
    Symplectic,
}

impl Integrator {
    /// The word a scenario writes for it.
    pub fn word(self) -> &'static str {
        match self {
            Integrator::PredictorCorrector => "predictor_corrector",
            Integrator::Symplectic => "symplectic",
        }
    }
}

/// The SPH form of the laminar viscous term μ∇²v.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ViscousTerm {
    /// The seed's eq. (6) (Cleary 1998): Π_ab ∝ ξ (v_ab·r_ab), a force along r_ab, with
    /// ξ = d + 2. On a lattice its sums fall short of the continuum integral behind ξ: plane
    /// Poiseuille flow measures ν_eff/ν = 0.886 with the cubic spline at h = 1.3 Δp and 0.949
    /// with Wendland C2 at h = 2 Δp (`tests/poiseuille.rs`).
    #[default]
    Cleary,
    /// Morris et al. (1997): (μ_a + μ_b)/(ρ_a ρ_b) (r_ab·∇W)/(r² + η²) v_ab, a force along
    /// v_ab (the laminar term of DualSPHysics, as Lo & Shao 2002 write it). Its lattice sum
    /// is within 1 % of the continuum one for both kernels at their usual h.
    Morris,
}

impl ViscousTerm {
    /// The word a scenario writes for it.
    pub fn word(self) -> &'static str {
        match self {
            ViscousTerm::Cleary => "cleary",
            ViscousTerm::Morris => "morris",
        }
    }
}

/// Where the health monitor warns and where it stops a run. Shares are fractions (0.01 = 1 %).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HealthLimits {
    /// Off only when the scenario says `enabled = false`.
    pub enabled: bool,
    /// Write every step's figures to `health.csv` (`log = true`).
    pub log: bool,
    /// Largest |ρ/ρ0 − 1| of a fluid particle before a warning: the seed's weak
    /// compressibility assumption (1 %).
    pub density_warning: Real,
    /// |ρ/ρ0 − 1| a particle may not pass ...
    pub density_limit: Real,
    /// ... in more than this share of the fluid, else the run stops (one particle past it is
    /// a splash or a tensile clump, warned of).
    pub density_share: Real,
    /// The run stops when the time step falls below this share of the first one.
    pub dt_collapse: Real,
    /// Mechanical energy gained beyond the work of moving bodies, as a share of the fluid's
    /// potential energy above the tank floor at t = 0: a warning, then a stop. A stable run only
    /// loses energy (viscosity dissipates it).
    pub energy_warning: Real,
    pub energy_limit: Real,
    /// Share of the fluid particles behind a wall surface (through a wall) before the run stops;
    /// the first one is warned of.
    pub crossing_limit: Real,
    /// Share of the fluid particles outside the domain before the run stops; the first one is
    /// warned of.
    pub leaving_limit: Real,
}

impl Default for HealthLimits {
    fn default() -> Self {
        HealthLimits {
            enabled: true,
            log: false,
            density_warning: 0.01,
            // An impact compresses water by about v/c (the water-hammer relation): 10 % where the
            // sound speed is the seed's 10 x the largest speed. SPHERIC Test 1 at 30 mm reaches
            // 12-13 % in single particles with either boundary; far past that the sound speed is
            // too low for the flow.
            density_limit: 0.25,
            density_share: 0.001,
            dt_collapse: 0.05,
            // The repulsive wall's force field holds energy the budget does not count: at 30 mm
            // the fluid gains up to 8 % from it in the first 50 ms.
            energy_warning: 0.10,
            energy_limit: 0.50,
            crossing_limit: 0.001,
            leaving_limit: 0.01,
        }
    }
}

/// How the chosen boundary model wants its particles laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayout {
    /// Layers of boundary particles behind every wall surface.
    pub layers: usize,
    /// Depth of the first layer behind the wall surface, in units of Δp (0.5: the fluid lattice
    /// continued through the wall, so the wall lies midway between fluid and boundary).
    pub first_layer_depth: Real,
    /// Whether the boundary particles join the continuity and pressure sums, so the solver keeps
    /// density and pressure arrays for them (evolved by continuity, or set from ghost nodes).
    pub joins_sums: bool,
}

#[derive(Debug, Clone)]
pub struct Probe {
    pub name: String,
    pub kind: ProbeKind,
    /// Sampling interval [s].
    pub every: Real,
    pub filter: Option<Filter>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ProbeKind {
    /// Net force that the fluid exerts on a body, or the sum over several (a structure of
    /// several parts: piles, a deck and its legs).
    Force {
        bodies: Vec<BodyId>,
    },
    Velocity {
        at: Vec3,
    },
    Pressure {
        at: Vec3,
        /// The face of a solid the point lies on (`on = deck  face = bottom`), if it was
        /// placed on one: the point is then the face's, and the probe reads the pressure the
        /// fluid puts on it.
        on: Option<FaceOf>,
    },
    /// The x of the surge front, the foremost fluid with a neighbour (`probes::FrontGauge`).
    Front,
    /// Free-surface height at (x, y).
    SurfaceHeight {
        x: Real,
        y: Real,
    },
}

/// One face of a box solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceOf {
    pub body: BodyId,
    pub face: Face,
}

/// A box's face, by its outward normal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    XMin,
    XMax,
    YMin,
    YMax,
    ZMin,
    ZMax,
}

impl Face {
    pub const ALL: [Face; 6] = [Face::XMin, Face::XMax, Face::YMin, Face::YMax, Face::ZMin, Face::ZMax];

    pub fn word(self) -> &'static str {
        match self {
            Face::XMin => "x_min",
            Face::XMax => "x_max",
            Face::YMin => "y_min",
            Face::YMax => "y_max",
            Face::ZMin => "z_min",
            Face::ZMax => "z_max",
        }
    }

    /// The axis across the face (0, 1, 2) and whether it is the box's upper face on it.
    pub fn axis(self) -> (usize, bool) {
        match self {
            Face::XMin => (0, false),
            Face::XMax => (0, true),
            Face::YMin => (1, false),
            Face::YMax => (1, true),
            Face::ZMin => (2, false),
            Face::ZMax => (2, true),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Filter {
    /// Triangular-weighted, double-sided moving average of total width [s] (the seed's 13 ms).
    Triangular { width: Real },
}

#[derive(Debug, Clone, Default)]
pub struct OutputSettings {
    pub vtk: Option<VtkOutput>,
    /// Write each probe's time series as CSV (on unless `csv = false`).
    pub probe_csv: bool,
    /// Folder of measured data to plot the probes against, as written in the scenario
    /// (relative to the scenario file's folder).
    pub experiment: Option<String>,
}

#[derive(Debug, Clone)]
pub struct VtkOutput {
    /// Interval between frames [s].
    pub every: Real,
    pub fields: Vec<Field>,
}

/// Per-particle fields that output may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Field {
    Velocity,
    Pressure,
    Density,
    Kind,
    Body,
    Acceleration,
    Normal,
}

impl Field {
    pub const ALL: [(Field, &'static str); 7] = [
        (Field::Velocity, "velocity"),
        (Field::Pressure, "pressure"),
        (Field::Density, "density"),
        (Field::Kind, "kind"),
        (Field::Body, "body"),
        (Field::Acceleration, "acceleration"),
        (Field::Normal, "normal"),
    ];
}

impl Scene {
    /// The body called `name`.
    pub fn body_by_name(&self, name: &str) -> Option<BodyId> {
        self.bodies.iter().position(|b| b.name == name).map(BodyId)
    }

    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0]
    }

    /// Whether anything reads the fluid's pressure after a step (a pressure probe, or VTK's
    /// `pressure` field); if not, the solver keeps only P/ρ², the factor its sums need.
    pub fn reads_fluid_pressure(&self) -> bool {
        let probe = self.probes.iter().any(|p| matches!(p.kind, ProbeKind::Pressure { .. }));
        probe || self.output.vtk.as_ref().is_some_and(|v| v.fields.contains(&Field::Pressure))
    }

    /// Whether a gate moves (one that is not gone at t = 0): its particles then need their rest
    /// heights and room above the tank to be lifted into.
    pub fn gates_move(&self) -> bool {
        self.gates().any(|(_, g)| g.motion != GateMotion::Instant)
    }

    /// Whether an obstacle moves: its particles then need their rest positions.
    pub fn obstacles_move(&self) -> bool {
        self.bodies.iter().any(|b| b.motion.is_some())
    }

    /// Whether a body turns about a hinge: its particles then need their rest normals (and
    /// ghost offsets) and a velocity each, which differs along the body.
    pub fn bodies_turn(&self) -> bool {
        self.bodies.iter().any(|b| b.motion.as_ref().is_some_and(BodyMotion::turns))
    }

    /// Whether any body's particles move during the run.
    pub fn walls_move(&self) -> bool {
        self.gates_move() || self.obstacles_move()
    }

    /// The obstacles, with their ids.
    pub fn obstacles(&self) -> impl Iterator<Item = (BodyId, &Solid)> {
        self.bodies.iter().enumerate().filter_map(|(i, b)| match &b.kind {
            BodyKind::Obstacle { shape } => Some((BodyId(i), shape)),
            _ => None,
        })
    }

    /// The gates, with their ids.
    pub fn gates(&self) -> impl Iterator<Item = (BodyId, &Gate)> {
        self.bodies.iter().enumerate().filter_map(|(i, b)| match &b.kind {
            BodyKind::Gate(g) => Some((BodyId(i), g)),
            _ => None,
        })
    }
}

impl Gate {
    /// The solid slab the gate occupies at t = 0 when it carries `layout` (none when instant).
    pub fn solid(&self, tank: &Aabb, spacing: Real, layout: &BoundaryLayout) -> Option<Aabb> {
        if self.motion == GateMotion::Instant {
            return None;
        }
        let thickness = spacing * (layout.first_layer_depth + layout.layers as Real - 0.5);
        let mut min = tank.min;
        let mut max = tank.max;
        max.z = self.top;
        let (a, b) = (self.position, self.position + self.layer_side * thickness);
        min[self.axis] = a.min(b);
        max[self.axis] = a.max(b);
        Some(Aabb { min, max })
    }
}
