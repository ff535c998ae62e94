//! Waves in a flume scored against linear theory (`sphwave waves RUN_DIR`): each gauge's mean
//! height over its clean window against the wave maker's target, the celerity from the phase
//! lag between gauges against the dispersion relation, the mean level's change and drift, and
//! the reflection coefficient by Goda and Suzuki's two-gauge separation.

mod flume;
mod harmonic;
mod reflection;
mod run;

pub use flume::{score_flume, CelerityScore, Flume, FlumeScore, GaugeRecord, GaugeScore, ReflectionScore};
pub use harmonic::{fit_harmonic, zero_up_crossing_heights, Harmonic};
pub use reflection::{separate, wave_number_from_lag, IllPosed, Separated};
pub use run::{score_flume_run, FlumeError, FlumeRun};
