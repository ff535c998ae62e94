//! The health monitor, provoked: a CFL factor far too large, a sound speed far too low, a wall
//! with a gap, and a plugin that starts writing NaN. Each test asserts which monitor fires, when
//! (against a bound worked out from the physics), and that the run kept its probe CSVs and wrote
//! a last VTK frame of the failing state.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::scenes::scene_of;
use sphwave::health::{HealthMonitor, Monitor};
use sphwave::plugin::{plugin_env, BoundaryPlugin, EosPlugin, PluginSearch};
use sphwave::scene::{BoundaryLayout, Scene};
use sphwave::solver::Simulation;

const G: f64 = 9.81;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `sphwave run` of `text` (written to `dir/scene.wave`) into `dir/run`, with `env` set.
fn run(dir: &Path, text: &str, sets: &[&str], env: &[(&str, &Path)]) -> Output {
    let file = dir.join("scene.wave");
    std::fs::write(&file, text).unwrap();
    let mut command = Command::new(env!("CARGO_BIN_EXE_sphwave"));
    command.arg("run").arg(&file).arg("--out").arg(dir.join("run")).arg("--force");
    for s in sets {
        command.args(["--set", s]);
    }
    for (k, v) in env {
        command.env(k, v);
    }
    command.env("SPHWAVE_PROGRESS", "plain").output().expect("sphwave runs")
}

/// A simulation of `text` at t = 0, with the plugins it names (no symmetry planes).
fn started(text: &str) -> (Scene, BoundaryLayout, Simulation) {
    let search = PluginSearch::from_env();
    let (scene, layout) = scene_of(text, &[], &search);
    let filled = sphwave::particles::fill(&scene, &layout);
    let env = plugin_env(&scene);
    let eos = EosPlugin::load(&search, &scene.fluid.eos, &env).unwrap();
    let wall = BoundaryPlugin::load(&search, &scene.solver.boundary, &env).unwrap();
    let sim = Simulation::new(&scene, filled, Box::new(eos), Box::new(wall)).unwrap();
    (scene, layout, sim)
}

/// Times of the frames listed in a run's `vtk/particles.pvd`, each checked to exist.
fn frame_times(run: &Path) -> Vec<f64> {
    let pvd = std::fs::read_to_string(run.join("vtk/particles.pvd")).expect("particles.pvd");
    pvd.lines()
        .filter(|l| l.contains("<DataSet"))
        .map(|l| {
            let attr =
                |name: &str| l.split(&format!("{name}=\"")).nth(1).unwrap().split('"').next().unwrap().to_string();
            assert!(run.join("vtk").join(attr("file")).is_file(), "{l}");
            attr("timestep").parse().unwrap()
        })
        .collect()
}

/// The time column of a probe CSV.
fn probe_times(csv: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(csv).unwrap_or_else(|e| panic!("{}: {e}", csv.display()));
    text.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect()
}

fn failure_json(run: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(run.join("failure.json")).expect("failure.json")).unwrap()
}

/// After a failure: a last frame at the failing time, and the probe CSVs up to it.
fn assert_outputs_kept(run: &Path, failed_at: f64, probe: &str) {
    let frames = frame_times(run);
    assert!(frames.len() >= 2 && frames[0] == 0.0, "{frames:?}");
    assert!((frames.last().unwrap() - failed_at).abs() < 1e-12, "last frame {frames:?}, failed at {failed_at}");
    let times = probe_times(&run.join("probes").join(format!("{probe}.csv")));
    let last = *times.last().expect("probe rows");
    assert!(last <= failed_at + 1e-12 && last > 0.0, "probe rows end at {last}, the run failed at {failed_at}");
}

fn test1_at_30mm(cfl: &str) -> String {
    let text = std::fs::read_to_string(common::repo_root().join("scenarios/spheric_test1.wave")).unwrap();
    let data = common::repo_root().join("data/spheric-test1");
    text.replace("cfl = 0.3", &format!("cfl = {cfl}"))
        .replace("\"../data/spheric-test1\"", &format!("\"{}\"", data.display()))
        .replace("param dp = 12 mm", "param dp = 30 mm")
}

#[test]
fn a_cfl_factor_far_too_large_stops_within_a_few_steps_on_the_density_error() {
    let dir = scratch("health-cfl");
    let out = run(&dir, &test1_at_30mm("3"), &[], &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(5), "the monitor's own exit status:\n{stderr}");
    let run_dir = dir.join("run");
    let f = failure_json(&run_dir);
    assert_eq!(f["monitor"], "density", "{f}");
    // Ten times the stable step: the acoustic wave crosses several particles a step and the
    // density runs away at once. The first step is fine; it must not take more than five.
    let (step, t) = (f["step"].as_u64().unwrap(), f["time_s"].as_f64().unwrap());
    assert!((2..=5).contains(&step) && t < 0.03, "step {step}, t = {t}");
    assert!(stderr.contains("health monitor: density error") && stderr.contains("last steps:"), "{stderr}");
    assert!(std::fs::read_to_string(run_dir.join("failure.txt")).unwrap().contains("lower the CFL factor"));
    let manifest = std::fs::read_to_string(run_dir.join("manifest.json")).unwrap();
    assert!(manifest.contains("failed: density error"), "{manifest}");
    assert_outputs_kept(&run_dir, t, "column_force");
}

/// Still water `depth` deep at 10 mm, with a probe and VTK output, sound speed `factor` times
/// the free-fall speed of the column. The EOS `nan_later` (of the bad plugins) gets its settings.
fn still_water(depth: f64, factor: f64, eos: &str) -> String {
    // Every plugin block is checked against an installed plugin: this one only where it is.
    let nan_later = if eos == "nan_later" { "plugin nan_later { after = 600 }" } else { "" };
    format!(
        r#"
fluid water {{ density = 1000 kg/m^3  viscosity = 0.001 Pa*s  sound_speed = {factor} x max_speed  eos = {eos} }}
{nan_later}
plugin dynamic {{ layers = 3 }}
tank {{ min = (0, 0, 0) m  max = (0.2, 0.1, 0.3) m  top = closed }}
water pool {{ min = (0, 0, 0) m  max = (0.2, 0.1, {depth}) m }}
solver {{ spacing = 10 mm  end_time = 1 s  boundary = dynamic }}
probe pressure bottom {{ at = (0.1, 0.05, 0.02) m  every = 1 ms }}
output {{ vtk {{ every = 50 ms  fields = [pressure, density] }} }}
"#
    )
}

#[test]
fn a_sound_speed_far_too_low_stops_at_the_first_step_with_the_hydrostatic_compression() {
    // c = 0.9 √(2 g H): Tait's equation (γ = 7) compresses the deepest particle, d = H − Δp/2
    // under the surface, to ρ/ρ0 = (1 + 7 g d / c²)^(1/7), 26.6 % here: past the 25 % limit
    // before anything moves.
    let (depth, factor) = (0.2, 0.9);
    let d = depth - 0.005;
    let c2 = factor * factor * 2.0 * G * depth;
    let expected = (1.0 + 7.0 * G * d / c2).powf(1.0 / 7.0) - 1.0;
    assert!(expected > 0.25);
    let dir = scratch("health-sound-speed");
    let out = run(&dir, &still_water(depth, factor, "tait"), &[], &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(5), "{stderr}");
    let run_dir = dir.join("run");
    let f = failure_json(&run_dir);
    assert_eq!((f["monitor"].as_str(), f["step"].as_u64()), (Some("density"), Some(1)), "{f}");
    let reached = f["history"][0]["density_error"].as_f64().unwrap();
    assert!((reached - expected).abs() < 0.01, "density error {reached}, hydrostatic Tait {expected}");
    // The worst particle is in the bottom layer.
    let z = f["particles"][0]["position_m"][2].as_f64().unwrap();
    assert!(z < 0.01, "worst particle at z = {z}");
    assert_outputs_kept(&run_dir, f["time_s"].as_f64().unwrap(), "bottom");
}

#[test]
fn a_gap_in_the_floor_is_a_wall_crossing_before_the_water_could_fall_through_it() {
    let search = PluginSearch::from_env();
    let text = common::scenes::still_tank(0.2)
        + "probe pressure bottom { at = (0.03, 0.05, 0.02) m  every = 1 ms }\n"
        + "output { vtk { every = 50 ms  fields = [pressure, density] } }\n";
    let (scene, layout) = scene_of(&text, &[], &search);
    let mut filled = sphwave::particles::fill(&scene, &layout);
    // Take every layer of the floor out under an 8 x 6 cm patch.
    let inside = |p: &nalgebra::Vector3<f64>| (0.06..0.14).contains(&p.x) && (0.02..0.08).contains(&p.y);
    let b = &mut filled.boundary;
    let keep: Vec<bool> = (0..b.len()).map(|k| !(b.normals[k].z > 0.9 && inside(&b.positions[k]))).collect();
    assert!(keep.iter().filter(|k| !**k).count() >= 8 * 6 * 3, "the patch holds three layers of 48");
    let mut k = 0;
    b.positions.retain(|_| (keep[k], k += 1).0);
    k = 0;
    b.normals.retain(|_| (keep[k], k += 1).0);
    k = 0;
    b.body.retain(|_| (keep[k], k += 1).0);
    k = 0;
    b.layer.retain(|_| (keep[k], k += 1).0);
    let env = plugin_env(&scene);
    let eos = EosPlugin::load(&search, &scene.fluid.eos, &env).unwrap();
    let wall = BoundaryPlugin::load(&search, &scene.solver.boundary, &env).unwrap();
    let mut sim = Simulation::new(&scene, filled, Box::new(eos), Box::new(wall)).unwrap();
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    // The outputs as `sphwave run` writes them, through the same library calls.
    let dir = scratch("health-gap");
    let mut probes = sphwave::probes::ProbeSet::new(&scene, &dir).unwrap();
    let mut vtk = sphwave::output::vtk::VtkWriter::new(&scene, &dir).unwrap();

    // The bottom row stands Δp/2 above the floor; it is through once Δp/2 below it (behind the
    // first layer). Falling freely that takes √(2 Δp / g); the water above only pushes harder,
    // at most with its whole weight ρ g H on one particle's layer, a = g (1 + H / Δp).
    let free_fall = (2.0 * 0.01 / G).sqrt();
    let pushed_by_the_column = (2.0 * 0.01 / (G * (1.0 + 0.2 / 0.01))).sqrt();
    let mut first_warning = None;
    let failure = loop {
        vtk.write_frame(&sim).unwrap();
        sim.step().unwrap();
        let verdict = monitor.check(&sim);
        probes.sample(&sim.view()).unwrap();
        match verdict {
            Ok(warnings) => {
                if let Some(w) = warnings.iter().find(|w| w.monitor == Monitor::WallCrossing) {
                    first_warning.get_or_insert(w.time_s);
                }
            }
            Err(f) => break f,
        }
        assert!(sim.time < 1.0, "no failure in a second");
    };
    vtk.write_last_frame(&sim).unwrap();
    probes.finish().unwrap();
    assert_outputs_kept(&dir, failure.time_s, "bottom");
    assert_eq!(failure.monitor, Monitor::WallCrossing, "{}", failure.message);
    let warned = first_warning.expect("the first particle through is warned of");
    eprintln!("gap: first through at {warned:.4} s, stopped at {:.4} s, free fall {free_fall:.4} s", failure.time_s);
    assert!(
        (pushed_by_the_column..=free_fall).contains(&warned),
        "first through at {warned} s, not within [{pushed_by_the_column}, {free_fall}] s"
    );
    // The limit is 0.1 % of 4000 particles: the fifth through stops the run, soon after.
    assert!(failure.time_s >= warned && failure.time_s <= 2.5 * free_fall, "stopped at {} s", failure.time_s);
    assert!(failure.message.contains("through the walls, first through `tank`"), "{}", failure.message);
    for p in &failure.particles {
        let [x, y, z] = p.position_m;
        assert!(inside(&nalgebra::Vector3::new(x, y, z)) && z < -0.005, "{p:?} is not in the gap");
    }
    assert_eq!(failure.nearest_body.as_ref().map(|b| b.0.as_str()), Some("tank"));
}

#[test]
fn a_plugin_that_starts_writing_nan_stops_the_run_naming_it_and_keeps_its_outputs() {
    let dir = scratch("health-nan-plugin");
    let plugins = common::build_bad_plugins();
    let out = run(&dir, &still_water(0.1, 10.0, "nan_later"), &[], &[("SPHWAVE_PLUGIN_PATH", &plugins)]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "a plugin fault, not an unstable flow:\n{stderr}");
    assert!(stderr.contains("nan_later") && stderr.contains("NaN"), "{stderr}");
    let run_dir = dir.join("run");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("manifest.json")).unwrap()).unwrap();
    let status = manifest["run"]["status"].as_str().unwrap();
    assert!(status.starts_with("failed") && status.contains("nan_later"), "{status}");
    // It fails mid-run (its first 600 calls answer the setup and some 90 evaluations), and the outputs end there.
    let steps = manifest["run"]["steps"].as_u64().unwrap();
    assert!(steps > 10, "failed after {steps} steps");
    let t = manifest["run"]["simulated_time_s"].as_f64().unwrap();
    assert_outputs_kept(&run_dir, t, "bottom");
}

#[test]
fn one_particle_past_the_density_limit_is_warned_of_a_share_of_the_fluid_stops_the_run() {
    let (scene, layout, mut sim) = started(&common::scenes::still_tank(0.1));
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    sim.step().unwrap();
    // A splash droplet: one particle 30 % light.
    sim.fluid.rho[7] = 700.0;
    let warnings = monitor.check(&sim).expect("one particle does not stop the run");
    assert!(warnings.iter().any(|w| w.monitor == Monitor::DensityLimit), "{warnings:?}");
    // A tenth of the fluid 30 % heavy: no longer weakly compressible.
    let n = sim.fluid.len();
    for rho in sim.fluid.rho.iter_mut().take(n / 10) {
        *rho = 1300.0;
    }
    let failure = monitor.check(&sim).expect_err("a share of the fluid stops it");
    assert_eq!(failure.monitor, Monitor::Density);
    assert!(failure.message.contains(&format!("{} particles", n / 10)), "{}", failure.message);
}

#[test]
fn a_particle_past_the_density_limit_is_excluded_and_the_run_goes_on_until_a_share_is() {
    // Issue 17: the modern scheme at 16 mm put one particle into the column at 1.35 s; past the
    // density limit, kept, it reached 7.6e7 m/s and collapsed the time step at 1.41 s. It is now
    // taken out of the run (as DualSPHysics excludes particles outside its density range).
    let (scene, layout, mut sim) = started(&common::scenes::still_tank(0.1));
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    sim.step().unwrap();
    let n = sim.fluid.len();
    let before: Vec<u32> = sim.fluid.id.clone();
    let (rogue, rogue_id) = (7, sim.fluid.id[7]);
    // Moving at 3 m/s, its kinetic energy is in the budget's reading before it goes ...
    sim.fluid.vel[rogue] = nalgebra::Vector3::new(0.0, 0.0, 3.0).cast();
    monitor.check(&sim).expect("a fast particle does not stop the run");
    let drift_before = monitor.last_record().unwrap().energy_drift;
    sim.fluid.rho[rogue] = 1300.0;
    let warnings = monitor.exclude_runaways(&mut sim);
    assert_eq!(sim.fluid.len(), n - 1);
    assert!(!sim.fluid.id.contains(&rogue_id));
    let kept: Vec<u32> = before.iter().copied().filter(|&i| i != rogue_id).collect();
    assert_eq!(sim.fluid.id, kept, "the others keep their order");
    assert!(
        warnings.iter().any(|w| w.monitor == Monitor::DensityLimit && w.message.contains("excluded")),
        "{warnings:?}"
    );
    assert_eq!(monitor.excluded(), 1);
    // ... and after: its energy stays in the budget, so excluding it neither adds nor takes any.
    monitor.check(&sim).expect("one excluded particle does not stop the run");
    let drift_after = monitor.last_record().unwrap().energy_drift;
    assert!(drift_before > 1e-4, "the fast particle's energy shows: {drift_before}");
    assert!((drift_after - drift_before).abs() < 1e-12, "{drift_before} then {drift_after}");
    // The step goes on with the others.
    sim.step().unwrap();
    assert!(monitor.exclude_runaways(&mut sim).is_empty());
    monitor.check(&sim).expect("still water is stable");
    // More than 0.1 % of the fluid excluded stops the run.
    let share = n / 500;
    for rho in sim.fluid.rho.iter_mut().take(share) {
        *rho = 1300.0;
    }
    assert!(monitor.exclude_runaways(&mut sim).is_empty());
    assert_eq!((sim.fluid.len(), monitor.excluded()), (n - 1, 1), "left in for the failure to show");
    let failure = monitor.check(&sim).expect_err("a share past the limit stops the run");
    assert_eq!(failure.monitor, Monitor::Density);
    let counted = format!("{} particles", share + 1);
    assert!(
        failure.message.contains(&counted) && failure.message.contains("1 of them excluded"),
        "{}",
        failure.message
    );
}

#[test]
fn a_run_with_an_excluded_particle_checkpoints_and_resumes_as_it_was() {
    use sphwave::checkpoint::{Decoder, Encoder};
    let (scene, layout, mut sim) = started(&common::scenes::still_tank(0.1));
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    sim.step().unwrap();
    sim.fluid.rho[3] = 1300.0;
    monitor.exclude_runaways(&mut sim);
    monitor.check(&sim).unwrap();
    let (mut e, mut h) = (Encoder::default(), Encoder::default());
    sim.save(&mut e);
    monitor.save(&mut h);
    // A fresh simulation of the same scene (the full fill) takes the shorter state back.
    let (_, _, mut resumed) = started(&common::scenes::still_tank(0.1));
    let bytes = e.into_bytes();
    resumed.restore(&mut Decoder::new(&bytes)).expect("fewer particles than the fill are accepted");
    assert_eq!((resumed.fluid.len(), &resumed.fluid.id), (sim.fluid.len(), &sim.fluid.id));
    let mut again = HealthMonitor::new(&scene, &layout, &resumed);
    let budget = h.into_bytes();
    again.restore(&mut Decoder::new(&budget)).unwrap();
    assert_eq!(again.excluded(), 1);
    for s in [&mut sim, &mut resumed] {
        s.step().unwrap();
    }
    assert_eq!(sim.fluid.pos, resumed.fluid.pos, "the same step from the same state");
    again.check(&resumed).unwrap();
    monitor.check(&sim).unwrap();
    assert_eq!(again.last_record(), monitor.last_record());
}

#[test]
fn still_water_compressed_by_its_own_weight_draws_no_density_warning() {
    // Issue 15, item 7. At c = 4 √(2 g H) the bottom of a still 0.2 m column is 2.9 % denser
    // than ρ0 under its own weight (Tait): |ρ/ρ0 − 1| passes the 1 % warning at once, though
    // nothing moves. Against the density at rest at each particle's depth it stays under.
    let text = common::scenes::still_tank(0.2).replace("sound_speed = 10 x max_speed", "sound_speed = 4 x max_speed");
    let (scene, layout, mut sim) = started(&text);
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    let mut warned = Vec::new();
    let mut compression: f64 = 0.0;
    for _ in 0..200 {
        sim.step().unwrap();
        compression = compression.max(sim.fluid.rho.iter().map(|r| r / 1000.0 - 1.0).fold(0.0, f64::max));
        warned.extend(monitor.check(&sim).expect("still water is stable"));
    }
    assert!(compression > 0.02, "the hydrostatic compression the old measure warned of: {compression}");
    assert!(warned.iter().all(|w| w.monitor != Monitor::Density), "{warned:?}");
}

#[test]
fn the_bulk_density_error_leaves_one_compressed_particle_out_and_reads_still_water_as_at_rest() {
    // Issue 17: the 99.9th percentile of |ρ/ρ_h − 1|. A still 0.2 m column (4000 particles),
    // filled in hydrostatic balance, is at its density at rest: the percentile is near 0 although
    // the bottom is 0.5 % denser than ρ0. One particle 30 % heavy (an impact's) sets the largest
    // error, not the percentile; five in a thousand 10 % heavy do.
    let text =
        common::scenes::still_tank(0.2).replace("boundary = $boundary", "boundary = $boundary  health { log = true }");
    let (scene, layout, mut sim) = started(&text);
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    assert_eq!(monitor.bulk_density_error(), None, "nothing measured before a check");
    sim.step().unwrap();
    monitor.check(&sim).expect("still water is stable");
    let still = monitor.bulk_density_error().expect("measured with a health log");
    let compression = sim.fluid.rho.iter().map(|r| r / 1000.0 - 1.0).fold(0.0, f64::max);
    assert!(still < 0.001 && compression > 0.004, "bulk {still}, largest compression {compression}");
    sim.fluid.rho[7] = 1300.0;
    let census = monitor.census(&sim);
    monitor.check(&sim).expect("one particle does not stop the run");
    assert!(census.density_error.0 > 0.29, "the largest error is the compressed particle's: {census:?}");
    assert!(monitor.bulk_density_error().unwrap() < 0.001, "{:?}", monitor.bulk_density_error());
    let n = sim.fluid.len();
    for rho in sim.fluid.rho.iter_mut().take(5 * n / 1000) {
        *rho = 1100.0;
    }
    monitor.check(&sim).expect("five in a thousand do not stop the run");
    let bulk = monitor.bulk_density_error().unwrap();
    assert!(bulk > 0.09 && bulk < 0.1, "the percentile is theirs: {bulk}");
}

#[test]
fn without_a_health_log_the_bulk_density_error_is_not_measured() {
    let (scene, layout, mut sim) = started(&common::scenes::still_tank(0.1));
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    sim.step().unwrap();
    monitor.check(&sim).expect("still water is stable");
    assert_eq!(monitor.bulk_density_error(), None);
}

#[test]
fn a_flow_that_compresses_the_water_is_still_warned_of() {
    // The same measure on a dam break at a low sound speed (5 √(2 g H)): the collapsing column
    // compresses its foot by several per cent beyond the hydrostatic state.
    let dir = scratch("health-density-warning");
    let short = test1_at_30mm("0.3").replace("end_time = 2 s", "end_time = 0.2 s");
    let out = run(&dir, &short, &["sound_factor=5", "boundary=dynamic"], &[]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{text}");
    let manifest = std::fs::read_to_string(dir.join("run/manifest.json")).unwrap_or_default();
    assert!(manifest.contains("density error passed 1.00 %"), "{text}");
}

#[test]
fn a_time_step_already_collapsed_at_the_start_is_caught_against_the_scenes_expected_step() {
    // Issue 15, item 10: the first step is no yardstick when it is already tiny.
    let (scene, layout, mut sim) = started(&common::scenes::still_tank(0.1));
    let expected = sphwave::solver::expected_time_step(&scene).0;
    sim.dt = 1e-6 * expected;
    let mut monitor = HealthMonitor::new(&scene, &layout, &sim);
    sim.step().unwrap();
    sim.dt = 1e-6 * expected;
    let failure = monitor.check(&sim).expect_err("a step a millionth of the expected one");
    assert_eq!(failure.monitor, Monitor::TimeStepCollapse, "{}", failure.message);
    assert!(failure.message.contains("the scene's expected step"), "{}", failure.message);
}
