//! Files a scenario names (`motion = table { file = "lift.csv"  units = [s, m] }`): where they
//! are read from, the bytes read (a run folder keeps a copy, so a resumed run reads the same),
//! and the two-column tables they hold, read with the `csv` crate.

use std::path::{Path, PathBuf};

use sphwave_core::math::Real;

/// Where a scenario's files are read from.
#[derive(Debug, Clone, Default, PartialEq)]
pub enum InputFiles {
    /// Nowhere (a scenario given as text): naming a file is an error.
    #[default]
    Unavailable,
    /// The folder of the scenario file, which the names are relative to.
    Beside(PathBuf),
    /// A run folder's `inputs/`, which holds the copies of a run's files under [`kept_name`].
    Kept(PathBuf),
}

/// A file a scenario read: its name as written and its bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct InputFile {
    pub written: String,
    pub bytes: Vec<u8>,
}

/// The folder in a run folder that holds the copies of the files its scenario read.
pub const KEPT_FOLDER: &str = "inputs";

/// The name a file written as `written` is kept under in a run folder's `inputs/`: the path's
/// parts joined by `_`, `..` spelled `up` (so a file from a parent folder stays inside).
pub fn kept_name(written: &str) -> String {
    written
        .split(['/', '\\'])
        .filter(|p| !p.is_empty() && *p != ".")
        .map(|p| if p == ".." { "up" } else { p })
        .collect::<Vec<_>>()
        .join("_")
}

impl InputFiles {
    /// The bytes of the file written as `written`, or why they cannot be had.
    pub fn read(&self, written: &str) -> Result<Vec<u8>, String> {
        let path: PathBuf = match self {
            InputFiles::Unavailable => {
                return Err("this scenario is not read from a file, so the files it names cannot be found".into())
            }
            InputFiles::Beside(dir) => dir.join(written),
            InputFiles::Kept(dir) => dir.join(kept_name(written)),
        };
        std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", shown(&path)))
    }
}

fn shown(path: &Path) -> String {
    path.display().to_string()
}

/// A table of (time, value) rows from CSV bytes: two numeric columns, times in `time_unit`
/// and values in `value_unit` (SI factors); `#` starts a comment, a first row that is not two
/// numbers is a header. Errors name the line.
pub fn read_table(bytes: &[u8], time_unit: Real, value_unit: Real) -> Result<Vec<(Real, Real)>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(bytes);
    let mut rows = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| format!("it is not CSV: {e}"))?;
        let line = record.position().map_or(k as u64 + 1, |p| p.line());
        let fields: Vec<&str> = record.iter().collect();
        let numbers: Vec<Option<Real>> = fields.iter().map(|f| f.parse::<Real>().ok()).collect();
        match numbers.as_slice() {
            [Some(t), Some(v)] if t.is_finite() && v.is_finite() => rows.push((t * time_unit, v * value_unit)),
            _ if k == 0 => continue, // a header
            _ => {
                return Err(format!(
                    "line {line} is `{}`: a row is two numbers, a time and a value, separated by a comma",
                    fields.join(",")
                ))
            }
        }
    }
    if rows.is_empty() {
        return Err("it holds no rows of two numbers".into());
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_reads_with_a_header_and_comments_and_scales_by_its_units() {
        let text = b"# measured lift\nt [s], lift [mm]\n0, 0\n0.05, 100\n 0.1 , 400 \n";
        let rows = read_table(text, 1.0, 1e-3).unwrap();
        assert_eq!(rows, vec![(0.0, 0.0), (0.05, 100.0 * 1e-3), (0.1, 400.0 * 1e-3)]);
    }

    #[test]
    fn a_bad_row_is_named_by_its_line() {
        let e = read_table(b"0, 0\n0.1, x\n", 1.0, 1.0).unwrap_err();
        assert!(e.contains("line 2") && e.contains("0.1,x"), "{e}");
        assert!(read_table(b"", 1.0, 1.0).unwrap_err().contains("no rows"));
    }

    #[test]
    fn a_kept_name_stays_inside_the_folder() {
        assert_eq!(kept_name("lift.csv"), "lift.csv");
        assert_eq!(kept_name("../data/gate/lift.csv"), "up_data_gate_lift.csv");
        assert_eq!(kept_name("./motions\\paddle.csv"), "motions_paddle.csv");
    }
}
