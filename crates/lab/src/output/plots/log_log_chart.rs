//! Scatter charts over logarithmic x and y axes, side by side in one PNG: a cost against an
//! error spanning decades (the speed–accuracy chart of `sphwave study`). Each point carries a
//! short label (its spacing, its variant) written beside it; a series can be joined by a line
//! when its points are one setting refined step by step.

use std::path::Path;

use plotters::prelude::*;

use super::figure::{HEIGHT, RUNS, WIDTH};
use super::{font, PlotError};

/// One point, with the text written beside it.
pub struct LabelledPoint {
    pub x: f64,
    pub y: f64,
    pub label: String,
}

/// Points drawn alike, named in the legend.
pub struct PointSeries {
    pub label: String,
    pub points: Vec<LabelledPoint>,
    /// Join the points in order by a line.
    pub joined: bool,
    /// Drawn as squares in black (another code's figures), not in the runs' colours.
    pub reference: bool,
}

/// One chart of the row.
pub struct LogLogPanel {
    pub title: String,
    pub y_label: &'static str,
    pub series: Vec<PointSeries>,
}

const STROKE: u32 = 2;
const DOT: i32 = 6;

/// Draw `panels` side by side into `path` (created or replaced). Points that cannot be shown
/// on a log axis (zero, negative, not finite) are left out.
pub fn draw_log_log_panels(path: &Path, x_label: &'static str, panels: &[LogLogPanel]) -> Result<(), PlotError> {
    let fail = |message: String| PlotError::Draw { path: path.to_path_buf(), message };
    font::register().map_err(fail)?;
    draw_on(path, x_label, panels).map_err(|e| fail(e.to_string()))
}

fn draw_on(path: &Path, x_label: &'static str, panels: &[LogLogPanel]) -> Result<(), Box<dyn std::error::Error>> {
    let width = WIDTH * panels.len().max(1) as u32 * 3 / 4;
    let root = BitMapBackend::new(path, (width, HEIGHT + 120)).into_drawing_area();
    root.fill(&WHITE)?;
    for (panel, area) in panels.iter().zip(root.split_evenly((1, panels.len().max(1)))) {
        draw_panel(&area, x_label, panel)?;
    }
    root.present()?;
    Ok(())
}

fn shown(p: &LabelledPoint) -> bool {
    p.x > 0.0 && p.y > 0.0 && p.x.is_finite() && p.y.is_finite()
}

/// The axis range around `values` (positive), widened by a margin in log space.
fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (0.1, 10.0);
    }
    (lo / 1.6, hi * 1.6)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    x_label: &'static str,
    panel: &LogLogPanel,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let points = || panel.series.iter().flat_map(|s| &s.points).filter(|p| shown(p));
    let (x0, x1) = log_range(points().map(|p| p.x));
    let (y0, y1) = log_range(points().map(|p| p.y));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (font::FAMILY, 26))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (x0..x1).log_scale().with_key_points(one_two_five(x0, x1)),
            (y0..y1).log_scale().with_key_points(one_two_five(y0, y1)),
        )?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label)
        .x_label_formatter(&|x| short_number(*x))
        .y_label_formatter(&|y| short_number(*y))
        .label_style((font::FAMILY, 18))
        .axis_desc_style((font::FAMILY, 20))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let mut run_colours = RUNS.iter().cycle();
    for series in &panel.series {
        let colour = if series.reference { BLACK } else { *run_colours.next().unwrap_or(&BLACK) };
        let pts: Vec<&LabelledPoint> = series.points.iter().filter(|p| shown(p)).collect();
        let coords: Vec<(f64, f64)> = pts.iter().map(|p| (p.x, p.y)).collect();
        let style = ShapeStyle { color: colour.to_rgba(), filled: true, stroke_width: STROKE };
        let legend = if series.joined {
            chart.draw_series(LineSeries::new(coords.clone(), style))?
        } else {
            chart.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        };
        let reference = series.reference;
        legend.label(series.label.as_str()).legend(move |(x, y)| {
            let marker: DynElement<_, _> = if reference {
                Rectangle::new([(x + 8, y - 6), (x + 20, y + 6)], colour.filled()).into_dyn()
            } else {
                Circle::new((x + 14, y), DOT, colour.filled()).into_dyn()
            };
            marker
        });
        for (p, &(x, y)) in pts.iter().zip(&coords) {
            let style = (font::FAMILY, 15).into_font().color(&colour);
            if reference {
                // Another code's labels are long: they go under the square, ending at it, so
                // one at the right edge stays inside the chart.
                let square = Rectangle::new([(-DOT, -DOT), (DOT, DOT)], colour.filled());
                let width = 8 * p.label.chars().count() as i32;
                let text = Text::new(p.label.clone(), (-width, 10), style);
                chart.draw_series(std::iter::once(EmptyElement::at((x, y)) + square + text))?;
            } else {
                chart.draw_series(std::iter::once(Circle::new((x, y), DOT, colour.filled())))?;
                // The label sits up and to the right of its point, in pixels.
                let text = Text::new(p.label.clone(), (8, -18), style);
                chart.draw_series(std::iter::once(EmptyElement::at((x, y)) + text))?;
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((font::FAMILY, 16))
        .draw()?;
    Ok(())
}

/// 1, 2 and 5 times the powers of ten within `lo..=hi`: the labelled ticks of a log axis
/// (plotters labels only some decades by itself).
fn one_two_five(lo: f64, hi: f64) -> Vec<f64> {
    let (first, last) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    (first..=last).flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e))).filter(|v| (lo..=hi).contains(v)).collect()
}

/// `0.05`, `2`, `300`, `5 k`: log axis labels, short enough not to collide.
fn short_number(v: f64) -> String {
    match v.abs() {
        a if a >= 1e3 => format!("{:.0} k", v / 1e3),
        a if a >= 1.0 => format!("{v:.0}"),
        a if a >= 0.1 => format!("{v:.1}"),
        a if a >= 0.01 => format!("{v:.2}"),
        _ => format!("{v:.0e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_axes_span_the_shown_points_with_a_margin() {
        let (lo, hi) = log_range([2.0, 50.0, 8.0].into_iter());
        assert!((lo - 2.0 / 1.6).abs() < 1e-12 && (hi - 80.0).abs() < 1e-9);
        assert_eq!(log_range(std::iter::empty()), (0.1, 10.0));
        assert!(!shown(&LabelledPoint { x: 1.0, y: 0.0, label: String::new() }));
        assert!(!shown(&LabelledPoint { x: f64::NAN, y: 1.0, label: String::new() }));
    }

    #[test]
    fn log_ticks_are_one_two_five_times_powers_of_ten() {
        assert_eq!(one_two_five(150.0, 3000.0), [200.0, 500.0, 1000.0, 2000.0]);
        assert_eq!(one_two_five(0.03, 0.3), [0.05, 0.1, 0.2]);
    }

    #[test]
    fn axis_numbers_stay_short() {
        assert_eq!(short_number(3000.0), "3 k");
        assert_eq!(short_number(300.0), "300");
        assert_eq!(short_number(0.25), "0.2");
        assert_eq!(short_number(0.05), "0.05");
    }
}
