//! What `scaling` measured: one row per spacing and thread count, the costs per particle-step and
//! per neighbour interaction, and how far the cost per particle-step spreads across the sweep.
//! Written as `scaling.json`; `performance-page` reads it back and renders it as `scaling.md` does.

use serde::{Deserialize, Serialize};

use crate::bench::BenchReport;
use crate::markdown::{count, rate, significant, table, Align};

/// The goal for the cost per particle-step: within this many per cent of its mean over the sweep.
pub const GOAL_PERCENT: f64 = 20.0;

/// One run of the sweep (one child process).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ScalingRow {
    /// The spacing as given on the command line (`6.5mm`).
    pub spacing: String,
    pub spacing_m: f64,
    pub threads: usize,
    pub fluid: usize,
    pub boundary: usize,
    pub particles: usize,
    pub mean_neighbours: f64,
    pub steps: u64,
    pub wall_s: f64,
    pub particle_steps_per_s: f64,
    pub interactions_per_s: f64,
    /// Wall time per particle per step [ns]: the wall clock, not CPU time summed over threads.
    pub ns_per_particle_step: f64,
    /// Wall time per fluid particle per step [ns]: boundary particles cost little (they are only
    /// neighbours), and their share falls as the spacing shrinks, so this is the cost a user
    /// scales by.
    #[serde(default)]
    pub ns_per_fluid_particle_step: f64,
    /// Wall time per neighbour interaction [ns].
    pub ns_per_interaction: f64,
    pub peak_memory_bytes: Option<u64>,
    pub bytes_per_particle: Option<f64>,
    /// The 1-thread wall time over this run's, at the same spacing; `None` on the 1-thread row.
    pub speedup: Option<f64>,
}

impl ScalingRow {
    /// The row of one child's report at `spacing`.
    pub fn new(spacing: String, spacing_m: f64, r: &BenchReport) -> Self {
        let per_s = |v: f64| if v > 0.0 { 1e9 / v } else { f64::INFINITY };
        ScalingRow {
            spacing,
            spacing_m,
            threads: r.threads,
            fluid: r.fluid,
            boundary: r.boundary,
            particles: r.particles,
            mean_neighbours: r.mean_neighbours,
            steps: r.steps,
            wall_s: r.wall_s,
            particle_steps_per_s: r.particle_steps_per_s,
            interactions_per_s: r.interactions_per_s,
            ns_per_particle_step: per_s(r.particle_steps_per_s),
            ns_per_fluid_particle_step: per_s(r.particle_steps_per_s) * r.particles as f64 / r.fluid.max(1) as f64,
            ns_per_interaction: per_s(r.interactions_per_s),
            peak_memory_bytes: r.peak_memory_bytes,
            bytes_per_particle: r.bytes_per_particle,
            speedup: None,
        }
    }
}

/// How the cost per particle-step of one thread count spreads over the sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Spread {
    pub threads: usize,
    pub min_ns: f64,
    pub max_ns: f64,
    pub mean_ns: f64,
    pub max_over_min: f64,
    /// The largest distance of a run from the mean, in per cent of the mean.
    pub plus_minus_percent: f64,
    /// `plus_minus_percent` ≤ [`GOAL_PERCENT`].
    pub within_goal: bool,
}

impl Spread {
    /// The spread of `costs` (one per spacing); `None` when there are none.
    pub fn of(threads: usize, costs: &[f64]) -> Option<Spread> {
        if costs.is_empty() {
            return None;
        }
        let min_ns = costs.iter().copied().fold(f64::INFINITY, f64::min);
        let max_ns = costs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean_ns = costs.iter().sum::<f64>() / costs.len() as f64;
        let plus_minus_percent = 100.0 * costs.iter().map(|c| (c - mean_ns).abs()).fold(0.0, f64::max) / mean_ns;
        Some(Spread {
            threads,
            min_ns,
            max_ns,
            mean_ns,
            max_over_min: max_ns / min_ns,
            plus_minus_percent,
            within_goal: plus_minus_percent <= GOAL_PERCENT,
        })
    }
}

/// The whole sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ScalingReport {
    pub scenario: String,
    /// The scenario parameter the spacings were given to.
    pub param: String,
    pub steps: u64,
    pub warmup: u64,
    /// Runs per point, the fastest kept.
    #[serde(default = "one")]
    pub repeat: u64,
    /// Cores the machine offers (`available_parallelism`).
    pub cores: usize,
    pub thread_counts: Vec<usize>,
    /// In the order run: spacing by spacing, each thread count in turn.
    pub rows: Vec<ScalingRow>,
    pub spread: Vec<Spread>,
    /// The same spread of the cost per fluid particle-step.
    #[serde(default)]
    pub fluid_spread: Vec<Spread>,
}

impl ScalingReport {
    /// The report of `rows`, with each row's speed-up and each thread count's spread filled in.
    pub fn new(head: ScalingHead, mut rows: Vec<ScalingRow>) -> Self {
        let single: Vec<(String, f64)> =
            rows.iter().filter(|r| r.threads == 1).map(|r| (r.spacing.clone(), r.wall_s)).collect();
        for r in rows.iter_mut().filter(|r| r.threads != 1) {
            r.speedup = single.iter().find(|(s, _)| *s == r.spacing).map(|(_, wall)| wall / r.wall_s.max(1e-12));
        }
        let spread_of = |cost: fn(&ScalingRow) -> f64| -> Vec<Spread> {
            head.thread_counts
                .iter()
                .filter_map(|&t| {
                    let costs: Vec<f64> = rows.iter().filter(|r| r.threads == t).map(cost).collect();
                    Spread::of(t, &costs)
                })
                .collect()
        };
        let spread = spread_of(|r| r.ns_per_particle_step);
        let fluid_spread = spread_of(|r| r.ns_per_fluid_particle_step);
        let ScalingHead { scenario, param, steps, warmup, repeat, cores, thread_counts } = head;
        ScalingReport { scenario, param, steps, warmup, repeat, cores, thread_counts, rows, spread, fluid_spread }
    }

    /// The markdown fragment: what was run, the table, the spread against the goal.
    pub fn markdown(&self) -> String {
        let threads: Vec<String> = self.thread_counts.iter().map(|t| t.to_string()).collect();
        let mut out = format!(
            "`{}`, {} steps timed after {} warm-up at each spacing (`{}`), on {} thread{}; \
             each run in a fresh process, the fastest of {}; {} cores.\n\n",
            self.scenario,
            self.steps,
            self.warmup,
            self.param,
            threads.join(" and "),
            if self.thread_counts == [1] { "" } else { "s" },
            self.repeat,
            self.cores,
        );
        out.push_str(&self.table());
        out.push('\n');
        for s in &self.spread {
            out.push_str(&spread_line(s, "particle-step"));
        }
        for s in &self.fluid_spread {
            out.push_str(&spread_line(s, "fluid particle-step"));
        }
        out
    }

    fn table(&self) -> String {
        let columns = [
            ("spacing", Align::Left),
            ("threads", Align::Right),
            ("particles", Align::Right),
            ("fluid", Align::Right),
            ("boundary", Align::Right),
            ("neighbours", Align::Right),
            ("particle-steps/s", Align::Right),
            ("interactions/s", Align::Right),
            ("ns / particle-step", Align::Right),
            ("ns / fluid particle-step", Align::Right),
            ("ns / interaction", Align::Right),
            ("bytes / particle", Align::Right),
            ("speed-up", Align::Right),
        ];
        let rows: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| {
                vec![
                    r.spacing.clone(),
                    r.threads.to_string(),
                    count(r.particles),
                    count(r.fluid),
                    count(r.boundary),
                    format!("{:.1}", r.mean_neighbours),
                    rate(r.particle_steps_per_s),
                    rate(r.interactions_per_s),
                    significant(r.ns_per_particle_step),
                    significant(r.ns_per_fluid_particle_step),
                    significant(r.ns_per_interaction),
                    r.bytes_per_particle.map_or("?".into(), |b| format!("{b:.0}")),
                    r.speedup.map_or(String::new(), |s| format!("{s:.2}×")),
                ]
            })
            .collect();
        table(&columns, &rows)
    }
}

fn one() -> u64 {
    1
}

/// What a report says about its runs before any is made.
pub struct ScalingHead {
    pub scenario: String,
    pub param: String,
    pub steps: u64,
    pub warmup: u64,
    pub repeat: u64,
    pub cores: usize,
    pub thread_counts: Vec<usize>,
}

/// `- 1 thread: cost per particle-step 1020 to 1180 ns, max/min 1.16, ±8.1 % around 1100 ns (goal ±20 %: met)`
fn spread_line(s: &Spread, per: &str) -> String {
    format!(
        "- {} thread{}: cost per {per} {} to {} ns, max/min {:.2}, ±{:.1} % around the mean {} ns \
         (goal ±{GOAL_PERCENT:.0} %: {}).\n",
        s.threads,
        if s.threads == 1 { "" } else { "s" },
        significant(s.min_ns),
        significant(s.max_ns),
        s.max_over_min,
        s.plus_minus_percent,
        significant(s.mean_ns),
        if s.within_goal { "met" } else { "not met" },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(spacing: &str, threads: usize, wall_s: f64, particles: usize) -> ScalingRow {
        let ns = 1e9 * wall_s / (particles as f64 * 10.0);
        ScalingRow {
            spacing: spacing.into(),
            spacing_m: 0.01,
            threads,
            fluid: particles - 10,
            boundary: 10,
            particles,
            mean_neighbours: 100.0,
            steps: 10,
            wall_s,
            particle_steps_per_s: 1e9 / ns,
            interactions_per_s: 1e11 / ns,
            ns_per_particle_step: ns,
            ns_per_fluid_particle_step: ns * particles as f64 / (particles - 10) as f64,
            ns_per_interaction: ns / 100.0,
            peak_memory_bytes: Some(1000),
            bytes_per_particle: Some(250.0),
            speedup: None,
        }
    }

    fn head() -> ScalingHead {
        ScalingHead {
            scenario: "s.wave".into(),
            param: "dp".into(),
            steps: 10,
            warmup: 3,
            repeat: 1,
            cores: 2,
            thread_counts: vec![1, 2],
        }
    }

    #[test]
    fn speedup_is_the_one_thread_wall_time_over_this_one_at_the_same_spacing() {
        let rows = vec![row("20mm", 1, 2.0, 1000), row("20mm", 2, 1.0, 1000), row("10mm", 1, 16.0, 8000)];
        let r = ScalingReport::new(head(), rows);
        assert_eq!(r.rows[0].speedup, None);
        assert_eq!(r.rows[1].speedup, Some(2.0));
        assert_eq!(r.rows[2].speedup, None);
    }

    #[test]
    fn spread_is_max_over_min_and_the_largest_distance_from_the_mean() {
        let s = Spread::of(1, &[80.0, 100.0, 120.0]).unwrap();
        assert!((s.max_over_min - 1.5).abs() < 1e-12);
        assert!((s.mean_ns - 100.0).abs() < 1e-12);
        assert!((s.plus_minus_percent - 20.0).abs() < 1e-9);
        assert!(s.within_goal);
        assert!(!Spread::of(1, &[50.0, 100.0]).unwrap().within_goal);
        assert!(Spread::of(1, &[]).is_none());
    }

    #[test]
    fn markdown_has_a_row_per_run_and_a_spread_line_per_thread_count() {
        let rows = vec![row("20mm", 1, 2.0, 1000), row("20mm", 2, 1.0, 1000)];
        let md = ScalingReport::new(head(), rows).markdown();
        assert_eq!(md.lines().filter(|l| l.starts_with("| 20mm")).count(), 2, "{md}");
        assert!(md.contains("2.00×"), "{md}");
        assert!(md.contains("- 1 thread: cost per particle-step 200000 to 200000 ns, max/min 1.00"), "{md}");
        assert!(md.contains("- 2 threads:"), "{md}");
    }
}
