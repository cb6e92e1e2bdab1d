//! The general curve as free functions over flat slices (`coords` interleaved, optional
//! `weights`), validated on every call: what a stateless caller uses. [`BSpline`](crate::BSpline)
//! holds validated data and calls the same code.

use crate::bspline::Spline;
use crate::bspline_basis::check_len;
use crate::knots::{check_parameter, Side};
use crate::{CurveError, Point};

/// Validates the data of a curve of degree `degree` with control points
/// `coords = [x0, y0, x1, y1, …]` (`n = coords.len() / 2`), knots `knots` and optional weights.
///
/// The checks, in order (the first failure is reported):
/// 1. [`CurveError::OddCoordinateCount`] for an odd `coords.len()`, and
///    [`CurveError::TooManyPoints`] for more than [`MAX_POINT_COUNT`](crate::MAX_POINT_COUNT) points;
/// 2. [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] for the first
///    coordinate that is not finite or exceeds [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE)
///    (the checks of [`UniformCubicBSpline::new`](crate::UniformCubicBSpline::new));
/// 3. the degree and knot checks of [`validate_knots`](crate::validate_knots) (`1 ≤ degree < n`, `n + degree + 1`
///    finite non-decreasing knots, multiplicities `≤ degree + 1`, `t_p < t_n`);
/// 4. with weights: [`CurveError::WeightCount`] unless there is one per point, and
///    [`CurveError::InvalidWeight`] for the first weight that is not a finite number in
///    `[MIN_WEIGHT, MAX_WEIGHT]` (so zero and negative weights are rejected).
///
/// Coordinate errors have [`ErrorKind::Type`](crate::ErrorKind::Type), all others
/// [`ErrorKind::Range`](crate::ErrorKind::Range).
pub fn validate_bspline(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
) -> Result<(), CurveError> {
    Spline::new(degree, knots, coords, weights).map(|_| ())
}

/// The curve point `C(u)` by de Boor's algorithm: with `s` the knot span of `u`
/// ([`find_span`](crate::find_span)) and `d_i^0 = P_i`,
///
/// ```text
/// d_i^r = (1 − α) d_{i−1}^{r−1} + α d_i^{r−1},  α = (u − t_i)/(t_{i+p+1−r} − t_i),
/// r = 1 … p,  i = s − p + r … s;    C(u) = d_s^p
/// ```
///
/// (rational: the same on `(w x, w y, w)`, divided by `w`). Every step is a convex
/// combination, so the point lies in the convex hull of `P_{s−p} … P_s`. At a knot the span
/// that starts there is used; this only matters where the curve is discontinuous (a knot of
/// multiplicity `degree + 1`). `O(p²)`, no allocation.
///
/// # Errors
/// As [`validate_bspline`], and [`CurveError::ParameterOutOfDomain`] (`name: "u"`) unless `u`
/// is in the domain `[t_p, t_n]`.
///
/// ```
/// use bspline_core::{bspline_point_at, Point};
/// // The quadratic Bézier curve (0,0), (1,2), (2,0) as a clamped B-spline.
/// let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
/// let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
/// assert_eq!(bspline_point_at(2, &knots, &coords, None, 0.5)?, Point::new(1.0, 1.0));
/// // A weight of 3 on the middle point pulls the curve towards it: (0 + 2·3·2 + 0)/(1 + 2·3 + 1).
/// let p = bspline_point_at(2, &knots, &coords, Some(&[1.0, 3.0, 1.0]), 0.5)?;
/// assert!((p.y - 1.5).abs() < 1e-15);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bspline_point_at(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    u: f64,
) -> Result<Point, CurveError> {
    Spline::new(degree, knots, coords, weights)?.derivative_on_side(u, 0, Side::Right)
}

/// The derivative `d^order C / du^order` at `u`, for `order = 0 … degree` (0 is the point).
///
/// Non-rational: `C^{(k)}(u) = Σ_i N^{(k)}_{i,p}(u) (P_i − P_s)` over the span's points (the
/// basis derivatives sum to zero, so subtracting `P_s` changes nothing but the rounding).
/// Rational, with `A = Σ N_{i,p} w_i P_i` and `w = Σ N_{i,p} w_i`: from `A = w C`,
///
/// ```text
/// C^{(k)} = (A^{(k)} − Σ_{i=1}^{k} C(k, i) w^{(i)} C^{(k−i)}) / w
/// ```
///
/// At a knot of multiplicity `m` derivatives of order `> degree − m` jump; the right-hand
/// one is returned (at the end of the domain, the left-hand one). See
/// [`bspline_derivative_limit`] for either side.
///
/// # Errors
/// As [`bspline_point_at`]; [`CurveError::DerivativeOrderAboveDegree`] for `order > degree`;
/// [`CurveError::DerivativeOverflow`] if the result is not finite (knot spans so short or
/// weights so uneven that the true value exceeds the `f64` range).
///
/// ```
/// use bspline_core::{bspline_derivative_at, Point};
/// let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
/// let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
/// // B'(0) = 2 (P1 − P0), B'' = 2 (P0 − 2 P1 + P2).
/// assert_eq!(bspline_derivative_at(2, &knots, &coords, None, 0.0, 1)?, Point::new(2.0, 4.0));
/// assert_eq!(bspline_derivative_at(2, &knots, &coords, None, 0.3, 2)?, Point::new(0.0, -8.0));
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bspline_derivative_at(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    u: f64,
    order: u32,
) -> Result<Point, CurveError> {
    bspline_derivative_limit(degree, knots, coords, weights, u, order, Side::Right)
}

/// The one-sided derivative `lim_{v → u±} C^{(order)}(v)` ([`Side::Left`]: from below, with the
/// knot span that ends at `u`; [`Side::Right`]: from above, as [`bspline_derivative_at`]).
/// Away from knots both sides agree; at a knot of multiplicity `m` they agree for
/// `order ≤ degree − m` (the curve is `C^{degree−m}` there), which is how continuity is shown.
/// At the start of the domain `Left` uses the first span, at its end `Right` uses the last.
///
/// # Errors
/// As [`bspline_derivative_at`].
pub fn bspline_derivative_limit(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    u: f64,
    order: u32,
    side: Side,
) -> Result<Point, CurveError> {
    Spline::new(degree, knots, coords, weights)?.derivative_on_side(u, order, side)
}

/// The number of points of a de Boor triangle of degree `degree`:
/// `(p + 1) + p + … + 1 = (p + 1)(p + 2)/2`; `usize::MAX` where that does not fit (no curve has
/// such a degree, see [`MAX_DEGREE`](crate::MAX_DEGREE)).
pub fn de_boor_triangle_len(degree: usize) -> usize {
    let len = degree
        .checked_add(2)
        .and_then(|two| two.checked_mul(degree + 1));
    len.map_or(usize::MAX, |v| v / 2)
}

/// The de Boor triangle at `u`, level by level, as flat coordinates into `out`: level `r`
/// (`r = 0 … p`) holds the `p + 1 − r` points `d_{s−p+r}^r … d_s^r` of [`bspline_point_at`]
/// and starts at point index `r(p + 1) − r(r − 1)/2`; level 0 is `P_{s−p} … P_s`, the last
/// level's single point is `C(u)`. Returns the span `s` (so level 0 is control points
/// `s − p … s`).
///
/// For a rational curve the triangle is computed on the homogeneous points `(w x, w y, w)`
/// and every point is given projected (divided by its weight): level 0 is then again the
/// control points, and each intermediate point lies on the segment between its two parents
/// (at the parameter `β = α w_b / w` rather than `α`).
///
/// # Errors
/// As [`bspline_point_at`], and [`CurveError::BufferLength`] (`name: "out"`) unless
/// `out.len() == 2 · de_boor_triangle_len(degree)`.
///
/// ```
/// use bspline_core::{bspline_de_boor_triangle, de_boor_triangle_len};
/// let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
/// let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
/// let mut out = vec![0.0; 2 * de_boor_triangle_len(2)];
/// assert_eq!(bspline_de_boor_triangle(2, &knots, &coords, None, 0.5, &mut out)?, 2);
/// // level 0: the three control points; level 1: midpoints; level 2: the curve point.
/// assert_eq!(out, [0.0, 0.0, 1.0, 2.0, 2.0, 0.0, 0.5, 1.0, 1.5, 1.0, 1.0, 1.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bspline_de_boor_triangle(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    u: f64,
    out: &mut [f64],
) -> Result<usize, CurveError> {
    let spline = Spline::new(degree, knots, coords, weights)?;
    check_parameter(u, spline.domain())?;
    check_len("out", out.len(), 2 * de_boor_triangle_len(degree))?;
    let s = spline.span(u, Side::Right);
    let mut k = 0;
    spline.triangle(
        s,
        |_| u,
        |_, level| {
            for (p, _) in level {
                out[2 * k] = p.x;
                out[2 * k + 1] = p.y;
                k += 1;
            }
        },
    );
    Ok(s)
}

/// Samples the curve at `count` evenly spaced parameters
/// `u_j = (1 − f_j) t_p + f_j t_n`, `f_j = j/(count − 1)`, `j = 0 … count − 1` (the first
/// exactly `t_p`, the last exactly `t_n`; `count = 1` gives `t_p` alone, `count = 0` nothing),
/// writing `out[2j], out[2j+1] = C(u_j)`, bit for bit what [`bspline_point_at`] gives at
/// `u_j`. One validation for all points; the knot
/// span is walked forwards rather than searched, so the cost is `O(n + count·p²)`, with no
/// allocation.
///
/// # Errors
/// As [`validate_bspline`], and [`CurveError::BufferLength`] (`name: "out"`) unless
/// `out.len() == 2 · count`.
///
/// ```
/// use bspline_core::bspline_sample_into;
/// let knots = [0.0, 0.0, 1.0, 2.0, 2.0]; // degree 1: the polygon itself
/// let coords = [0.0, 0.0, 2.0, 2.0, 4.0, 0.0];
/// let mut out = [0.0; 10];
/// bspline_sample_into(1, &knots, &coords, None, 5, &mut out)?;
/// assert_eq!(out, [0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 1.0, 4.0, 0.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bspline_sample_into(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    count: usize,
    out: &mut [f64],
) -> Result<(), CurveError> {
    let spline = Spline::new(degree, knots, coords, weights)?;
    let expected = count.saturating_mul(2);
    check_len("out", out.len(), expected)?;
    spline.sample(count, |j, p| {
        out[2 * j] = p.x;
        out[2 * j + 1] = p.y;
    });
    Ok(())
}
