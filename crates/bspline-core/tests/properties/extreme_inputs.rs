//! Extreme but accepted inputs (coordinates at the bound, huge offsets, subnormal scales) give
//! finite and accurate outputs from every operation.

use crate::common::{curve, ok, sample_us, scale_of, square};
use bspline_core::{
    de_boor, hull_contains, Point, SampleMethod, UniformCubicBSpline, MAX_ABS_COORDINATE,
};

/// Checks that every output is finite.
fn assert_all_finite(c: &UniformCubicBSpline, context: &str) {
    for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
        let s = ok(c.sample(16, method), context);
        assert!(
            s.iter().all(|p| p.is_finite()),
            "{context}: sample {method:?}"
        );
    }
    for u in sample_us(c, 8) {
        assert!(ok(c.point_at(u), context).is_finite(), "{context}: u = {u}");
        for order in 1..=3 {
            let d = ok(c.derivative_at(u, order), context);
            assert!(d.is_finite(), "{context}: u = {u}, order {order}: {d:?}");
        }
        let k = ok(c.curvature_at(u), context);
        assert!(k.is_finite(), "{context}: curvature at {u} = {k}");
        let d = ok(de_boor(c.points(), c.is_closed(), u), context);
        assert!(d.is_finite(), "{context}: de Boor at {u}");
    }
    assert!(
        c.to_bezier().iter().all(|p| p.is_finite()),
        "{context}: to_bezier"
    );
    for k in 0..c.segment_count() {
        let h = ok(c.segment_hull(k), context);
        assert!(
            !h.is_empty() && h.iter().all(|p| p.is_finite()),
            "{context}: hull {k}"
        );
        let q = c.segments()[k].eval(0.5);
        assert!(
            hull_contains(&h, q, 1e-9 * scale_of(c.points())),
            "{context}: hull {k} misses {q:?}"
        );
    }
}

#[test]
fn extreme_inputs_give_finite_outputs() {
    let m = MAX_ABS_COORDINATE;
    let alternating: Vec<Point> = (0..7)
        .map(|i| {
            if i % 2 == 0 {
                Point::new(m, -m)
            } else {
                Point::new(-m, m)
            }
        })
        .collect();
    let corners = vec![
        Point::new(m, m),
        Point::new(-m, m),
        Point::new(-m, -m),
        Point::new(m, -m),
        Point::new(m, m),
    ];
    let offset: Vec<Point> = square()
        .iter()
        .map(|&p| Point::new(1e9 + p.x * 1e-3, 1e9 - p.y * 1e-3))
        .collect();
    let tiny: Vec<Point> = square().iter().map(|&p| p * 1e-9).collect();
    let subnormal: Vec<Point> = square().iter().map(|&p| p * 1e-310).collect();
    let repeated = vec![Point::new(-2.5, 7.0); 4];
    for (name, pts) in [
        ("alternating ±MAX", alternating),
        ("corners ±MAX", corners),
        ("offset 1e9", offset),
        ("scale 1e-9", tiny),
        ("subnormal", subnormal),
        ("repeated", repeated),
    ] {
        for closed in [false, true] {
            let c = curve(pts.clone(), closed);
            assert_all_finite(&c, &format!("{name}, closed = {closed}"));
        }
    }
}

/// Curvature is invariant under translation and scales as 1/s: check with a 1e9 offset and
/// a 1e-9 scale (the offset costs about 1e9·ε/1e-3 ≈ 1e-4 relative accuracy).
#[test]
fn curvature_under_offset_and_tiny_scale() {
    let base: Vec<Point> = vec![
        Point::new(0.0, 0.0),
        Point::new(1.0, 2.0),
        Point::new(3.0, 2.5),
        Point::new(4.0, 0.0),
        Point::new(6.0, 1.0),
    ];
    let c = curve(base.clone(), false);
    let shifted = curve(
        base.iter().map(|&p| p + Point::new(1e9, -1e9)).collect(),
        false,
    );
    let small = curve(base.iter().map(|&p| p * 1e-9).collect(), false);
    for u in sample_us(&c, 8) {
        let k = ok(c.curvature_at(u), "base");
        let ks = ok(shifted.curvature_at(u), "shifted");
        let kt = ok(small.curvature_at(u), "small");
        assert!(
            (ks - k).abs() <= 1e-5 * k.abs().max(1.0),
            "u = {u}: {ks} vs {k}"
        );
        assert!(
            (kt * 1e-9 - k).abs() <= 1e-9 * k.abs().max(1.0),
            "u = {u}: {kt} vs {k}"
        );
    }
}
