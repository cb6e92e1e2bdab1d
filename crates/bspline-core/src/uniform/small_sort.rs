//! Sorting the handful of elements (at most four) that hulls and segment lists hold.
//!
//! The standard library's sorts are built for large inputs; an insertion sort of four elements
//! is a few comparisons and keeps the wasm module small.

use core::cmp::Ordering;

/// Sorts `items` in place by `compare` (stable), in `O(len²)`: meant for a few elements.
pub(crate) fn sort_small_by<T, F>(items: &mut [T], mut compare: F)
where
    F: FnMut(&T, &T) -> Ordering,
{
    for i in 1..items.len() {
        let mut j = i;
        while j > 0 && compare(&items[j - 1], &items[j]) == Ordering::Greater {
            items.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorts_like_the_standard_library() {
        let cases: [&[i32]; 5] = [&[], &[1], &[3, 1, 2, 0], &[2, 2, 1, 1], &[0, 1, 2, 3]];
        for case in cases {
            let mut mine = case.to_vec();
            sort_small_by(&mut mine, |a, b| a.cmp(b));
            let mut std = case.to_vec();
            std.sort();
            assert_eq!(mine, std, "{case:?}");
        }
    }
}
