//! Another code's scores on the same benchmark, to set beside sphwave's runs (the issue's
//! DualSPHysics bar): read from a small CSV so the figures live with their provenance, in a
//! file, not in the code. One row per run of the other code:
//!
//! `label,wall_s,peak,plateau,impulse_0_6,impulse_1_2,impulse_2_0,nrmse`
//!
//! errors relative to the experiment (0.14 for +14 %), arrivals aligned; an empty cell is a
//! figure not measured. Lines starting with `#` are comments.

use std::path::Path;

use serde::Serialize;

use sphwave_core::math::Real;

const HEADER: [&str; 8] = ["label", "wall_s", "peak", "plateau", "impulse_0_6", "impulse_1_2", "impulse_2_0", "nrmse"];

/// One run of another code, as it was scored.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferenceScore {
    pub label: String,
    pub wall_time_s: Real,
    /// Relative errors (NaN: not measured).
    pub peak: Real,
    pub plateau: Real,
    /// At 0.6, 1.2 and 2.0 s.
    pub impulse: [Real; 3],
    pub nrmse: Real,
}

impl ReferenceScore {
    /// Every row of the CSV at `path`; an error names the file, line and what is wrong.
    pub fn read_all(path: &Path) -> Result<Vec<ReferenceScore>, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&text).map_err(|(line, why)| format!("{}:{line}: {why}", path.display()))
    }

    /// The rows of a CSV text, or (line number, what is wrong).
    pub fn parse(text: &str) -> Result<Vec<ReferenceScore>, (usize, String)> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let Some((n, header)) = lines.next() else { return Err((1, "no header line".into())) };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names != HEADER {
            return Err((n, format!("the header must be `{}`", HEADER.join(","))));
        }
        lines
            .map(|(n, line)| {
                let cells: Vec<&str> = line.split(',').map(str::trim).collect();
                if cells.len() != HEADER.len() {
                    return Err((n, format!("{} cells, the header has {}", cells.len(), HEADER.len())));
                }
                let number = |i: usize| -> Result<Real, (usize, String)> {
                    if cells[i].is_empty() {
                        return Ok(Real::NAN);
                    }
                    cells[i].parse().map_err(|_| (n, format!("`{}` ({}) is not a number", cells[i], HEADER[i])))
                };
                let wall_time_s = number(1)?;
                if !wall_time_s.is_finite() || wall_time_s <= 0.0 {
                    return Err((n, "wall_s must be a positive number of seconds".into()));
                }
                Ok(ReferenceScore {
                    label: cells[0].to_string(),
                    wall_time_s,
                    peak: number(2)?,
                    plateau: number(3)?,
                    impulse: [number(4)?, number(5)?, number(6)?],
                    nrmse: number(7)?,
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "label,wall_s,peak,plateau,impulse_0_6,impulse_1_2,impulse_2_0,nrmse";

    #[test]
    fn rows_are_read_with_empty_cells_as_not_measured() {
        let text = format!("# from issue 6\n{HEAD}\nother 20 mm,390,2.56,0.14,,0.147,0.108,0.22\n");
        let rows = ReferenceScore::parse(&text).unwrap();
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0].label, "other 20 mm");
        assert_eq!((rows[0].wall_time_s, rows[0].peak, rows[0].impulse[1]), (390.0, 2.56, 0.147));
        assert!(rows[0].impulse[0].is_nan());
    }

    #[test]
    fn a_bad_row_is_refused_with_its_line() {
        let bad_number = format!("{HEAD}\nx,390,lots,0,0,0,0,0\n");
        assert_eq!(ReferenceScore::parse(&bad_number).unwrap_err().0, 2);
        let short = format!("{HEAD}\nx,390\n");
        assert!(ReferenceScore::parse(&short).unwrap_err().1.contains("2 cells"));
        let no_time = format!("{HEAD}\nx,,1,1,1,1,1,1\n");
        assert!(ReferenceScore::parse(&no_time).unwrap_err().1.contains("wall_s"));
        assert!(ReferenceScore::parse("label,peak\n").unwrap_err().1.contains("header"));
    }
}
