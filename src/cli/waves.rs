//! `sphwave waves RUN_DIR`: a flume run's waves against linear theory, as a table.

use super::args::WavesArgs;
use super::Exit;
use crate::validation::waves::score_flume_run;

pub fn waves(args: &WavesArgs) -> Exit {
    let run = match score_flume_run(&args.run_dir) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };
    let (f, t) = (&run.flume, &run.flume.target);
    println!("target     `{}`: {}, ramp {} s", f.paddle, t.describe(), f.ramp);
    let reflector = match f.absorber {
        Some(s) => format!("the damping zone {s:.3} m from the paddle"),
        None => format!("the far wall {:.3} m from the paddle", f.far_wall),
    };
    println!("windows    from the ramped train's arrival to the reflection's return from {reflector}");
    println!("recorded   to {:.3} s", run.recorded_to);
    println!("gauge      distance [m]  window [s]       waves  mean H [m]  error    H of 1st harmonic [m]  level change [mm]  drift [mm/s]");
    for g in &run.score.gauges {
        let window = g.window.map_or("none".to_string(), |(a, b)| format!("{a:.2}-{b:.2}"));
        let num = |x: Option<f64>, scale: f64, digits: usize| {
            x.map_or("-".to_string(), |v| format!("{:.*}", digits, v * scale))
        };
        let error = g.height_error(t).map_or("-".to_string(), |e| format!("{:+.1} %", 100.0 * e));
        println!(
            "{:<10} {:>12.3}  {:<15}  {:>5}  {:>10}  {:>7}  {:>21}  {:>17}  {:>12}",
            g.name,
            g.distance,
            window,
            g.waves,
            num(g.mean_height, 1.0, 5),
            error,
            num(g.first_harmonic_height, 1.0, 5),
            num(g.set_down, 1e3, 2),
            num(g.drift, 1e3, 3)
        );
    }
    for c in &run.score.celerities {
        println!(
            "celerity   {} -> {}: {:.4} m/s over {:.2}-{:.2} s, {:+.2} % of linear theory",
            c.from,
            c.to,
            c.celerity,
            c.window.0,
            c.window.1,
            100.0 * (c.celerity / t.celerity() - 1.0)
        );
    }
    match &run.score.reflection {
        Some(r) => println!(
            "reflection {} / {} ({:.3} L apart), {:.2}-{:.2} s: K_r = {:.3}, incident H = {:.5} m",
            r.gauges.0, r.gauges.1, r.spacing_in_wavelengths, r.window.0, r.window.1, r.coefficient, r.incident_height
        ),
        None => println!(
            "reflection not measured: no pair of gauges 0.05-0.45 wavelengths apart, or the run ends before the reflection is steady"
        ),
    }
    Exit::Success
}
