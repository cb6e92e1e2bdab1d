//! Named regression cases: every failure that a property test or the fuzz target
//! (`crates/bspline-core/fuzz`) found, reduced and kept.

use crate::common::{assert_close, curve, ok, square};
use bspline_core::{Point, SampleMethod};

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
