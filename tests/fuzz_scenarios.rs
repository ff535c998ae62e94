//! Property test: the parser never panics and every diagnostic span lies inside the text, on
//! char boundaries, whatever the input. Inputs are random and mutated scenarios from a
//! deterministic PRNG, so a failure reproduces. `SPHWAVE_FUZZ_CASES` sets the count and
//! `SPHWAVE_FUZZ_SEED` another seed.

use std::panic::{catch_unwind, AssertUnwindSafe};

use sphwave::scenario::{parse, parse_value, Diagnostic, SourceFile, Span};

/// Fixed, so that a failing case is the same on every run.
const SEED: u64 = 0x5eed_0f5a_2024_0001;

/// xorshift64*: small, deterministic, and no new dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

const VOCABULARY: &[&str] = &[
    "scenario",
    "param",
    "dimension",
    "dimension 2",
    "symmetry",
    "fluid",
    "plugin",
    "tank",
    "obstacle",
    "water",
    "gate",
    "solver",
    "probe",
    "output",
    "variant",
    "column",
    "tnak",
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    "=",
    ",",
    ";",
    "$",
    "$dp",
    " x ",
    "x",
    " + ",
    " - ",
    " / ",
    "$dp + 1 m",
    "$dp x 2",
    "#",
    "\"",
    "\"title\"",
    "^",
    "/",
    "*",
    "·",
    "é",
    "12",
    "-9.81",
    "1e-3",
    "1.2.3",
    "1e999",
    ".5",
    "0",
    "mm",
    "kg/m^3",
    "Pa*s",
    "Pa·s",
    "m/s^2",
    "s",
    "\n",
    " ",
    "\t",
    "\r\n",
    "max_speed",
    "open",
    "lift",
    "motion = sine { amplitude = 1 cm  period = 1 s  direction = x }",
    "sine",
    "motion = wave { height = 4 cm  period = 1.2 s  depth = 0.5 m  direction = x }",
    "wave",
    "shape = cylinder { axis = z  base = (0.5, 0.3, 0) m  radius = 5 cm  length = 0.3 m }",
    "shape = cylinder { center = (0.5, 0.1) m  radius = 5 cm }",
    "cylinder",
    "radius",
    "shape = polygon { points = [(1.0, 0) m, (1.5, 0) m, (1.5, 0.25) m] }",
    "shape = polygon { points = [(0, 0) m, (1, 1) m, (1, 0) m, (0, 1) m] }",
    "polygon",
    "shape = box { center = (0.96, 0.31, 0.375) m  size = (0.2, 0.12, 0.75) m  rotate = (0, 0, 30) deg }",
    "shape = box { center = (0.6, 0.1) m  size = (0.2, 0) m  rotate = 30 deg }",
    "points",
    "shape = mesh { file = \"meshes/column.stl\"  units = mm  translate = (0.9, 0.25, 0) m }",
    "shape = mesh { file = \"missing.stl\"  units = mm  rotate = (0, 0, 30) deg }",
    "mesh",
    "units = mm",
    "rotate",
    "translate",
    "wall_artificial_viscosity = 0.5",
    "height",
    "depth",
    "direction",
    "hinge = (0.45, 0, 0) m",
    "axis = y",
    "motion = sine { amplitude = 3 deg  period = 1 s  hinge = (0.45, 0) m }",
    "units = [s, deg]",
    "deg",
    "90 deg",
    "rad",
    "damping",
    "damping d { from = 1 m  to = 2 m }",
    "file = \"lift.csv\"",
    "units = [s, mm]",
    "\\",
    "\u{feff}",
    "∞",
];

/// The single place that runs the pipeline on one input; later layers join here.
fn check_one(text: &str) {
    let source = SourceFile::new("fuzz.wave", text);
    let outcome = catch_unwind(AssertUnwindSafe(|| parse(&source)));
    let Ok((document, diagnostics)) = outcome else {
        panic!("parse panicked on {text:?}");
    };
    for diagnostic in &diagnostics {
        check_spans(text, diagnostic);
        check_render(&source, diagnostic);
    }
    if diagnostics.iter().any(Diagnostic::is_error) {
        return;
    }
    BUILT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    // The meaning, and (for affordable scenes) the particle fill, must not panic either.
    let options = sphwave::scene::BuildOptions { name: "fuzz".into(), ..Default::default() };
    let built = catch_unwind(AssertUnwindSafe(|| sphwave::scene::build(&document, &options, catalog())));
    let Ok(outcome) = built else {
        panic!("scene::build panicked on {text:?}");
    };
    for diagnostic in &outcome.diagnostics {
        check_spans(text, diagnostic);
        check_render(&source, diagnostic);
    }
    if let (Some(scene), Some(layout)) = (outcome.scene, outcome.layout) {
        VALID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let filled = catch_unwind(AssertUnwindSafe(|| {
            let (fluid, boundary) = sphwave::particles::estimate_counts(&scene, &layout);
            if fluid + boundary < 200_000 {
                let p = sphwave::particles::fill(&scene, &layout);
                assert_eq!(p.fluid.positions.len(), fluid);
            }
        }));
        assert!(filled.is_ok(), "filling panicked on {text:?}");
    }
}

/// How many inputs reached the scene checks, and how many of those were valid scenes.
static BUILT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
static VALID: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The plugins built with the tests, found once.
fn catalog() -> &'static sphwave::plugin::HostCatalog {
    static CATALOG: std::sync::OnceLock<sphwave::plugin::HostCatalog> = std::sync::OnceLock::new();
    CATALOG.get_or_init(sphwave::plugin::HostCatalog::from_env)
}

fn check_render(source: &SourceFile, diagnostic: &Diagnostic) {
    let rendered = catch_unwind(AssertUnwindSafe(|| sphwave::scenario::render(diagnostic, source, &[])));
    assert!(rendered.is_ok(), "rendering panicked on {:?}: {diagnostic:?}", source.text);
}

/// `parse_value` on a snippet, as `--set NAME=SNIPPET` would pass it.
fn check_value(snippet: &str) {
    let outcome = catch_unwind(AssertUnwindSafe(|| parse_value(snippet)));
    match outcome {
        Ok(Err(diagnostic)) => check_spans(snippet, &diagnostic),
        Ok(Ok(_)) => {}
        Err(_) => panic!("parse_value panicked on {snippet:?}"),
    }
}

fn check_spans(text: &str, diagnostic: &Diagnostic) {
    let spans = std::iter::once(diagnostic.span).chain(diagnostic.labels.iter().map(|l| l.span));
    for Span { start, end } in spans {
        assert!(
            start <= end && end <= text.len() && text.is_char_boundary(start) && text.is_char_boundary(end),
            "span {start}..{end} outside or inside a char of {text:?}: {diagnostic:?}"
        );
    }
}

fn seeds() -> Vec<String> {
    let mut seeds: Vec<String> = std::fs::read_dir("scenarios")
        .expect("scenarios/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "wave"))
        .filter_map(|p| std::fs::read_to_string(p).ok())
        .collect();
    seeds.sort();
    assert!(!seeds.is_empty());
    seeds
}

/// Splits into words, spaces and single punctuation characters, so mutations act on tokens.
fn tokens(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    let mut kind_of_last = 0;
    for (i, c) in text.char_indices() {
        let kind = if c.is_alphanumeric() || c == '_' || c == '.' {
            1
        } else if c == ' ' {
            2
        } else {
            3
        };
        if i > start && (kind != kind_of_last || kind == 3) {
            out.push(&text[start..i]);
            start = i;
        }
        kind_of_last = kind;
    }
    out.push(&text[start..]);
    out
}

/// One mutation of `text` as bytes, which may leave invalid UTF-8 for `from_bytes` to decode.
fn mutate(rng: &mut Rng, text: &str) -> Vec<u8> {
    match rng.below(12) {
        9..=11 => change_values(rng, text).into_bytes(),
        0 => text.as_bytes()[..rng.below(text.len() + 1)].to_vec(),
        1 | 2 => {
            let mut toks: Vec<String> = tokens(text).into_iter().map(String::from).collect();
            for _ in 0..1 + rng.below(4) {
                let at = rng.below(toks.len() + 1);
                match rng.below(3) {
                    0 => toks.insert(at, rng.pick(VOCABULARY).to_string()),
                    1 if at < toks.len() => {
                        toks.remove(at);
                    }
                    _ if at + 1 < toks.len() => toks.swap(at, at + 1),
                    _ => {}
                }
            }
            toks.concat().into_bytes()
        }
        3 => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let at = rng.below(lines.len());
                if rng.below(2) == 0 {
                    lines.insert(at, lines[at]);
                } else {
                    lines.remove(at);
                }
            }
            lines.join("\n").into_bytes()
        }
        4 => {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..1 + rng.below(8) {
                let at = rng.below(bytes.len() + 1);
                bytes.insert(at, rng.next() as u8);
            }
            bytes
        }
        5 => (0..rng.below(200)).map(|_| *rng.pick(VOCABULARY)).collect::<String>().into_bytes(),
        6 => (0..rng.below(200)).map(|_| rng.next() as u8).collect(),
        7 => {
            let bracket = *rng.pick(&["{", "(", "[", "a { ", "[(", "x = {"]);
            let depth = [10, 63, 64, 65, 200, 5000][rng.below(6)];
            let at = rng.below(text.len() + 1);
            let mut bytes = text.as_bytes()[..at].to_vec();
            bytes.extend(bracket.repeat(depth).bytes());
            bytes.extend(&text.as_bytes()[at..]);
            bytes
        }
        _ => {
            // Splice two halves of the text at unrelated points.
            let (a, b) = (rng.below(text.len() + 1), rng.below(text.len() + 1));
            let mut bytes = text.as_bytes()[..a].to_vec();
            bytes.extend(&text.as_bytes()[b..]);
            bytes
        }
    }
}

/// Swap numbers, units and words for others of the same shape, so the syntax stays valid and
/// the scene checks (and the fill) see the damage.
fn change_values(rng: &mut Rng, text: &str) -> String {
    const NUMBERS: &[&str] = &["0", "-1", "1e9", "1e-9", "0.5", "3", "0.001", "-0.3", "1e300", "2"];
    const UNITS: &[&str] = &["m", "mm", "s", "ms", "kg", "kg/m^3", "Pa*s", "m/s", "m/s^2", "N", "Pa"];
    const WORDS: &[&str] = &[
        "open",
        "closed",
        "repulsive",
        "dynamic",
        "tait",
        "linear",
        "instant",
        "lift",
        "table",
        "column",
        "tank",
        "gate",
        "true",
        "false",
        "velocity",
        "spacing",
        "max_speed",
        "triangular",
        "x",
        "y",
        "mdbc",
        "x_min",
        "bottom",
    ];
    let mut toks: Vec<String> = tokens(text).into_iter().map(String::from).collect();
    for _ in 0..1 + rng.below(3) {
        if toks.is_empty() {
            break;
        }
        let at = rng.below(toks.len());
        let t = toks[at].as_str();
        if t.parse::<f64>().is_ok() {
            toks[at] = rng.pick(NUMBERS).to_string();
        } else if UNITS.contains(&t) {
            toks[at] = rng.pick(UNITS).to_string();
        } else if t.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) {
            toks[at] = rng.pick(WORDS).to_string();
        }
    }
    toks.concat()
}

/// A snippet of `text` between char boundaries, at most 40 bytes long.
fn snippet(rng: &mut Rng, text: &str) -> String {
    let start = rng.below(text.len() + 1);
    let end = (start + rng.below(40)).min(text.len());
    String::from_utf8_lossy(&text.as_bytes()[start..end]).into_owned()
}

#[test]
fn parser_survives_random_and_mutated_scenarios() {
    let cases: usize = std::env::var("SPHWAVE_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(3000);
    let seeds = seeds();
    let seed = std::env::var("SPHWAVE_FUZZ_SEED").ok().and_then(|n| n.parse().ok()).unwrap_or(SEED);
    let mut rng = Rng(seed | 1);
    let mut text = seeds[0].clone();
    for case in 0..cases {
        // Mostly mutate the last input again, so damage accumulates; sometimes start over.
        if case % 8 == 0 || text.len() > 200_000 {
            text = rng.pick(&seeds).clone();
        }
        let bytes = mutate(&mut rng, &text);
        let (source, not_utf8) = SourceFile::from_bytes("fuzz.wave", &bytes);
        if let Some(diagnostic) = &not_utf8 {
            check_spans(&source.text, diagnostic);
        }
        text = source.text;
        check_one(&text);
        check_value(&snippet(&mut rng, &text));
        let word = *rng.pick(VOCABULARY);
        check_value(word);
    }
    let built = BUILT.load(std::sync::atomic::Ordering::Relaxed);
    let valid = VALID.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!("{cases} cases: {built} reached the scene checks, {valid} were valid scenes");
}
