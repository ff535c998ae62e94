//! Charts over a logarithmic x axis, side by side in one PNG: for quantities measured at sizes
//! that grow by factors (particle counts of a spacing sweep). Each line is drawn with a dot at
//! every measured point, since the points are few and a line between them only guides the eye.

use std::path::Path;

use plotters::prelude::*;

use super::figure::{EXPERIMENT, HEIGHT, SIMULATION, WIDTH};
use super::{font, PlotError};

/// One measured line: `(x, y)` points in order of x.
pub struct PointLine {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// One chart of the row.
pub struct LogXPanel {
    pub title: String,
    pub y_label: &'static str,
    pub lines: Vec<PointLine>,
}

/// The lines' colours in turn: the probe plots' blue and red first, so the charts look alike.
const COLOURS: [RGBColor; 4] = [SIMULATION, EXPERIMENT, RGBColor(40, 140, 60), RGBColor(120, 60, 160)];
/// Stroke width of the lines [px].
const STROKE: u32 = 3;
/// Radius of the dots [px].
const DOT: i32 = 6;

/// Draw `panels` side by side into `path` (created or replaced); the y axes start at zero so a
/// spread reads as the share of the value it is.
pub fn draw_log_x_panels(path: &Path, x_label: &'static str, panels: &[LogXPanel]) -> Result<(), PlotError> {
    let fail = |message: String| PlotError::Draw { path: path.to_path_buf(), message };
    font::register().map_err(fail)?;
    draw_on(path, x_label, panels).map_err(|e| fail(e.to_string()))
}

fn draw_on(path: &Path, x_label: &'static str, panels: &[LogXPanel]) -> Result<(), Box<dyn std::error::Error>> {
    let width = WIDTH * panels.len().max(1) as u32 * 3 / 4;
    let root = BitMapBackend::new(path, (width, HEIGHT)).into_drawing_area();
    root.fill(&WHITE)?;
    for (panel, area) in panels.iter().zip(root.split_evenly((1, panels.len().max(1)))) {
        draw_panel(&area, x_label, panel)?;
    }
    root.present()?;
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    x_label: &'static str,
    panel: &LogXPanel,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let points = || panel.lines.iter().flat_map(|l| &l.points).filter(|(x, y)| *x > 0.0 && y.is_finite());
    let (x0, x1) = points().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &(x, _)| (lo.min(x), hi.max(x)));
    let (x0, x1) = if x0.is_finite() { (x0 / 1.3, x1 * 1.3) } else { (1.0, 10.0) };
    let y1 = points().map(|p| p.1).fold(0.0_f64, f64::max) * 1.15;
    let y1 = if y1 > 0.0 { y1 } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (font::FAMILY, 26))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d((x0..x1).log_scale(), 0.0..y1)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label)
        .x_label_formatter(&|x| if is_one_two_five(*x) { particle_count(*x) } else { String::new() })
        .y_label_formatter(&|y| if y1 >= 20.0 { format!("{y:.0}") } else { format!("{y:.1}") })
        .label_style((font::FAMILY, 18))
        .axis_desc_style((font::FAMILY, 20))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (line, &colour) in panel.lines.iter().zip(COLOURS.iter().cycle()) {
        let style = ShapeStyle { color: colour.to_rgba(), filled: false, stroke_width: STROKE };
        let pts: Vec<(f64, f64)> = line.points.iter().copied().filter(|(x, y)| *x > 0.0 && y.is_finite()).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), style))?
            .label(line.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 28, y)], style));
        chart.draw_series(pts.into_iter().map(|p| Circle::new(p, DOT, colour.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((font::FAMILY, 18))
        .draw()?;
    Ok(())
}

/// Whether `x` is 1, 2 or 5 times a power of ten: the log axis labels only those, so that the
/// labels of a decade's upper end do not run into each other.
fn is_one_two_five(x: f64) -> bool {
    if x <= 0.0 {
        return false;
    }
    let mantissa = x / 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0].iter().any(|m| (mantissa / m - 1.0).abs() < 0.01)
}

/// `20 k`, `1.5 M`: axis labels for particle counts.
fn particle_count(x: f64) -> String {
    if x >= 1e6 {
        let millions = format!("{:.3}", x / 1e6);
        format!("{} M", millions.trim_end_matches('0').trim_end_matches('.'))
    } else if x >= 1e3 {
        format!("{:.0} k", x / 1e3)
    } else {
        format!("{x:.0}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_one_two_five_times_a_power_of_ten_is_labelled() {
        assert!(is_one_two_five(20_000.0) && is_one_two_five(1e6) && is_one_two_five(500_000.0));
        assert!(!is_one_two_five(300_000.0) && !is_one_two_five(0.0) && !is_one_two_five(70_000.0));
    }

    #[test]
    fn particle_counts_are_labelled_in_thousands_and_millions() {
        assert_eq!(particle_count(20_000.0), "20 k");
        assert_eq!(particle_count(1_000_000.0), "1 M");
        assert_eq!(particle_count(1_500_000.0), "1.5 M");
        assert_eq!(particle_count(500.0), "500");
    }
}
