//! One segment in power form: Horner equals the blending sum, derivatives against finite
//! differences, the notes' continuity conditions.

use crate::common::{assert_close, four_points, scale_of, EVAL_REL};
use bspline_core::{blending_functions, CubicSegment};
use proptest::prelude::*;

proptest! {
    #[test]
    fn horner_equals_blending_sum(p in four_points(), t in 0.0..=1.0f64) {
        let s = CubicSegment::from_control_points(p);
        let w = blending_functions(t);
        let expected = p[0] * w[0] + p[1] * w[1] + p[2] * w[2] + p[3] * w[3];
        let tol = EVAL_REL * scale_of(&p);
        assert_close(s.eval(t), expected, tol, &format!("p = {p:?}, t = {t}"));
    }

    #[test]
    fn derivatives_match_finite_differences(p in four_points(), t in 0.01..0.99f64) {
        const H: f64 = 1e-5;
        // Relative to the coordinate scale: truncation ~h²·|Q'''| ~ 1e-10·scale, rounding
        // ~ 1e-16·scale/h = 1e-11·scale per order.
        const FD_REL: f64 = 1e-7;
        let s = CubicSegment::from_control_points(p);
        let tol = FD_REL * scale_of(&p);
        for order in 1..=3 {
            let fd = (s.derivative(t + H, order - 1) - s.derivative(t - H, order - 1)) * (0.5 / H);
            assert_close(fd, s.derivative(t, order), tol, &format!("p = {p:?}, t = {t}, order {order}"));
        }
    }

    /// The notes' continuity conditions 1–4 for a random segment.
    #[test]
    fn notes_continuity_conditions(p in four_points()) {
        let s = CubicSegment::from_control_points(p);
        let tol = EVAL_REL * scale_of(&p);
        let ctx = format!("p = {p:?}");
        assert_close(s.derivative(0.0, 1), (p[2] - p[0]) * 0.5, tol, &ctx);
        assert_close(s.derivative(1.0, 1), (p[3] - p[1]) * 0.5, tol, &ctx);
        assert_close(s.derivative(0.0, 2), (p[2] - p[1]) - (p[1] - p[0]), tol, &ctx);
        assert_close(s.derivative(1.0, 2), (p[3] - p[2]) - (p[2] - p[1]), tol, &ctx);
        assert_close(s.eval(0.0), (p[0] + p[1] * 4.0 + p[2]) * (1.0 / 6.0), tol, &ctx);
    }
}
