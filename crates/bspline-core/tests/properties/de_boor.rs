//! De Boor's algorithm against the curve's cached coefficients.

use crate::common::{assert_close, points, scale_of, EVAL_REL};
use bspline_core::{de_boor, UniformCubicBSpline};
use proptest::prelude::*;

proptest! {
    #[test]
    fn de_boor_equals_point_at(pts in points(3, 10), closed: bool, frac in 0.0..=1.0f64) {
        prop_assume!(closed || pts.len() >= 4);
        let curve = UniformCubicBSpline::new(pts.clone(), closed);
        prop_assert!(curve.is_ok(), "{:?}", curve);
        if let Ok(curve) = curve {
            let u = frac * curve.domain().1;
            let a = de_boor(&pts, closed, u);
            let b = curve.point_at(u);
            prop_assert!(a.is_ok() && b.is_ok());
            if let (Ok(a), Ok(b)) = (a, b) {
                assert_close(a, b, EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, u = {u}"));
            }
        }
    }
}
