//! A failure as a person reads it: what failed, when, where, which particles, and the last
//! steps' time step, density error and energy drift.

use super::verdict::Failure;

pub fn failure_text(f: &Failure) -> String {
    let mut out = format!(
        "health monitor: {} — {}\n  when:  step {}, t = {:.6} s\n",
        f.monitor.name(),
        f.message,
        f.step,
        f.time_s
    );
    if let (Some((body, distance)), Some(p)) = (&f.nearest_body, f.particles.first()) {
        let [x, y, z] = p.position_m;
        out.push_str(&format!("  where: ({x:.4}, {y:.4}, {z:.4}) m, {:.1} mm from `{body}`\n", 1000.0 * distance));
    }
    if !f.particles.is_empty() {
        out.push_str("  particles:\n");
        for p in &f.particles {
            let [x, y, z] = p.position_m;
            out.push_str(&format!("    {:>9} at ({x:.4}, {y:.4}, {z:.4}) m: {}\n", p.id, p.detail));
        }
    }
    out.push_str("  last steps:     step      t [s]     dt [s]  density error  energy drift\n");
    for h in &f.history {
        out.push_str(&format!(
            "            {:>12} {:>10.6} {:>10.3e} {:>12.3} % {:>+11.3} %\n",
            h.step,
            h.time_s,
            h.dt_s,
            100.0 * h.density_error,
            100.0 * h.energy_drift
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::health::{Monitor, NamedParticle, StepRecord};

    #[test]
    fn a_report_says_what_when_where_who_and_how_it_went() {
        let f = Failure {
            monitor: Monitor::Density,
            message: "the density error reached 7.00 %".into(),
            step: 120,
            time_s: 0.25,
            nearest_body: Some(("column".into(), 0.004)),
            particles: vec![NamedParticle {
                id: 42,
                position_m: [1.0, 0.2, 0.05],
                detail: "density error +7.00 %".into(),
            }],
            history: vec![StepRecord {
                step: 120,
                time_s: 0.25,
                dt_s: 1e-4,
                density_error: 0.07,
                energy_drift: -0.01,
                crossed: 0,
                outside: 0,
            }],
        };
        let text = failure_text(&f);
        for part in [
            "density error — the density error reached 7.00 %",
            "step 120, t = 0.250000 s",
            "4.0 mm from `column`",
            "42 at (1.0000, 0.2000, 0.0500)",
            "7.000 %",
            "-1.000 %",
        ] {
            assert!(text.contains(part), "{part} in:\n{text}");
        }
    }
}
