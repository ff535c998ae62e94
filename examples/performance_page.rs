//! A developer's task, not a user command: write docs/performance.md from its template and the
//! measured JSON files. `scripts/performance_report.sh` measures them and then runs
//!     cargo run --release --example performance_page -- --template T --data DIR --out PAGE
//! Each template line `<!-- sphwave:KIND FILE... -->` is replaced by the tables (or image) of
//! those files; a file not measured yet leaves a marked placeholder.

use std::path::PathBuf;
use std::process::ExitCode;

use sphwave::lab::performance_page::write_page;

const USAGE: &str = "usage: performance_page --template FILE --data DIR --out FILE";

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let (mut template, mut data, mut out) = (None, None, None);
    while let Some(flag) = args.next() {
        let slot = match flag.as_str() {
            "--template" => &mut template,
            "--data" => &mut data,
            "--out" => &mut out,
            _ => {
                eprintln!("error: unknown argument `{flag}`\n{USAGE}");
                return ExitCode::from(2);
            }
        };
        *slot = args.next().map(PathBuf::from);
    }
    let (Some(template), Some(data), Some(out)) = (template, data, out) else {
        eprintln!("error: all three are needed\n{USAGE}");
        return ExitCode::from(2);
    };
    match write_page(&template, &data, &out) {
        Ok(missing) => {
            for m in &missing {
                eprintln!("warning: not measured yet: {} (a placeholder stands in its place)", m.display());
            }
            println!("wrote     {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
