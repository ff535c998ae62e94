//! Validation against experiments: simulated histories scored figure for figure the way the
//! project's independent checkers score them.

pub mod checker_format;
pub mod force_score;
pub mod reference_scores;
pub mod run_score;
