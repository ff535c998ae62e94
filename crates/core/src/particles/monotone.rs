//! Finding where a monotone predicate over sample indices switches on, in O(1) from a guess.

/// The smallest index in `0..=limit` where `pred` holds, `limit` when it never holds before.
///
/// `pred` must be monotone (false, then true). `guess` is a closed-form estimate (e.g. from a
/// division); the search walks from it, so it costs a step or two when the guess is good, and
/// the answer is exactly what `pred` says rather than what the division rounded to.
pub(crate) fn first_index_where(limit: u64, guess: f64, pred: impl Fn(u64) -> bool) -> u64 {
    // `as` saturates (NaN to 0), so any guess lands inside the range.
    let mut i = (guess.max(0.0) as u64).min(limit);
    while i > 0 && pred(i - 1) {
        i -= 1;
    }
    while i < limit && !pred(i) {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn search_is_exact_whatever_the_guess() {
        for guess in [-5.0, 0.0, 3.0, 7.0, 9.5, 1e30, f64::NAN] {
            assert_eq!(first_index_where(10, guess, |i| i >= 7), 7);
            assert_eq!(first_index_where(10, guess, |_| false), 10);
            assert_eq!(first_index_where(10, guess, |_| true), 0);
        }
    }
}
