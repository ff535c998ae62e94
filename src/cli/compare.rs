//! `sphwave compare REFERENCE CANDIDATE [--rtol R] [--atol A] [--tolerance NAME=REL,ABS]`:
//! probe histories compared with tolerances (`validation::history`), a table per file.

use super::args::CompareArgs;
use super::Exit;
use crate::validation::history::{compare_files, pairs_to_compare, Tolerance, Tolerances};

pub fn compare(args: &CompareArgs) -> Exit {
    let valid = |x: f64| x >= 0.0 && x.is_finite();
    if !valid(args.rtol) || !valid(args.atol) {
        eprintln!("error: --rtol and --atol are tolerances: numbers ≥ 0");
        return Exit::Usage;
    }
    let mut tolerances =
        Tolerances { default: Tolerance { rel: args.rtol, abs: args.atol }, columns: Default::default() };
    for text in &args.tolerance {
        match Tolerances::parse_column(text) {
            Ok((name, t)) => {
                tolerances.columns.insert(name, t);
            }
            Err(e) => {
                eprintln!("error: --tolerance {e}");
                return Exit::Usage;
            }
        }
    }
    let pairs = match pairs_to_compare(&args.reference, &args.candidate) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };
    let mut all_within = true;
    for (reference, candidate) in pairs {
        match compare_files(&reference, &candidate, &tolerances) {
            Ok(c) => {
                println!("{}", c.table());
                all_within &= c.passed();
            }
            Err(e) => {
                println!("{e}: DIFFERENT\n");
                all_within = false;
            }
        }
    }
    if all_within {
        Exit::Success
    } else {
        Exit::Differs
    }
}
