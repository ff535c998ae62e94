//! A run telling how it goes: simulated time against the end time, dt and what limits it,
//! throughput and time left. On a terminal, an indicatif bar redrawn at most ten times a second;
//! elsewhere (CI, pipes, or `SPHWAVE_PROGRESS=plain`) a plain line to stderr every few seconds
//! (`SPHWAVE_PROGRESS_EVERY_S`, 5 by default), so logs stay free of escape codes and redraws.

use crate::solver::StepLimit;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Environment variable: `plain` asks for plain lines even on a terminal.
pub const PROGRESS_ENV: &str = "SPHWAVE_PROGRESS";
/// Environment variable: seconds between plain lines.
pub const PROGRESS_EVERY_ENV: &str = "SPHWAVE_PROGRESS_EVERY_S";

const PLAIN_EVERY: Duration = Duration::from_secs(5);
const BAR_EVERY: Duration = Duration::from_millis(100);
/// The bar counts simulated time in microseconds: fine enough for any end time a run has.
const BAR_UNITS_PER_SECOND: f64 = 1e6;

pub struct Progress {
    end: f64,
    particles: usize,
    started: Instant,
    last: Instant,
    every: Duration,
    /// `None`: plain lines.
    bar: Option<ProgressBar>,
}

impl Progress {
    /// Choose, once, a bar or plain lines for a run to `end` seconds over `particles` particles.
    pub fn new(end: f64, particles: usize) -> Self {
        let wants_plain = std::env::var(PROGRESS_ENV).is_ok_and(|v| v.trim().eq_ignore_ascii_case("plain"));
        let bar = (std::io::stderr().is_terminal() && !wants_plain).then(|| new_bar(end));
        let every = if bar.is_some() { BAR_EVERY } else { plain_interval() };
        let now = Instant::now();
        Progress { end, particles, started: now, last: now, every, bar }
    }

    /// Call after every step; does nothing but read the clock until the next report is due.
    pub fn update(&mut self, time: f64, steps: u64, dt: f64, limit: StepLimit) {
        if self.last.elapsed() < self.every {
            return;
        }
        self.last = Instant::now();
        let wall = self.started.elapsed().as_secs_f64();
        let rate = self.particles as f64 * steps as f64 / wall.max(1e-9);
        let left = if time > 0.0 { wall * (self.end - time) / time } else { f64::NAN };
        let limit = limit_name(limit);
        match &self.bar {
            Some(bar) => {
                bar.set_position(bar_units(time));
                bar.set_message(format!(
                    "t = {time:.4} / {:.4} s  step {steps}  dt {dt:.3e} s ({limit})  {rate:.3e} particle-steps/s  ETA {}",
                    self.end,
                    eta(left)
                ));
            }
            None => eprintln!(
                "t = {time:.4} / {:.4} s  step {steps}  dt {dt:.3e} s ({limit})  {rate:.3e} particle-steps/s  about {left:.0} s left",
                self.end
            ),
        }
    }

    /// A line for the user while the run goes on (a health warning), above the bar if any.
    pub fn note(&self, line: &str) {
        match &self.bar {
            Some(bar) => bar.println(line),
            None => eprintln!("{line}"),
        }
    }

    /// Take the bar off the terminal, before the run's summary is printed.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

fn new_bar(end: f64) -> ProgressBar {
    let style = ProgressStyle::with_template("{bar:30.cyan/blue} {percent:>3}%  {wide_msg}")
        .expect("the template is valid")
        .progress_chars("=> ");
    ProgressBar::with_draw_target(Some(bar_units(end)), ProgressDrawTarget::stderr()).with_style(style)
}

fn bar_units(time: f64) -> u64 {
    (time.max(0.0) * BAR_UNITS_PER_SECOND).round() as u64
}

/// Seconds between plain lines: `SPHWAVE_PROGRESS_EVERY_S` when it is a number ≥ 0, else 5.
fn plain_interval() -> Duration {
    match std::env::var(PROGRESS_EVERY_ENV) {
        Err(_) => PLAIN_EVERY,
        Ok(text) => match text.trim().parse::<f64>() {
            Ok(s) if s.is_finite() && s >= 0.0 => Duration::from_secs_f64(s),
            _ => {
                eprintln!("warning: {PROGRESS_EVERY_ENV}=`{text}` is not a number of seconds; using 5");
                PLAIN_EVERY
            }
        },
    }
}

fn limit_name(limit: StepLimit) -> &'static str {
    match limit {
        StepLimit::Acoustic => "sound",
        StepLimit::Viscous => "viscosity",
        StepLimit::BodyForce => "acceleration",
    }
}

/// Time left as `1h02m`, `3m05s` or `42s`; `?` before there is anything to go on.
fn eta(seconds: f64) -> String {
    if !seconds.is_finite() || seconds < 0.0 {
        return "?".into();
    }
    let s = seconds.round() as u64;
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, sec) => format!("{sec}s"),
        (0, min, sec) => format!("{min}m{sec:02}s"),
        (h, min, _) => format!("{h}h{min:02}m"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eta_reads_in_hours_minutes_seconds() {
        assert_eq!(eta(f64::NAN), "?");
        assert_eq!(eta(42.4), "42s");
        assert_eq!(eta(185.0), "3m05s");
        assert_eq!(eta(3720.0), "1h02m");
    }
}
