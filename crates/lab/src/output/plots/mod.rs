//! PNG plots of a run's probes, drawn from the CSV files the probes wrote (so a finished,
//! stopped or failed run can be redrawn at any time): force against time, cumulative impulse,
//! velocity against time, each with the experiment (`validation::experiment`) on the same axes
//! when its data is known.
//! Also the log-x charts of `sphwave scaling` and the log-log speed–accuracy chart of
//! `sphwave study`. Text is drawn with a font embedded in the binary;
//! no system font is looked up.

mod class_map;
mod error;
mod figure;
mod font;
mod log_log_chart;
mod log_x_chart;
mod probe_plots;
mod table;

pub use class_map::{draw_class_maps, Cell, ClassMap};
pub use error::PlotError;
pub use figure::{Figure, Line, EXPERIMENT, HEIGHT, RUNS, WIDTH};
pub use log_log_chart::{draw_log_log_panels, LabelledPoint, LogLogPanel, PointSeries};
pub use log_x_chart::{draw_log_x_panels, LogXPanel, PointLine};
pub use probe_plots::{plot_run, PlotReport};
pub use table::Table;
