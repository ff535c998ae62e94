//! Probes read what the fluid does: Shepard interpolation on a still lattice gives back the
//! uniform velocity and the hydrostatic pressure, the surface gauge finds the lattice top, force
//! rows are the solver's body forces, sampling keeps its interval, derived files hold the filter.

use std::path::{Path, PathBuf};

use sphwave::kernel::{CubicSpline, Kernel};
use sphwave::math::{narrow, Aabb, Real, Stored, StoredVec3, Vec3};
use sphwave::neighbors::{permute, CellGrid};
use sphwave::probes::{stretch_at, ProbeSet, SurfaceGauge};
use sphwave::scene::*;
use sphwave::signal::{filter, impulse};
use sphwave::solver::StepView;

const DP: Real = 0.01;
/// Water depth: the lattice fills 0 < z < H.
const H: Real = 0.2;
const RHO: Real = 1000.0;
const G: Real = 9.81;
const U: Vec3 = Vec3::new(1.0, 2.0, 3.0);

fn plugin(name: &str) -> PluginChoice {
    PluginChoice { name: name.into(), settings: vec![] }
}

fn probe(name: &str, kind: ProbeKind, every: Real, filter: Option<Filter>) -> Probe {
    Probe { name: name.into(), kind, every, filter }
}

/// A 0.3 × 0.2 × 0.3 m tank with a column (body 1) and the given probes.
fn scene(probes: Vec<Probe>, csv: bool) -> Scene {
    let tank = Aabb::new(Vec3::zeros(), Vec3::new(0.3, 0.2, 0.3));
    let column = Aabb::new(Vec3::new(0.2, 0.08, 0.0), Vec3::new(0.24, 0.12, 0.3));
    Scene {
        name: "probe test".into(),
        params: vec![],
        dimension: Dimension::Three,
        fluid: Fluid {
            name: "water".into(),
            density: RHO,
            viscosity: 1e-3,
            sound_speed: 20.0,
            sound_speed_rule: SoundSpeedRule::Given,
            max_speed: 2.0,
            eos: plugin("tait"),
        },
        tank: Tank { body: BodyId(0), shape: tank, open_top: true, periodic_x: false },
        bodies: vec![
            Body::new("tank", BodyKind::Tank, None),
            Body::new("column", BodyKind::Obstacle { shape: sphwave::math::Solid::Box(column) }, None),
        ],
        water: vec![],
        symmetry: vec![],
        damping: vec![],
        boundary: plugin("repulsive"),
        solver: SolverSettings {
            spacing: DP,
            smoothing_length: 1.3 * DP,
            kernel: Default::default(),
            diffusion: Default::default(),
            artificial_viscosity: 0.0,
            wall_artificial_viscosity: 0.0,
            integrator: Default::default(),
            viscous_term: Default::default(),
            cfl: 0.3,
            end_time: 1.0,
            gravity: Vec3::new(0.0, 0.0, -G),
            boundary: plugin("repulsive"),
            health: HealthLimits::default(),
        },
        probes,
        output: OutputSettings { vtk: None, probe_csv: csv, experiment: None },
        variants: vec![],
    }
}

/// Still water on the lattice (i + ½) Δp filling the tank up to H, moving uniformly at U, with
/// hydrostatic pressure, sorted by a real cell grid.
struct Lattice {
    positions: Vec<StoredVec3>,
    velocities: Vec<StoredVec3>,
    densities: Vec<Stored>,
    pressures: Vec<Stored>,
    kernel: Kernel,
    grid: CellGrid,
    forces: Vec<Vec3>,
}

impl Lattice {
    fn new() -> Self {
        let n = |len: Real| (len / DP).round() as usize;
        let mut positions = Vec::new();
        for k in 0..n(H) {
            for j in 0..n(0.2) {
                for i in 0..n(0.3) {
                    positions.push(narrow(&(Vec3::new(i as Real + 0.5, j as Real + 0.5, k as Real + 0.5) * DP)));
                }
            }
        }
        let kernel = Kernel::CubicSpline(CubicSpline::new(1.3 * DP, 3));
        let mut grid = CellGrid::new(&Aabb::new(Vec3::zeros(), Vec3::new(0.3, 0.2, 0.3)), kernel.radius());
        let order = grid.sort(&positions).to_vec();
        permute(&mut positions, &order);
        let pressures = positions.iter().map(|p| (RHO * G * (H - p.z as Real)) as Stored).collect();
        let count = positions.len();
        Lattice {
            positions,
            velocities: vec![narrow(&U); count],
            densities: vec![RHO as Stored; count],
            pressures,
            kernel,
            grid,
            forces: vec![Vec3::zeros(); 2],
        }
    }

    /// One more particle (a droplet) at `at`, at rest, the grid sorted again.
    fn add(&mut self, at: Vec3) {
        self.positions.push(narrow(&at));
        self.velocities.push(narrow(&Vec3::zeros()));
        self.densities.push(RHO as Stored);
        self.pressures.push(0.0);
        let order = self.grid.sort(&self.positions).to_vec();
        permute(&mut self.positions, &order);
        permute(&mut self.velocities, &order);
        permute(&mut self.densities, &order);
        permute(&mut self.pressures, &order);
    }

    fn view(&self, time: Real, step: u64, dt: Real) -> StepView<'_> {
        StepView {
            time,
            step,
            dt,
            positions: &self.positions,
            velocities: &self.velocities,
            densities: &self.densities,
            pressures: &self.pressures,
            particle_mass: RHO * DP * DP * DP,
            kernel: &self.kernel,
            grid: &self.grid,
            body_forces: &self.forces,
            boundary_positions: &[],
        }
    }
}

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphwave-probes-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The rows of a CSV: header, then numbers.
fn read_csv(path: &Path) -> (String, Vec<Vec<Real>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

fn point_probes() -> Vec<Probe> {
    vec![
        probe("u_inside", ProbeKind::Velocity { at: Vec3::new(0.1537, 0.1021, 0.0874) }, 1e-3, None),
        probe("p_inside", ProbeKind::Pressure { at: Vec3::new(0.1537, 0.1021, 0.0874), on: None }, 1e-3, None),
        probe("u_dry", ProbeKind::Velocity { at: Vec3::new(0.15, 0.1, 0.28) }, 1e-3, None),
        probe("level", ProbeKind::SurfaceHeight { x: 0.1512, y: 0.0987 }, 1e-3, None),
        probe("level_dry", ProbeKind::SurfaceHeight { x: 0.5, y: 0.1 }, 1e-3, None),
    ]
}

#[test]
fn shepard_interpolation_returns_a_uniform_velocity_exactly() {
    let lattice = Lattice::new();
    let mut set = ProbeSet::new(&scene(point_probes(), false), Path::new("/nonexistent")).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    let row = set.samples("u_inside").unwrap().rows().next().unwrap().to_vec();
    for (got, want) in row[1..4].iter().zip(U.iter()) {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    assert!((row[4] - 1.0).abs() < 0.05, "a full kernel sums to about 1, got {}", row[4]);
}

#[test]
fn shepard_interpolation_returns_the_hydrostatic_pressure() {
    let lattice = Lattice::new();
    let mut set = ProbeSet::new(&scene(point_probes(), false), Path::new("/nonexistent")).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    let p = set.samples("p_inside").unwrap().rows().next().unwrap()[1];
    let want = RHO * G * (H - 0.0874);
    // A linear field is reproduced up to the lattice's asymmetry about an off-lattice point.
    // Measured: 7e-5 relative; the bound leaves room, the 0.5 % asked of a probe is far wider.
    assert!((p - want).abs() < 1e-3 * want, "p = {p}, hydrostatic {want}");
}

#[test]
fn a_dry_point_reads_zero_with_a_zero_kernel_sum() {
    let lattice = Lattice::new();
    let mut set = ProbeSet::new(&scene(point_probes(), false), Path::new("/nonexistent")).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    assert_eq!(set.samples("u_dry").unwrap().rows().next().unwrap(), &[0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(set.samples("level_dry").unwrap().rows().next().unwrap(), &[0.0, 0.0]);
}

/// The gauge's level for `scene` on `lattice`.
fn level(scene: &Scene, lattice: &Lattice, at: (Real, Real)) -> Real {
    SurfaceGauge::in_scene(scene, at.0, at.1).height(&lattice.view(0.0, 0, 1e-4))
}

#[test]
fn the_surface_gauge_finds_the_top_of_the_lattice() {
    let lattice = Lattice::new();
    let mut set = ProbeSet::new(&scene(point_probes(), false), Path::new("/nonexistent")).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    let height = set.samples("level").unwrap().rows().next().unwrap()[1];
    // The water's top is H (top row centres at H − Δp/2): the fluid fraction falls through one
    // half within a quarter of a spacing of it.
    assert!((height - H).abs() < 0.25 * DP, "height {height}, water top {H}");
    // The particles' top, the gauge before issue 18, is exactly H.
    let highest =
        SurfaceGauge::in_scene(&scene(vec![], false), 0.1512, 0.0987).highest_particle(&lattice.view(0.0, 0, 1e-4));
    let tolerance = if std::mem::size_of::<Stored>() == 4 { 1e-7 } else { 1e-12 };
    assert!((highest - H).abs() < tolerance, "highest particle {highest}");
    println!("lattice top {H} m: interpolated level {height:.5} m ({:+.3} dp)", (height - H) / DP);
}

/// Issue 18: a droplet over the water is not the water level.
#[test]
fn a_droplet_above_the_water_is_not_read_as_the_level() {
    let mut lattice = Lattice::new();
    let scene = scene(vec![], false);
    let at = (0.1512, 0.0987);
    let still = level(&scene, &lattice, at);
    lattice.add(Vec3::new(at.0, at.1, H + 5.0 * DP));
    let with_droplet = level(&scene, &lattice, at);
    assert!((with_droplet - still).abs() < 1e-9, "level {still} without, {with_droplet} with a droplet");
    let highest = SurfaceGauge::in_scene(&scene, at.0, at.1).highest_particle(&lattice.view(0.0, 0, 1e-4));
    assert!(highest > H + 5.0 * DP, "the droplet is there: highest particle {highest}");
}

/// Issue 18: over a submerged solid the gauge measures from the solid's top, under a deck up
/// to its underside; where a solid rises out of the water the gauge is dry and reads its top.
#[test]
fn solids_under_and_over_the_gauge_bound_what_it_measures() {
    let lattice = Lattice::new();
    let at = (0.05, 0.05);
    let with = |solids: &[(Real, Real)]| {
        let mut s = scene(vec![], false);
        s.water.push(WaterVolume {
            name: "water".into(),
            region: Aabb::new(Vec3::zeros(), Vec3::new(0.3, 0.2, H)),
            is_bed: false,
        });
        for (k, &(bottom, top)) in solids.iter().enumerate() {
            let shape = Aabb::new(Vec3::new(0.02, 0.02, bottom), Vec3::new(0.08, 0.08, top));
            s.bodies.push(Body::new(
                format!("solid{k}"),
                BodyKind::Obstacle { shape: sphwave::math::Solid::Box(shape) },
                None,
            ));
        }
        s
    };
    let open = level(&with(&[]), &lattice, at);
    // A submerged step from the floor to 0.1 m: the same surface, measured from the step.
    let step = with(&[(0.0, 0.1)]);
    assert_eq!(stretch_at(&step, at.0, at.1), Some((0.1, 0.3)));
    assert!((level(&step, &lattice, at) - open).abs() < 1e-9);
    // A deck from 0.25 to 0.3 m above the water: the stretch below it, the same surface.
    let deck = with(&[(0.25, 0.3)]);
    assert_eq!(stretch_at(&deck, at.0, at.1), Some((0.0, 0.25)));
    assert!((level(&deck, &lattice, at) - open).abs() < 1e-9);
    // A deck whose underside is in the water: the stretch on top of it, which is dry.
    let low_deck = with(&[(0.1, 0.25)]);
    assert_eq!(stretch_at(&low_deck, at.0, at.1), Some((0.25, 0.3)));
    assert_eq!(level(&low_deck, &lattice, at), 0.25);
    // A solid through the whole line: no stretch (the frontend refuses such a gauge).
    assert_eq!(stretch_at(&with(&[(0.0, 0.3)]), at.0, at.1), None);
}

#[test]
fn csv_headers_are_exactly_what_the_checkers_read() {
    let lattice = Lattice::new();
    let dir = temp_dir("headers");
    let mut probes = point_probes();
    probes.push(probe("column_force", ProbeKind::Force { bodies: vec![BodyId(1)] }, 1e-4, None));
    let mut set = ProbeSet::new(&scene(probes, true), &dir).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    set.finish().unwrap();
    for (name, header) in [
        ("column_force", "t,fx,fy,fz"),
        ("column_force.impulse", "t,impulse"),
        ("u_inside", "t,u,v,w,kernel_sum"),
        ("p_inside", "t,p,kernel_sum"),
        ("level", "t,height"),
    ] {
        assert_eq!(read_csv(&dir.join("probes").join(format!("{name}.csv"))).0, header);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A force that changes every step, so each row can be matched to its step.
fn force_at(t: Real) -> Vec3 {
    Vec3::new(100.0 * (40.0 * t).sin(), -20.0 * t, 5.0 + (t * 300.0).cos())
}

#[test]
fn force_rows_are_the_body_forces_at_each_sample() {
    let mut lattice = Lattice::new();
    let dir = temp_dir("force");
    let probes = vec![probe("column_force", ProbeKind::Force { bodies: vec![BodyId(1)] }, 1e-4, None)];
    let mut set = ProbeSet::new(&scene(probes, true), &dir).unwrap();
    let dt = 0.7e-4;
    let mut expected = Vec::new();
    for step in 0..200u64 {
        let t = step as Real * dt;
        lattice.forces = vec![Vec3::new(9.0, 9.0, 9.0), force_at(t)];
        let before = set.samples("column_force").unwrap().len();
        set.sample(&lattice.view(t, step, dt)).unwrap();
        if set.samples("column_force").unwrap().len() > before {
            expected.push(vec![t, force_at(t).x, force_at(t).y, force_at(t).z]);
        }
    }
    set.flush().unwrap();
    let (_, rows) = read_csv(&dir.join("probes/column_force.csv"));
    assert_eq!(rows, expected, "the file holds exactly the rows sampled, bit for bit");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Issue 18: `body = [a, b]` records the sum of the bodies' forces, which is the sum of their
/// own probes' rows.
#[test]
fn a_force_probe_over_several_bodies_is_the_sum_of_their_probes() {
    let mut lattice = Lattice::new();
    let dir = temp_dir("force-sum");
    let probes = vec![
        probe("tank_force", ProbeKind::Force { bodies: vec![BodyId(0)] }, 1e-4, None),
        probe("column_force", ProbeKind::Force { bodies: vec![BodyId(1)] }, 1e-4, None),
        probe("both", ProbeKind::Force { bodies: vec![BodyId(0), BodyId(1)] }, 1e-4, None),
    ];
    let mut set = ProbeSet::new(&scene(probes, true), &dir).unwrap();
    let dt = 0.7e-4;
    for step in 0..100u64 {
        let t = step as Real * dt;
        lattice.forces = vec![Vec3::new(0.3 * t.sin(), -2.0, 7.0 + t), force_at(t)];
        set.sample(&lattice.view(t, step, dt)).unwrap();
    }
    set.flush().unwrap();
    let read = |name: &str| read_csv(&dir.join(format!("probes/{name}.csv"))).1;
    let (tank, column, both) = (read("tank_force"), read("column_force"), read("both"));
    assert_eq!(both.len(), tank.len());
    assert!(both.len() > 50);
    for ((b, a), c) in both.iter().zip(&tank).zip(&column) {
        let sum: Vec<Real> = (1..4).map(|k| a[k] + c[k]).collect();
        assert_eq!(&b[1..], sum.as_slice(), "at t = {}", b[0]);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sampling_keeps_its_interval_without_duplicates() {
    let lattice = Lattice::new();
    let every = 1e-3;
    for dt in [0.3e-3, 1e-3, 2.5e-3] {
        let probes = vec![probe("level", ProbeKind::SurfaceHeight { x: 0.15, y: 0.1 }, every, None)];
        let mut set = ProbeSet::new(&scene(probes, false), Path::new("/nonexistent")).unwrap();
        let steps = 400u64;
        for step in 0..steps {
            let t = step as Real * dt;
            set.sample(&lattice.view(t, step, dt)).unwrap();
            set.sample(&lattice.view(t, step, dt)).unwrap(); // a second call at the same time adds nothing
        }
        let times = set.samples("level").unwrap().times();
        for (k, &t) in times.iter().enumerate() {
            assert!(t >= k as Real * every, "dt {dt}: row {k} at {t} is early");
        }
        assert!(times.windows(2).all(|w| w[1] > w[0]), "dt {dt}: times strictly increase");
        let end = (steps - 1) as Real * dt;
        if dt > every {
            assert_eq!(times.len() as u64, steps, "a step longer than the interval samples once per step");
        } else {
            // One sample per interval: the first step at or after each k · every.
            let due = (end / every).floor() as usize + 1;
            assert!((times.len() as i64 - due as i64).abs() <= 1, "dt {dt}: {} rows for {due} intervals", times.len());
        }
    }
}

#[test]
fn finish_writes_the_filtered_force_and_its_impulse() {
    let mut lattice = Lattice::new();
    let dir = temp_dir("filtered");
    let width = 0.013;
    let filt = Some(Filter::Triangular { width });
    let probes = vec![probe("column_force", ProbeKind::Force { bodies: vec![BodyId(1)] }, 1e-4, filt)];
    let mut set = ProbeSet::new(&scene(probes, true), &dir).unwrap();
    let dt = 0.8e-4;
    for step in 0..2000u64 {
        let t = step as Real * dt;
        lattice.forces = vec![Vec3::zeros(), force_at(t)];
        set.sample(&lattice.view(t, step, dt)).unwrap();
    }
    let summaries = set.finish().unwrap();
    let (_, raw) = read_csv(&dir.join("probes/column_force.csv"));
    let (header, derived) = read_csv(&dir.join("probes/column_force.filtered.csv"));
    assert_eq!(header, "t,fx_filtered,fy_filtered,fz_filtered,impulse");
    let times: Vec<Real> = raw.iter().map(|r| r[0]).collect();
    let forces: Vec<Vec3> = raw.iter().map(|r| Vec3::new(r[1], r[2], r[3])).collect();
    let want = filter::triangular(&times, &forces, width);
    let want_impulse = impulse::of_magnitude(&times, &forces);
    assert_eq!(derived.len(), raw.len());
    for (i, row) in derived.iter().enumerate() {
        assert_eq!(row[0], times[i]);
        assert_eq!(&row[1..4], want[i].as_slice());
        assert_eq!(row[4], want_impulse[i]);
    }
    let s = &summaries[0];
    assert_eq!((s.name.as_str(), s.kind.as_str(), s.samples), ("column_force", "force", raw.len()));
    assert_eq!(s.figure("impulse_Ns"), Some(*want_impulse.last().unwrap()));
    let peak_fx = want.iter().map(|f| f.x).fold(Real::NEG_INFINITY, Real::max);
    assert_eq!(s.figure("peak_filtered_fx_N"), Some(peak_fx));
    assert!(!dir.join("probes/column_force.impulse.csv").exists(), "one derived file per probe");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_scene_without_csv_or_probes_writes_nothing() {
    let lattice = Lattice::new();
    let dir = temp_dir("nothing");
    let mut set = ProbeSet::new(&scene(point_probes(), false), &dir).unwrap();
    set.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    assert_eq!(set.finish().unwrap().len(), 5);
    let mut empty = ProbeSet::new(&scene(vec![], true), &dir).unwrap();
    assert!(empty.is_empty());
    empty.sample(&lattice.view(0.0, 0, 1e-4)).unwrap();
    assert!(empty.finish().unwrap().is_empty());
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "no file, not even probes/");
    std::fs::remove_dir_all(&dir).unwrap();
}
