use sphwave::frontend::check_scenario;
use sphwave::plugin::{plugin_env, BoundaryPlugin, EosPlugin, HostCatalog, PluginSearch};
use sphwave::scene::{BuildOptions, Override};
use sphwave::solver::Simulation;

fn build(path: &str, sets: &[&str]) -> Simulation {
    let bytes = std::fs::read(path).unwrap();
    let overrides = sets.iter().enumerate().map(|(i, s)| Override::parse(s, i).unwrap()).collect();
    let c = check_scenario(
        path,
        &bytes,
        &BuildOptions { name: "t".into(), overrides, variant: None },
        &HostCatalog::from_env(),
    );
    let s = c.scene.unwrap_or_else(|| panic!("{:?}", c.diagnostics));
    let filled = sphwave::particles::fill(&s, &c.layout.unwrap());
    eprintln!("fluid {} boundary {}", filled.fluid.positions.len(), filled.boundary.len());
    let search = PluginSearch::from_env();
    let env = plugin_env(&s);
    let eos = EosPlugin::load(&search, &s.fluid.eos, &env).unwrap();
    let wall = BoundaryPlugin::load(&search, &s.solver.boundary, &env).unwrap();
    Simulation::new(&s, &filled, Box::new(eos), Box::new(wall)).unwrap()
}

#[test]
fn dev_dam_break() {
    let dp = std::env::var("DP").unwrap_or("30mm".into());
    let bnd = std::env::var("BND").unwrap_or("repulsive".into());
    let mut sim = build("scenarios/spheric_test1.wave", &[&format!("dp={dp}"), &format!("boundary={bnd}")]);
    let column = 1;
    let t0 = std::time::Instant::now();
    let mut next = 0.0;
    let tend: f64 = std::env::var("TEND").ok().and_then(|x| x.parse().ok()).unwrap_or(0.6);
    let mut csv = String::from("t,fx,fy,fz\n");
    while sim.time < tend {
        sim.step().unwrap();
        let f = sim.body_forces[column];
        csv += &format!("{},{},{},{}\n", sim.time, f.x, f.y, f.z);
        let amax = sim.fluid.acc.iter().map(|a| a.norm()).fold(0.0, f64::max);
        if sim.time >= next || (sim.time > 0.298 && sim.time < 0.3142) {
            next += 0.02;
            let vmax = sim.fluid.vel.iter().map(|x| x.norm()).fold(0.0, f64::max);
            let xmax = sim.fluid.pos.iter().map(|p| p.x).fold(0.0, f64::max);
            eprintln!("t={:.5} amax={amax:.3e} step={} dt={:.2e} {:?} F=({:.2},{:.2},{:.2}) vmax={:.3} front={:.3} wall={:.1}s", sim.time, sim.steps, sim.dt, sim.dt_limit, f.x, f.y, f.z, vmax, xmax, t0.elapsed().as_secs_f64());
        }
    }
    std::fs::write("/tmp/dev_force.csv", csv).unwrap();
    eprintln!("wall {:.2} s for {} steps", t0.elapsed().as_secs_f64(), sim.steps);
}
