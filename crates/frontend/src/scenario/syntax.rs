//! The syntax tree of a `.wave` scenario, with a span on every node.
//!
//! It records what was written, not what it means: units are still text, `$name` references are
//! still unresolved and keys inside blocks are not checked. The scene layer gives them meaning.

use super::diagnostic::Span;

/// An identifier as written, with its span.
#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    pub text: String,
    pub span: Span,
}

/// A whole file: its top-level items in order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Document {
    pub items: Vec<Item>,
}

/// A top-level item.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `scenario "A title"`: a human-readable title for reports.
    Title { text: String, span: Span },
    /// `param NAME = VALUE`: a named value that `--set NAME=VALUE` may override.
    Param(ParamDecl),
    /// `dimension 2`: how many space dimensions the scene has (2: the x-z plane; 3 unless given).
    Dimension { value: Value, span: Span },
    /// `KEYWORD LABEL* { ... }`: `tank { }`, `obstacle column { }`, `probe force f { }`.
    Entity(Entity),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParamDecl {
    pub name: Ident,
    pub value: Value,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Entity {
    /// One of the top-level keywords (`tank`, `fluid`, `obstacle`, ...).
    pub keyword: Ident,
    /// Words between the keyword and the block: a kind and/or a name.
    pub labels: Vec<Ident>,
    pub body: Block,
    pub span: Span,
}

/// `{ entry* }`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Block {
    pub entries: Vec<Entry>,
    pub span: Span,
}

/// `key = value`, or `key { ... }` which is the same as `key = { ... }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub key: Ident,
    pub value: Value,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    pub kind: ValueKind,
    pub span: Span,
}

/// A unit as written after a number or vector: `mm`, `kg/m^3`, `Pa*s`, `m/s^2`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitText {
    pub text: String,
    pub span: Span,
}

/// An operator of an arithmetic value, with where it was written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operator {
    pub op: Op,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Add,
    Subtract,
    Multiply,
    Divide,
}

impl Op {
    pub fn symbol(self) -> &'static str {
        match self {
            Op::Add => "+",
            Op::Subtract => "-",
            Op::Multiply => "x",
            Op::Divide => "/",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ValueKind {
    /// `12 mm`, `0.3`, `-9.81 m/s^2`.
    Number { value: f64, unit: Option<UnitText> },
    /// `(0.9, 0.25, 0) m` or `(0 s, 0.3 m)`: elements are numbers or `$refs`; a trailing unit
    /// applies to every element written without one.
    Vector { elements: Vec<Value>, unit: Option<UnitText> },
    /// `10 x max_speed`, `1.3 x spacing`, `$sound_factor x max_speed`: a factor times a named
    /// reference quantity. The factor is a unitless `Number` or a `ParamRef`.
    Multiple { factor: Box<Value>, of: Ident },
    /// `open`, `repulsive`, `lift { opening_time = 0.1 s }`: a word, optionally with settings.
    Word { word: Ident, settings: Option<Block> },
    /// `"SPHERIC Test 1"`.
    Text(String),
    /// `[velocity, pressure]` or `[(0 s, 0 m), (0.1 s, 0.3 m)]`.
    List(Vec<Value>),
    /// `$x0 + 2 x $dp`: operands (numbers with their units, or `$refs`) joined by operators, as
    /// written, left to right; the scene layer applies the precedence (`x`, `/` before `+`, `-`).
    Arithmetic { first: Box<Value>, rest: Vec<(Operator, Value)> },
    /// `$dp`: the value of a declared parameter.
    ParamRef(Ident),
    /// `{ ... }` after a key.
    Block(Block),
}
