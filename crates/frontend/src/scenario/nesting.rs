//! A cap on bracket nesting, checked by a cheap scan before pest sees the text: pest's parser
//! is recursive, and `{{{{...` a hundred thousand deep would overflow the stack.

use super::text_walk::{Mark, Walk};

/// Deepest nesting of `{ ( [` an item may have; real scenarios stay below 5.
pub(super) const MAX_NESTING: usize = 64;

/// Finds, for an item that starts at some offset, the first offset where its brackets nest
/// deeper than [`MAX_NESTING`]; the parser then parses only the text before it.
pub(super) struct NestingGuard<'a> {
    text: &'a str,
    /// The last answer, valid for every start from `from` up to `first_bracket`, since no
    /// bracket lies between: items without brackets all share the next item's answer.
    cached: Option<Cached>,
}

#[derive(Clone, Copy)]
struct Cached {
    from: usize,
    first_bracket: usize,
    too_deep_at: Option<usize>,
}

impl<'a> NestingGuard<'a> {
    pub(super) fn new(text: &'a str) -> Self {
        NestingGuard { text, cached: None }
    }

    /// The offset of the bracket that first nests too deep when parsing starts at `start`.
    /// The scan stops once the first bracket group closes: an item ends with it.
    pub(super) fn too_deep_from(&mut self, start: usize) -> Option<usize> {
        if let Some(c) = self.cached {
            if c.from <= start && start <= c.first_bracket {
                return c.too_deep_at;
            }
        }
        let mut depth = 0usize;
        let mut first_bracket = self.text.len();
        let mut too_deep_at = None;
        for mark in Walk::new(self.text, start) {
            match mark {
                Mark::Open(at, _) => {
                    first_bracket = first_bracket.min(at);
                    depth += 1;
                    if depth > MAX_NESTING {
                        too_deep_at = Some(at);
                        break;
                    }
                }
                Mark::Close(at, _) => {
                    first_bracket = first_bracket.min(at);
                    if depth <= 1 {
                        break;
                    }
                    depth -= 1;
                }
                Mark::LineStart(_) => {}
            }
        }
        self.cached = Some(Cached { from: start, first_bracket, too_deep_at });
        too_deep_at
    }
}
