//! Interpolation: the uniform cubic B-spline through given data points (the notes' "forcing
//! interpolation", done by solving for the control points instead of tripling them).
//!
//! With this crate's indexing ([`UniformCubicBSpline`]: segment `k` uses `P_k … P_{k+3}` on
//! `u ∈ [k, k + 1]`), the curve at the integer parameter `u = j` and its second derivative
//! there are
//!
//! ```text
//! Q(j)  = (P_j + 4P_{j+1} + P_{j+2}) / 6,      Q″(j) = P_j − 2P_{j+1} + P_{j+2}.
//! ```
//!
//! **Open**, `n ≥ 2` data points `D_0 … D_{n−1}`: `n + 2` control points `P_0 … P_{n+1}`,
//! `n − 1` segments, domain `[0, n − 1]`, `Q(j) = D_j`. Those are `n` equations for `n + 2`
//! unknowns; the natural end conditions `Q″(0) = Q″(n − 1) = 0` close the system:
//!
//! ```text
//! Q″(0) = 0  and  Q(0) = D_0:   P_0 + P_2 = 2P_1  and  P_0 + 4P_1 + P_2 = 6D_0
//!                               ⇒  P_1 = D_0,  P_0 = 2D_0 − P_2
//! likewise at the end:          P_n = D_{n−1},  P_{n+1} = 2D_{n−1} − P_{n−1}
//! j = 1 … n − 2:                P_j + 4P_{j+1} + P_{j+2} = 6D_j
//! ```
//!
//! a tridiagonal system `(1, 4, 1)` for `P_2 … P_{n−1}` (right-hand sides of the first and last
//! rows minus the known `D_0` and `D_{n−1}`), solved by the Thomas algorithm in `O(n)`; it is
//! strictly diagonally dominant, so elimination without pivoting is stable. The curve is `C²`,
//! cubic on each unit interval, through every `D_j` at `u = j`, with `Q″ = 0` at both ends: the
//! natural cubic spline at uniform parameters (what d3-shape's `curveNatural` draws). With two
//! data points it is the straight segment `D_0 D_1`.
//!
//! **Closed**, `n ≥ 3`: `n` control points (indices mod `n`), `n` segments, domain `[0, n]`, and
//! `Q(j) = D_j` for `j = 0 … n − 1`:
//!
//! ```text
//! P_j + 4P_{j+1} + P_{j+2} = 6D_j   (mod n)
//! ```
//!
//! With `X_j = P_{j+1}` this is the symmetric cyclic system `X_{j−1} + 4X_j + X_{j+1} = 6D_j`:
//! the control point *after* the one with the same index carries the weight 4 (the index shift
//! is `P_{(j+1) mod n} = X_j`). It is solved in `O(n)` by the Sherman–Morrison formula: with
//! `γ = −4`, `A = T + u vᵀ`, `u = (γ, 0, …, 0, 1)ᵀ`, `v = (1, 0, …, 0, 1/γ)ᵀ`, where `T` is
//! tridiagonal `(1, 4, 1)` with its corner diagonal entries changed to `4 − γ = 8` and
//! `4 − 1/γ = 4.25`; then `X = y − (v·y)/(1 + v·z) z` with `T y = 6D` and `T z = u`.

use crate::checks::validate_point;
use crate::{CurveError, Point, UniformCubicBSpline, MAX_ABS_COORDINATE, MAX_POINT_COUNT};

/// The number of control points of the interpolating curve through `data_points` points:
/// `n + 2` when open, `n` when closed.
pub fn interpolation_point_count(data_points: usize, closed: bool) -> usize {
    if closed {
        data_points
    } else {
        data_points.saturating_add(2)
    }
}

/// The length of the `scratch` slice that [`interpolate_uniform_cubic_into`] needs: `n` when
/// open, `2n` when closed (`n` = the number of data points).
pub fn interpolation_scratch_len(data_points: usize, closed: bool) -> usize {
    if closed {
        data_points.saturating_mul(2)
    } else {
        data_points
    }
}

/// Point `i` of flat coordinates.
fn get(flat: &[f64], i: usize) -> Point {
    Point::new(flat[2 * i], flat[2 * i + 1])
}

/// Sets point `i` of flat coordinates.
fn set(flat: &mut [f64], i: usize, p: Point) {
    flat[2 * i] = p.x;
    flat[2 * i + 1] = p.y;
}

/// Solves `X_{k−1} + b_k X_k + X_{k+1} = r_k`, `k = 0 … m − 1` (no wrap), by the Thomas
/// algorithm, in place on the points `first … first + m − 1` of `x` (both coordinates; on entry
/// they hold `r_k`). `c` (`m` entries) receives the elimination factors `c'_k = 1/(b_k − c'_{k−1})`:
///
/// ```text
/// d'_k = (r_k − d'_{k−1}) c'_k,    X_{m−1} = d'_{m−1},    X_k = d'_k − c'_k X_{k+1}
/// ```
///
/// `b` must make the matrix strictly diagonally dominant (`|b_k| > 2`), so no pivoting is
/// needed and every `|c'_k| < 1/2`.
fn thomas(x: &mut [f64], first: usize, c: &mut [f64], b: impl Fn(usize) -> f64) {
    let m = c.len();
    let mut previous = 0.0;
    for (k, ck) in c.iter_mut().enumerate() {
        let inv = 1.0 / (b(k) - previous);
        *ck = inv;
        let r = get(x, first + k);
        let v = if k > 0 { r - get(x, first + k - 1) } else { r };
        set(x, first + k, v * inv);
        previous = inv;
    }
    for k in (0..m.saturating_sub(1)).rev() {
        let v = get(x, first + k) - get(x, first + k + 1) * c[k];
        set(x, first + k, v);
    }
}

/// [`thomas`] for one scalar right-hand side with the factors `c` already computed.
fn thomas_scalar(x: &mut [f64], c: &[f64]) {
    let m = x.len();
    for k in 0..m {
        x[k] = if k > 0 {
            (x[k] - x[k - 1]) * c[k]
        } else {
            x[k] * c[k]
        };
    }
    for k in (0..m.saturating_sub(1)).rev() {
        x[k] -= x[k + 1] * c[k];
    }
}

/// The open system (module documentation) into `out` (`n + 2` points): `P_1 = D_0`,
/// `P_n = D_{n−1}`, Thomas for `P_2 … P_{n−1}`, then `P_0` and `P_{n+1}`; `c` needs `n − 2`
/// entries.
fn solve_open(data: &[f64], out: &mut [f64], c: &mut [f64]) {
    let n = data.len() / 2;
    let m = n - 2;
    // Row k (unknown P_{k+2}) is equation j = k + 1: 6 D_{k+1}, minus the known P_1 = D_0 in
    // the first row and P_n = D_{n−1} in the last one.
    for k in 0..m {
        let mut r = get(data, k + 1) * 6.0;
        if k == 0 {
            r = r - get(data, 0);
        }
        if k + 1 == m {
            r = r - get(data, n - 1);
        }
        set(out, k + 2, r);
    }
    thomas(out, 2, &mut c[..m], |_| 4.0);
    let (d0, dn) = (get(data, 0), get(data, n - 1));
    set(out, 1, d0);
    set(out, n, dn);
    let p0 = d0 * 2.0 - get(out, 2);
    set(out, 0, p0);
    let pn1 = dn * 2.0 - get(out, n - 1);
    set(out, n + 1, pn1);
}

/// The closed system (module documentation) by Sherman–Morrison into `out` (`n` points);
/// `scratch` needs `2n` entries (the elimination factors and the correction vector `z`).
fn solve_closed(data: &[f64], out: &mut [f64], scratch: &mut [f64]) {
    /// `γ = −b_0`, the usual choice: it keeps `T` diagonally dominant (`8` and `4.25`).
    const GAMMA: f64 = -4.0;
    let n = data.len() / 2;
    let (c, z) = scratch.split_at_mut(n);
    let b = |k: usize| {
        if k == 0 {
            4.0 - GAMMA
        } else if k == n - 1 {
            4.0 - 1.0 / GAMMA
        } else {
            4.0
        }
    };
    // T y = 6D, y stored as X_j at point j for now.
    for j in 0..n {
        set(out, j, get(data, j) * 6.0);
    }
    thomas(out, 0, c, b);
    // T z = u = (γ, 0, …, 0, 1)ᵀ.
    z.fill(0.0);
    z[0] = GAMMA;
    z[n - 1] = 1.0;
    thomas_scalar(z, c);
    // X = y − (v·y)/(1 + v·z) z,  v = (1, 0, …, 0, 1/γ)ᵀ.
    let vy = get(out, 0) + get(out, n - 1) * (1.0 / GAMMA);
    let vz = z[0] + z[n - 1] / GAMMA;
    let factor = 1.0 / (1.0 + vz);
    for (j, &zj) in z.iter().enumerate() {
        let v = get(out, j) - vy * (factor * zj);
        set(out, j, v);
    }
    // P_{(j+1) mod n} = X_j: shift by one point.
    out.rotate_right(2);
}

/// Computes the control points of the uniform cubic B-spline that passes through the data
/// points `data = [x0, y0, x1, y1, …]` (`n` points) at `u = 0, 1, …`: open, `n + 2` control
/// points with natural end conditions, domain `[0, n − 1]`; closed, `n` control points,
/// domain `[0, n]` (see the module documentation for the systems and their derivation).
/// Writes the flat control-point coordinates into `out` and uses `scratch`; `O(n)`, no
/// allocation. The result is the control polygon of a [`UniformCubicBSpline`] with the same
/// `closed` flag: `Q(j) = (P_j + 4P_{j+1} + P_{j+2})/6 = D_j`.
///
/// # Errors
/// - [`CurveError::OddCoordinateCount`] for an odd `data.len()`;
/// - [`CurveError::TooFewDataPoints`] for fewer than 2 data points (3 when closed);
/// - [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] for a data
///   coordinate that is not finite or exceeds [`MAX_ABS_COORDINATE`] (index = data point);
/// - [`CurveError::TooManyPoints`] if the curve would have more than
///   [`MAX_POINT_COUNT`] control points;
/// - [`CurveError::BufferLength`] unless `out.len() == 2 · interpolation_point_count(n, closed)`
///   and `scratch.len() == interpolation_scratch_len(n, closed)`;
/// - [`CurveError::InterpolatedPointTooLarge`] if a control point would exceed
///   [`MAX_ABS_COORDINATE`] (only possible for data beyond [`MAX_ABS_INTERPOLATION_DATA`](crate::MAX_ABS_INTERPOLATION_DATA);
///   `out` then holds the oversized result).
///
/// ```
/// use bspline_core::{interpolate_uniform_cubic_into, Point, UniformCubicBSpline};
/// let data = [0.0, 0.0, 1.0, 2.0, 3.0, 2.0, 4.0, 0.0];
/// let mut out = [0.0; 12];
/// let mut scratch = [0.0; 4];
/// interpolate_uniform_cubic_into(&data, false, &mut out, &mut scratch)?;
/// let curve = UniformCubicBSpline::from_flat(&out, false)?;
/// for j in 0..4 {
///     let q = curve.point_at(j as f64)?;
///     assert!(q.distance(Point::new(data[2 * j], data[2 * j + 1])) < 1e-12);
/// }
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn interpolate_uniform_cubic_into(
    data: &[f64],
    closed: bool,
    out: &mut [f64],
    scratch: &mut [f64],
) -> Result<(), CurveError> {
    if data.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: data.len() });
    }
    let n = data.len() / 2;
    let minimum = if closed { 3 } else { 2 };
    if n < minimum {
        return Err(CurveError::TooFewDataPoints { count: n, minimum });
    }
    let d = |j: usize| Point::new(data[2 * j], data[2 * j + 1]);
    for j in 0..n {
        validate_point(j, d(j))?;
    }
    let points = interpolation_point_count(n, closed);
    if points > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count: points,
            max: MAX_POINT_COUNT,
        });
    }
    if out.len() != 2 * points {
        return Err(CurveError::BufferLength {
            name: "out",
            len: out.len(),
            expected: 2 * points,
        });
    }
    if scratch.len() != interpolation_scratch_len(n, closed) {
        return Err(CurveError::BufferLength {
            name: "scratch",
            len: scratch.len(),
            expected: interpolation_scratch_len(n, closed),
        });
    }
    if closed {
        solve_closed(data, out, scratch);
    } else {
        solve_open(data, out, scratch);
    }
    for (index, c) in out.chunks_exact(2).enumerate() {
        for (axis, value) in [(crate::Axis::X, c[0]), (crate::Axis::Y, c[1])] {
            if value.is_nan() || value.abs() > MAX_ABS_COORDINATE {
                return Err(CurveError::InterpolatedPointTooLarge { index, axis, value });
            }
        }
    }
    Ok(())
}

/// The interpolating [`UniformCubicBSpline`] through `data` (see
/// [`interpolate_uniform_cubic_into`]): open, `n + 2` control points, `Q(j) = D_j` for
/// `u = j ∈ [0, n − 1]` and `Q″ = 0` at both ends; closed, `n` control points, `Q(j) = D_j`
/// for `j = 0 … n − 1`, domain `[0, n]`.
///
/// # Errors
/// As [`interpolate_uniform_cubic_into`] (without the buffer errors).
///
/// ```
/// use bspline_core::{interpolate_uniform_cubic, Point};
/// let data = [Point::new(0.0, 0.0), Point::new(1.0, 1.0), Point::new(2.0, 0.0)];
/// let curve = interpolate_uniform_cubic(&data, true)?;
/// assert_eq!(curve.point_count(), 3);
/// assert!(curve.point_at(1.0)?.distance(data[1]) < 1e-12);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn interpolate_uniform_cubic(
    data: &[Point],
    closed: bool,
) -> Result<UniformCubicBSpline, CurveError> {
    let flat: Vec<f64> = data.iter().flat_map(|p| [p.x, p.y]).collect();
    let n = data.len();
    let mut out = vec![0.0; 2 * interpolation_point_count(n, closed)];
    let mut scratch = vec![0.0; interpolation_scratch_len(n, closed)];
    interpolate_uniform_cubic_into(&flat, closed, &mut out, &mut scratch)?;
    UniformCubicBSpline::from_flat(&out, closed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{assert_close, points, scale_of};
    use crate::MAX_ABS_INTERPOLATION_DATA;
    use crate::{Axis, ErrorKind};
    use proptest::prelude::*;

    /// Relative tolerance (relative to the data scale) for `Q(j) = D_j` and `Q″ = 0`: a few
    /// dozen roundings in a well-conditioned (`‖A⁻¹‖∞ ≤ 1/2`) O(n) solve.
    const SOLVE_REL: f64 = 1e-13;

    /// Two data points: the curve is the segment between them, absolute (coordinates ≤ 7).
    const LINE_ABS: f64 = 1e-14;

    fn ok<T>(r: Result<T, CurveError>, ctx: &str) -> T {
        r.unwrap_or_else(|e| panic!("{ctx}: {e}"))
    }

    fn flat(points: &[Point]) -> Vec<f64> {
        points.iter().flat_map(|p| [p.x, p.y]).collect()
    }

    #[test]
    fn two_points_give_a_segment() {
        let data = [Point::new(1.0, 2.0), Point::new(4.0, -1.0)];
        let c = ok(interpolate_uniform_cubic(&data, false), "line");
        assert_eq!(
            c.points(),
            &[
                Point::new(-2.0, 5.0),
                data[0],
                data[1],
                Point::new(7.0, -4.0)
            ]
        );
        for j in 0..=8 {
            let u = f64::from(j) / 8.0;
            let q = ok(c.point_at(u), "point");
            assert_close(q, data[0].lerp(data[1], u), LINE_ABS, &format!("u = {u}"));
        }
    }

    #[test]
    fn three_points_by_hand() {
        // n = 3: P_1 = D_0, P_3 = D_2, 4 P_2 = 6 D_1 − D_0 − D_2, P_0 = 2 D_0 − P_2,
        // P_4 = 2 D_2 − P_2. D = (0,0), (1,1), (2,0): P_2 = (1, 1.5).
        let data = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 0.0),
        ];
        let c = ok(interpolate_uniform_cubic(&data, false), "three");
        assert_eq!(
            c.points(),
            &[
                Point::new(-1.0, -1.5),
                Point::new(0.0, 0.0),
                Point::new(1.0, 1.5),
                Point::new(2.0, 0.0),
                Point::new(3.0, -1.5)
            ]
        );
    }

    #[test]
    fn errors() {
        let mut out = [0.0; 8];
        let mut scratch = [0.0; 4];
        let e = interpolate_uniform_cubic_into(&[0.0, 0.0], false, &mut out, &mut scratch);
        assert_eq!(
            e,
            Err(CurveError::TooFewDataPoints {
                count: 1,
                minimum: 2
            })
        );
        assert_eq!(
            e.map_err(|e| e.to_string()),
            Err("an interpolating curve needs at least 2 data points, got 1".to_string())
        );
        let e = interpolate_uniform_cubic(&[Point::ZERO, Point::ZERO], true);
        assert_eq!(
            e.map_err(|e| e.to_string()),
            Err("a closed interpolating curve needs at least 3 data points, got 2".to_string())
        );
        assert_eq!(
            interpolate_uniform_cubic_into(&[0.0; 5], false, &mut out, &mut scratch),
            Err(CurveError::OddCoordinateCount { len: 5 })
        );
        let bad = [0.0, 0.0, 1.0, f64::NAN, 2.0, 0.0];
        let e = interpolate_uniform_cubic_into(&bad, false, &mut out, &mut scratch);
        assert_eq!(
            e,
            Err(CurveError::NonFiniteCoordinate {
                index: 1,
                axis: Axis::Y
            })
        );
        assert_eq!(e.map_err(|e| e.kind()), Err(ErrorKind::Type));
        let big = [0.0, 0.0, 2e300, 0.0];
        assert!(matches!(
            interpolate_uniform_cubic_into(&big, false, &mut out, &mut scratch),
            Err(CurveError::CoordinateTooLarge { index: 1, .. })
        ));
        let data = [0.0; 6];
        assert_eq!(
            interpolate_uniform_cubic_into(&data, false, &mut out, &mut scratch),
            Err(CurveError::BufferLength {
                name: "out",
                len: 8,
                expected: 10
            })
        );
        let mut out10 = [0.0; 10];
        assert_eq!(
            interpolate_uniform_cubic_into(&data, false, &mut out10, &mut scratch),
            Err(CurveError::BufferLength {
                name: "scratch",
                len: 4,
                expected: 3
            })
        );
        assert_eq!(
            interpolate_uniform_cubic_into(&data, true, &mut out10[..6], &mut [0.0; 6]),
            Ok(())
        );
    }

    /// Alternating data make the largest control points (about 3 |D| inside, more at the open
    /// ends): within the documented bound they always fit, at MAX_ABS_COORDINATE they do not.
    #[test]
    fn size_bounds() {
        for closed in [false, true] {
            for n in [2usize, 3, 4, 5, 10, 11] {
                if closed && n < 3 {
                    continue;
                }
                let alternating = |m: f64| -> Vec<Point> {
                    (0..n)
                        .map(|j| {
                            let s = if j % 2 == 0 { m } else { -m };
                            Point::new(s, -s)
                        })
                        .collect()
                };
                let fits =
                    interpolate_uniform_cubic(&alternating(MAX_ABS_INTERPOLATION_DATA), closed);
                assert!(fits.is_ok(), "closed = {closed}, n = {n}: {fits:?}");
                let too_big = interpolate_uniform_cubic(&alternating(MAX_ABS_COORDINATE), closed);
                assert!(
                    matches!(too_big, Err(CurveError::InterpolatedPointTooLarge { .. })),
                    "closed = {closed}, n = {n}: {too_big:?}"
                );
            }
        }
        let e = CurveError::InterpolatedPointTooLarge {
            index: 0,
            axis: Axis::X,
            value: 5e300,
        };
        assert_eq!(
            e.to_string(),
            "the interpolating curve's control point 0 would have x = 5e+300, beyond the \
             largest accepted magnitude 1e+300 (data coordinates up to 1.25e+299 always fit)"
        );
    }

    proptest! {
        /// Open: the curve passes through D_j at u = j, with Q″ = 0 at both ends.
        #[test]
        fn open_curve_passes_through_the_data(data in points(2, 40)) {
            let c = ok(interpolate_uniform_cubic(&data, false), "open");
            let n = data.len();
            prop_assert_eq!(c.point_count(), n + 2);
            prop_assert_eq!(c.domain(), (0.0, (n - 1) as f64));
            let tol = SOLVE_REL * scale_of(&data);
            for (j, d) in data.iter().enumerate() {
                let q = ok(c.point_at(j as f64), "point");
                assert_close(q, *d, tol, &format!("data = {data:?}, j = {j}"));
            }
            for u in [0.0, (n - 1) as f64] {
                let q2 = ok(c.derivative_at(u, 2), "Q''");
                assert_close(q2, Point::ZERO, 8.0 * tol, &format!("data = {data:?}, Q''({u})"));
            }
        }

        /// Closed: n control points, the curve passes through D_j at u = j for j = 0 … n − 1.
        #[test]
        fn closed_curve_passes_through_the_data(data in points(3, 40)) {
            let c = ok(interpolate_uniform_cubic(&data, true), "closed");
            let n = data.len();
            prop_assert_eq!(c.point_count(), n);
            prop_assert_eq!(c.domain(), (0.0, n as f64));
            let tol = SOLVE_REL * scale_of(&data);
            for (j, d) in data.iter().enumerate() {
                let q = ok(c.point_at(j as f64), "point");
                assert_close(q, *d, tol, &format!("data = {data:?}, j = {j}"));
                // The equation itself, with this crate's indexing and the shift P_{j+1} ↔ X_j.
                let p = c.points();
                let e = (p[j] + p[(j + 1) % n] * 4.0 + p[(j + 2) % n]) * (1.0 / 6.0);
                assert_close(e, *d, tol, &format!("data = {data:?}, equation {j}"));
            }
        }

        /// Interpolation commutes with affine maps (the systems are linear and every row of
        /// the interpolation operator sums to one), and reproduces data on a line exactly.
        #[test]
        fn affine_maps_and_lines(data in points(3, 20), closed: bool, m in prop::array::uniform4(-3.0..3.0f64), shift in crate::test_util::point()) {
            let map = |p: Point| Point::new(m[0] * p.x + m[1] * p.y + shift.x, m[2] * p.x + m[3] * p.y + shift.y);
            let c = ok(interpolate_uniform_cubic(&data, closed), "data");
            let mapped: Vec<Point> = data.iter().map(|&p| map(p)).collect();
            let cm = ok(interpolate_uniform_cubic(&mapped, closed), "mapped");
            let tol = 20.0 * SOLVE_REL * scale_of(&data).max(scale_of(&mapped));
            for (i, (a, b)) in c.points().iter().zip(cm.points()).enumerate() {
                assert_close(map(*a), *b, 8.0 * tol, &format!("data = {data:?}, closed = {closed}, point {i}"));
            }
            if !closed {
                // Data at equal steps on a line: the control points continue the steps.
                let (a, d) = (data[0], data[1] - data[0]);
                let line: Vec<Point> = (0..data.len()).map(|j| a + d * j as f64).collect();
                let cl = ok(interpolate_uniform_cubic(&line, false), "line");
                for (i, q) in cl.points().iter().enumerate() {
                    let expected = a + d * (i as f64 - 1.0);
                    assert_close(*q, expected, 8.0 * tol, &format!("line {line:?}, point {i}"));
                }
            }
        }

        /// The slice form and the Vec form agree; the flat output is a valid curve.
        #[test]
        fn slice_form(data in points(3, 20), closed: bool) {
            let n = data.len();
            let mut out = vec![0.0; 2 * interpolation_point_count(n, closed)];
            let mut scratch = vec![0.0; interpolation_scratch_len(n, closed)];
            prop_assert_eq!(interpolate_uniform_cubic_into(&flat(&data), closed, &mut out, &mut scratch), Ok(()));
            let c = ok(interpolate_uniform_cubic(&data, closed), "vec");
            prop_assert_eq!(out, flat(c.points()));
        }
    }
}
