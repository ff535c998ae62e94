//! One line chart written as a PNG: a title, labelled axes, lines with a legend. The axes span
//! every line's data, so an experiment longer than the run is shown whole.

use std::path::Path;

use plotters::prelude::*;

use super::{font, PlotError};
use sphwave_core::math::Real;

/// Width of every plot [px].
pub const WIDTH: u32 = 1200;
/// Height of every plot [px].
pub const HEIGHT: u32 = 720;

/// One line of a chart.
pub struct Line<'a> {
    pub label: String,
    pub t: &'a [Real],
    pub v: &'a [Real],
    pub color: RGBColor,
    /// Stroke width [px].
    pub width: u32,
}

/// A chart: what it shows and in which units.
pub struct Figure<'a> {
    pub title: String,
    pub x_label: &'static str,
    pub y_label: &'static str,
    pub lines: Vec<Line<'a>>,
}

/// A light line for noisy raw data.
pub const LIGHT: RGBColor = RGBColor(150, 185, 235);
/// The simulation's main line.
pub const SIMULATION: RGBColor = RGBColor(20, 60, 170);
/// The experiment.
pub const EXPERIMENT: RGBColor = RGBColor(200, 50, 30);
/// Lines of several runs in one chart, told apart (none is the experiment's red).
pub const RUNS: [RGBColor; 8] = [
    RGBColor(20, 60, 170),
    RGBColor(40, 150, 60),
    RGBColor(150, 60, 170),
    RGBColor(230, 140, 20),
    RGBColor(20, 160, 170),
    RGBColor(120, 120, 120),
    RGBColor(170, 120, 60),
    RGBColor(0, 0, 0),
];

impl Figure<'_> {
    /// Draw the figure into `path` (created or replaced).
    pub fn draw(&self, path: &Path) -> Result<(), PlotError> {
        let fail = |message: String| PlotError::Draw { path: path.to_path_buf(), message };
        font::register().map_err(fail)?;
        self.draw_on(path).map_err(|e| fail(e.to_string()))
    }

    fn draw_on(&self, path: &Path) -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::new(path, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let points = |l: &Line| -> Vec<(f64, f64)> {
            l.t.iter().zip(l.v).map(|(&t, &v)| (t, v)).filter(|(t, v)| t.is_finite() && v.is_finite()).collect()
        };
        let data: Vec<Vec<(f64, f64)>> = self.lines.iter().map(points).collect();
        let (x0, x1) = span(data.iter().flatten().map(|p| p.0), 0.0);
        let (y0, y1) = span(data.iter().flatten().map(|p| p.1), 0.05);
        let mut chart = ChartBuilder::on(&root)
            .caption(&self.title, (font::FAMILY, 28))
            .margin(20)
            .x_label_area_size(60)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .label_style((font::FAMILY, 18))
            .axis_desc_style((font::FAMILY, 20))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (line, pts) in self.lines.iter().zip(data) {
            let style = ShapeStyle { color: line.color.to_rgba(), filled: false, stroke_width: line.width };
            chart
                .draw_series(LineSeries::new(pts, style))?
                .label(line.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 28, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((font::FAMILY, 18))
            .draw()?;
        root.present()?;
        Ok(())
    }
}

/// The range of `values` widened by `pad` of its length on each side; never empty.
fn span(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        return (lo - 1.0, hi + 1.0);
    }
    let d = (hi - lo) * pad;
    (lo - d, hi + d)
}
