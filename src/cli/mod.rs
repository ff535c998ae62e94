//! The command line: `check`, `run`, `plot`, `score`, `waves`, `compare`, and the lab's `bench`, `scaling`, `study` and `stability`. `main.rs` only calls [`main`].

mod args;
mod check;
mod compare;
mod lab;
mod load;
mod plot;
mod progress;
mod run;
mod score;
mod setup;
mod summary;
mod waves;

pub use crate::scenario::{kind_name, render};
pub use args::{Cli, Command};

use clap::Parser;
use std::process::ExitCode;

/// How a command ended; each has its own exit status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    Success,
    /// The scenario has errors (exit 1).
    ScenarioErrors,
    /// The command line itself is wrong, or a file cannot be read (exit 2).
    Usage,
    /// A run stopped by Ctrl-C; what it wrote is kept (exit 3).
    Interrupted,
    /// A run that failed (a plugin fault, a file that cannot be written) (exit 4).
    RunFailed,
    /// A run the health monitor stopped: it went unstable (exit 5). Its outputs and a report
    /// (`failure.txt`) are kept.
    Unstable,
    /// `compare` found a value past its tolerance (exit 6).
    Differs,
    /// A bug inside sphwave (exit 70).
    Internal,
}

impl Exit {
    pub fn code(self) -> u8 {
        match self {
            Exit::Success => 0,
            Exit::ScenarioErrors => 1,
            Exit::Usage => 2,
            Exit::Interrupted => 3,
            Exit::RunFailed => 4,
            Exit::Unstable => 5,
            Exit::Differs => 6,
            Exit::Internal => 70,
        }
    }
}

/// Whether a panic is `println!`'s on a closed pipe (Rust ignores SIGPIPE, so the write fails
/// and the print panics with the error).
fn closed_stdout(info: &std::panic::PanicHookInfo) -> bool {
    let payload = info.payload();
    let message =
        payload.downcast_ref::<String>().map(String::as_str).or_else(|| payload.downcast_ref::<&str>().copied());
    message.is_some_and(|m| m.starts_with("failed printing to stdout") && m.contains("Broken pipe"))
}

/// Parse the arguments and run the command. A panic is caught here and reported as an
/// internal error, so none reaches a user as a backtrace.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    std::panic::set_hook(Box::new(|info| {
        // `sphwave check FILE | head`: the reader stopped reading, nothing is wrong. Leave as a
        // process killed by SIGPIPE leaves (status 141), without a word.
        if closed_stdout(info) {
            std::process::exit(141);
        }
        eprintln!("internal error in sphwave (please report it): {info}");
    }));
    let exit = std::panic::catch_unwind(|| match &cli.command {
        Command::Check(a) => check::check(a),
        Command::Run(a) => run::run(a),
        Command::Plot(a) => plot::plot(a),
        Command::Score(a) => score::score(a),
        Command::Waves(a) => waves::waves(a),
        Command::Compare(a) => compare::compare(a),
        Command::Bench(a) => lab::bench(a),
        Command::Scaling(a) => lab::scaling(a),
        Command::Study(a) => lab::study(a),
        Command::Stability(a) => lab::stability(a),
    })
    .unwrap_or(Exit::Internal);
    ExitCode::from(exit.code())
}
