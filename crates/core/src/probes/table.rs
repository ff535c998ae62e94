//! The samples a probe took, kept in memory as one flat row-major array under a fixed header.

use crate::math::Real;

#[derive(Debug, Clone)]
pub struct SampleTable {
    header: &'static [&'static str],
    data: Vec<Real>,
}

impl SampleTable {
    pub fn new(header: &'static [&'static str]) -> Self {
        SampleTable { header, data: Vec::new() }
    }

    pub fn header(&self) -> &'static [&'static str] {
        self.header
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.data.len() / self.header.len()
    }

    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Every value, row after row (for a checkpoint).
    pub fn values(&self) -> &[Real] {
        &self.data
    }

    /// The table a checkpoint saved with [`SampleTable::values`].
    pub fn from_values(header: &'static [&'static str], data: Vec<Real>) -> Result<Self, String> {
        if data.len() % header.len() != 0 {
            return Err(format!("{} values do not make rows of {}", data.len(), header.len()));
        }
        Ok(SampleTable { header, data })
    }

    pub fn push(&mut self, row: &[Real]) {
        assert_eq!(row.len(), self.header.len(), "row width differs from the header");
        self.data.extend_from_slice(row);
    }

    /// The rows in the order sampled.
    pub fn rows(&self) -> impl Iterator<Item = &[Real]> {
        self.data.chunks_exact(self.header.len())
    }

    /// One column, by position.
    pub fn column(&self, index: usize) -> Vec<Real> {
        self.rows().map(|r| r[index]).collect()
    }

    /// The sample times (column 0 of every probe).
    pub fn times(&self) -> Vec<Real> {
        self.column(0)
    }
}
