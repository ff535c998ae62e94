//! Neighbour search: a uniform grid of cells at least 2h wide, particles sorted by cell.

mod grid;
pub use grid::{permute, CellGrid, BLOCK_ROWS};
