//! Knot vectors of general B-spline curves: validation, the usual knot vectors (uniform,
//! clamped, periodic), multiplicities and the knot span of a parameter.
//!
//! A B-spline curve of degree `p` with `n` control points `P_0 … P_{n−1}` has `n + p + 1`
//! non-decreasing knots `t_0 ≤ t_1 ≤ … ≤ t_{n+p}` and is
//!
//! ```text
//! C(u) = Σ_{i=0}^{n−1} N_{i,p}(u) P_i,   u ∈ [t_p, t_n]   (the domain)
//! ```
//!
//! On the domain the basis functions `N_{i,p}` sum to one (outside it they do not, which is why
//! the first and last `p` knots lie outside the domain). The knot span `[t_s, t_{s+1})` holds
//! the `p + 1` non-zero functions `N_{s−p,p} … N_{s,p}`, so a point of the curve depends on
//! `P_{s−p} … P_s` only. A knot of multiplicity `m` makes the curve `C^{p−m}` there.

use crate::checks::check_parameter;
use crate::limits::MAX_DEGREE;
use crate::{CurveError, MAX_ABS_COORDINATE, MAX_POINT_COUNT};

/// Which one-sided limit to take at a knot, where a curve of degree `p` with a knot of
/// multiplicity `m` has only `p − m` continuous derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The limit from below: the knot span that *ends* at `u` (`t_s < u ≤ t_{s+1}`); at the
    /// start of the domain, the first non-empty span.
    Left,
    /// The limit from above: the knot span that *starts* at `u` (`t_s ≤ u < t_{s+1}`); at the
    /// end of the domain, the last non-empty span. This is the convention of every evaluation
    /// that takes no [`Side`] (and of scipy's `BSpline`).
    Right,
}

/// `InvalidDegree` unless `1 ≤ degree ≤ MAX_DEGREE` and `degree < point_count`.
pub(crate) fn check_degree(degree: usize, point_count: usize) -> Result<(), CurveError> {
    if degree == 0 || degree > MAX_DEGREE || degree >= point_count {
        return Err(CurveError::InvalidDegree {
            degree,
            point_count,
        });
    }
    Ok(())
}

/// Validates the knot vector of a curve of degree `degree` with `point_count` control points.
///
/// The checks, in order (the first failure is reported):
/// 1. `1 ≤ degree ≤ MAX_DEGREE` and `degree < n` ([`CurveError::InvalidDegree`]);
/// 2. exactly `n + degree + 1` knots ([`CurveError::KnotCount`]);
/// 3. for each knot in order: finite with `|t_i| ≤ MAX_ABS_COORDINATE`
///    ([`CurveError::InvalidKnot`]), `t_i ≥ t_{i−1}` ([`CurveError::DecreasingKnots`]), and no
///    value repeated more than `degree + 1` times ([`CurveError::KnotMultiplicityTooHigh`]: a
///    basis function over `degree + 2` equal knots is identically zero);
/// 4. a non-degenerate domain `t_p < t_n` ([`CurveError::EmptyDomain`]).
///
/// All of these have [`ErrorKind::Range`](crate::ErrorKind::Range).
///
/// ```
/// use bspline_core::validate_knots;
/// assert!(validate_knots(2, 4, &[0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]).is_ok());
/// let err = validate_knots(3, 4, &[0.0, 1.0, 2.0, 3.0, 3.0, 2.0, 6.0, 7.0]).unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "knots[5] = 2 is less than knots[4] = 3: knots must be non-decreasing"
/// );
/// ```
pub fn validate_knots(degree: usize, point_count: usize, knots: &[f64]) -> Result<(), CurveError> {
    check_degree(degree, point_count)?;
    if Some(knots.len()) != point_count.checked_add(degree + 1) {
        return Err(CurveError::KnotCount {
            len: knots.len(),
            point_count,
            degree,
        });
    }
    let mut run = 0usize;
    for (index, &value) in knots.iter().enumerate() {
        if !value.is_finite() || value.abs() > MAX_ABS_COORDINATE {
            return Err(CurveError::InvalidKnot { index, value });
        }
        if index > 0 {
            let previous = knots[index - 1];
            if value < previous {
                return Err(CurveError::DecreasingKnots {
                    index,
                    value,
                    previous,
                });
            }
            run = if value == previous { run + 1 } else { 1 };
        } else {
            run = 1;
        }
        if run > degree + 1 {
            return Err(CurveError::KnotMultiplicityTooHigh {
                index,
                value,
                degree,
            });
        }
    }
    if knots[degree] >= knots[point_count] {
        return Err(CurveError::EmptyDomain {
            degree,
            point_count,
            value: knots[degree],
        });
    }
    Ok(())
}

/// Validates a knot vector given without its control points: `n = knots.len() − degree − 1`.
///
/// # Errors
/// [`CurveError::InvalidDegree`] for `degree = 0` or `degree > MAX_DEGREE`,
/// [`CurveError::TooFewKnots`] for fewer than `2·degree + 2` knots, then as
/// [`validate_knots`].
pub(crate) fn validate_knot_vector(degree: usize, knots: &[f64]) -> Result<usize, CurveError> {
    if degree == 0 || degree > MAX_DEGREE {
        return Err(CurveError::InvalidDegree {
            degree,
            point_count: knots.len().saturating_sub(degree.saturating_add(1)),
        });
    }
    if knots.len() < 2 * degree + 2 {
        return Err(CurveError::TooFewKnots {
            len: knots.len(),
            degree,
        });
    }
    let n = knots.len() - degree - 1;
    validate_knots(degree, n, knots)?;
    Ok(n)
}

/// `TooManyPoints` above [`MAX_POINT_COUNT`], then `InvalidDegree` as in [`validate_knots`].
fn check_count(n: usize, degree: usize) -> Result<(), CurveError> {
    if n > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count: n,
            max: MAX_POINT_COUNT,
        });
    }
    check_degree(degree, n)
}

/// The uniform knot vector `t_j = j`, `j = 0 … n + degree`, for `n` control points.
///
/// The domain is `[t_p, t_n] = [degree, n]`; each unit interval `[k + p, k + p + 1]` is one
/// polynomial piece made of `P_k … P_{k+p}`. The curve does *not* start at `P_0` (for degree 3
/// it starts at `(P_0 + 4P_1 + P_2)/6`). With `degree = 3` this is the curve of
/// [`UniformCubicBSpline`](crate::UniformCubicBSpline) with its parameter shifted by 3: its
/// `u ∈ [0, n − 3]` is `u + 3` here (subtract `degree` from every knot to get the domain
/// `[0, n − degree]` instead; any knot vector may be shifted or scaled without changing the
/// shape).
///
/// # Errors
/// [`CurveError::TooManyPoints`] for `n > MAX_POINT_COUNT`; [`CurveError::InvalidDegree`]
/// unless `1 ≤ degree ≤ MAX_DEGREE` and `degree < n`.
///
/// ```
/// use bspline_core::uniform_knots;
/// assert_eq!(uniform_knots(4, 2)?, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn uniform_knots(n: usize, degree: usize) -> Result<Vec<f64>, CurveError> {
    check_count(n, degree)?;
    Ok((0..n + degree + 1).map(|j| j as f64).collect())
}

/// The knots `t_j = j − degree`, `j = 0 … n + degree`: uniform, with the domain
/// `[t_p, t_n] = [0, n − degree]`, so that a curve of any degree is parametrised like the
/// uniform cubic one (`u ∈ [0, segment count]`).
///
/// # Errors
/// As [`uniform_knots`].
///
/// ```
/// use bspline_core::uniform_knots_from_zero;
/// assert_eq!(uniform_knots_from_zero(4, 2)?, vec![-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn uniform_knots_from_zero(n: usize, degree: usize) -> Result<Vec<f64>, CurveError> {
    let mut knots = uniform_knots(n, degree)?;
    for t in &mut knots {
        *t -= degree as f64;
    }
    Ok(knots)
}

/// The clamped knot vector: `degree + 1` equal knots at each end, uniform inside,
///
/// ```text
/// 0, …, 0 (p + 1 times), 1, 2, …, n − p − 1, n − p, …, n − p (p + 1 times)
/// ```
///
/// with the domain `[0, n − degree]` (`n − degree` unit spans). The curve starts at `P_0` and
/// ends at `P_{n−1}`, tangent there to the first and last legs of the control polygon; with
/// `n = degree + 1` it is the Bézier curve of the control points.
///
/// Terminology clash: many texts (and the issue) call this knot vector *open uniform*; others
/// use "open" for a non-closed curve with the plain [`uniform_knots`], and "clamped" is what
/// e.g. the NURBS Book and OpenNURBS say. Here *clamped* always means the curve touches its end
/// points.
///
/// # Errors
/// As [`uniform_knots`].
///
/// ```
/// use bspline_core::clamped_knots;
/// assert_eq!(clamped_knots(5, 2)?, vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn clamped_knots(n: usize, degree: usize) -> Result<Vec<f64>, CurveError> {
    check_count(n, degree)?;
    let end = (n - degree) as f64;
    Ok((0..n + degree + 1)
        .map(|j| crate::point::clamp(j as f64 - degree as f64, 0.0, end))
        .collect())
}

/// The knot vector of a closed (periodic) curve of degree `degree` through `n` distinct
/// control points.
///
/// A closed curve of degree `p` is represented as an ordinary B-spline over the `n + p`
/// *wrapped* control points `P_0, …, P_{n−1}, P_0, …, P_{p−1}` (indices mod `n`, see
/// [`closed_control_points`]) with uniform knots `t_j = j`, `j = 0 … n + 2p`: this function is
/// `uniform_knots(n + degree, degree)`. The domain is `[p, n + p]` (`n` unit spans); the piece
/// on `[k + p, k + p + 1]` is made of `P_k … P_{k+p}` (mod `n`), so the end joins the start
/// with `C^{p−1}` continuity, like every other knot. For degree 3 this is the closed
/// [`UniformCubicBSpline`](crate::UniformCubicBSpline) with its parameter shifted by 3.
///
/// # Errors
/// [`CurveError::TooFewPoints`] (`minimum: 3`) for `n < 3`; [`CurveError::TooManyPoints`] for
/// `n > MAX_POINT_COUNT`; [`CurveError::InvalidDegree`] for `degree = 0` or
/// `degree > MAX_DEGREE` (a degree above `n` is fine: the points wrap more than once).
///
/// ```
/// use bspline_core::periodic_knots;
/// assert_eq!(periodic_knots(3, 2)?.len(), 3 + 2 * 2 + 1);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn periodic_knots(n: usize, degree: usize) -> Result<Vec<f64>, CurveError> {
    check_closed_count(n, degree)?;
    uniform_knots(n + degree, degree)
}

fn check_closed_count(n: usize, degree: usize) -> Result<(), CurveError> {
    if n < 3 {
        return Err(CurveError::TooFewPoints {
            count: n,
            minimum: 3,
        });
    }
    if n > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count: n,
            max: MAX_POINT_COUNT,
        });
    }
    if degree == 0 || degree > MAX_DEGREE {
        return Err(CurveError::InvalidDegree {
            degree,
            point_count: n,
        });
    }
    Ok(())
}

/// The wrapped control points of a closed curve: the flat coordinates of
/// `P_0, …, P_{n−1}, P_0, …, P_{degree−1}` (point `i` is `P_{i mod n}`, `n + degree` points),
/// to be used with [`periodic_knots`]`(n, degree)`.
///
/// # Errors
/// [`CurveError::OddCoordinateCount`] for an odd `coords.len()`, then as [`periodic_knots`]
/// for `n = coords.len() / 2`. Coordinates are copied, not checked (the curve functions check
/// them).
pub fn closed_control_points(coords: &[f64], degree: usize) -> Result<Vec<f64>, CurveError> {
    if coords.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: coords.len() });
    }
    let n = coords.len() / 2;
    check_closed_count(n, degree)?;
    Ok((0..n + degree)
        .flat_map(|i| [coords[2 * (i % n)], coords[2 * (i % n) + 1]])
        .collect())
}

/// The multiplicity of `u` in `knots`: how many knots are exactly equal to `u` (0 if none).
///
/// A knot of multiplicity `m` inside the domain makes a curve of degree `p` exactly `C^{p−m}`
/// there (derivatives up to order `p − m` are continuous, order `p − m + 1` may jump).
pub fn knot_multiplicity(knots: &[f64], u: f64) -> usize {
    knots.iter().filter(|&&t| t == u).count()
}

/// The distinct values of a (non-decreasing) knot vector with their multiplicities, in order:
/// `[(value, multiplicity), …]` (runs of equal consecutive knots).
///
/// ```
/// use bspline_core::distinct_knots;
/// assert_eq!(
///     distinct_knots(&[0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.0]),
///     vec![(0.0, 3), (1.0, 1), (2.0, 2), (3.0, 3)]
/// );
/// ```
pub fn distinct_knots(knots: &[f64]) -> Vec<(f64, usize)> {
    let mut out: Vec<(f64, usize)> = Vec::new();
    for &t in knots {
        match out.last_mut() {
            Some((value, count)) if *value == t => *count += 1,
            _ => out.push((t, 1)),
        }
    }
    out
}

/// The domain `(t_p, t_n)` of a validated knot vector with `n` control points.
pub(crate) fn domain_of(degree: usize, n: usize, knots: &[f64]) -> (f64, f64) {
    (knots[degree], knots[n])
}

/// The span of `u ∈ [t_p, t_n]` for validated knots (no checks): see [`find_span`].
pub(crate) fn span_of(degree: usize, n: usize, knots: &[f64], u: f64, side: Side) -> usize {
    let inner = &knots[degree..=n];
    let (start, end) = (inner[0], inner[inner.len() - 1]);
    // Number of knots t_p … t_n that are ≤ u (Right) or < u (Left). The span is the last of
    // them; at the ends of the domain the rule switches so that the span is never empty.
    let count = match side {
        Side::Right if u < end => inner.partition_point(|&t| t <= u),
        Side::Left if u > start => inner.partition_point(|&t| t < u),
        Side::Right => inner.partition_point(|&t| t < end),
        Side::Left => inner.partition_point(|&t| t <= start),
    };
    degree + count - 1
}

/// The knot span `s` of `u`: the index with `t_s ≤ u < t_{s+1}` and `degree ≤ s ≤ n − 1`, so
/// that `N_{s−p,p} … N_{s,p}` are the basis functions that may be non-zero at `u` and
/// `P_{s−p} … P_s` the control points that matter (binary search, `O(log n)`).
///
/// `n = knots.len() − degree − 1`. At a knot the span that starts there is returned
/// (right-continuous, as [`Side::Right`]); at `u = t_n`, the end of the domain, the last
/// non-empty span (`t_s < t_{s+1} = t_n`). The returned span is never empty.
///
/// # Errors
/// The knot errors of [`validate_knots`] (and [`CurveError::TooFewKnots`] for fewer than
/// `2·degree + 2` knots); [`CurveError::ParameterOutOfDomain`] (`name: "u"`) unless `u` is in
/// the domain `[t_p, t_n]`.
///
/// ```
/// use bspline_core::find_span;
/// let knots = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.0]; // degree 2, 6 points
/// assert_eq!(find_span(2, &knots, 0.0)?, 2);
/// assert_eq!(find_span(2, &knots, 1.5)?, 3);
/// assert_eq!(find_span(2, &knots, 2.0)?, 5); // the span [t_5, t_6) = [2, 3) starts at 2
/// assert_eq!(find_span(2, &knots, 3.0)?, 5); // the end: the last non-empty span
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn find_span(degree: usize, knots: &[f64], u: f64) -> Result<usize, CurveError> {
    find_span_on_side(degree, knots, u, Side::Right)
}

/// The knot span of `u` on the given [`Side`]: [`Side::Right`] is [`find_span`];
/// [`Side::Left`] returns the `s` with `t_s < u ≤ t_{s+1}` (the span that ends at a knot `u`),
/// and at `u = t_p` the first non-empty span.
///
/// # Errors
/// As [`find_span`].
pub fn find_span_on_side(
    degree: usize,
    knots: &[f64],
    u: f64,
    side: Side,
) -> Result<usize, CurveError> {
    let n = validate_knot_vector(degree, knots)?;
    check_parameter("u", u, domain_of(degree, n, knots))?;
    Ok(span_of(degree, n, knots, u, side))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ErrorKind;

    #[test]
    fn helpers() {
        assert_eq!(
            uniform_knots(5, 3),
            Ok((0..9).map(f64::from).collect::<Vec<_>>())
        );
        assert_eq!(
            clamped_knots(4, 3),
            Ok(vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
        );
        assert_eq!(
            clamped_knots(6, 1),
            Ok(vec![0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0])
        );
        for (n, p) in [(2, 1), (4, 3), (9, 7), (40, 5)] {
            for knots in [uniform_knots(n, p), clamped_knots(n, p)] {
                let knots = knots.unwrap_or_default();
                assert_eq!(validate_knots(p, n, &knots), Ok(()), "n = {n}, p = {p}");
            }
        }
        assert_eq!(
            uniform_knots(3, 3),
            Err(CurveError::InvalidDegree {
                degree: 3,
                point_count: 3
            })
        );
        assert_eq!(
            clamped_knots(MAX_POINT_COUNT + 1, 3),
            Err(CurveError::TooManyPoints {
                count: MAX_POINT_COUNT + 1,
                max: MAX_POINT_COUNT
            })
        );
        assert_eq!(
            periodic_knots(usize::MAX, 3).map_err(|e| e.kind()),
            Err(ErrorKind::Range)
        );
        assert_eq!(
            periodic_knots(2, 3),
            Err(CurveError::TooFewPoints {
                count: 2,
                minimum: 3
            })
        );
        // A degree above n is fine when closed: the points wrap more than once.
        let knots = periodic_knots(3, 7).unwrap_or_default();
        assert_eq!(validate_knots(7, 10, &knots), Ok(()));
        let wrapped = closed_control_points(&[0.0, 1.0, 2.0, 3.0, 4.0, 5.0], 4);
        assert_eq!(
            wrapped,
            Ok(vec![
                0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 0.0, 1.0
            ])
        );
        assert_eq!(
            closed_control_points(&[0.0; 5], 2),
            Err(CurveError::OddCoordinateCount { len: 5 })
        );
        assert_eq!(knot_multiplicity(&[0.0, 1.0, 1.0, 1.0, 2.0], 1.0), 3);
        assert_eq!(knot_multiplicity(&[0.0, 1.0], 0.5), 0);
        assert_eq!(distinct_knots(&[]), vec![]);
    }

    #[test]
    fn validation_messages() {
        let cases: Vec<(usize, usize, Vec<f64>, &str)> = vec![
            (0, 4, vec![0.0; 5], "degree must be at least 1, got 0"),
            (
                33,
                40,
                vec![0.0; 74],
                "degree = 33 exceeds the largest supported degree 32",
            ),
            (
                3,
                3,
                vec![0.0; 7],
                "a curve of degree 3 needs at least 4 control points, got 3",
            ),
            (
                2,
                4,
                vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
                "knots must have n + degree + 1 = 7 entries (n = 4 control points, degree 2), got 6",
            ),
            (
                1,
                2,
                vec![0.0, f64::NAN, 2.0, 3.0],
                "knots[1] = NaN is not a finite number",
            ),
            (
                1,
                2,
                vec![0.0, 1.0, f64::NEG_INFINITY, 3.0],
                "knots[2] = -Infinity is not a finite number",
            ),
            (
                1,
                2,
                vec![0.0, 1.0, 2.0, 2e300],
                "knots[3] = 2e+300 exceeds the largest accepted magnitude 1e+300",
            ),
            (
                3,
                4,
                vec![0.0, 1.0, 2.0, 3.0, 3.0, 2.0, 6.0, 7.0],
                "knots[5] = 2 is less than knots[4] = 3: knots must be non-decreasing",
            ),
            (
                2,
                5,
                vec![0.0, 1.0, 2.0, 2.0, 2.0, 2.0, 4.0, 5.0],
                "knots[5] = 2 repeats the value more than degree + 1 = 3 times",
            ),
            (
                2,
                4,
                vec![0.0, 1.0, 2.0, 2.0, 2.0, 3.0, 4.0],
                "knots[2] = knots[4] = 2: the domain [knots[degree], knots[n]] is empty \
                 (it needs knots[2] < knots[4])",
            ),
        ];
        for (degree, n, knots, message) in cases {
            let result = validate_knots(degree, n, &knots);
            let ctx = format!("degree {degree}, n = {n}, knots = {knots:?}");
            match result {
                Err(e) => {
                    assert_eq!(e.to_string(), message, "{ctx}");
                    assert_eq!(e.kind(), ErrorKind::Range, "{ctx}");
                }
                Ok(()) => panic!("{ctx}: accepted"),
            }
        }
        // p + 1 equal knots (clamped ends, or a break inside) are fine.
        assert_eq!(
            validate_knots(2, 6, &[0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0]),
            Ok(())
        );
        assert_eq!(
            validate_knot_vector(3, &[0.0; 7]),
            Err(CurveError::TooFewKnots { len: 7, degree: 3 })
        );
        assert_eq!(
            CurveError::TooFewKnots { len: 7, degree: 3 }.to_string(),
            "a knot vector of degree 3 needs at least 2 * degree + 2 = 8 knots, got 7"
        );
    }

    #[test]
    fn spans() {
        // degree 2, n = 6, domain [0, 3]; knot 2 has multiplicity 2.
        let knots = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.0];
        let right = |u| find_span(2, &knots, u);
        let left = |u| find_span_on_side(2, &knots, u, Side::Left);
        assert_eq!(right(0.0), Ok(2));
        assert_eq!(left(0.0), Ok(2));
        assert_eq!(right(0.5), Ok(2));
        assert_eq!(right(1.0), Ok(3));
        assert_eq!(left(1.0), Ok(2));
        assert_eq!(right(2.0), Ok(5));
        assert_eq!(left(2.0), Ok(3));
        assert_eq!(right(3.0), Ok(5));
        assert_eq!(left(3.0), Ok(5));
        for u in [-0.1, 3.1, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(right(u), Err(CurveError::ParameterOutOfDomain { min, max, .. }) if min == 0.0 && max == 3.0),
                "u = {u}"
            );
        }
        // An empty first span inside the domain: t_2 = t_3 = 1 (degree 2, n = 5).
        let knots = [0.0, 0.5, 1.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(find_span_on_side(2, &knots, 1.0, Side::Left), Ok(3));
        assert_eq!(find_span(2, &knots, 1.0), Ok(3));
        // An empty last span: t_4 = t_5 = 3 (degree 2, n = 5).
        let knots = [0.0, 1.0, 2.0, 2.5, 3.0, 3.0, 4.0, 5.0];
        assert_eq!(find_span(2, &knots, 3.0), Ok(3));
    }
}
