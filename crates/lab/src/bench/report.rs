//! What `bench` measured and how it prints: a table for people, JSON for scripts.

use serde::{Deserialize, Serialize};
use sphwave_core::solver::StageTimes;
use std::fmt::Write;

/// One stage's accumulated time and its share of the timed wall time.
#[derive(Debug, Serialize, Deserialize)]
pub struct StageRow {
    pub name: String,
    pub seconds: f64,
    pub percent: f64,
}

/// The results of one `bench`; `scaling` and `performance-page` read them back from `--json`.
#[derive(Debug, Serialize, Deserialize)]
pub struct BenchReport {
    pub scenario: String,
    pub threads: usize,
    pub fluid: usize,
    pub boundary: usize,
    pub particles: usize,
    pub steps: u64,
    pub warmup: u64,
    pub wall_s: f64,
    pub particle_steps_per_s: f64,
    /// Neighbour interactions summed over the timed force evaluations (see [`StageTimes`]).
    pub interactions: u64,
    pub interactions_per_s: f64,
    /// Neighbours (fluid and boundary) inside the kernel support per fluid particle and evaluation.
    pub mean_neighbours: f64,
    /// Peak resident memory of the process (`VmHWM`); `None` where it cannot be read.
    pub peak_memory_bytes: Option<u64>,
    pub bytes_per_particle: Option<f64>,
    pub stages: Vec<StageRow>,
    /// Time the health monitor took over the timed steps (also the last row of `stages`).
    #[serde(default)]
    pub health_s: f64,
    /// Wall time outside every named stage (the loop itself, clock reads).
    pub other_s: f64,
}

impl BenchReport {
    /// The report of `steps` timed steps that took `wall_s`, from the counters they filled.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        scenario: String,
        threads: usize,
        (fluid, boundary): (usize, usize),
        (steps, warmup): (u64, u64),
        wall_s: f64,
        (times, health_s): (&StageTimes, f64),
        peak_memory_bytes: Option<u64>,
    ) -> Self {
        let particles = fluid + boundary;
        let wall = wall_s.max(1e-12);
        let row =
            |name: &str, seconds: f64| StageRow { name: name.to_string(), seconds, percent: 100.0 * seconds / wall };
        let mut stages: Vec<StageRow> = times.stages().iter().map(|&(name, d)| row(name, d.as_secs_f64())).collect();
        stages.push(row("health monitor", health_s));
        let per_eval = (fluid as u64 * times.evaluations).max(1);
        BenchReport {
            scenario,
            threads,
            fluid,
            boundary,
            particles,
            steps,
            warmup,
            wall_s,
            particle_steps_per_s: particles as f64 * steps as f64 / wall,
            interactions: times.interactions,
            interactions_per_s: times.interactions as f64 / wall,
            mean_neighbours: times.interactions as f64 / per_eval as f64,
            peak_memory_bytes,
            bytes_per_particle: peak_memory_bytes.map(|b| b as f64 / particles.max(1) as f64),
            stages,
            health_s,
            other_s: (wall_s - times.total().as_secs_f64() - health_s).max(0.0),
        }
    }

    /// A plain-text table, names in a left column as in `run`'s summary.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "bench       {}, {} thread{}", self.scenario, self.threads, plural(self.threads));
        let _ = writeln!(out, "particles   {} (fluid {}, boundary {})", self.particles, self.fluid, self.boundary);
        let _ = writeln!(out, "neighbours  {:.1} per fluid particle", self.mean_neighbours);
        let _ = writeln!(out, "steps       {} (after {} warm-up)", self.steps, self.warmup);
        let _ = writeln!(out, "wall        {:.3} s", self.wall_s);
        let _ = writeln!(
            out,
            "speed       {:.3e} particle-steps/s, {:.3e} neighbour interactions/s",
            self.particle_steps_per_s, self.interactions_per_s
        );
        match (self.peak_memory_bytes, self.bytes_per_particle) {
            (Some(b), Some(per)) => {
                let _ = writeln!(out, "memory      peak {:.1} MiB, {per:.0} bytes per particle", b as f64 / 1048576.0);
            }
            _ => {
                let _ = writeln!(out, "memory      unknown");
            }
        }
        let _ = writeln!(out, "stage                    time [s]   share");
        for s in &self.stages {
            let _ = writeln!(out, "  {:<22} {:>9.3} {:>6.1} %", s.name, s.seconds, s.percent);
        }
        let other = 100.0 * self.other_s / self.wall_s.max(1e-12);
        let _ = writeln!(out, "  {:<22} {:>9.3} {:>6.1} %", "other", self.other_s, other);
        out
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// Peak resident set size from a `/proc/self/status` text (`VmHWM:  1234 kB`).
pub fn peak_rss_from_status(status: &str) -> Option<u64> {
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line["VmHWM:".len()..].trim().trim_end_matches("kB").trim().parse().ok()?;
    Some(kb * 1024)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn peak_rss_is_read_from_vmhwm_in_kibibytes() {
        let status = "Name:\tsphwave\nVmPeak:\t  9999 kB\nVmHWM:\t    2048 kB\nVmRSS:\t 1000 kB\n";
        assert_eq!(peak_rss_from_status(status), Some(2 * 1024 * 1024));
        assert_eq!(peak_rss_from_status("Name:\tx\n"), None);
    }

    #[test]
    fn report_divides_interactions_by_fluid_and_evaluations_and_shares_by_wall() {
        let times = StageTimes {
            rates: Duration::from_millis(750),
            pressure: Duration::from_millis(230),
            evaluations: 10,
            interactions: 50_000,
            ..StageTimes::default()
        };
        let r = BenchReport::new("s.wave".into(), 2, (100, 50), (10, 2), 1.0, (&times, 0.02), Some(1_500_000));
        assert_eq!(r.particles, 150);
        assert!((r.mean_neighbours - 50.0).abs() < 1e-12);
        assert!((r.interactions_per_s - 50_000.0).abs() < 1e-9);
        assert!((r.particle_steps_per_s - 1500.0).abs() < 1e-9);
        assert_eq!(r.bytes_per_particle, Some(10_000.0));
        let total: f64 = r.stages.iter().map(|s| s.percent).sum();
        assert!((total - 100.0).abs() < 1e-9, "{total}");
        let text = r.table();
        assert!(text.contains("particles   150 (fluid 100, boundary 50)"), "{text}");
        assert!(text.contains("walls, gravity, forces"), "{text}");
        assert!(text.contains("fluid pairs"), "{text}");
        assert!(text.contains("health monitor"), "{text}");
        assert!(r.other_s < 1e-12, "the monitor's 20 ms fill the second with the stages: {}", r.other_s);
    }
}
