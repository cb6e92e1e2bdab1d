//! The B-spline basis functions `N_{i,p}` of a general knot vector and their derivatives.
//!
//! Cox–de Boor recursion, with terms over an empty knot interval taken as zero:
//!
//! ```text
//! N_{i,0}(u) = 1 if t_i ≤ u < t_{i+1}, else 0
//! N_{i,q}(u) = (u − t_i)/(t_{i+q} − t_i) · N_{i,q−1}(u) + (t_{i+q+1} − u)/(t_{i+q+1} − t_{i+1}) · N_{i+1,q−1}(u)
//! N′_{i,q}(u) = q/(t_{i+q} − t_i) · N_{i,q−1}(u) − q/(t_{i+q+1} − t_{i+1}) · N_{i+1,q−1}(u)
//! ```
//!
//! `N_{i,p}` is a piecewise polynomial of degree `p`, positive on `(t_i, t_{i+p+1})` and zero
//! outside `[t_i, t_{i+p+1}]` (local support); on the domain `[t_p, t_n]` the basis functions
//! are non-negative and sum to one (partition of unity).

use super::knots::{domain_of, span_of, validate_knot_vector, Side};
use crate::checks::check_parameter;
use crate::limits::MAX_DEGREE;
use crate::CurveError;

/// A stack buffer for `degree + 1` values.
pub(super) type Row = [f64; MAX_DEGREE + 1];

/// `N_{s−q,q}(u) … N_{s,q}(u)` into `out[0..=q]`, by the triangular scheme (the NURBS Book's
/// A2.2): no zero denominators when the span `s` is non-empty, and all values are convex
/// combinations, `≥ 0`, for `u ∈ [t_s, t_{s+1}]`. Needs `q ≤ s` and `s + q < knots.len()`.
pub(super) fn basis_in_span(knots: &[f64], s: usize, u: f64, q: usize, out: &mut Row) {
    let mut left: Row = [0.0; MAX_DEGREE + 1];
    let mut right: Row = [0.0; MAX_DEGREE + 1];
    out[0] = 1.0;
    for j in 1..=q {
        left[j] = u - knots[s + 1 - j];
        right[j] = knots[s + j] - u;
        let mut saved = 0.0;
        for r in 0..j {
            // right[r+1] + left[j−r] = t_{s+r+1} − t_{s+1−j+r} ≥ t_{s+1} − t_s > 0.
            let temp = out[r] / (right[r + 1] + left[j - r]);
            out[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        out[j] = saved;
    }
}

/// The derivatives of order `order ≤ p` of `N_{s−p,p} … N_{s,p}` at `u` into `out[0..=p]`:
/// the values of degree `p − order` raised `order` times by
/// `N^{(k)}_{i,q} = q (N^{(k−1)}_{i,q−1}/(t_{i+q} − t_i) − N^{(k−1)}_{i+1,q−1}/(t_{i+q+1} − t_{i+1}))`
/// (denominators inside a non-empty span are positive; a term outside the row is zero).
pub(super) fn basis_derivatives_in_span(
    knots: &[f64],
    p: usize,
    s: usize,
    u: f64,
    order: usize,
    out: &mut Row,
) {
    let q0 = p - order;
    basis_in_span(knots, s, u, q0, out);
    for q in q0 + 1..=p {
        // out[0..q] holds the row of degree q − 1: global indices s − q + 1 … s.
        let qf = q as f64;
        let mut next: Row = [0.0; MAX_DEGREE + 1];
        for (j, slot) in next.iter_mut().enumerate().take(q + 1) {
            let i = s + j - q; // global index of N_{i,q}
            let mut value = 0.0;
            if j >= 1 {
                value += out[j - 1] / (knots[i + q] - knots[i]);
            }
            if j < q {
                value -= out[j] / (knots[i + q + 1] - knots[i + 1]);
            }
            *slot = qf * value;
        }
        *out = next;
    }
}

/// `BufferLength` unless `out.len() == expected`.
fn check_len(name: &'static str, len: usize, expected: usize) -> Result<(), CurveError> {
    if len != expected {
        return Err(CurveError::BufferLength {
            name,
            len,
            expected,
        });
    }
    Ok(())
}

/// The `degree + 1` basis functions that may be non-zero at `u`: writes
/// `out[j] = N_{s−p+j,p}(u)`, `j = 0 … p`, and returns `s − p`, the index of the first one
/// (`s` = [`find_span`](crate::find_span)`(degree, knots, u)`). Every other `N_{i,p}(u)` is
/// zero. For `u` in the domain `[t_p, t_n]` the values are `≥ 0` and sum to 1 up to rounding.
/// At a knot the right-hand limit is taken (at `t_n`, the left one).
///
/// # Errors
/// The knot errors of [`validate_knots`](crate::validate_knots) (with
/// `n = knots.len() − degree − 1`); [`CurveError::ParameterOutOfDomain`] (`name: "u"`) for `u`
/// outside `[t_p, t_n]`; [`CurveError::BufferLength`] (`name: "out"`) unless
/// `out.len() == degree + 1`.
///
/// ```
/// use bspline_core::nonzero_basis;
/// let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]; // degree 2: the Bernstein polynomials
/// let mut n = [0.0; 3];
/// assert_eq!(nonzero_basis(2, &knots, 0.5, &mut n)?, 0);
/// assert_eq!(n, [0.25, 0.5, 0.25]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn nonzero_basis(
    degree: usize,
    knots: &[f64],
    u: f64,
    out: &mut [f64],
) -> Result<usize, CurveError> {
    nonzero_basis_derivatives(degree, knots, u, 0, out)
}

/// The derivatives `d^order N_{i,p} / du^order` at `u` of the `degree + 1` basis functions
/// that may be non-zero there: `out[j]` for `i = s − p + j`, returning `s − p` as
/// [`nonzero_basis`] (`order = 0` is [`nonzero_basis`]). For `order ≥ 1` they sum to zero.
/// At a knot of multiplicity `m` the derivatives of order `> p − m` jump; the right-hand one
/// is returned (at `t_n`, the left one).
///
/// # Errors
/// As [`nonzero_basis`], and [`CurveError::DerivativeOrderAboveDegree`] for `order > degree`.
pub fn nonzero_basis_derivatives(
    degree: usize,
    knots: &[f64],
    u: f64,
    order: u32,
    out: &mut [f64],
) -> Result<usize, CurveError> {
    let n = validate_knot_vector(degree, knots)?;
    if order as usize > degree {
        return Err(CurveError::DerivativeOrderAboveDegree { order, degree });
    }
    check_parameter("u", u, domain_of(degree, n, knots))?;
    check_len("out", out.len(), degree + 1)?;
    let s = span_of(degree, n, knots, u, Side::Right);
    let mut row: Row = [0.0; MAX_DEGREE + 1];
    basis_derivatives_in_span(knots, degree, s, u, order as usize, &mut row);
    out.copy_from_slice(&row[..=degree]);
    Ok(s - degree)
}

/// One basis function `N_{i,p}(u)` anywhere on the whole knot range `u ∈ [t_0, t_{n+p}]`
/// (not only the domain), by the Cox–de Boor recursion over its own `p + 2` knots: zero
/// outside `[t_i, t_{i+p+1}]`, positive inside `(t_i, t_{i+p+1})`. This is what a plot of the
/// basis over the whole knot vector needs (outside the domain the functions no longer sum to
/// one).
///
/// Half-open intervals as in the recursion, `t_j ≤ u < t_{j+1}` (right-continuous at a knot),
/// except at the end of the domain `u = t_n` and at the last knot `u = t_{n+p}`, where the
/// interval to the left is used; so on the domain this agrees with [`nonzero_basis`].
///
/// # Errors
/// The knot errors of [`validate_knots`](crate::validate_knots) (with
/// `n = knots.len() − degree − 1`); [`CurveError::IndexOutOfRange`] (`name: "i"`) for `i ≥ n`;
/// [`CurveError::ParameterOutOfDomain`] (`name: "u"`) for `u` outside `[t_0, t_{n+p}]`.
///
/// ```
/// use bspline_core::basis_function_value;
/// let knots: Vec<f64> = (0..8).map(f64::from).collect(); // uniform, degree 3, n = 4
/// // N_{0,3} is the cubic B-spline on [0, 4]: 1/6 at u = 1, 2/3 at u = 2.
/// assert!((basis_function_value(3, &knots, 0, 1.0)? - 1.0 / 6.0).abs() < 1e-15);
/// assert!((basis_function_value(3, &knots, 0, 2.0)? - 2.0 / 3.0).abs() < 1e-15);
/// assert_eq!(basis_function_value(3, &knots, 0, 5.0)?, 0.0);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn basis_function_value(
    degree: usize,
    knots: &[f64],
    i: usize,
    u: f64,
) -> Result<f64, CurveError> {
    let n = validate_knot_vector(degree, knots)?;
    if i >= n {
        return Err(CurveError::IndexOutOfRange {
            name: "i",
            index: i,
            len: n,
        });
    }
    let last = knots[knots.len() - 1];
    check_parameter("u", u, (knots[0], last))?;
    // The index j of the degree-0 function that is 1 at u.
    let j = if u == knots[n] {
        span_of(degree, n, knots, u, Side::Right)
    } else if u == last {
        knots.partition_point(|&t| t < last) - 1
    } else {
        knots.partition_point(|&t| t <= u) - 1
    };
    let p = degree;
    if j < i || j > i + p {
        return Ok(0.0);
    }
    // row[k] = N_{i+k,q}(u), k = 0 … p − q.
    let mut row: Row = [0.0; MAX_DEGREE + 1];
    row[j - i] = 1.0;
    for q in 1..=p {
        for k in 0..=p - q {
            let a = i + k;
            let mut value = 0.0;
            let d1 = knots[a + q] - knots[a];
            if d1 > 0.0 {
                value += (u - knots[a]) / d1 * row[k];
            }
            let d2 = knots[a + q + 1] - knots[a + 1];
            if d2 > 0.0 {
                value += (knots[a + q + 1] - u) / d2 * row[k + 1];
            }
            row[k] = value;
        }
    }
    Ok(row[0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::test_splines::{knot_vector, KnotKind};
    use proptest::prelude::*;

    /// Absolute tolerance for basis values (order one, a few dozen roundings).
    const BASIS_ABS: f64 = 1e-13;

    /// Relative tolerance for basis derivatives against central differences of the values.
    const FD_REL: f64 = 1e-6;

    /// The central-difference step, relative to the length of the domain.
    const FD_STEP_REL: f64 = 1e-6;

    /// Derivatives of order ≥ 1 sum to zero, relative to their largest magnitude.
    const DERIVATIVE_SUM_REL: f64 = 1e-12;

    /// Uniform basis functions are translates of each other (the knots themselves are rounded
    /// sums `c + h j`), absolute.
    const TRANSLATE_ABS: f64 = 1e-12;

    #[test]
    fn bernstein_and_uniform_cubic() {
        // Clamped knots of degree p with p + 1 points: the Bernstein polynomials.
        let knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
        let mut out = [0.0; 4];
        for t in [0.0, 0.25, 0.6, 1.0] {
            assert_eq!(nonzero_basis(3, &knots, t, &mut out), Ok(0));
            let s = 1.0 - t;
            let expected = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
            for (a, b) in out.iter().zip(expected) {
                assert!(
                    (a - b).abs() <= BASIS_ABS,
                    "t = {t}: {out:?} vs {expected:?}"
                );
            }
        }
        // Uniform knots: the blending functions of the uniform cubic B-spline, shifted.
        let knots: Vec<f64> = (0..10).map(f64::from).collect(); // n = 6
        for u in [3.0, 3.5, 4.25, 5.9, 6.0] {
            let first = nonzero_basis(3, &knots, u, &mut out);
            let k = (u as usize).min(5) - 3;
            assert_eq!(first, Ok(k), "u = {u}");
            let expected = crate::blending_functions(u - 3.0 - k as f64);
            for (a, b) in out.iter().zip(expected) {
                assert!(
                    (a - b).abs() <= BASIS_ABS,
                    "u = {u}: {out:?} vs {expected:?}"
                );
            }
        }
    }

    #[test]
    fn errors() {
        let knots = [0.0, 0.0, 1.0, 1.0];
        let mut two = [0.0; 2];
        let mut three = [0.0; 3];
        assert_eq!(
            nonzero_basis(1, &knots, 0.5, &mut three),
            Err(CurveError::BufferLength {
                name: "out",
                len: 3,
                expected: 2
            })
        );
        assert_eq!(
            nonzero_basis_derivatives(1, &knots, 0.5, 2, &mut two),
            Err(CurveError::DerivativeOrderAboveDegree {
                order: 2,
                degree: 1
            })
        );
        assert!(matches!(
            nonzero_basis(1, &knots, 1.5, &mut two),
            Err(CurveError::ParameterOutOfDomain { .. })
        ));
        assert_eq!(
            basis_function_value(1, &knots, 2, 0.5),
            Err(CurveError::IndexOutOfRange {
                name: "i",
                index: 2,
                len: 2
            })
        );
        assert_eq!(
            basis_function_value(0, &knots, 0, 0.5),
            Err(CurveError::InvalidDegree {
                degree: 0,
                point_count: 3
            })
        );
    }

    #[test]
    fn the_whole_knot_range() {
        // Uniform quadratic, n = 4, knots 0..7: N_{0,2} on [0, 3] outside the domain [2, 4].
        let knots: Vec<f64> = (0..7).map(f64::from).collect();
        let n0 = |u: f64| basis_function_value(2, &knots, 0, u);
        assert_eq!(n0(0.0), Ok(0.0));
        assert_eq!(n0(0.5), Ok(0.125)); // u²/2
        assert_eq!(n0(1.5), Ok(0.75)); // −u² + 3u − 3/2
        assert_eq!(n0(3.0), Ok(0.0));
        let last = basis_function_value(2, &knots, 3, 6.0);
        assert_eq!(last, Ok(0.0)); // continuous at the last knot
                                   // Clamped: the last function is 1 at the last knot.
        let knots = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0];
        assert_eq!(basis_function_value(2, &knots, 3, 2.0), Ok(1.0));
        assert_eq!(basis_function_value(2, &knots, 0, 0.0), Ok(1.0));
    }

    proptest! {
        /// Partition of unity and non-negativity on the domain; the span's functions are the
        /// single-function recursion's; every other function is zero there (local support).
        #[test]
        fn partition_of_unity_and_local_support(
            (degree, knots) in knot_vector(KnotKind::Any),
            frac in 0.0..=1.0f64,
        ) {
            let n = knots.len() - degree - 1;
            let u = knots[degree] + frac * (knots[n] - knots[degree]);
            let mut out = vec![0.0; degree + 1];
            let first = nonzero_basis(degree, &knots, u, &mut out);
            prop_assert!(first.is_ok(), "{:?}", first);
            let first = first.unwrap_or_default();
            let ctx = format!("degree {degree}, knots = {knots:?}, u = {u}");
            let sum: f64 = out.iter().sum();
            prop_assert!((sum - 1.0).abs() <= BASIS_ABS, "{}: sum {}", ctx, sum);
            prop_assert!(out.iter().all(|&v| v >= 0.0), "{}: {:?}", ctx, out);
            for i in 0..n {
                let v = basis_function_value(degree, &knots, i, u);
                prop_assert!(v.is_ok(), "{}: {:?}", ctx, v);
                let v = v.unwrap_or_default();
                let expected = if (first..=first + degree).contains(&i) { out[i - first] } else { 0.0 };
                prop_assert!((v - expected).abs() <= BASIS_ABS, "{}: N_{} = {} vs {}", ctx, i, v, expected);
            }
        }

        /// Each N_{i,p} over the whole knot range: zero outside [t_i, t_{i+p+1}], positive
        /// inside (t_i, t_{i+p+1}), never negative.
        #[test]
        fn support_of_each_basis_function(
            (degree, knots) in knot_vector(KnotKind::Any),
            frac in 0.0..=1.0f64,
            i_frac in 0.0..1.0f64,
        ) {
            let n = knots.len() - degree - 1;
            let i = ((i_frac * n as f64) as usize).min(n - 1);
            let (first, last) = (knots[0], knots[knots.len() - 1]);
            let u = (first + frac * (last - first)).min(last);
            let v = basis_function_value(degree, &knots, i, u);
            prop_assert!(v.is_ok(), "{:?}", v);
            let v = v.unwrap_or_default();
            let (a, b) = (knots[i], knots[i + degree + 1]);
            let ctx = format!("degree {degree}, knots = {knots:?}, i = {i}, u = {u}, N = {v}");
            prop_assert!(v >= 0.0, "{}", ctx);
            if u < a || u > b {
                prop_assert_eq!(v, 0.0, "{}", ctx);
            }
            if u > a && u < b {
                prop_assert!(v > 0.0, "{}", ctx);
            }
        }

        /// Uniform knots: every basis function is a translate of the first,
        /// N_{i,p}(u) = N_{0,p}(u − (t_i − t_0)).
        #[test]
        fn uniform_basis_functions_are_translates(
            (degree, knots) in knot_vector(KnotKind::Uniform),
            frac in 0.0..=1.0f64,
            i_frac in 0.0..1.0f64,
        ) {
            let n = knots.len() - degree - 1;
            let i = ((i_frac * n as f64) as usize).min(n - 1);
            let h = knots[1] - knots[0];
            // A point of N_i's support [t_i, t_{i+p+1}) and the same point of N_0's support.
            let x = frac * (degree + 1) as f64 * h;
            let a = basis_function_value(degree, &knots, i, (knots[i] + x).min(knots[knots.len() - 1]));
            let b = basis_function_value(degree, &knots, 0, knots[0] + x);
            prop_assert!(a.is_ok() && b.is_ok(), "{:?} {:?}", a, b);
            let (a, b) = (a.unwrap_or_default(), b.unwrap_or_default());
            prop_assert!((a - b).abs() <= TRANSLATE_ABS, "degree {}, knots = {:?}, i = {}, x = {}: {} vs {}", degree, knots, i, x, a, b);
        }

        /// Derivatives against central differences of the values (away from knots, where the
        /// pieces are polynomials), and derivatives of order ≥ 1 sum to zero.
        #[test]
        fn derivatives_match_finite_differences(
            (degree, knots) in knot_vector(KnotKind::Any),
            frac in 0.0..=1.0f64,
            order_frac in 0.0..1.0f64,
        ) {
            let n = knots.len() - degree - 1;
            let (a, b) = (knots[degree], knots[n]);
            let u = a + frac * (b - a);
            let h = FD_STEP_REL * (b - a);
            // Keep [u − h, u + h] inside one knot span.
            prop_assume!(knots.iter().all(|&t| (t - u).abs() > 2.0 * h));
            let order = 1 + ((order_frac * degree as f64) as u32).min(degree as u32 - 1);
            let mut d = vec![0.0; degree + 1];
            let mut lo = vec![0.0; degree + 1];
            let mut hi = vec![0.0; degree + 1];
            let f0 = nonzero_basis_derivatives(degree, &knots, u, order, &mut d);
            let f1 = nonzero_basis_derivatives(degree, &knots, u - h, order - 1, &mut lo);
            let f2 = nonzero_basis_derivatives(degree, &knots, u + h, order - 1, &mut hi);
            prop_assert!(f0.is_ok() && f0 == f1 && f0 == f2, "{:?} {:?} {:?}", f0, f1, f2);
            let scale = d.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            let ctx = format!("degree {degree}, knots = {knots:?}, u = {u}, order {order}");
            for j in 0..=degree {
                let fd = (hi[j] - lo[j]) / (2.0 * h);
                prop_assert!((fd - d[j]).abs() <= FD_REL * scale, "{}: j = {}: {} vs {}", ctx, j, d[j], fd);
            }
            let sum: f64 = d.iter().sum();
            prop_assert!(sum.abs() <= DERIVATIVE_SUM_REL * scale, "{}: sum {}", ctx, sum);
        }
    }
}
