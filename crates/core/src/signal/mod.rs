//! Time-series arithmetic shared by the probes and the plots: the seed's triangular-weighted
//! moving average and the cumulative impulse. Pure functions on slices; no I/O, no scene.

pub mod filter;
pub mod impulse;
