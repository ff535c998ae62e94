//! The scenario parser on the canonical example and on broken inputs. Broken-input cases are
//! data: the text, the diagnostic kind expected first, and its line:column.

use sphwave::scenario::syntax::{Item, Value, ValueKind};
use sphwave::scenario::{parse, parse_value, DiagnosticKind, SourceFile, TOP_LEVEL_KEYWORDS};

fn parse_text(text: &str) -> (SourceFile, sphwave::scenario::syntax::Document, Vec<sphwave::scenario::Diagnostic>) {
    let source = SourceFile::new("test.wave", text);
    let (document, diagnostics) = parse(&source);
    (source, document, diagnostics)
}

fn canonical() -> SourceFile {
    let text = std::fs::read_to_string("scenarios/spheric_test1.wave").expect("canonical scenario");
    SourceFile::new("spheric_test1.wave", text)
}

fn entity<'d>(items: &'d [Item], keyword: &str, label: Option<&str>) -> &'d sphwave::scenario::syntax::Entity {
    items
        .iter()
        .find_map(|item| match item {
            Item::Entity(e)
                if e.keyword.text == keyword && label.is_none_or(|l| e.labels.last().is_some_and(|x| x.text == l)) =>
            {
                Some(e)
            }
            _ => None,
        })
        .unwrap_or_else(|| panic!("no `{keyword} {label:?}`"))
}

fn entry<'b>(block: &'b sphwave::scenario::syntax::Block, key: &str) -> &'b Value {
    &block.entries.iter().find(|e| e.key.text == key).unwrap_or_else(|| panic!("no `{key}`")).value
}

#[test]
fn canonical_scenario_parses_without_diagnostics() {
    let source = canonical();
    let (document, diagnostics) = parse(&source);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    // 1 title, 9 params, 14 entities, 8 variants.
    assert_eq!(document.items.len(), 1 + 9 + 14 + 8);
    assert!(matches!(&document.items[0], Item::Title { text, .. } if text.starts_with("SPHERIC Test 1")));
}

#[test]
fn canonical_scenario_tree_spot_checks() {
    let source = canonical();
    let (document, _) = parse(&source);
    let Some(Item::Param(dp)) = document.items.iter().find(|i| matches!(i, Item::Param(p) if p.name.text == "dp"))
    else {
        panic!("no param dp")
    };
    let ValueKind::Number { value, unit: Some(unit) } = &dp.value.kind else { panic!("{dp:?}") };
    assert_eq!((*value, unit.text.as_str(), source.slice(unit.span)), (12.0, "mm", "mm"));

    let water = entity(&document.items, "fluid", Some("water"));
    let ValueKind::Multiple { factor, of } = &entry(&water.body, "sound_speed").kind else { panic!() };
    assert!(matches!(&factor.kind, ValueKind::ParamRef(name) if name.text == "sound_factor"));
    assert_eq!(of.text, "max_speed");
    let density = entry(&water.body, "density");
    assert!(
        matches!(&density.kind, ValueKind::Number { value, unit: Some(u) } if *value == 1000.0 && u.text == "kg/m^3")
    );

    let solver = entity(&document.items, "solver", None);
    let ValueKind::Vector { elements, unit: Some(unit) } = &entry(&solver.body, "gravity").kind else { panic!() };
    assert_eq!((elements.len(), unit.text.as_str()), (3, "m/s^2"));
    assert!(matches!(elements[2].kind, ValueKind::Number { value, unit: None } if value == -9.81));
    assert!(matches!(&entry(&solver.body, "scheme").kind, ValueKind::ParamRef(name) if name.text == "scheme"));

    let output = entity(&document.items, "output", None);
    let ValueKind::Block(vtk) = &entry(&output.body, "vtk").kind else { panic!("vtk is no block") };
    let ValueKind::List(fields) = &entry(vtk, "fields").kind else { panic!() };
    let names: Vec<&str> = fields
        .iter()
        .map(|f| match &f.kind {
            ValueKind::Word { word, settings: None } => word.text.as_str(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(names, ["velocity", "pressure", "density", "body"]);

    let gate = entity(&document.items, "gate", Some("gate"));
    let ValueKind::Word { word, settings: Some(settings) } = &entry(&gate.body, "motion").kind else { panic!() };
    assert_eq!(word.text, "lift");
    assert!(matches!(&entry(settings, "opening_time").kind, ValueKind::ParamRef(p) if p.text == "gate_time"));

    let probe = entity(&document.items, "probe", Some("column_force"));
    assert_eq!(probe.labels.iter().map(|l| l.text.as_str()).collect::<Vec<_>>(), ["force", "column_force"]);

    let variants: Vec<&str> = document
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Entity(e) if e.keyword.text == "variant" => Some(e.labels[0].text.as_str()),
            _ => None,
        })
        .collect();
    assert_eq!(variants, ["A", "B", "C", "F", "H", "I", "J", "K"]);
    let j = entity(&document.items, "variant", Some("J"));
    assert_eq!(j.body.entries.len(), 4);
    assert!(
        matches!(&entry(&j.body, "gate_time").kind, ValueKind::Number { value, unit: Some(u) } if *value == 0.05 && u.text == "s")
    );
}

/// (what, text, first diagnostic's kind, its line, its column).
const BROKEN: &[(&str, &str, DiagnosticKind, usize, usize)] = &[
    ("empty file", "", DiagnosticKind::EmptyFile, 1, 1),
    ("only comments", "# a\n   # b\n\n", DiagnosticKind::EmptyFile, 1, 1),
    ("truncated in a block", "tank {\n  min = (0, 0, 0) m\n  max = (1", DiagnosticKind::UnexpectedEnd, 3, 11),
    ("truncated in a vector", "tank {\n  min = (0.9, 0.2", DiagnosticKind::UnexpectedEnd, 2, 18),
    ("truncated after =", "solver {\n  cfl =\n", DiagnosticKind::UnexpectedEnd, 2, 8),
    ("unknown keyword", "tank { }\ntnak { }\n", DiagnosticKind::UnknownKeyword, 2, 1),
    ("entity without keyword", "column { min = (0, 0, 0) m }", DiagnosticKind::UnknownKeyword, 1, 1),
    ("missing =", "tank {\n  max (1.6, 0.61, 0.75) m\n}", DiagnosticKind::UnexpectedToken, 2, 7),
    ("missing value before }", "solver { cfl = }", DiagnosticKind::UnexpectedToken, 1, 16),
    ("missing value at line end", "solver {\n  cfl =\n  end_time = 2 s\n}", DiagnosticKind::UnexpectedToken, 2, 8),
    ("missing param value", "param dp =\nparam x = 1", DiagnosticKind::UnexpectedToken, 1, 11),
    ("unbalanced }", "tank { }\n}\nsolver { }", DiagnosticKind::UnexpectedToken, 2, 1),
    ("unclosed block before next item", "tank {\n  a = 1\nobstacle column { }", DiagnosticKind::UnexpectedToken, 3, 1),
    ("bad number", "solver { cfl = 1.2.3 }", DiagnosticKind::InvalidNumber, 1, 16),
    ("overflowing number", "param x = 1e999", DiagnosticKind::InvalidNumber, 1, 11),
    ("unit with spaces", "fluid w { density = 1000 kg / m^3 }", DiagnosticKind::UnexpectedToken, 1, 29),
    ("unterminated string", "scenario \"abc\ntank { }", DiagnosticKind::UnexpectedToken, 1, 14),
    ("vector of four", "tank { min = (0, 0, 0, 0) m }", DiagnosticKind::InvalidValue, 1, 14),
    ("stray character", "tank { }\n@", DiagnosticKind::UnexpectedToken, 2, 1),
    ("lone brace", "{", DiagnosticKind::UnexpectedToken, 1, 1),
];

#[test]
fn broken_inputs_report_kind_and_position() {
    let mut failures = Vec::new();
    for &(what, text, kind, line, column) in BROKEN {
        let (source, _, diagnostics) = parse_text(text);
        let first = diagnostics.first().map(|d| (d.kind, source.line_col(d.span.start)));
        if first != Some((kind, (line, column))) {
            failures.push(format!("{what}: expected {kind:?} at {line}:{column}, got {diagnostics:#?}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn messages_speak_words_not_rule_names() {
    for &(what, text, ..) in BROKEN {
        let (_, _, diagnostics) = parse_text(text);
        for d in &diagnostics {
            assert!(!d.message.contains('_') || d.message.contains("`"), "{what}: {}", d.message);
            for rule_word in ["close_brace", "vector_element", "EOI", "param_decl", "quantity"] {
                assert!(!d.message.contains(rule_word), "{what}: {}", d.message);
            }
        }
    }
}

#[test]
fn hints_for_common_slips() {
    let cases: &[(&str, &str)] = &[
        ("tank { }\ntnak { }", "did you mean `tank`?"),
        ("column { }", "`column` is an obstacle: write `obstacle column { ... }`"),
        ("tank {\n  max (1, 2, 3) m\n}", "write `key = value`"),
        ("fluid w { density = 1000 kg / m^3 }", "write units without spaces: `kg/m^3`"),
        ("dp = 12 mm", "for a parameter, write `param dp = ...`"),
    ];
    for (text, hint) in cases {
        let (_, _, diagnostics) = parse_text(text);
        let hints: Vec<&String> = diagnostics.iter().flat_map(|d| &d.hints).collect();
        assert!(hints.iter().any(|h| h.contains(hint)), "{text:?}: {hints:?}");
    }
}

#[test]
fn truncated_block_labels_the_unclosed_brace() {
    let (source, _, diagnostics) = parse_text("output {\n  vtk { every = 20");
    let d = &diagnostics[0];
    assert_eq!(d.kind, DiagnosticKind::UnexpectedEnd);
    let labelled: Vec<(usize, usize)> = d.labels.iter().map(|l| source.line_col(l.span.start)).collect();
    assert_eq!(labelled, [(2, 7), (1, 8)]);
    assert!(d.labels.iter().all(|l| l.message == "this block is never closed"));
}

#[test]
fn two_errors_in_one_file_are_both_reported() {
    let text = "tank {\n  min = (0, 0, 0) m\n  max (1, 1, 1) m\n}\n\nwater w {\n  min = (0, 0, 0) m\n}\nsolver {\n  cfl = 1.2.3\n}\nprobe {\n  x =\n}\n";
    let (source, document, diagnostics) = parse_text(text);
    let found: Vec<(DiagnosticKind, (usize, usize))> =
        diagnostics.iter().map(|d| (d.kind, source.line_col(d.span.start))).collect();
    assert_eq!(
        found,
        [
            (DiagnosticKind::UnexpectedToken, (3, 7)),
            (DiagnosticKind::InvalidNumber, (10, 9)),
            (DiagnosticKind::UnexpectedToken, (13, 6)),
        ]
    );
    // The good item between the broken ones is in the tree; so is the solver, less its entry.
    assert_eq!(document.items.len(), 2);
}

#[test]
fn binary_garbage_is_not_utf8_and_still_parses() {
    let (source, diagnostic) = SourceFile::from_bytes("bin.wave", &[0x66, 0x6c, 0xff, 0xfe, 0x00]);
    let diagnostic = diagnostic.expect("NotUtf8");
    assert_eq!(diagnostic.kind, DiagnosticKind::NotUtf8);
    assert_eq!(source.line_col(diagnostic.span.start), (1, 3));
    let (_, diagnostics) = parse(&source);
    assert!(!diagnostics.is_empty());
    let (source, diagnostic) = SourceFile::from_bytes("bin.wave", b"tank {\n  a = 1\x80 }\n");
    assert_eq!(source.line_col(diagnostic.expect("NotUtf8").span.start), (2, 8));
    let _ = parse(&source);
}

#[test]
fn deep_nesting_is_rejected_without_overflowing_the_stack() {
    for (open, close) in [("{", "}"), ("(", ")"), ("[", "]")] {
        for prefix in ["", "tank { a = ", "param p = "] {
            let text = format!("{prefix}{}{}", open.repeat(100_000), close.repeat(100_000));
            let (_, _, diagnostics) = parse_text(&text);
            assert!(!diagnostics.is_empty(), "{prefix}{open}");
            assert!(parse_value(&open.repeat(100_000)).is_err());
        }
    }
    let (source, _, diagnostics) = parse_text(&format!("tank {{\n  a = {}", "[".repeat(1000)));
    assert!(diagnostics[0].message.contains("deeper than 64"), "{diagnostics:?}");
    assert_eq!(source.line_col(diagnostics[0].span.start), (2, 70));
}

#[test]
fn nesting_up_to_the_cap_parses() {
    let depth = 63;
    let text = format!("tank {{ {} }}", "a { ".repeat(depth - 1) + &"}".repeat(depth - 1));
    let (_, document, diagnostics) = parse_text(&text);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    assert_eq!(document.items.len(), 1);
}

#[test]
fn very_long_lines_are_fine() {
    let list = vec!["velocity"; 120_000].join(", ");
    let text =
        format!("output {{ fields = [{list}] }}\n# {}\nscenario \"{}\"", "x".repeat(1 << 20), "y".repeat(1 << 20));
    let (_, document, diagnostics) = parse_text(&text);
    assert!(diagnostics.is_empty(), "{:?}", diagnostics.first());
    assert_eq!(document.items.len(), 2);
}

/// (override text, expected value kind in words, unit text).
#[test]
fn command_line_values() {
    let number = |text: &str| match parse_value(text).map(|v| v.kind) {
        Ok(ValueKind::Number { value, unit }) => (value, unit.map(|u| u.text)),
        other => panic!("{text}: {other:?}"),
    };
    assert_eq!(number("10mm"), (10.0, Some("mm".into())));
    assert_eq!(number("10 mm"), (10.0, Some("mm".into())));
    assert_eq!(number(" 0.1 s "), (0.1, Some("s".into())));
    assert_eq!(number("1e-3 Pa*s"), (1e-3, Some("Pa*s".into())));
    assert_eq!(number("0.001 Pa·s"), (0.001, Some("Pa·s".into())));
    assert_eq!(number("-9.81"), (-9.81, None));
    assert!(
        matches!(parse_value("dynamic").map(|v| v.kind), Ok(ValueKind::Word { word, .. }) if word.text == "dynamic")
    );
    let v = parse_value("(0 s, 0.3 m)").expect("tuple");
    assert!(matches!(&v.kind, ValueKind::Vector { elements, unit: None } if elements.len() == 2));
    assert!(matches!(parse_value("[]").map(|v| v.kind), Ok(ValueKind::List(l)) if l.is_empty()));
    assert!(matches!(parse_value("[a, b,]").map(|v| v.kind), Ok(ValueKind::List(l)) if l.len() == 2));
    assert!(matches!(parse_value("10 x max_speed").map(|v| v.kind), Ok(ValueKind::Multiple { .. })));
    assert!(
        matches!(parse_value("10 xyz").map(|v| v.kind), Ok(ValueKind::Number { unit: Some(u), .. }) if u.text == "xyz")
    );
    let err = parse_value("1.2.3").unwrap_err();
    assert_eq!((err.kind, err.span.start), (DiagnosticKind::InvalidNumber, 0));
    let err = parse_value("10 mm extra").unwrap_err();
    assert_eq!((err.kind, err.span.start), (DiagnosticKind::UnexpectedToken, 6));
    assert_eq!(parse_value("").unwrap_err().kind, DiagnosticKind::UnexpectedEnd);
}

#[test]
fn grammar_and_parser_agree_on_the_keywords() {
    let grammar = include_str!("../grammar/scenario.pest");
    let rule = |name: &str| {
        grammar.split(&format!("{name} = _{{")).nth(1).and_then(|r| r.split("\n}").next()).expect("rule").to_string()
    };
    // The entity keywords, then the items `next_item` names itself (`"param" ~ !ident_char ...`).
    let entities = rule("entity_keyword_word");
    let mut in_grammar: Vec<&str> = entities.split('|').map(|k| k.trim().trim_matches('"')).collect();
    let next_item = rule("next_item");
    in_grammar.extend(next_item.split('"').collect::<Vec<_>>().windows(2).filter_map(|w| {
        (w[1].trim_start().starts_with("~ !ident_char") && w[0].chars().all(|c| c.is_ascii_lowercase())).then_some(w[0])
    }));
    let mut in_parser = TOP_LEVEL_KEYWORDS.to_vec();
    in_grammar.sort_unstable();
    in_parser.sort_unstable();
    assert_eq!(in_grammar, in_parser);
}

#[test]
fn regression_unit_hint_after_multibyte_char_did_not_panic() {
    // Found by the fuzz test: the spaced-unit hint sliced inside `·`.
    assert!(parse_value("\n0Pa·s^Pa·").is_err());
    let (_, _, diagnostics) = parse_text("fluid w { mu = 1 Pa·s ^ 2 }");
    assert!(!diagnostics.is_empty());
}

#[test]
fn a_word_value_that_is_a_keyword_may_be_followed_by_the_next_entry_on_its_line() {
    // Issue 15, item 1: the example scenarios name their gate `gate`, so this is what users write.
    for text in [
        "probe force f { body = gate  every = 1 ms }",
        "probe force f { body = gate every = 1 ms filter = triangular { width = 13 ms } }",
        "probe force f {\n  body = water\n  every = 1 ms\n}",
        "solver { boundary = probe  spacing = 12 mm }",
    ] {
        let (_, document, diagnostics) = parse_text(text);
        assert!(diagnostics.is_empty(), "{text}: {diagnostics:#?}");
        let Item::Entity(e) = &document.items[0] else { panic!("{text}: not an entity") };
        assert_eq!(e.body.entries.len(), if text.contains("filter") { 3 } else { 2 }, "{text}");
        assert!(matches!(&e.body.entries[0].value.kind, ValueKind::Word { .. }), "{text}: {:?}", e.body.entries[0]);
    }
    // A value that is missing before the next item is still caught there, not taken as a word.
    for text in [
        "solver { boundary =\ngate g { x = 1 m }",
        "solver { boundary =\nparam dp = 12 mm",
        "solver { boundary =\nscenario \"t\"",
        "solver { boundary =\ndimension 2",
    ] {
        let (source, _, diagnostics) = parse_text(text);
        let first = diagnostics.first().unwrap_or_else(|| panic!("{text}: no error"));
        assert!(first.message.contains("expected"), "{text}: {first:?}");
        assert!(source.line_col(first.span.start).0 <= 2, "{text}: {first:?}");
    }
}
