//! Indices and counts that arrive as `f64` (every JavaScript number is one): checked here,
//! at the boundary, before the core sees them as `usize`.

use bspline_core::CurveError;

/// The largest index or count accepted from an `f64`, `u32::MAX`: more than any curve or
/// sampling can have, and exactly representable.
pub(crate) const MAX_INDEX: f64 = u32::MAX as f64;

/// `value` as a `usize` if it is a non-negative integer no larger than [`MAX_INDEX`].
///
/// Casting an `f64` silently truncates fractions, saturates negatives to 0 and NaN to 0, so a
/// binding that receives indices as numbers must check them first.
///
/// # Errors
/// [`CurveError::NotAnIndex`] naming `name` otherwise (`-0` is accepted as 0).
pub(crate) fn index_from_f64(name: &'static str, value: f64) -> Result<usize, CurveError> {
    if (0.0..=MAX_INDEX).contains(&value) && value.fract() == 0.0 {
        Ok(value as usize)
    } else {
        Err(CurveError::NotAnIndex { name, value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_non_negative_integers_up_to_max_index_are_indices() {
        assert_eq!(index_from_f64("i", 3.0), Ok(3));
        assert_eq!(index_from_f64("i", -0.0), Ok(0));
        assert_eq!(index_from_f64("i", MAX_INDEX), Ok(u32::MAX as usize));
        for bad in [1.5, -1.0, f64::NAN, f64::INFINITY, MAX_INDEX + 1.0] {
            assert!(
                matches!(
                    index_from_f64("i", bad),
                    Err(CurveError::NotAnIndex { name: "i", .. })
                ),
                "{bad}"
            );
        }
    }
}
