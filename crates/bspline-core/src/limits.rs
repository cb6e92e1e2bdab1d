//! What the core accepts: the limits on points and coordinates, and the checks that enforce
//! them for every kind of input (curves, Bézier polygons, de Boor, parameters).

use crate::error::{Axis, CurveError};
use crate::point::Point;

/// The largest accepted coordinate magnitude, `1e300`.
///
/// Every accepted input gives finite results. With `M = MAX_ABS_COORDINATE` and every
/// `|coordinate| ≤ M`:
/// - the coefficients `M_BS · P` satisfy `|a| ≤ 8M/6`, `|b| ≤ 2M`, `|c| ≤ M`, `|d| ≤ M`
///   (row sums of `|M_BS|`), and the differences they are computed from stay below `8M`;
/// - on `t ∈ [0, 1]` (Horner and its partial results): `|Q| ≤ |a|+|b|+|c|+|d| ≤ 16M/3`,
///   `|Q'| ≤ 3|a| + 2|b| + |c| ≤ 9M`, `|Q''| ≤ 6|a| + 2|b| ≤ 12M`, `|Q'''| = 6|a| ≤ 8M`;
/// - forward differences stay below a small multiple of these bounds;
/// - Bézier points, de Boor and de Casteljau steps are convex combinations (`≤ M`);
/// - curvature and convex hulls are computed on rescaled values.
///
/// The largest intermediate, `12M = 1.2e301`, is far below `f64::MAX ≈ 1.8e308`; the margin of
/// about `1e7` also leaves room for callers' own arithmetic on the results (e.g. sums of a few
/// points or differences of neighbouring samples).
pub const MAX_ABS_COORDINATE: f64 = 1e300;

/// The largest accepted number of control points, 1 000 000: every operation on a curve of this
/// size fits in a few hundred MB of (wasm) memory, so no accepted input can exhaust it.
pub const MAX_POINT_COUNT: usize = 1_000_000;

/// The fewest control points a curve needs: 4 open (one segment), 3 closed.
pub const fn minimum_points(closed: bool) -> usize {
    if closed {
        3
    } else {
        4
    }
}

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
