//! The laws of the blending functions and of `M_BS`: partition of unity, non-negativity,
//! symmetry, derivatives against finite differences, the notes' continuity conditions.

use crate::common::{close, cubic_d1, cubic_d2, cubic_value, matrix_times, TIGHT_ABS};
use bspline_core::{blending_derivatives, blending_functions, BASIS_MATRIX};
use proptest::prelude::*;

proptest! {
    #[test]
    fn partition_of_unity_and_non_negative(t in 0.0..=1.0f64) {
        let w = blending_functions(t);
        let sum: f64 = w.iter().sum();
        prop_assert!(close(sum, 1.0, TIGHT_ABS), "t = {}, w = {:?}", t, w);
        prop_assert!(w.iter().all(|&v| v >= 0.0), "t = {}, w = {:?}", t, w);
        for order in 1..=3 {
            let d = blending_derivatives(t, order);
            let s: f64 = d.iter().sum();
            prop_assert!(close(s, 0.0, TIGHT_ABS), "t = {}, order {}: {:?}", t, order, d);
        }
    }

    #[test]
    fn symmetric(t in 0.0..=1.0f64) {
        let mut w = blending_functions(1.0 - t);
        w.reverse();
        let v = blending_functions(t);
        for j in 0..4 {
            prop_assert!(close(w[j], v[j], TIGHT_ABS), "t = {}", t);
        }
    }

    #[test]
    fn derivatives_match_finite_differences(t in 0.01..0.99f64) {
        const H: f64 = 1e-5;
        // Central differences of a cubic have truncation error h²·|f'''|/6 <= 1e-10 and
        // rounding error ~ 1e-16/h = 1e-11, so 1e-8 absolute is ample for order-one values.
        const FD_ABS: f64 = 1e-8;
        for order in 1..=3u32 {
            let plus = blending_derivatives(t + H, order - 1);
            let minus = blending_derivatives(t - H, order - 1);
            let d = blending_derivatives(t, order);
            for j in 0..4 {
                let fd = (plus[j] - minus[j]) / (2.0 * H);
                prop_assert!(close(fd, d[j], FD_ABS), "t = {}, order {}, j {}: {} vs {}", t, order, j, fd, d[j]);
            }
        }
    }

    /// The notes' four continuity conditions and the `d` condition hold for every segment.
    #[test]
    fn continuity_conditions_hold(p in prop::array::uniform4(-100.0..100.0f64)) {
        let c = matrix_times(&BASIS_MATRIX, p);
        let tol = 1e-12 * 100.0;
        prop_assert!(close(cubic_d1(c, 0.0), (p[2] - p[0]) / 2.0, tol), "{:?}", p);
        prop_assert!(close(cubic_d1(c, 1.0), (p[3] - p[1]) / 2.0, tol), "{:?}", p);
        prop_assert!(close(cubic_d2(c, 0.0), p[0] - 2.0 * p[1] + p[2], tol), "{:?}", p);
        prop_assert!(close(cubic_d2(c, 1.0), p[1] - 2.0 * p[2] + p[3], tol), "{:?}", p);
        prop_assert!(close(cubic_value(c, 0.0), (p[0] + 4.0 * p[1] + p[2]) / 6.0, tol), "{:?}", p);
        prop_assert!(close(cubic_value(c, 1.0), (p[1] + 4.0 * p[2] + p[3]) / 6.0, tol), "{:?}", p);
    }
}
