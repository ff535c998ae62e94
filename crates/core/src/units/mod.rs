//! Physical quantities with dimensions: parsing unit text such as `kg/m^3` and converting to SI.

mod dimension;
mod parse;

pub use dimension::Dim;
pub use parse::{parse_unit, UnitError};

/// A value in SI units with its dimension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    pub value: f64,
    pub dim: Dim,
}

impl Quantity {
    pub fn new(value: f64, dim: Dim) -> Self {
        Quantity { value, dim }
    }
}

impl std::fmt::Display for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.dim.si_symbol() {
            "" => write!(f, "{}", self.value),
            sym => write!(f, "{} {}", self.value, sym),
        }
    }
}
