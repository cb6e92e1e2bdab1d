//! Helpers shared by the unit tests: tolerances, comparisons and proptest strategies.

use crate::Point;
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
