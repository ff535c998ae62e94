//! Whether one series' error-against-wall-time front lies below the others': for every run of
//! a series and every figure (impulse at 1.2 and 2.0 s, nrmse, peak; arrivals lined up), its
//! error beside the smallest error any run of another series reached in no more wall time.
//! Below that, the series buys more accuracy for the same time; above, the others do. Another
//! code's scores (`--reference`) are not counted: they were measured on their own terms.

use crate::markdown::{table, Align};

/// One run as the front compares it.
pub struct FrontPoint {
    pub series: String,
    pub point: String,
    pub wall_time_s: f64,
    /// |error| of each figure of `FIGURES`.
    pub errors: [f64; 4],
}

pub const FIGURES: [&str; 4] = ["impulse 1.2 s", "impulse 2.0 s", "nrmse", "peak"];

/// For `p` and figure `k`: the smallest error of another series' run with no more wall time,
/// and that run's "series point" (`None` when no other run was as cheap).
fn best_other<'a>(points: &'a [FrontPoint], p: &FrontPoint, k: usize) -> Option<(f64, &'a FrontPoint)> {
    points
        .iter()
        .filter(|q| q.series != p.series && q.wall_time_s <= p.wall_time_s && q.errors[k].is_finite())
        .map(|q| (q.errors[k], q))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The section, or nothing with fewer than two series.
pub fn section(points: &[FrontPoint]) -> String {
    let mut series: Vec<&str> = Vec::new();
    for p in points {
        if !series.contains(&p.series.as_str()) {
            series.push(&p.series);
        }
    }
    if series.len() < 2 {
        return String::new();
    }
    let mut md = String::from(
        "\n### Fronts\n\nEach run's |error| beside the smallest |error| of another series' run that took no \
         more wall time (`-`: none was as cheap). *below*: this run is the more accurate for its time.\n",
    );
    for name in series {
        let mine: Vec<&FrontPoint> = points.iter().filter(|p| p.series == name).collect();
        let mut below = 0;
        let mut compared = 0;
        let rows: Vec<Vec<String>> = mine
            .iter()
            .map(|p| {
                let mut row = vec![p.point.clone(), format!("{:.0}", p.wall_time_s)];
                for k in 0..FIGURES.len() {
                    row.push(match best_other(points, p, k) {
                        Some((other, q)) => {
                            compared += 1;
                            let mark = if p.errors[k] < other {
                                below += 1;
                                " below"
                            } else {
                                ""
                            };
                            format!("{} vs {} ({} {}){mark}", size(p.errors[k], k), size(other, k), q.series, q.point)
                        }
                        None => format!("{} vs -", size(p.errors[k], k)),
                    });
                }
                row
            })
            .collect();
        md.push_str(&format!("\n**{name}**: below the others' front in {below} of {compared} comparisons.\n\n"));
        let mut columns = vec![("run", Align::Left), ("wall [s]", Align::Right)];
        columns.extend(FIGURES.iter().map(|f| (*f, Align::Left)));
        md.push_str(&table(&columns, &rows));
    }
    md
}

/// An error as written in the table: a percentage, the nrmse as a number.
fn size(error: f64, k: usize) -> String {
    match (error.is_finite(), FIGURES[k]) {
        (false, _) => "n/a".into(),
        (true, "nrmse") => format!("{error:.3}"),
        _ => format!("{:.1} %", 100.0 * error),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(series: &str, name: &str, wall: f64, e: f64) -> FrontPoint {
        FrontPoint { series: series.into(), point: name.into(), wall_time_s: wall, errors: [e; 4] }
    }

    #[test]
    fn a_run_is_compared_with_the_others_no_dearer_than_it() {
        let points = [
            point("seed", "20mm", 50.0, 0.20),
            point("seed", "10mm", 600.0, 0.10),
            point("modern", "20mm", 300.0, 0.05),
            point("modern", "12mm", 2000.0, 0.03),
        ];
        // modern 20mm (300 s) meets only seed 20mm (50 s): below it.
        let (best, q) = best_other(&points, &points[2], 0).unwrap();
        assert_eq!((best, q.point.as_str()), (0.20, "20mm"));
        // seed 20mm (50 s) meets nothing as cheap.
        assert!(best_other(&points, &points[0], 0).is_none());
        let md = section(&points);
        assert!(md.contains("**modern**: below the others' front in 8 of 8 comparisons."), "{md}");
        assert!(md.contains("**seed**: below the others' front in 0 of 4 comparisons."), "{md}");
        assert!(section(&points[..2]).is_empty(), "one series has no front to compare with");
    }
}
