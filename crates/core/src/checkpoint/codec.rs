//! The checkpoint's payload encoding: numbers and arrays as little-endian bytes, each array
//! preceded by its length, read back in the order written. Floats of every width are kept as
//! f64, which holds an f32 exactly, so a restored state is bit for bit the saved one.

use crate::math::{Real, Stored, StoredVec3, Vec3};

#[derive(Debug, Default)]
pub struct Encoder {
    bytes: Vec<u8>,
}

impl Encoder {
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }

    pub fn u64(&mut self, x: u64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }

    pub fn f64(&mut self, x: f64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }

    pub fn f64s(&mut self, xs: impl ExactSizeIterator<Item = f64>) {
        self.u64(xs.len() as u64);
        for x in xs {
            self.f64(x);
        }
    }

    pub fn reals(&mut self, xs: &[Real]) {
        self.f64s(xs.iter().copied());
    }

    pub fn stored(&mut self, xs: &[Stored]) {
        self.f64s(xs.iter().map(|&x| x as f64));
    }

    pub fn vec3s(&mut self, xs: &[Vec3]) {
        self.u64(xs.len() as u64);
        for v in xs {
            v.iter().for_each(|&c| self.f64(c));
        }
    }

    pub fn stored_vec3s(&mut self, xs: &[StoredVec3]) {
        self.u64(xs.len() as u64);
        for v in xs {
            v.iter().for_each(|&c| self.f64(c as f64));
        }
    }

    pub fn u32s(&mut self, xs: &[u32]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.bytes.extend_from_slice(&x.to_le_bytes());
        }
    }

    pub fn text(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.bytes.extend_from_slice(s.as_bytes());
    }
}

/// Reads what an [`Encoder`] wrote; every read fails cleanly on a short or malformed payload.
pub struct Decoder<'a> {
    bytes: &'a [u8],
    at: usize,
    /// The file format the bytes were written in (`FORMAT_VERSION` unless told).
    format: u32,
}

impl<'a> Decoder<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Decoder { bytes, at: 0, format: super::FORMAT_VERSION }
    }

    /// Bytes written in an older `format` that this sphwave still reads.
    pub fn of_format(bytes: &'a [u8], format: u32) -> Self {
        Decoder { bytes, at: 0, format }
    }

    /// The format the bytes were written in: a part that grew reads what that format holds.
    pub fn format(&self) -> u32 {
        self.format
    }

    /// Whether everything was read.
    pub fn finished(&self) -> bool {
        self.at == self.bytes.len()
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| format!("the payload ends early (byte {} of {})", self.at, self.bytes.len()))?;
        let out = &self.bytes[self.at..end];
        self.at = end;
        Ok(out)
    }

    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    /// An array length, checked against what is left so a corrupt length cannot allocate wildly.
    fn len(&mut self, item_bytes: usize) -> Result<usize, String> {
        let n = self.u64()? as usize;
        if n.saturating_mul(item_bytes) > self.bytes.len() - self.at {
            return Err(format!("an array of {n} items does not fit in the payload"));
        }
        Ok(n)
    }

    pub fn reals(&mut self) -> Result<Vec<Real>, String> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }

    pub fn stored(&mut self) -> Result<Vec<Stored>, String> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64().map(|x| x as Stored)).collect()
    }

    pub fn vec3s(&mut self) -> Result<Vec<Vec3>, String> {
        let n = self.len(24)?;
        (0..n).map(|_| Ok(Vec3::new(self.f64()?, self.f64()?, self.f64()?))).collect()
    }

    pub fn stored_vec3s(&mut self) -> Result<Vec<StoredVec3>, String> {
        let n = self.len(24)?;
        (0..n)
            .map(|_| Ok(StoredVec3::new(self.f64()? as Stored, self.f64()? as Stored, self.f64()? as Stored)))
            .collect()
    }

    pub fn u32s(&mut self) -> Result<Vec<u32>, String> {
        let n = self.len(4)?;
        (0..n).map(|_| Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))).collect()
    }

    pub fn text(&mut self) -> Result<String, String> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| "a text in the payload is not UTF-8".to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn everything_written_reads_back_bit_for_bit() {
        let mut e = Encoder::default();
        e.u64(7);
        e.reals(&[0.1, -2.5e-300, f64::MAX]);
        e.stored(&[1.0e-7 as Stored, 3.3 as Stored]);
        e.vec3s(&[Vec3::new(1.0, 2.0, 0.3)]);
        e.stored_vec3s(&[StoredVec3::new(0.1, 0.2, 0.3)]);
        e.u32s(&[4, 5]);
        e.text("column");
        let bytes = e.into_bytes();
        let mut d = Decoder::new(&bytes);
        assert_eq!(d.u64().unwrap(), 7);
        assert_eq!(d.reals().unwrap(), [0.1, -2.5e-300, f64::MAX]);
        assert_eq!(d.stored().unwrap(), [1.0e-7 as Stored, 3.3 as Stored]);
        assert_eq!(d.vec3s().unwrap(), [Vec3::new(1.0, 2.0, 0.3)]);
        assert_eq!(d.stored_vec3s().unwrap(), [StoredVec3::new(0.1, 0.2, 0.3)]);
        assert_eq!(d.u32s().unwrap(), [4, 5]);
        assert_eq!(d.text().unwrap(), "column");
        assert!(d.finished());
    }

    #[test]
    fn a_short_or_corrupt_payload_is_an_error_not_a_panic() {
        let mut e = Encoder::default();
        e.reals(&[1.0, 2.0]);
        let bytes = e.into_bytes();
        assert!(Decoder::new(&bytes[..12]).reals().unwrap_err().contains("does not fit"));
        let mut huge = bytes.clone();
        huge[..8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(Decoder::new(&huge).reals().is_err());
        assert!(Decoder::new(&bytes[..3]).u64().unwrap_err().contains("ends early"));
    }
}
