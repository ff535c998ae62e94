//! Validation against experiments: simulated histories scored figure for figure the way the
//! project's independent checkers score them; the SPHERIC Test 1 data prepared as they prepare
//! it (`experiment`); probe histories compared with tolerances (`history`).

pub mod checker_format;
pub mod experiment;
pub mod force_score;
pub mod history;
pub mod noise;
pub mod reference_scores;
pub mod run_score;
pub mod waves;
