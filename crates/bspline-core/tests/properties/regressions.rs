//! Named regression cases: every failure that a property test or the fuzz target
//! (`crates/bspline-core/fuzz`) found, reduced and kept.

use crate::common::{assert_close, curve};
use bspline_core::Point;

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
