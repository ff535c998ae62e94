//! Reads back the numeric CSV files the probes write (`output::csv`): one header row, then rows
//! of numbers. A last line cut short (a run killed mid-write) is dropped, not an error.

use std::path::Path;

use super::PlotError;
use sphwave_core::math::Real;

/// A CSV file of numbers, by column.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub columns: Vec<Vec<Real>>,
}

impl Table {
    /// Read `path`; every full row must have as many numbers as the header has names.
    pub fn read(path: &Path) -> Result<Table, PlotError> {
        let text = std::fs::read_to_string(path).map_err(PlotError::io(path))?;
        Self::parse(&text).map_err(|(line, message)| PlotError::Format { path: path.to_path_buf(), line, message })
    }

    /// Parse the text of a CSV file; an error carries its line number (from 1).
    pub fn parse(text: &str) -> Result<Table, (usize, String)> {
        let mut lines = text.lines().enumerate();
        let header: Vec<String> = match lines.next() {
            Some((_, h)) if !h.trim().is_empty() => h.split(',').map(|s| s.trim().to_string()).collect(),
            _ => return Err((1, "no header row".into())),
        };
        let mut columns = vec![Vec::new(); header.len()];
        let complete = text.ends_with('\n');
        let count = text.lines().count();
        for (i, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let values: Result<Vec<Real>, _> = line.split(',').map(|s| s.trim().parse::<Real>()).collect();
            match values {
                Ok(v) if v.len() == header.len() => columns.iter_mut().zip(v).for_each(|(c, x)| c.push(x)),
                // The row being written when the run stopped.
                _ if !complete && i + 1 == count => break,
                Ok(v) => return Err((i + 1, format!("{} values in a row of {} columns", v.len(), header.len()))),
                Err(e) => return Err((i + 1, format!("not a number: {e}"))),
            }
        }
        Ok(Table { header, columns })
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[Real]> {
        self.header.iter().position(|h| h == name).map(|i| self.columns[i].as_slice())
    }

    /// Whether the header is exactly `names`.
    pub fn has_header(&self, names: &[&str]) -> bool {
        self.header.len() == names.len() && self.header.iter().zip(names).all(|(a, b)| a == b)
    }

    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_cut_short_at_the_end_is_dropped() {
        let t = Table::parse("t,fx\n0,1\n0.1,2\n0.2,").unwrap();
        assert_eq!(t.column("fx").unwrap(), &[1.0, 2.0]);
    }

    #[test]
    fn a_short_row_inside_the_file_is_an_error_with_its_line() {
        assert_eq!(Table::parse("t,fx\n0,1\n0.1\n0.2,3\n").unwrap_err().0, 3);
    }
}
