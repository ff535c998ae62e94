//! Probe histories compared with tolerances: a candidate CSV against a reference, row by row and
//! column by column, each column with its own relative and absolute tolerance. A value passes
//! when |candidate − reference| ≤ abs + rel · |reference|. This judges changes that legitimately
//! alter the last bits of a result (another order of summation, another compiler), where a
//! byte-identity test can only say "different". Rows are matched by index, and the two files
//! must have the same header and the same number of rows: a history cut short or sampled at
//! other times is a difference, not something to interpolate away.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::markdown::{table, Align};
use crate::output::plots::Table;

/// What a column may differ by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub rel: f64,
    pub abs: f64,
}

/// The tolerances of a comparison: one for every column, and any column by name.
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerances {
    pub default: Tolerance,
    pub columns: BTreeMap<String, Tolerance>,
}

impl Tolerances {
    pub fn of(&self, column: &str) -> Tolerance {
        self.columns.get(column).copied().unwrap_or(self.default)
    }

    /// `NAME=REL,ABS` (`fx=1e-6,1e-3`): one column's tolerance, for the command line.
    pub fn parse_column(text: &str) -> Result<(String, Tolerance), String> {
        let (name, values) =
            text.split_once('=').ok_or_else(|| format!("`{text}` is not NAME=REL,ABS (as in `fx=1e-6,1e-3`)"))?;
        let (rel, abs) = values
            .split_once(',')
            .ok_or_else(|| format!("`{text}`: give both tolerances, relative then absolute (`{name}=1e-6,1e-3`)"))?;
        let number = |s: &str| match s.trim().parse::<f64>() {
            Ok(x) if x >= 0.0 && x.is_finite() => Ok(x),
            _ => Err(format!("`{text}`: `{s}` is not a tolerance (a number ≥ 0)")),
        };
        Ok((name.trim().to_string(), Tolerance { rel: number(rel)?, abs: number(abs)? }))
    }
}

/// How one column compares.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnVerdict {
    pub name: String,
    pub tolerance: Tolerance,
    /// The largest |candidate − reference| and its row (from 0 after the header).
    pub worst_abs: (f64, usize),
    /// The largest share of the allowance used, |d| / (abs + rel |ref|), and its row: above 1
    /// fails. Infinite where the allowance is 0 and the values differ.
    pub worst_share: (f64, usize),
    /// Rows past the tolerance.
    pub failing_rows: usize,
}

/// Two histories compared.
#[derive(Debug, Clone, PartialEq)]
pub struct HistoryComparison {
    pub reference: PathBuf,
    pub candidate: PathBuf,
    pub rows: usize,
    pub columns: Vec<ColumnVerdict>,
}

impl HistoryComparison {
    pub fn passed(&self) -> bool {
        self.columns.iter().all(|c| c.failing_rows == 0)
    }

    /// A table for people: each column's tolerance, its worst difference and row, the share of
    /// the allowance used, the rows past it.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let verdict = if self.passed() { "within the tolerances" } else { "DIFFERENT" };
        let _ = writeln!(
            out,
            "{} against {}: {} rows, {verdict}\n",
            self.candidate.display(),
            self.reference.display(),
            self.rows
        );
        let header = [
            ("column", Align::Left),
            ("rel", Align::Right),
            ("abs", Align::Right),
            ("largest |difference|", Align::Right),
            ("at row", Align::Right),
            ("allowance used", Align::Right),
            ("rows past it", Align::Right),
        ];
        let rows: Vec<Vec<String>> = self
            .columns
            .iter()
            .map(|c| {
                vec![
                    c.name.clone(),
                    format!("{:.0e}", c.tolerance.rel),
                    format!("{:.0e}", c.tolerance.abs),
                    format!("{:.3e}", c.worst_abs.0),
                    c.worst_abs.1.to_string(),
                    format!("{:.3}", c.worst_share.0),
                    c.failing_rows.to_string(),
                ]
            })
            .collect();
        out.push_str(&table(&header, &rows));
        out
    }
}

/// Compare two tables already read.
pub fn compare_tables(
    reference: &Table,
    candidate: &Table,
    tolerances: &Tolerances,
) -> Result<Vec<ColumnVerdict>, String> {
    if reference.header != candidate.header {
        return Err(format!(
            "the headers differ: `{}` against the reference's `{}`",
            candidate.header.join(","),
            reference.header.join(",")
        ));
    }
    if reference.len() != candidate.len() {
        return Err(format!("{} rows against the reference's {}", candidate.len(), reference.len()));
    }
    let verdicts = reference
        .header
        .iter()
        .zip(reference.columns.iter().zip(&candidate.columns))
        .map(|(name, (r, c))| {
            let tolerance = tolerances.of(name);
            let mut v = ColumnVerdict {
                name: name.clone(),
                tolerance,
                worst_abs: (0.0, 0),
                worst_share: (0.0, 0),
                failing_rows: 0,
            };
            for (row, (&r, &c)) in r.iter().zip(c).enumerate() {
                let d = (c - r).abs();
                // A NaN on either side (and not on both) is a difference no tolerance covers.
                let d = if r.is_nan() && c.is_nan() {
                    0.0
                } else if d.is_nan() {
                    f64::INFINITY
                } else {
                    d
                };
                let allowance = tolerance.abs + tolerance.rel * r.abs();
                let share = if d == 0.0 {
                    0.0
                } else if allowance > 0.0 {
                    d / allowance
                } else {
                    f64::INFINITY
                };
                if d > v.worst_abs.0 {
                    v.worst_abs = (d, row);
                }
                if share > v.worst_share.0 {
                    v.worst_share = (share, row);
                }
                v.failing_rows += usize::from(share > 1.0);
            }
            v
        })
        .collect();
    Ok(verdicts)
}

/// Compare the CSV file `candidate` with `reference`.
pub fn compare_files(reference: &Path, candidate: &Path, tolerances: &Tolerances) -> Result<HistoryComparison, String> {
    let read = |p: &Path| Table::read(p).map_err(|e| e.to_string());
    let (r, c) = (read(reference)?, read(candidate)?);
    let columns = compare_tables(&r, &c, tolerances)
        .map_err(|e| format!("{} against {}: {e}", candidate.display(), reference.display()))?;
    Ok(HistoryComparison {
        reference: reference.to_path_buf(),
        candidate: candidate.to_path_buf(),
        rows: r.len(),
        columns,
    })
}

/// The probe CSV files two run folders (or two files) are compared by: each file of the
/// reference's `probes/` with the candidate's of the same name; a file the candidate lacks is
/// an error. Two files are compared as they are.
pub fn pairs_to_compare(reference: &Path, candidate: &Path) -> Result<Vec<(PathBuf, PathBuf)>, String> {
    if reference.is_file() && candidate.is_file() {
        return Ok(vec![(reference.to_path_buf(), candidate.to_path_buf())]);
    }
    let dir = reference.join("probes");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("cannot read {}: {e} (give two run folders, or two CSV files)", dir.display()))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".csv"))
        .collect();
    names.sort();
    if names.is_empty() {
        return Err(format!("{} holds no probe CSV file", dir.display()));
    }
    names
        .into_iter()
        .map(|n| {
            let theirs = candidate.join("probes").join(&n);
            match theirs.is_file() {
                true => Ok((dir.join(&n), theirs)),
                false => Err(format!("{} has no {n}, which the reference has", candidate.join("probes").display())),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        Table::parse(text).unwrap()
    }

    fn tolerances(rel: f64, abs: f64) -> Tolerances {
        Tolerances { default: Tolerance { rel, abs }, columns: BTreeMap::new() }
    }

    #[test]
    fn values_within_abs_plus_rel_times_the_reference_pass_and_others_fail() {
        let r = table("t,fx\n0,100\n1,200\n");
        // 200 · 1e-3 + 0.1 = 0.3 allowed at row 1; 0.25 used.
        let c = table("t,fx\n0,100\n1,200.25\n");
        let v = compare_tables(&r, &c, &tolerances(1e-3, 0.1)).unwrap();
        assert_eq!(v[1].failing_rows, 0);
        assert!((v[1].worst_share.0 - 0.25 / 0.3).abs() < 1e-9 && v[1].worst_share.1 == 1);
        let c = table("t,fx\n0,100\n1,200.35\n");
        let v = compare_tables(&r, &c, &tolerances(1e-3, 0.1)).unwrap();
        assert_eq!(v[1].failing_rows, 1);
        assert!((v[1].worst_abs.0 - 0.35).abs() < 1e-9);
    }

    #[test]
    fn a_column_has_its_own_tolerance_and_zero_allows_nothing() {
        let r = table("t,fx\n0,1\n");
        let c = table("t,fx\n1e-15,1.5\n");
        let mut tol = tolerances(0.0, 0.0);
        tol.columns.insert("fx".into(), Tolerance { rel: 1.0, abs: 0.0 });
        let v = compare_tables(&r, &c, &tol).unwrap();
        assert_eq!((v[0].failing_rows, v[1].failing_rows), (1, 0));
        assert!(v[0].worst_share.0.is_infinite());
    }

    #[test]
    fn another_header_another_length_or_a_nan_is_a_difference() {
        let r = table("t,fx\n0,1\n1,2\n");
        assert!(compare_tables(&r, &table("t,fy\n0,1\n1,2\n"), &tolerances(1.0, 1.0)).unwrap_err().contains("headers"));
        assert!(compare_tables(&r, &table("t,fx\n0,1\n"), &tolerances(1.0, 1.0)).unwrap_err().contains("1 rows"));
        let v = compare_tables(&r, &table("t,fx\n0,NaN\n1,2\n"), &tolerances(1.0, 1.0)).unwrap();
        assert_eq!(v[1].failing_rows, 1);
    }

    #[test]
    fn a_column_tolerance_is_read_from_name_rel_abs() {
        assert_eq!(
            Tolerances::parse_column("fx=1e-6,0.001").unwrap(),
            ("fx".into(), Tolerance { rel: 1e-6, abs: 1e-3 })
        );
        assert!(Tolerances::parse_column("fx=1e-6").unwrap_err().contains("both"));
        assert!(Tolerances::parse_column("fx").unwrap_err().contains("NAME=REL,ABS"));
        assert!(Tolerances::parse_column("fx=-1,0").unwrap_err().contains("not a tolerance"));
    }
}
