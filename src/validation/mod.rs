//! Validation against experiments: simulated histories scored figure for figure the way the
//! project's independent checkers score them.

pub mod force_score;
pub mod reference_scores;
