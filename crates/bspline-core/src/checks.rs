//! The checks that enforce the limits of `limits.rs` for every kind of input (curves, Bézier
//! polygons, de Boor, parameters), each returning the error that names what was rejected.

use crate::error::{Axis, CurveError};
use crate::limits::{minimum_points, MAX_ABS_COORDINATE, MAX_POINT_COUNT};
use crate::point::Point;

/// `TooFewPoints` unless `count ≥ minimum_points(closed)`; `TooManyPoints` beyond
/// [`MAX_POINT_COUNT`].
pub(crate) fn validate_count(count: usize, closed: bool) -> Result<(), CurveError> {
    let minimum = minimum_points(closed);
    if count < minimum {
        return Err(CurveError::TooFewPoints { count, minimum });
    }
    if count > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count,
            max: MAX_POINT_COUNT,
        });
    }
    Ok(())
}

/// `NonFiniteCoordinate` / `CoordinateTooLarge` for the first bad coordinate of point `index`.
pub(crate) fn validate_point(index: usize, p: Point) -> Result<(), CurveError> {
    for (axis, value) in [(Axis::X, p.x), (Axis::Y, p.y)] {
        if !value.is_finite() {
            return Err(CurveError::NonFiniteCoordinate { index, axis });
        }
        if value.abs() > MAX_ABS_COORDINATE {
            return Err(CurveError::CoordinateTooLarge { index, axis, value });
        }
    }
    Ok(())
}

/// The checks of [`UniformCubicBSpline::set_point`](crate::UniformCubicBSpline::set_point) for moving control point `i` of a curve of
/// `n` points to `p`, for callers that keep the points themselves.
///
/// # Errors
/// [`CurveError::IndexOutOfRange`] (`name: "i"`) if `i ≥ n`, then
/// [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] (with `index: i`).
pub fn check_point(i: usize, n: usize, p: Point) -> Result<(), CurveError> {
    if i >= n {
        return Err(CurveError::IndexOutOfRange {
            name: "i",
            index: i,
            len: n,
        });
    }
    validate_point(i, p)
}

/// [`validate_point`] for every point, in order.
pub(crate) fn validate_coordinates(points: &[Point]) -> Result<(), CurveError> {
    points
        .iter()
        .enumerate()
        .try_for_each(|(index, &p)| validate_point(index, p))
}

/// [`validate_point`] for every point of interleaved coordinates `[x0, y0, …]` (a trailing odd
/// coordinate is ignored: the caller checks the length first).
pub(crate) fn validate_flat(coords: &[f64]) -> Result<(), CurveError> {
    coords
        .chunks_exact(2)
        .enumerate()
        .try_for_each(|(index, c)| validate_point(index, Point::new(c[0], c[1])))
}

/// `ParameterOutOfDomain` (named `name`) unless `min ≤ value ≤ max` (NaN and infinities
/// beyond the bounds are outside): the one check of every parameter, whatever its domain.
pub(crate) fn check_parameter(
    name: &'static str,
    value: f64,
    (min, max): (f64, f64),
) -> Result<(), CurveError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(CurveError::ParameterOutOfDomain {
            name,
            value,
            min,
            max,
        })
    }
}

/// The segment and local parameter of `u` among `segments ≥ 1` unit segments:
/// `k = min(⌊u⌋, segments − 1)`, `t = u − k`.
///
/// # Errors
/// `ParameterOutOfDomain` (`name: "u"`) unless `u ∈ [0, segments]`.
pub(crate) fn locate_in(segments: usize, u: f64) -> Result<(usize, f64), CurveError> {
    check_parameter("u", u, (0.0, segments as f64))?;
    // u is finite and in [0, segments], so the cast is exact for its integer part.
    let k = (u.floor() as usize).min(segments - 1);
    Ok((k, u - k as f64))
}
