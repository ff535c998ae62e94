//! The summary `check` prints: parameters, physics, particles per set, memory, time step.

use crate::particles::{fill, FillReport};
use crate::probes::SurfaceGauge;
use crate::scene::{
    BodyKind, BodyMotion, BoundaryLayout, DisplacementLaw, Filter, GateMotion, MotionPath, Paddle, ParamSource,
    ParamValue, PluginChoice, PluginValue, ProbeKind, Scene, SoundSpeedRule,
};
use crate::solver::{expected_time_step, BoundaryState, FluidState};

/// The seed paper's particle totals (Table 1), for comparison at the same spacing and model.
const SEED_TOTALS: [(f64, &str, usize); 4] = [
    (0.012, "repulsive", 59_223),
    (0.010, "repulsive", 106_051),
    (0.005, "repulsive", 744_391),
    (0.005, "dynamic", 891_916),
];

/// A moving obstacle's motion in words; a wave maker with the wave theory gives for its target.
fn describe_motion(m: &BodyMotion) -> String {
    let (path, unit) = match m.path {
        MotionPath::Along(d) => (format!("along ({:.3}, {:.3}, {:.3})", d.x, d.y, d.z), "m"),
        MotionPath::About { hinge: h, axis: a } => (
            format!(
                "turning about ({:.3}, {:.3}, {:.3}) through ({:.4}, {:.4}, {:.4}) m",
                a.x, a.y, a.z, h.x, h.y, h.z
            ),
            "rad",
        ),
    };
    match &m.law {
        DisplacementLaw::Sine { amplitude, period, phase, ramp } => {
            format!("sine {path}, amplitude {amplitude} {unit}, period {period} s, phase {phase} rad, ramp {ramp} s")
        }
        DisplacementLaw::Table(rows) => format!("a table of {} rows ({unit}) {path}", rows.len()),
        DisplacementLaw::Wave(w) => {
            let t = &w.target;
            let (kind, ratio, angle) = match w.paddle {
                Paddle::Piston => ("piston", t.piston_height_to_stroke(), String::new()),
                Paddle::Flap => (
                    "flap",
                    t.flap_height_to_stroke(),
                    format!(", angle amplitude {:.5} rad ({:.3} deg)", w.amplitude(), w.amplitude().to_degrees()),
                ),
            };
            format!(
                "{kind} wave maker {path}: {}; stroke S = {:.4} m at the still-water level (Biesel H/S = {ratio:.3}){angle}, ramp {} s",
                t.describe(),
                w.stroke(),
                w.ramp
            )
        }
    }
}

pub fn print_summary(scene: &Scene, layout: &BoundaryLayout, file: &str) {
    println!("scenario  {} ({file})", scene.name);
    if !scene.params.is_empty() {
        println!("parameters");
        for p in &scene.params {
            let value = match &p.value {
                ParamValue::Quantity(q) => q.to_string(),
                ParamValue::Word(w) => w.clone(),
            };
            let from = match p.source {
                ParamSource::Scenario => "",
                ParamSource::Variant => "  (variant)",
                ParamSource::CommandLine => "  (--set)",
            };
            println!("  {:<14} {value}{from}", p.name);
        }
    }
    let f = &scene.fluid;
    let rule = match f.sound_speed_rule {
        SoundSpeedRule::Given => String::new(),
        SoundSpeedRule::FactorOfMaxSpeed(k) => format!(" = {k} x max_speed {:.3} m/s", f.max_speed),
    };
    println!(
        "fluid     {}: density {} kg/m^3, viscosity {} Pa*s, sound speed {:.3} m/s{rule}, eos {}",
        f.name,
        f.density,
        f.viscosity,
        f.sound_speed,
        plugin(&f.eos)
    );
    let s = &scene.solver;
    println!(
        "solver    spacing {:.2} mm, h = {:.2} mm ({:.2} x spacing), CFL {}, end {} s",
        s.spacing * 1e3,
        s.smoothing_length * 1e3,
        s.smoothing_length / s.spacing,
        s.cfl,
        s.end_time,
    );
    let mut diffusion = match s.diffusion.delta() {
        Some(delta) => format!("{} (delta = {delta})", s.diffusion.word()),
        None => "none".to_string(),
    };
    if s.artificial_viscosity > 0.0 {
        diffusion += &format!(", artificial viscosity alpha = {}", s.artificial_viscosity);
    }
    if s.wall_artificial_viscosity != s.artificial_viscosity {
        diffusion += &format!(", at the walls alpha = {}", s.wall_artificial_viscosity);
    }
    for body in &scene.bodies {
        if let Some(alpha) = body.wall_artificial_viscosity {
            diffusion += &format!(", at `{}` alpha = {alpha}", body.name);
        }
    }
    println!(
        "scheme    kernel {}, density diffusion {diffusion}, integrator {}, viscous term {}, boundary {}",
        s.kernel.word(),
        s.integrator.word(),
        s.viscous_term.word(),
        plugin(&s.boundary)
    );
    for (id, g) in scene.gates() {
        let motion = match &g.motion {
            GateMotion::Instant => "removed at t = 0".to_string(),
            GateMotion::Lift { speed, start } => format!("lifted at {speed:.3} m/s from t = {start} s"),
            GateMotion::Table(rows) => format!("lifted by a table of {} rows", rows.len()),
        };
        println!("gate      {} at {} = {} m: {motion}", scene.body(id).name, ["x", "y"][g.axis], g.position);
    }
    for body in &scene.bodies {
        if let Some(m) = &body.motion {
            println!("moving    {}: {}", body.name, describe_motion(m));
        }
    }
    if scene.dimension.is_plane() {
        println!("space     2D, the x-z plane (forces per metre of width)");
    }
    for p in &scene.symmetry {
        let side = if p.inward > 0.0 { "low" } else { "high" };
        let axis = ["x", "y"][p.axis];
        println!("symmetry  {}: the tank's {side} face {axis} = {} m, a mirror", p.name, p.at);
    }
    for z in &scene.damping {
        println!(
            "damping   {}: x = {} to {} m, velocities relaxed to rest (time {} s where strongest, growing as the square)",
            z.name, z.from, z.to, z.time
        );
    }
    let particles = fill(scene, layout);
    print_particles(scene, &particles.report, layout.layers);

    let fluid_n = particles.fluid.positions.len();
    let boundary_n = particles.boundary.len();
    let bytes = fluid_n * FluidState::bytes_per_particle(scene.reads_fluid_pressure())
        + boundary_n * BoundaryState::bytes_per_particle(layout.joins_sums, scene.walls_move());
    println!(
        "memory    about {:.1} MB of particle state (an estimate from the solver's arrays; the cell grid and pair lists come on top)",
        bytes as f64 / 1e6
    );
    let (dt, limit) = expected_time_step(scene);
    let limit = limit.describe();
    let steps = (s.end_time / dt).ceil();
    let steps_text = if steps < 1e9 { format!("{steps:.0}") } else { format!("{steps:.2e}") };
    println!("time step about {:.3e} s (limited by {limit}), about {steps_text} steps to {} s", dt, s.end_time);
    println!("          {:.2e} particle-steps in all", steps * (fluid_n + boundary_n) as f64);
    for p in &scene.probes {
        let what = match &p.kind {
            ProbeKind::Force { bodies } => {
                let names: Vec<String> = bodies.iter().map(|b| format!("`{}`", scene.body(*b).name)).collect();
                format!("force on {}", names.join(" + "))
            }
            ProbeKind::Velocity { at } => format!("velocity at {}", scene.dimension.write_point([at.x, at.y, at.z])),
            ProbeKind::Pressure { at, on } => {
                let face = on.map_or(String::new(), |f| {
                    format!(" on the {} face of `{}`", f.face.word(), scene.body(f.body).name)
                });
                format!("pressure at {}{face}", scene.dimension.write_point([at.x, at.y, at.z]))
            }
            ProbeKind::SurfaceHeight { x, y } => {
                let gauge = SurfaceGauge::in_scene(scene, *x, *y);
                let floor = scene.tank.shape.min.z;
                let stretch = if gauge.from > floor || gauge.to < scene.tank.shape.max.z {
                    format!(" (measured between z = {:.3} and {:.3} m)", gauge.from, gauge.to)
                } else {
                    String::new()
                };
                format!("free-surface height at {}{stretch}", scene.dimension.write_gauge(*x, *y))
            }
            ProbeKind::Front => "surge front along +x".to_string(),
        };
        let filter = match p.filter {
            Some(Filter::Triangular { width }) => format!(", triangular filter {:.1} ms", width * 1e3),
            None => String::new(),
        };
        println!("probe     {}: {what}, every {:.2} ms{filter}", p.name, p.every * 1e3);
    }
    if let Some(vtk) = &scene.output.vtk {
        let names: Vec<&str> = vtk
            .fields
            .iter()
            .filter_map(|f| crate::scene::Field::ALL.iter().find(|(g, _)| g == f).map(|(_, n)| *n))
            .collect();
        println!("output    VTK every {:.1} ms: {}", vtk.every * 1e3, names.join(", "));
    }
    if scene.output.probe_csv && !scene.probes.is_empty() {
        println!("output    one CSV per probe");
    }
}

fn print_particles(scene: &Scene, report: &FillReport, layers: usize) {
    println!("particles ({layers} boundary layer{})", if layers == 1 { "" } else { "s" });
    // A 2D scene's water is a slab one spacing thick: its area over spacing² is the same count.
    let (measure, unit, power, amount) = match scene.dimension.is_plane() {
        true => ("area", "m^2", "2", report.water_volume / scene.solver.spacing),
        false => ("volume", "m^3", "3", report.water_volume),
    };
    println!(
        "  fluid          {:>10}   (water {measure} {amount:.6} {unit} / spacing^{power} = {:.0}, {:+.2}%)",
        report.fluid_count,
        report.expected_fluid_count,
        100.0 * report.fluid_count_relative_difference
    );
    let mut boundary = 0;
    for c in &report.boundary_counts {
        let body = scene.body(c.body);
        let kind = match body.kind {
            BodyKind::Tank => "tank",
            BodyKind::Obstacle { .. } => "obstacle",
            BodyKind::Gate(_) => "gate",
        };
        let note = match &body.kind {
            BodyKind::Gate(g) if g.motion == GateMotion::Instant => "gate removed at t = 0: no particles".to_string(),
            _ => format!("{kind} boundary"),
        };
        println!("  {:<14} {:>10}   ({note})", body.name, c.count);
        boundary += c.count;
    }
    let total = report.fluid_count + boundary;
    println!("  total          {total:>10}");
    let dp = scene.solver.spacing;
    // The seed's totals are of its 3D Test 1 tank: no comparison for a 2D scene.
    let seed_totals = if scene.dimension.is_plane() { &SEED_TOTALS[..0] } else { &SEED_TOTALS[..] };
    for &(seed_dp, model, n) in seed_totals {
        if (dp - seed_dp).abs() < 1e-9 && scene.solver.boundary.name == model {
            println!(
                "  seed paper     {n:>10}   (Silvester & Cleary, Table 1, {model} at {:.0} mm: {:+.1}% here)",
                seed_dp * 1e3,
                100.0 * (total as f64 / n as f64 - 1.0)
            );
        }
    }
    for w in &report.warnings {
        println!("  note: {w}");
    }
}

fn plugin(p: &PluginChoice) -> String {
    if p.settings.is_empty() {
        return p.name.clone();
    }
    let settings: Vec<String> = p
        .settings
        .iter()
        .map(|s| match &s.value {
            PluginValue::Number(v) => format!("{} = {v}", s.key),
            PluginValue::Word(w) => format!("{} = {w}", s.key),
        })
        .collect();
    format!("{} {{ {} }}", p.name, settings.join(", "))
}
