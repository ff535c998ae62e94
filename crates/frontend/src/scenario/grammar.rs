//! The pest grammar of `.wave` files, compiled into a `Rule` enum and a parser.

use pest_derive::Parser;

/// Generated from `grammar/scenario.pest`; see that file for the language.
#[derive(Parser)]
#[grammar = "../../../grammar/scenario.pest"]
pub(super) struct ScenarioGrammar;
