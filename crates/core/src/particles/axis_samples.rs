//! The samples of a wall shell along one axis: evenly spaced at about the particle spacing from
//! one end of the wall to the other, with the ends marked when they lie on a face of the shell.

use crate::math::Real;

use super::monotone::first_index_where;

/// Which face of its shell a sample lies on, along one axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Face {
    /// Not on a face along this axis (inside the face's span, or at an absent face).
    None,
    /// On the face at the low end of the axis.
    Low,
    /// On the face at the high end of the axis.
    High,
}

/// Samples `t = 0..=intervals` at `lo + t (hi - lo) / intervals`, of which the contiguous range
/// `first..end` is kept (samples clipped away lie outside the tank).
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxisSamples {
    lo: Real,
    hi: Real,
    intervals: u64,
    face_at_lo: bool,
    face_at_hi: bool,
    first: u64,
    end: u64,
}

impl AxisSamples {
    /// Samples from `lo` to `hi` with `max(1, round(L / dp))` intervals, so the spacing is the
    /// nearest to `dp` that fits both ends exactly. A span shorter than `1e-9 dp` is one sample;
    /// a reversed or non-finite span has none.
    pub(crate) fn spanning(lo: Real, hi: Real, dp: Real, face_at_lo: bool, face_at_hi: bool) -> Self {
        let length = hi - lo;
        let mut samples = AxisSamples { lo, hi, intervals: 0, face_at_lo, face_at_hi, first: 0, end: 0 };
        if !(length >= 0.0 && length.is_finite()) {
            return samples;
        }
        if length > 1e-9 * dp {
            samples.intervals = ((length / dp).round() as u64).max(1);
        }
        samples.end = samples.intervals.saturating_add(1);
        samples
    }

    /// A single sample at `at`, on a face (a plate has its normal axis collapsed to one point).
    pub(crate) fn single(at: Real) -> Self {
        AxisSamples { lo: at, hi: at, intervals: 0, face_at_lo: true, face_at_hi: false, first: 0, end: 1 }
    }

    /// A single sample at `at` on no face: the collapsed y axis of a 2D scene.
    pub(crate) fn in_plane(at: Real) -> Self {
        AxisSamples { face_at_lo: false, ..AxisSamples::single(at) }
    }

    /// Keeps only the samples in `[min, max]`.
    pub(crate) fn clipped(mut self, min: Real, max: Real) -> Self {
        let limit = self.intervals.saturating_add(1);
        let step = (self.hi - self.lo) / self.intervals as Real;
        let first = first_index_where(limit, (min - self.lo) / step, |t| self.coord(t) >= min);
        let end = first_index_where(limit, (max - self.lo) / step + 1.0, |t| self.coord(t) > max);
        self.first = self.first.max(first);
        self.end = self.end.min(end).max(self.first);
        self
    }

    pub(crate) fn coord(&self, t: u64) -> Real {
        if t == 0 {
            self.lo
        } else if t >= self.intervals {
            self.hi
        } else {
            self.lo + t as Real * ((self.hi - self.lo) / self.intervals as Real)
        }
    }

    pub(crate) fn face(&self, t: u64) -> Face {
        if t == 0 && self.face_at_lo {
            Face::Low
        } else if t == self.intervals && self.face_at_hi {
            Face::High
        } else {
            Face::None
        }
    }

    /// The kept sample indices.
    pub(crate) fn kept(&self) -> std::ops::Range<u64> {
        self.first..self.end
    }

    pub(crate) fn kept_count(&self) -> u64 {
        self.end - self.first
    }

    /// The kept samples that lie on a face (at most two).
    pub(crate) fn kept_on_face(&self) -> impl Iterator<Item = u64> + '_ {
        let ends = [0, self.intervals];
        let distinct = if self.intervals == 0 { 1 } else { 2 };
        ends.into_iter().take(distinct).filter(move |&t| self.kept().contains(&t) && self.face(t) != Face::None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spacing_is_the_span_over_the_rounded_interval_count() {
        let s = AxisSamples::spanning(0.0, 1.0, 0.3, true, true);
        assert_eq!(s.kept_count(), 4);
        assert!((s.coord(1) - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(s.coord(3), 1.0);
        assert_eq!(s.kept_on_face().collect::<Vec<_>>(), vec![0, 3]);
    }

    #[test]
    fn clipping_keeps_exactly_the_samples_in_range() {
        let s = AxisSamples::spanning(-0.5, 10.5, 1.0, true, true).clipped(0.0, 10.0);
        let kept: Vec<Real> = s.kept().map(|t| s.coord(t)).collect();
        assert_eq!(kept.len(), 10);
        assert!(kept.iter().all(|&c| (0.0..=10.0).contains(&c)));
        assert_eq!(s.kept_on_face().count(), 0);
    }

    #[test]
    fn a_reversed_span_has_no_samples() {
        assert_eq!(AxisSamples::spanning(1.0, 0.0, 0.1, true, true).kept_count(), 0);
        assert_eq!(AxisSamples::spanning(0.0, Real::NAN, 0.1, true, true).kept_count(), 0);
    }
}
