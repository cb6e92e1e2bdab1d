//! Helpers shared by the tests: tolerances, comparisons, proptest strategies and independent
//! references (Cox–de Boor, scalar cubics).
//!
//! The unit tests use this file as `crate::test_util`; the integration tests in `tests/` include
//! the same file from `tests/common/mod.rs`. It therefore names the crate's types through
//! `super`: the crate root in the first case, the `common` module (which imports them from
//! `bspline_core`) in the second.
#![allow(dead_code)] // each test crate uses part of it

use super::{CurveError, Point, UniformCubicBSpline};
use proptest::prelude::*;

/// Absolute tolerance for quantities of order one computed with a handful of roundings.
pub const TIGHT_ABS: f64 = 1e-12;

/// Relative tolerance (relative to the coordinate scale of the inputs, see [`scale_of`]) for
/// results that pass through a few dozen floating-point operations.
pub const EVAL_REL: f64 = 1e-12;

/// The coordinate scale of a set of points, `max(1, max |coordinate|)`, used to turn relative
/// tolerances into absolute ones.
pub fn scale_of(points: &[Point]) -> f64 {
    points.iter().fold(1.0, |m: f64, p| m.max(p.max_abs()))
}

/// `max(|a.x − b.x|, |a.y − b.y|)`.
pub fn max_diff(a: Point, b: Point) -> f64 {
    (a.x - b.x).abs().max((a.y - b.y).abs())
}

/// Asserts that two points agree within an absolute tolerance, printing the context.
#[track_caller]
pub fn assert_close(a: Point, b: Point, tol: f64, context: &str) {
    let d = max_diff(a, b);
    assert!(
        d <= tol,
        "{context}: {a:?} vs {b:?} differ by {d:e} > {tol:e}"
    );
}

/// `|a − b| ≤ tol`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// A coordinate in [-100, 100].
pub fn coord() -> impl Strategy<Value = f64> {
    -100.0..100.0f64
}

/// A point with coordinates in [-100, 100].
pub fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}

/// Between `min` and `max` (inclusive) points with coordinates in [-100, 100].
pub fn points(min: usize, max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(point(), min..=max)
}

/// Four points with coordinates in [-100, 100].
pub fn four_points() -> impl Strategy<Value = [Point; 4]> {
    (point(), point(), point(), point()).prop_map(|(a, b, c, d)| [a, b, c, d])
}

/// The Cox–de Boor recursion for the B-spline `N_{j,order}(x)` on the integer knots `t_m = m`
/// (order 4 is the cubic): `N_{j,1}(x) = 1` on `[j, j + 1)`, else 0, and
/// `N_{j,k}(x) = (x − j)/(k − 1) · N_{j,k−1}(x) + (j + k − x)/(k − 1) · N_{j+1,k−1}(x)`.
///
/// A formulation independent of the basis matrix, the blending functions and de Boor's
/// algorithm. Half-open: at the last knot of the support it is 0, so evaluate the end of a
/// domain from the left.
pub fn cox_de_boor(j: f64, order: u32, x: f64) -> f64 {
    if order <= 1 {
        return if (j..j + 1.0).contains(&x) { 1.0 } else { 0.0 };
    }
    let w = f64::from(order - 1);
    (x - j) / w * cox_de_boor(j, order - 1, x)
        + (j + f64::from(order) - x) / w * cox_de_boor(j + 1.0, order - 1, x)
}

/// `[a, b, c, d] = m · p` for scalar control values `p` (a basis matrix times one coordinate).
pub fn matrix_times(m: &[[f64; 4]; 4], p: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (o, row) in out.iter_mut().zip(m) {
        *o = row.iter().zip(p).map(|(r, v)| r * v).sum();
    }
    out
}

/// `a t³ + b t² + c t + d` for `c = [a, b, c, d]`.
pub fn cubic_value(c: [f64; 4], t: f64) -> f64 {
    ((c[0] * t + c[1]) * t + c[2]) * t + c[3]
}

/// The first derivative `3a t² + 2b t + c`.
pub fn cubic_d1(c: [f64; 4], t: f64) -> f64 {
    (3.0 * c[0] * t + 2.0 * c[1]) * t + c[2]
}

/// The second derivative `6a t + 2b`.
pub fn cubic_d2(c: [f64; 4], t: f64) -> f64 {
    6.0 * c[0] * t + 2.0 * c[1]
}

/// The curve of `points`, panicking with the inputs if they are refused.
#[track_caller]
pub fn curve(points: Vec<Point>, closed: bool) -> UniformCubicBSpline {
    match UniformCubicBSpline::new(points.clone(), closed) {
        Ok(c) => c,
        Err(e) => panic!("new({points:?}, {closed}) failed: {e}"),
    }
}

/// The value of `r`, panicking with `context` and the error otherwise.
#[track_caller]
pub fn ok<T: std::fmt::Debug>(r: Result<T, CurveError>, context: &str) -> T {
    match r {
        Ok(v) => v,
        Err(e) => panic!("{context}: unexpected error {e}"),
    }
}

/// Random control polygons `(points, closed)`: 4 to 10 points open, 3 to 10 closed.
pub fn polygon() -> impl Strategy<Value = (Vec<Point>, bool)> {
    any::<bool>().prop_flat_map(|closed| (points(if closed { 3 } else { 4 }, 10), Just(closed)))
}

/// The parameters `u = j / per_segment`, `j = 0 … segment_count · per_segment`.
pub fn sample_us(c: &UniformCubicBSpline, per_segment: usize) -> Vec<f64> {
    let n = c.segment_count() * per_segment;
    (0..=n).map(|j| j as f64 / per_segment as f64).collect()
}

/// The unit square `(0, 0), (1, 0), (1, 1), (0, 1)`, counter-clockwise.
pub fn square() -> Vec<Point> {
    vec![
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(1.0, 1.0),
        Point::new(0.0, 1.0),
    ]
}
