//! One run of the sweep: `sphwave bench --json` in a child process of this same executable. A
//! fresh process per run makes its peak memory (`VmHWM`) its own and gives it its own thread
//! pool; its stderr (scenario warnings) is kept back and shown only when the run fails.

use std::fmt;
use std::path::Path;
use std::process::{Command, Stdio};

use crate::bench::BenchReport;
use sphwave_frontend::Changes;

/// What one child run is asked to do.
pub struct ChildRun<'a> {
    /// The `sphwave` executable.
    pub exe: &'a Path,
    pub file: &'a Path,
    pub changes: &'a Changes,
    /// `NAME=SPACING`, given after the other changes.
    pub spacing_set: String,
    pub threads: usize,
    pub steps: u64,
    pub warmup: u64,
}

/// Why a child run gave no report.
#[derive(Debug)]
pub enum ChildError {
    /// The executable could not be found or started.
    Spawn(String),
    /// It ended with a failure status (`None`: killed by a signal); the end of its stderr.
    Failed { code: Option<i32>, stderr_tail: String },
    /// It succeeded but its output is not a bench report.
    Output(String),
}

impl fmt::Display for ChildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChildError::Spawn(e) => write!(f, "cannot start sphwave bench: {e}"),
            ChildError::Failed { code: Some(c), stderr_tail } => write!(f, "exit status {c}{stderr_tail}"),
            ChildError::Failed { code: None, stderr_tail } => {
                write!(f, "killed by a signal (out of memory?){stderr_tail}")
            }
            ChildError::Output(e) => write!(f, "its report cannot be read: {e}"),
        }
    }
}

/// How many of the last stderr lines a failure shows: enough for a few diagnostics with carets.
const STDERR_LINES: usize = 40;

impl ChildRun<'_> {
    /// The arguments after the executable's name.
    pub fn args(&self) -> Vec<String> {
        let mut args = vec!["bench".to_string(), self.file.display().to_string()];
        if let Some(v) = &self.changes.variant {
            args.extend(["--variant".into(), v.clone()]);
        }
        for s in self.changes.set.iter().chain([&self.spacing_set]) {
            args.extend(["--set".into(), s.clone()]);
        }
        if self.changes.no_step_limit {
            args.push("--no-step-limit".into());
        }
        args.extend(["--steps".into(), self.steps.to_string(), "--warmup".into(), self.warmup.to_string()]);
        args.extend(["--threads".into(), self.threads.to_string(), "--json".into()]);
        args
    }

    /// Run it with `exe` and read its report.
    pub fn run(&self) -> Result<BenchReport, ChildError> {
        let exe = self.exe;
        let out = Command::new(exe)
            .args(self.args())
            .stdin(Stdio::null())
            .output()
            .map_err(|e| ChildError::Spawn(format!("{}: {e}", exe.display())))?;
        if !out.status.success() {
            return Err(ChildError::Failed { code: out.status.code(), stderr_tail: tail(&out.stderr) });
        }
        serde_json::from_slice(&out.stdout).map_err(|e| ChildError::Output(e.to_string()))
    }
}

/// The last lines of a child's stderr, each on its own indented line; empty when it wrote none.
fn tail(stderr: &[u8]) -> String {
    let text = String::from_utf8_lossy(stderr);
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let start = lines.len().saturating_sub(STDERR_LINES);
    lines[start..].iter().map(|l| format!("\n    {l}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spacing_comes_after_the_other_changes_so_it_wins() {
        let changes = Changes { set: vec!["boundary=dynamic".into()], variant: Some("A".into()), no_step_limit: false };
        let run = ChildRun {
            exe: Path::new("sphwave"),
            file: Path::new("s.wave"),
            changes: &changes,
            spacing_set: "dp=20mm".into(),
            threads: 2,
            steps: 10,
            warmup: 3,
        };
        let args = run.args().join(" ");
        assert_eq!(
            args,
            "bench s.wave --variant A --set boundary=dynamic --set dp=20mm --steps 10 --warmup 3 --threads 2 --json"
        );
    }

    #[test]
    fn a_failure_shows_the_last_lines_of_stderr_indented() {
        let stderr: String = (1..=50).map(|i| format!("line {i}\n\n")).collect();
        let e = ChildError::Failed { code: Some(4), stderr_tail: tail(stderr.as_bytes()) };
        let text = e.to_string();
        assert!(text.starts_with("exit status 4\n    line 11\n    line 12\n"), "{text}");
        assert!(text.ends_with("    line 50"), "{text}");
    }
}
