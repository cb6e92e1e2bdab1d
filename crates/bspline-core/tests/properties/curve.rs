//! The laws of the curve type: C² joins with their closed forms, derivatives against finite
//! differences, the convex-hull property, affine invariance, sampling = Bézier form = direct
//! evaluation, blending weights, local control under `set_point`.

use crate::common::{assert_close, curve, ok, point, points, polygon, scale_of, EVAL_REL};
use bspline_core::{hull_contains, Axis, CubicBez, CurveError, Point, SampleMethod};
use proptest::prelude::*;

proptest! {
    /// C0, C1, C2 at every join (the wrap join included when closed); the third derivative
    /// jumps by P_k − 4P_{k+1} + 6P_{k+2} − 4P_{k+3} + P_{k+4}.
    #[test]
    fn joins_are_c2((pts, closed) in polygon()) {
        let c = curve(pts.clone(), closed);
        let n = pts.len();
        let segs = c.segments();
        let joins = if closed { segs.len() } else { segs.len() - 1 };
        let tol = EVAL_REL * scale_of(&pts);
        for k in 0..joins {
            let (left, right) = (segs[k], segs[(k + 1) % segs.len()]);
            for order in 0..=2 {
                assert_close(left.derivative(1.0, order), right.derivative(0.0, order), tol,
                    &format!("points = {pts:?}, closed = {closed}, join {k}, order {order}"));
            }
            let p = |j: usize| pts[(k + j) % n];
            let jump = p(0) - p(1) * 4.0 + p(2) * 6.0 - p(3) * 4.0 + p(4);
            assert_close(right.derivative(0.0, 3) - left.derivative(1.0, 3), jump, 8.0 * tol,
                &format!("points = {pts:?}, closed = {closed}, join {k}, third derivative"));
        }
    }

    /// `join_derivatives(j)` at every join: both sides agree in Q, Q′, Q″ (to a relative
    /// tolerance) with the closed forms (P_j + 4P_{j+1} + P_{j+2})/6, (P_{j+2} − P_j)/2 and
    /// P_j − 2P_{j+1} + P_{j+2}; Q‴ jumps by P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3};
    /// the right side is what `derivative_at(j, ·)` reports (a knot belongs to the segment
    /// that starts there).
    #[test]
    fn join_derivatives_are_c2_with_the_closed_forms((pts, closed) in polygon()) {
        let c = curve(pts.clone(), closed);
        let n = pts.len();
        let segments = c.segment_count();
        let tol = EVAL_REL * scale_of(&pts);
        let first = if closed { 0 } else { 1 };
        for j in first..segments {
            let ctx = |what: &str| format!("points = {pts:?}, closed = {closed}, join {j}, {what}");
            let d = ok(c.join_derivatives(j), &ctx("join_derivatives"));
            prop_assert_eq!(d.join, j);
            prop_assert_eq!(d.right_segment, j);
            prop_assert_eq!(d.left_segment, (j + segments - 1) % segments);
            // P(i) = P_{j+i}, indices mod n (i = −1 … 3).
            let p = |i: isize| pts[(j as isize + i).rem_euclid(n as isize) as usize];
            let expected = [
                (p(0) + p(1) * 4.0 + p(2)) * (1.0 / 6.0),
                (p(2) - p(0)) * 0.5,
                p(0) - p(1) * 2.0 + p(2),
            ];
            for (r, e) in expected.into_iter().enumerate() {
                assert_close(d.left[r], d.right[r], 4.0 * tol, &ctx(&format!("C{r}")));
                assert_close(d.right[r], e, 4.0 * tol, &ctx(&format!("closed form of order {r}")));
            }
            let jump = p(-1) - p(0) * 4.0 + p(1) * 6.0 - p(2) * 4.0 + p(3);
            assert_close(d.third_derivative_jump(), jump, 16.0 * tol, &ctx("third derivative jump"));
            for r in 1..=3u32 {
                let at = ok(c.derivative_at(j as f64, r), &ctx("derivative_at"));
                prop_assert_eq!(at, d.right[r as usize]);
            }
            prop_assert_eq!(ok(c.point_at(j as f64), &ctx("point_at")), d.right[0]);
        }
    }

    #[test]
    fn derivatives_match_finite_differences((pts, closed) in polygon(), frac in 0.0..=1.0f64) {
        const H: f64 = 1e-5;
        const FD_REL: f64 = 1e-7; // relative to the coordinate scale
        let c = curve(pts.clone(), closed);
        let (_, max) = c.domain();
        // Stay away from the ends and evaluate symmetric differences inside the domain;
        // across a knot orders 1 and 2 are still fine (C2), order 3 is not compared there.
        let u = H + frac * (max - 2.0 * H);
        for order in 1..=3u32 {
            let f = |v: f64| if order == 1 { c.point_at(v) } else { c.derivative_at(v, order - 1) };
            let (a, b) = (ok(f(u + H), "u+h"), ok(f(u - H), "u-h"));
            let fd = (a - b) * (0.5 / H);
            let d = ok(c.derivative_at(u, order), "d");
            let crosses_knot = (u + H).floor() != (u - H).floor();
            if order == 3 && crosses_knot {
                continue;
            }
            assert_close(fd, d, FD_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, u = {u}, order {order}"));
        }
    }

    #[test]
    fn curve_lies_in_each_segments_hull((pts, closed) in polygon(), t in 0.0..=1.0f64) {
        let c = curve(pts.clone(), closed);
        for k in 0..c.segment_count() {
            let hull = ok(c.segment_hull(k), "hull");
            let q = c.segments()[k].eval(t);
            prop_assert!(hull_contains(&hull, q, EVAL_REL * scale_of(&pts)),
                "points = {:?}, closed = {}, k = {}, t = {}: {:?} outside {:?}", pts, closed, k, t, q, hull);
        }
    }

    #[test]
    fn affine_invariance(
        (pts, closed) in polygon(),
        m in prop::array::uniform4(-3.0..3.0f64),
        shift in point(),
        frac in 0.0..=1.0f64,
    ) {
        let map = |p: Point| Point::new(m[0] * p.x + m[1] * p.y + shift.x, m[2] * p.x + m[3] * p.y + shift.y);
        let c = curve(pts.clone(), closed);
        let mapped = curve(pts.iter().map(|&p| map(p)).collect(), closed);
        let u = frac * c.domain().1;
        let a = map(ok(c.point_at(u), "point"));
        let b = ok(mapped.point_at(u), "mapped point");
        assert_close(a, b, 10.0 * EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, m = {m:?}, shift = {shift:?}, u = {u}"));
    }

    #[test]
    fn sampling_methods_agree_with_point_at((pts, closed) in polygon(), per_segment in 1usize..40) {
        // Forward differences: error ~ per_segment · ε relative to the coefficient scale.
        const SAMPLE_REL: f64 = 1e-12;
        let c = curve(pts.clone(), closed);
        let direct = ok(c.sample(per_segment, SampleMethod::Direct), "direct");
        let fd = ok(c.sample(per_segment, SampleMethod::ForwardDifferences), "fd");
        prop_assert_eq!(direct.len(), c.segment_count() * per_segment + 1);
        prop_assert_eq!(fd.len(), direct.len());
        let tol = SAMPLE_REL * scale_of(&pts);
        for (j, (a, b)) in direct.iter().zip(&fd).enumerate() {
            let u = j as f64 / per_segment as f64;
            let ctx = format!("points = {pts:?}, closed = {closed}, per_segment = {per_segment}, j = {j}");
            assert_close(*a, *b, tol, &ctx);
            assert_close(*a, ok(c.point_at(u), "point_at"), tol, &ctx);
        }
        if closed {
            prop_assert_eq!(direct[0], direct[direct.len() - 1]);
            prop_assert_eq!(fd[0], fd[fd.len() - 1]);
        }
    }

    #[test]
    fn bezier_form_equals_direct_evaluation((pts, closed) in polygon(), t in 0.0..=1.0f64) {
        let c = curve(pts.clone(), closed);
        let b = c.to_bezier();
        prop_assert_eq!(b.len(), 3 * c.segment_count() + 1);
        if closed {
            prop_assert_eq!(b[0], b[b.len() - 1]);
        }
        for k in 0..c.segment_count() {
            let bez = CubicBez { p0: b[3 * k], p1: b[3 * k + 1], p2: b[3 * k + 2], p3: b[3 * k + 3] };
            assert_close(bez.eval(t), c.segments()[k].eval(t), EVAL_REL * scale_of(&pts),
                &format!("points = {pts:?}, closed = {closed}, k = {k}, t = {t}"));
        }
    }

    #[test]
    fn weights_reproduce_the_curve((pts, closed) in polygon(), frac in 0.0..=1.0f64) {
        let c = curve(pts.clone(), closed);
        let u = frac * c.domain().1;
        let w = ok(c.weights_at(u), "weights");
        let mut q = Point::ZERO;
        for j in 0..4 {
            q += pts[w.indices[j]] * w.weights[j];
        }
        let ctx = format!("points = {pts:?}, closed = {closed}, u = {u}");
        assert_close(q, ok(c.point_at(u), "point_at"), EVAL_REL * scale_of(&pts), &ctx);
        let total: f64 = (0..pts.len()).map(|i| ok(c.basis_weight(i, u), "weight")).sum();
        prop_assert!((total - 1.0).abs() <= 1e-14, "{}: sum = {}", ctx, total);
    }

    /// Notes: "reproduce a control point three times; the curve will then go through that
    /// point" — at u = j when P_j = P_{j+1} = P_{j+2}.
    #[test]
    fn triplicated_point_is_interpolated(mut pts in points(6, 10), x in point(), j_frac in 0.0..1.0f64, closed: bool) {
        let n = pts.len();
        let j = if closed { (j_frac * n as f64) as usize % n } else { (j_frac * (n - 3) as f64) as usize };
        for d in 0..3 {
            pts[(j + d) % n] = x;
        }
        let c = curve(pts.clone(), closed);
        let q = ok(c.point_at(j as f64), "point_at");
        assert_close(q, x, EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, j = {j}"));
        if j > 0 {
            // The segment ending there reaches it too.
            let q = c.segments()[j - 1].eval(1.0);
            assert_close(q, x, EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, j = {j} (from the left)"));
        }
    }

    #[test]
    fn moving_a_point_changes_exactly_the_affected_segments(
        (pts, closed) in polygon(),
        i_frac in 0.0..1.0f64,
        delta in point(),
    ) {
        prop_assume!(delta.max_abs() > 1e-3);
        let mut c = curve(pts.clone(), closed);
        let i = ((i_frac * pts.len() as f64) as usize).min(pts.len() - 1);
        let affected = ok(c.segments_affected_by(i), "affected");
        prop_assert!(!affected.is_empty() && affected.len() <= 4, "{:?}", affected);
        prop_assert!(affected.windows(2).all(|w| w[0] < w[1]), "{:?}", affected);
        for &k in &affected {
            prop_assert!(ok(c.segment_point_indices(k), "indices").contains(&i));
        }
        let before = c.clone();
        let moved = pts[i] + delta;
        ok(c.set_point(i, moved), "set_point");
        for k in 0..c.segment_count() {
            let changed = c.segments()[k] != before.segments()[k];
            prop_assert_eq!(changed, affected.contains(&k), "i = {}, k = {}, affected = {:?}, points = {:?}", i, k, affected, pts);
        }
        // The incremental update equals a fresh build.
        let mut expected = pts.clone();
        expected[i] = moved;
        prop_assert_eq!(&c, &curve(expected, closed));
    }

    #[test]
    fn set_point_with_bad_input_changes_nothing((pts, closed) in polygon(), i_frac in 0.0..1.0f64) {
        let mut c = curve(pts.clone(), closed);
        let before = c.clone();
        let n = pts.len();
        let i = ((i_frac * n as f64) as usize).min(n - 1);
        let bad = [
            (i, Point::new(f64::NAN, 0.0)),
            (i, Point::new(0.0, f64::INFINITY)),
            (i, Point::new(2e300, 0.0)),
            (i, Point::new(0.0, -1e301)),
            (n, Point::ZERO),
            (usize::MAX, Point::ZERO),
        ];
        for (index, p) in bad {
            let r = c.set_point(index, p);
            prop_assert!(r.is_err(), "set_point({}, {:?}) accepted", index, p);
            prop_assert_eq!(&c, &before);
        }
        let r = c.set_point(i, Point::new(0.0, f64::NAN));
        prop_assert_eq!(r, Err(CurveError::NonFiniteCoordinate { index: i, axis: Axis::Y }));
    }
}
