//! Reordering per-particle arrays into the order a sort found.

/// Reorder `values` in place so that place k holds the old `values[order[k]]`, following the
/// permutation's cycles: no second copy of the array, only one bit per element. After a step the
/// particles have barely moved, so the cycles are short and local and this runs at memory speed.
/// An empty array (a field the scene does not use) stays empty.
pub fn permute<T: Copy>(values: &mut [T], order: &[u32]) {
    if values.is_empty() {
        return;
    }
    assert_eq!(values.len(), order.len(), "one place per element");
    let mut placed = vec![0u64; values.len().div_ceil(64)];
    let is_placed = |placed: &[u64], k: usize| placed[k / 64] >> (k % 64) & 1 == 1;
    for start in 0..values.len() {
        if is_placed(&placed, start) {
            continue;
        }
        let first = values[start];
        let mut k = start;
        loop {
            placed[k / 64] |= 1 << (k % 64);
            let from = order[k] as usize;
            if from == start {
                values[k] = first;
                break;
            }
            values[k] = values[from];
            k = from;
        }
    }
}
