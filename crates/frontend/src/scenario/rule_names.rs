//! A readable name for every grammar rule, so that "expected ..." speaks in words, not in
//! rule names. The match has no wildcard: a new rule does not compile until it has a name.

use super::grammar::Rule;

/// What a user would call the thing a rule matches, for "expected X" messages.
pub(super) fn describe(rule: Rule) -> &'static str {
    match rule {
        Rule::EOI => "the end of the value",
        Rule::WHITESPACE => "a space",
        Rule::COMMENT => "a `#` comment",
        Rule::title_item | Rule::title => "a title such as `scenario \"Dam break\"`",
        Rule::param_item | Rule::param_decl => "a parameter such as `param dp = 12 mm`",
        Rule::entity_item | Rule::entity => "a block such as `tank { ... }`",
        Rule::value_only | Rule::value => "a value such as `12 mm`",
        Rule::kw_scenario => "`scenario`",
        Rule::kw_param => "`param`",
        Rule::dimension_item | Rule::dimension_decl => "a dimension such as `dimension 2`",
        Rule::kw_dimension => "`dimension`",
        Rule::entity_keyword => "a top-level keyword such as `tank` or `water`",
        Rule::label => "a name such as `column`",
        Rule::param_name => "a parameter name such as `dp`",
        Rule::block => "a block `{ ... }`",
        Rule::entry => "an entry such as `key = value`",
        Rule::key => "a key such as `density`",
        Rule::open_brace => "an opening `{`",
        Rule::close_brace => "a closing `}`",
        Rule::eq => "`=`",
        Rule::multiple => "a multiple such as `10 x max_speed`",
        Rule::arithmetic => "arithmetic such as `$x0 + 2 x $dp`",
        Rule::operand => "a number or `$name` between operators",
        Rule::operator => "`+`, `-`, `x` or `/`",
        Rule::factor => "a number or `$name` before `x`",
        Rule::multiple_of => "a reference quantity such as `max_speed`",
        Rule::quantity => "a number such as `12 mm`",
        Rule::number => "a number",
        Rule::exponent => "an exponent such as `e-3`",
        Rule::unit => "a unit such as `kg/m^3`",
        Rule::unit_atom => "a unit symbol such as `m`",
        Rule::unit_operator => "`*`, `·` or `/` between unit symbols",
        Rule::vector => "a vector such as `(0, 0, 1) m`",
        Rule::vector_body => "a vector such as `(0, 0, 1)`",
        Rule::vector_element => "a number or a `$name`",
        Rule::open_paren => "an opening `(`",
        Rule::close_paren => "a closing `)`",
        Rule::comma => "`,`",
        Rule::list => "a list such as `[velocity, pressure]`",
        Rule::open_bracket => "an opening `[`",
        Rule::close_bracket => "a closing `]`",
        Rule::string => "a string in double quotes",
        Rule::string_content => "the text of a string",
        Rule::close_quote => "a closing `\"`",
        Rule::param_ref => "a parameter reference such as `$dp`",
        Rule::param_ref_name => "a parameter name after `$`",
        Rule::word => "a word such as `open`",
        Rule::word_name => "a word such as `open`",
        Rule::ident_chars => "a name",
        Rule::ident_char => "a letter, digit or `_`",
        Rule::inline_space => "a space",
        Rule::trivia => "a space or a comment",
        Rule::next_item => "the next top-level item",
        Rule::entity_keyword_word => "a top-level keyword such as `tank` or `water`",
    }
}

/// "A", "A or B", "A, B or C", without repeats, in the order given.
pub(super) fn expected_list(rules: &[Rule]) -> String {
    let mut names: Vec<&str> = Vec::new();
    for &rule in rules {
        let name = describe(rule);
        if !names.contains(&name) {
            names.push(name);
        }
    }
    match names.split_last() {
        None => "something else".to_string(),
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}
