//! Named regression cases: every failure that a property test or the fuzz target
//! (`crates/bspline-core/fuzz`) found, reduced and kept.

use crate::common::{assert_close, curve, ok, square};
use bspline_core::{
    bezier_segment_count, convex_hull, de_boor_triangle_len, hull_contains,
    nonzero_basis_derivatives, CurveError, Point, SampleMethod,
};

/// Regression (proptest `joins_are_c2`, shrunk): the expected third-derivative jump was
/// first written with the wrong sign. Only P_4 non-zero: Q_1''' − Q_0''' = +P_4.
#[test]
fn third_derivative_jump_sign_regression() {
    let p4 = Point::new(0.0, -86.49934581704419);
    let c = curve(
        vec![Point::ZERO, Point::ZERO, Point::ZERO, Point::ZERO, p4],
        false,
    );
    let jump = c.segments()[1].derivative(0.0, 3) - c.segments()[0].derivative(1.0, 3);
    assert_close(jump, p4, 1e-12, "jump");
}

/// Fuzz target `curve`: `coefficients_into` with `first` past the last segment sliced
/// `segments[first..first]` and panicked ("range start index out of range"). It writes nothing.
#[test]
fn coefficients_into_past_the_end_regression() {
    let c = curve(square(), false);
    let mut out = [f64::NAN; 16];
    for first in [1, 2, usize::MAX] {
        assert_eq!(c.coefficients_into(first, &mut out), 0, "first = {first}");
        assert_eq!(c.to_bezier_into(first.saturating_mul(4), &mut out), 0);
    }
    assert!(out.iter().all(|v| v.is_nan()), "nothing written");
    assert_eq!(c.coefficients_into(0, &mut out), 1);
}

/// Fuzz target `curve`: a cursor started before `reload` to a curve with fewer segments indexed
/// past the new segments and panicked ("index out of bounds: the len is 8 but the index is 8").
/// A cursor of a curve with another number of segments now writes nothing.
#[test]
fn sample_cursor_after_a_reload_regression() {
    for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
        let mut c = curve(
            (0..12).map(|i| Point::new(f64::from(i), 0.0)).collect(),
            false,
        );
        let mut cursor = ok(c.sample_cursor(4, method), "cursor");
        let mut out = [0.0; 20];
        assert_eq!(c.sample_next(&mut cursor, &mut out), 10);
        ok(
            c.reload(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], false),
            "reload",
        );
        assert!(!cursor.is_done());
        assert_eq!(c.sample_next(&mut cursor, &mut out), 0, "{method:?}");
        let fresh = ok(c.sample_cursor(4, method), "fresh cursor");
        assert_eq!(fresh.total(), 5);
    }
}

/// Fuzz target `curve`: the hull of a segment whose points lie far from the origin and nearly on
/// one line listed a vertex twice, `[A, B, C, B]`: the coordinates were divided by their largest
/// magnitude (rounding away the 0.15 between B and C at 1e12) and the two chains of the monotone
/// chain judged the same three points with different origins, so both kept B. Exactly, A → C → B
/// turns counter-clockwise (twice the area is 0.58).
#[test]
fn hull_of_nearly_collinear_points_far_from_the_origin_regression() {
    let a = Point::new(-0.015625, -3.84375);
    let b = Point::new(1_000_000_000_000.01, 1_000_000_000_000.01);
    let c = Point::new(1_000_000_000_000.162, 1_000_000_000_000.162);
    let d = Point::new(-5e-324, -0.015625);
    let spline = curve(vec![a, b, c, b, d], false);
    assert_eq!(ok(spline.segment_hull(0), "hull 0"), vec![a, c, b]);
    assert_eq!(ok(spline.segment_hull(1), "hull 1"), vec![d, c, b]);
    assert_eq!(convex_hull(&[a, b, c, b]), vec![a, c, b]);
}

/// Fuzz target `functions`: the monotone chain sorted the points by their original coordinates
/// but judged turns on scaled ones, in which `5e-324` and `0` coincide next to `1.7e9`; out of
/// order, the chain dropped the lowest point `(5e-324, −6)`, 3.5 outside the hull it returned.
#[test]
fn hull_sorted_as_its_orientation_tests_see_the_points_regression() {
    let points = [
        Point::new(0.0, 107.0),
        Point::new(5e-324, -2.5),
        Point::new(1_685_383_220.0, -5e-324),
        Point::new(5e-324, -6.0),
    ];
    let hull = convex_hull(&points);
    assert!(hull.contains(&Point::new(5e-324, -6.0)), "{hull:?}");
    for p in points {
        assert!(
            hull_contains(&hull, p, 1e-9 * 1.7e9),
            "{p:?} outside {hull:?}"
        );
    }
}

/// Fuzz target `functions`: with every coordinate divided into `[−1, 1]`, the turn at
/// `(−5e-324, −2.2e-308)` between `(−2.2e-308, 14.625)` and `(0, 14.625)` (among points out to
/// `1.97e9`) was a product of about `1e-317 · 7e-9`, which underflowed to 0: the point was
/// dropped as collinear although it lies 13 below the hull returned. Coordinates are now scaled
/// towards `2^510`, where such products are far from underflow.
#[test]
fn hull_turns_do_not_underflow_regression() {
    let tiny = f64::MIN_POSITIVE;
    let points = [
        Point::new(-tiny, 14.625),
        Point::new(14.625, 7.625),
        Point::new(-5e-324, -tiny),
        Point::new(1_970_632_053.0, -7.625),
        Point::new(0.0, 14.625),
    ];
    let hull = convex_hull(&points);
    assert!(hull.contains(&Point::new(-5e-324, -tiny)), "{hull:?}");
    for p in points {
        assert!(
            hull_contains(&hull, p, 1e-9 * 1.97e9),
            "{p:?} outside {hull:?}"
        );
    }
}

/// Fuzz target `general`: for a degree of `usize::MAX` (which `u32::MAX` from JavaScript is on
/// wasm32) the refusal of the knot vector computed `degree + 1` for its message and overflowed: a
/// panic ("attempt to add with overflow") with overflow checks, a wrapped count without.
/// `de_boor_triangle_len` overflowed the same way for degrees no curve has.
#[test]
fn the_largest_degree_is_refused_without_overflow_regression() {
    let knots = [0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0];
    for degree in [usize::MAX, usize::MAX - 1, 1 << 40] {
        assert_eq!(
            bezier_segment_count(degree, &knots),
            Err(CurveError::InvalidDegree {
                degree,
                point_count: 0
            })
        );
        let mut out = [0.0; 4];
        assert!(nonzero_basis_derivatives(degree, &knots, 1.0, 1, &mut out).is_err());
    }
    assert_eq!(de_boor_triangle_len(usize::MAX), usize::MAX);
    assert_eq!(de_boor_triangle_len(3), 10);
}
