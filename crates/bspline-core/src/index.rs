//! Indices and counts that arrive as `f64` (every JavaScript number is one).

use crate::CurveError;

/// The largest index or count accepted from an `f64`, `u32::MAX`: more than any curve or
/// sampling can have, and exactly representable.
pub const MAX_INDEX: f64 = u32::MAX as f64;

/// `value` as a `usize` if it is a non-negative integer no larger than [`MAX_INDEX`].
///
/// Casting an `f64` silently truncates fractions, saturates negatives to 0 and NaN to 0, so a
/// binding that receives indices as numbers must check them first.
///
/// # Errors
/// [`CurveError::NotAnIndex`] naming `name` otherwise (`-0` is accepted as 0).
///
/// ```
/// use bspline_core::index_from_f64;
/// assert_eq!(index_from_f64("i", 3.0), Ok(3));
/// assert!(index_from_f64("i", 1.5).is_err());
/// assert!(index_from_f64("i", f64::NAN).is_err());
/// ```
pub fn index_from_f64(name: &'static str, value: f64) -> Result<usize, CurveError> {
    if (0.0..=MAX_INDEX).contains(&value) && value.fract() == 0.0 {
        Ok(value as usize)
    } else {
        Err(CurveError::NotAnIndex { name, value })
    }
}
