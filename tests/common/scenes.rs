//! Building simulations from scenario text, with the plugins the tests are built with.

#![allow(dead_code)] // not every test binary uses every helper

use sphwave::frontend::check_scenario;
use sphwave::plugin::{plugin_env, BoundaryPlugin, EosPlugin, HostCatalog, PluginSearch};
use sphwave::scene::{BuildOptions, Override, Scene};
use sphwave::solver::Simulation;

/// The checked scene of `text` with `sets` applied (`NAME=VALUE`); panics with the diagnostics.
pub fn scene_of(text: &str, sets: &[&str], search: &PluginSearch) -> (Scene, sphwave::scene::BoundaryLayout) {
    let overrides = sets.iter().enumerate().map(|(i, s)| Override::parse(s, i).expect("override")).collect();
    let options = BuildOptions { name: "test".into(), overrides, ..Default::default() };
    let catalog = HostCatalog { search: search.clone() };
    let c = check_scenario("test.wave", text.as_bytes(), &options, &catalog);
    match (c.scene, c.layout) {
        (Some(s), Some(l)) => (s, l),
        _ => panic!("scenario rejected: {:?}", c.diagnostics),
    }
}

/// A simulation of `text`, with its plugins loaded from `search`.
pub fn simulation_with(text: &str, sets: &[&str], search: &PluginSearch) -> (Scene, Simulation) {
    let (scene, layout) = scene_of(text, sets, search);
    let filled = sphwave::particles::fill(&scene, &layout);
    let env = plugin_env(&scene);
    let eos = EosPlugin::load(search, &scene.fluid.eos, &env).expect("eos plugin");
    let wall = BoundaryPlugin::load(search, &scene.solver.boundary, &env).expect("boundary plugin");
    let sim = Simulation::new(&scene, filled, Box::new(eos), Box::new(wall)).expect("simulation starts");
    (scene, sim)
}

pub fn simulation(text: &str, sets: &[&str]) -> (Scene, Simulation) {
    simulation_with(text, sets, &PluginSearch::from_env())
}

/// Shepard-normalised SPH interpolation of the pressure at `point` in the last evaluated state.
/// The pressure is read back from P/ρ², which the solver always keeps (P itself only when the
/// scene's output asks for it).
pub fn pressure_at(sim: &Simulation, point: nalgebra::Vector3<f64>) -> f64 {
    let v = sim.view();
    let (mut num, mut den) = (0.0, 0.0);
    v.grid.for_each_within(v.positions, &point, v.kernel.radius(), |j, r2| {
        let rho = v.densities[j] as f64;
        let w = v.kernel.w(r2.sqrt()) / rho;
        num += w * sim.fluid.pressure_term[j] as f64 * rho * rho;
        den += w;
    });
    num / den
}

/// A small closed tank of still water, `depth` deep, for hydrostatic tests.
pub fn still_tank(depth: f64) -> String {
    format!(
        r#"
param dp = 10 mm
param boundary = dynamic
param viscosity = 0.001 Pa*s
fluid water {{ density = 1000 kg/m^3  viscosity = $viscosity  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = 3 }}
tank {{ min = (0, 0, 0) m  max = (0.2, 0.1, 0.25) m  top = closed }}
water pool {{ min = (0, 0, 0) m  max = (0.2, 0.1, {depth}) m }}
solver {{ spacing = $dp  end_time = 1 s  boundary = $boundary }}
"#
    )
}

/// A closed 2D tank of still water, `depth` deep, 0.2 m wide, 10 mm spacing, `layers` of dynamic
/// wall, and `scheme` (`seed`, `delta_sph`) in its solver block; `boundary` and `viscosity` are
/// parameters.
pub fn still_tank_2d(depth: f64, layers: usize, scheme: &str) -> String {
    format!(
        r#"
dimension 2
param dp = 10 mm
param boundary = dynamic
param viscosity = 0.001 Pa*s
fluid water {{ density = 1000 kg/m^3  viscosity = $viscosity  sound_speed = 10 x max_speed  eos = tait }}
plugin dynamic {{ layers = {layers} }}
tank {{ min = (0, 0) m  max = (0.2, 0.25) m  top = closed }}
water pool {{ min = (0, 0) m  max = (0.2, {depth}) m }}
solver {{ scheme = {scheme}  spacing = $dp  end_time = 1 s  gravity = (0, -9.81) m/s^2  boundary = $boundary }}
"#
    )
}
