//! `sphwave check FILE`: validate and summarise.

use super::args::ScenarioArgs;
use super::load::load;
use super::summary::print_summary;
use super::Exit;

pub fn check(args: &ScenarioArgs) -> Exit {
    match load(args) {
        Ok(loaded) => {
            print_summary(&loaded.scene, &loaded.layout, &loaded.source.name);
            let w = loaded.warnings.len();
            println!("ok: the scenario is valid ({w} warning{})", if w == 1 { "" } else { "s" });
            Exit::Success
        }
        Err(exit) => exit,
    }
}
