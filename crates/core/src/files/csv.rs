//! A small buffered CSV writer for time series. Rows are flushed to disk at least once a second
//! of wall time or every `FLUSH_ROWS` rows, so a run that is stopped keeps what it wrote.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::math::Real;

/// Rows written between two forced flushes, whatever the wall time.
const FLUSH_ROWS: usize = 4096;
/// Longest wall time a written row may wait in the buffer.
const FLUSH_EVERY: Duration = Duration::from_secs(1);

/// A CSV file of numbers with a fixed header.
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    columns: usize,
    rows_since_flush: usize,
    last_flush: Instant,
}

impl CsvWriter {
    /// Create (or truncate) `path` and write the header row.
    pub fn create(path: &Path, header: &[&str]) -> io::Result<Self> {
        let file = File::create(path).map_err(|e| with_path(e, "cannot create", path))?;
        let mut w = CsvWriter {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
            columns: header.len(),
            rows_since_flush: 0,
            last_flush: Instant::now(),
        };
        writeln!(w.out, "{}", header.join(",")).map_err(|e| with_path(e, "cannot write", path))?;
        Ok(w)
    }

    /// Open the CSV a checkpoint saw at `path`, cut back to the `len` bytes it had then (rows
    /// written after the checkpoint are dropped, to be written again), to go on appending.
    pub fn resume(path: &Path, columns: usize, len: u64) -> io::Result<Self> {
        use std::io::{Seek, SeekFrom};
        let mut file =
            std::fs::OpenOptions::new().write(true).open(path).map_err(|e| with_path(e, "cannot open", path))?;
        let now = file.metadata().map_err(|e| with_path(e, "cannot read", path))?.len();
        if now < len {
            return Err(io::Error::new(
                io::ErrorKind::UnexpectedEof,
                format!(
                    "{} holds {now} bytes, the checkpoint saw {len}: it was cut after the checkpoint",
                    path.display()
                ),
            ));
        }
        file.set_len(len).map_err(|e| with_path(e, "cannot cut", path))?;
        file.seek(SeekFrom::End(0)).map_err(|e| with_path(e, "cannot seek in", path))?;
        Ok(CsvWriter {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
            columns,
            rows_since_flush: 0,
            last_flush: Instant::now(),
        })
    }

    /// Flush, then the file's length in bytes: where a resumed run cuts it back to.
    pub fn flushed_len(&mut self) -> io::Result<u64> {
        self.flush()?;
        self.out.get_ref().metadata().map(|m| m.len()).map_err(|e| with_path(e, "cannot read", &self.path))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Append one row. Numbers are written in Rust's shortest round-trip form, so reading the
    /// file back gives the very same `f64`s.
    pub fn row(&mut self, values: &[Real]) -> io::Result<()> {
        debug_assert_eq!(values.len(), self.columns, "row width differs from the header");
        let mut line = String::with_capacity(24 * values.len());
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            line.push_str(&v.to_string());
        }
        line.push('\n');
        self.out.write_all(line.as_bytes()).map_err(|e| with_path(e, "cannot write", &self.path))?;
        self.rows_since_flush += 1;
        if self.rows_since_flush >= FLUSH_ROWS || self.last_flush.elapsed() >= FLUSH_EVERY {
            self.flush()?;
        }
        Ok(())
    }

    /// Push everything written so far to the operating system.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush().map_err(|e| with_path(e, "cannot write", &self.path))?;
        self.rows_since_flush = 0;
        self.last_flush = Instant::now();
        Ok(())
    }
}

/// Write a whole table at once (derived files, rewritten in full each time).
pub fn write_table(path: &Path, header: &[&str], rows: impl Iterator<Item = Vec<Real>>) -> io::Result<()> {
    let mut w = CsvWriter::create(path, header)?;
    for r in rows {
        w.row(&r)?;
    }
    w.flush()
}

/// Create a folder (and its parents) for CSV files.
pub fn create_dir(path: &Path) -> io::Result<()> {
    std::fs::create_dir_all(path).map_err(|e| with_path(e, "cannot create", path))
}

/// The same error, with the path and what we were doing in the message.
pub(crate) fn with_path(e: io::Error, action: &str, path: &Path) -> io::Error {
    io::Error::new(e.kind(), format!("{action} {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_read_back_as_the_same_numbers() {
        let dir = std::env::temp_dir().join(format!("sphwave-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.csv");
        let values = [0.1 + 0.2, -1.0e-300, 12345.678, 0.0];
        let mut w = CsvWriter::create(&path, &["t", "a", "b", "c"]).unwrap();
        w.row(&values).unwrap();
        w.flush().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("t,a,b,c"));
        let back: Vec<Real> = lines.next().unwrap().split(',').map(|s| s.parse().unwrap()).collect();
        assert_eq!(back, values);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
