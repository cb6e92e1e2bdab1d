//! Forward differences equal Horner's rule up to a rounding error linear in the step count.

use crate::common::{assert_close, four_points};
use bspline_core::{CubicSegment, ForwardDifferences};
use proptest::prelude::*;

/// Relative tolerance (relative to the segment's coefficient scale) of forward differences
/// against Horner, per step: the error grows about linearly with the number of steps.
const FD_REL_PER_STEP: f64 = 1e-14;

proptest! {
    #[test]
    fn forward_differences_equal_horner(p in four_points(), steps in 1usize..2000) {
        let s = CubicSegment::from_control_points(p);
        let tol = FD_REL_PER_STEP * steps as f64 * s.coefficient_scale().max(1.0);
        let mut n = 0;
        for (j, q) in ForwardDifferences::new(&s, steps).enumerate() {
            let t = j as f64 / steps as f64;
            assert_close(q, s.eval(t), tol, &format!("p = {p:?}, steps = {steps}, j = {j}"));
            n += 1;
        }
        prop_assert_eq!(n, steps + 1);
    }
}
