//! Convex hulls: convex, counter-clockwise, made of input points and containing them all, at
//! any scale.

use crate::common::points;
use bspline_core::{convex_hull, hull_contains, Point};
use proptest::prelude::*;

/// `(a − o) × (b − o)`: positive when `o → a → b` turns counter-clockwise (y up).
fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

proptest! {
    #[test]
    fn hull_is_convex_ccw_and_contains_all_points(pts in points(0, 30)) {
        let h = convex_hull(&pts);
        prop_assert!(h.len() <= pts.len());
        for &p in &h {
            prop_assert!(pts.contains(&p), "{:?} not an input point", p);
        }
        if h.len() >= 3 {
            for k in 0..h.len() {
                let c = cross(h[k], h[(k + 1) % h.len()], h[(k + 2) % h.len()]);
                prop_assert!(c > 0.0, "not strictly convex at {}: {:?} (input {:?})", k, h, pts);
            }
        }
        for &p in &pts {
            prop_assert!(hull_contains(&h, p, 1e-9), "{:?} outside {:?}", p, h);
        }
    }

    #[test]
    fn scaled_hull_is_the_scaled_hull(pts in points(3, 12)) {
        // A power of two, so scaling is exact and the orientation tests see the same values.
        let s = 2f64.powi(960);
        let big: Vec<Point> = pts.iter().map(|&p| p * s).collect();
        let h = convex_hull(&big);
        prop_assert_eq!(h.len(), convex_hull(&pts).len(), "{:?}", pts);
        for &p in &big {
            prop_assert!(hull_contains(&h, p, 1e-9 * s), "{:?}", p);
        }
    }
}
