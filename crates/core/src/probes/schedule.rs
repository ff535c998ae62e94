//! When a probe is due: at the multiples k · every of its interval, counted by an integer so the
//! due times never drift, and at most once per step however long the step.

use crate::math::Real;

#[derive(Debug, Clone)]
pub struct SampleClock {
    every: Real,
    /// k of the next due time k · every.
    next: u64,
}

impl SampleClock {
    /// A clock first due at t = 0.
    pub fn new(every: Real) -> Self {
        SampleClock { every, next: 0 }
    }

    /// The clock as a checkpoint saw it: `next` as [`SampleClock::next_index`] gave it.
    pub fn resumed(every: Real, next: u64) -> Self {
        SampleClock { every, next }
    }

    /// k of the next due time, for a checkpoint.
    pub fn next_index(&self) -> u64 {
        self.next
    }

    /// The time at or after which the next sample is taken.
    pub fn due_time(&self) -> Real {
        self.next as Real * self.every
    }

    pub fn is_due(&self, time: Real) -> bool {
        time >= self.due_time()
    }

    /// After a sample at `time`: the next due time is the first multiple strictly after it, so a
    /// step longer than the interval gives one sample, never a burst of equal rows.
    pub fn advance(&mut self, time: Real) {
        let k = (time / self.every).floor();
        if k.is_finite() && k >= 0.0 {
            self.next = self.next.max(k as u64);
        }
        // The division may round either way; settle it against the product itself.
        while self.due_time() <= time {
            self.next += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn due_times_are_multiples_of_the_interval_and_each_is_taken_once() {
        let mut c = SampleClock::new(0.1);
        assert!(c.is_due(0.0));
        c.advance(0.0);
        assert!(!c.is_due(0.05) && c.is_due(0.1));
        c.advance(0.35); // a long step skips 0.2 and 0.3: one sample, then due at 0.4
        assert!(!c.is_due(0.35) && !c.is_due(0.399_999) && c.is_due(0.4));
        c.advance(0.4);
        assert!(c.due_time() > 0.4 && !c.is_due(0.4), "a second call at the same time takes no sample");
    }
}
