//! `sphwave run FILE`: the entry the solver fills (WCSPH issue). Today it checks the scenario,
//! fills the particles and says plainly that stepping is not available yet.

use super::args::RunArgs;
use super::load::load;
use super::summary::print_summary;
use super::Exit;

pub fn run(args: &RunArgs) -> Exit {
    let loaded = match load(&args.scenario) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    print_summary(&loaded.scene, &loaded.source.name);
    eprintln!("error: this build of sphwave has no time stepping yet; `run` stops after the particle fill");
    Exit::NotAvailable
}
