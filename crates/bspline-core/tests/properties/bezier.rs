//! The Bézier forms: a segment's Bézier form equals its power form, a polygon of four is the
//! cubic Bézier, degree elevation preserves the curve.

use crate::common::{assert_close, four_points, points, scale_of, EVAL_REL};
use bspline_core::{bezier_of_polygon, CubicBez, CubicSegment};
use proptest::prelude::*;

proptest! {
    #[test]
    fn bezier_form_equals_direct_evaluation(p in four_points(), t in 0.0..=1.0f64) {
        let bez = CubicBez::from_bspline(p);
        let seg = CubicSegment::from_control_points(p);
        let tol = EVAL_REL * scale_of(&p);
        assert_close(bez.eval(t), seg.eval(t), tol, &format!("p = {p:?}, t = {t}"));
    }

    #[test]
    fn polygon_of_four_is_the_cubic_bezier(p in four_points(), t in 0.0..=1.0f64) {
        let bez = CubicBez { p0: p[0], p1: p[1], p2: p[2], p3: p[3] };
        let r = bezier_of_polygon(&p, t);
        prop_assert!(r.is_ok(), "{:?}", r);
        if let Ok(q) = r {
            assert_close(q, bez.eval(t), EVAL_REL * scale_of(&p), &format!("p = {p:?}, t = {t}"));
        }
    }

    /// Degree elevation check: a polygon and its elevated polygon give the same curve.
    #[test]
    fn degree_elevation_preserves_curve(poly in points(2, 8), t in 0.0..=1.0f64) {
        let n = poly.len();
        let mut elevated = vec![poly[0]];
        for k in 1..n {
            let a = k as f64 / n as f64;
            elevated.push(poly[k - 1] * a + poly[k] * (1.0 - a));
        }
        elevated.push(poly[n - 1]);
        let (a, b) = (bezier_of_polygon(&poly, t), bezier_of_polygon(&elevated, t));
        prop_assert!(a.is_ok() && b.is_ok());
        if let (Ok(a), Ok(b)) = (a, b) {
            assert_close(a, b, EVAL_REL * scale_of(&poly), &format!("poly = {poly:?}, t = {t}"));
        }
    }
}
