//! What `run` prints when it ends: how it ended, how long it took, how fast it went, and where
//! each output went.

use crate::output::RunStatus;
use std::fmt::Write;
use std::path::PathBuf;

/// The facts of a finished (or stopped) run that its summary reports.
pub struct RunReport {
    pub status: RunStatus,
    pub wall_s: f64,
    pub steps: u64,
    pub time: f64,
    pub end: f64,
    pub particles: usize,
    /// Neighbour interactions in the last evaluation; 0 before the first step.
    pub interactions: u64,
    pub outputs: Vec<(&'static str, PathBuf)>,
}

/// The summary, one item a line, names in a left column as in `check`'s summary.
pub fn summary_of_run(r: &RunReport) -> String {
    let rate = r.particles as f64 * r.steps as f64 / r.wall_s.max(1e-9);
    let mut out = String::new();
    let status = String::from(r.status.clone());
    let _ = writeln!(out, "run       {status}: {} steps to t = {:.4} s of {:.4} s", r.steps, r.time, r.end);
    let _ = writeln!(out, "wall      {:.1} s, {rate:.3e} particle-steps/s ({} particles)", r.wall_s, r.particles);
    if r.interactions > 0 {
        let _ = writeln!(out, "          {} neighbour interactions per step", r.interactions);
    }
    let _ = writeln!(out, "outputs");
    for (what, path) in &r.outputs {
        let _ = writeln!(out, "  {what:<12} {}", path.display());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_names_every_output_and_the_throughput() {
        let r = RunReport {
            status: RunStatus::Completed,
            wall_s: 2.0,
            steps: 100,
            time: 0.3,
            end: 0.3,
            particles: 1000,
            interactions: 52_000,
            outputs: vec![("run folder", "/tmp/r".into()), ("probe", "/tmp/r/probes/f.csv".into())],
        };
        let text = summary_of_run(&r);
        assert!(text.contains("completed: 100 steps to t = 0.3000 s"), "{text}");
        assert!(text.contains("5.000e4 particle-steps/s"), "{text}");
        assert!(text.contains("52000 neighbour interactions per step"), "{text}");
        assert!(text.contains("  run folder   /tmp/r\n"), "{text}");
        assert!(text.contains("  probe        /tmp/r/probes/f.csv\n"), "{text}");
    }
}
