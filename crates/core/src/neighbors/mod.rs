//! Neighbour search: a uniform grid of cells at least 2h wide, particles sorted by cell.

mod grid;
mod permute;
pub use grid::{CellGrid, BLOCK_ROWS};
pub use permute::permute;
