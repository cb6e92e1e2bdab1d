//! The free functions that take user data, with hostile arguments: the Bézier curve of a
//! polygon, de Boor, the checked blending derivatives, convex hulls and
//! forward differences. Never a panic, every `Ok` result finite.
#![no_main]

use bspline_core::{
    bezier_of_polygon, bezier_of_polygon_into, blending_functions, checked_blending_derivatives,
    convex_hull, de_boor, hull_contains, CubicSegment, ForwardDifferences, Point,
    UniformCubicBSpline,
};
use bspline_core_fuzz::{assert_finite, assert_finite_point, describe, Input};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut input = Input::new(data);
    while !input.is_empty() {
        match input.byte() % 5 {
            0 => polygon(&mut input),
            1 => reference(&mut input),
            2 => blending(&mut input),
            3 => hull(&mut input),
            _ => differences(&mut input),
        }
    }
});

fn points_of(coords: &[f64]) -> Vec<Point> {
    coords
        .chunks_exact(2)
        .map(|c| Point::new(c[0], c[1]))
        .collect()
}

fn polygon(input: &mut Input) {
    let coords = input.coords();
    let t = input.parameter(1.0);
    match bezier_of_polygon(&points_of(&coords), t) {
        Ok(p) => assert_finite_point(p, "bezier_of_polygon"),
        Err(e) => describe(&e),
    }
    let samples = input.index(64);
    let first = input.index(samples.saturating_add(1));
    let mut out = input.buffer();
    let mut scratch =
        vec![f64::NAN; input.index(coords.len().saturating_add(1)) % (coords.len() + 3)];
    match bezier_of_polygon_into(&coords, samples, first, &mut out, &mut scratch) {
        Ok(count) => {
            assert!(count <= out.len() / 2);
            assert_finite(&out[..2 * count], "bezier_of_polygon_into");
        }
        Err(e) => describe(&e),
    }
}

/// De Boor against the curve type: both refuse alike and agree where they accept.
fn reference(input: &mut Input) {
    let coords = input.coords();
    let points = points_of(&coords);
    let closed = input.bool();
    let curve = UniformCubicBSpline::new(points.clone(), closed);
    let max = curve.as_ref().map_or(4.0, |c| c.domain().1);
    let u = input.parameter(max);
    match (
        de_boor(&points, closed, u),
        curve.and_then(|c| c.point_at(u)),
    ) {
        (Ok(a), Ok(b)) => {
            assert_finite_point(a, "de_boor");
            let scale = points.iter().fold(1.0, |m: f64, p| m.max(p.max_abs()));
            assert!(
                (a - b).max_abs() <= 1e-9 * scale,
                "de_boor {a:?} vs point_at {b:?}"
            );
        }
        (Err(a), Err(b)) => {
            describe(&a);
            assert_eq!(
                format!("{a:?}"),
                format!("{b:?}"),
                "de_boor and the curve refuse alike"
            );
        }
        (a, b) => panic!("de_boor {a:?} but the curve {b:?}"),
    }
}

fn blending(input: &mut Input) {
    let t = input.parameter(1.0);
    let order = input.index(4);
    match checked_blending_derivatives(t, order) {
        Ok(w) => {
            assert_finite(&w, "checked_blending_derivatives");
            let expected = if order == 0 { 1.0 } else { 0.0 };
            assert!(
                (w.iter().sum::<f64>() - expected).abs() < 1e-12,
                "t = {t}, order {order}: {w:?}"
            );
        }
        Err(e) => describe(&e),
    }
    if (0.0..=1.0).contains(&t) {
        let w = blending_functions(t);
        assert!(
            w.iter().all(|&v| v >= 0.0 && v.is_finite()),
            "t = {t}: {w:?}"
        );
    }
}

fn hull(input: &mut Input) {
    let points: Vec<Point> = (0..usize::from(input.byte() % 24))
        .map(|_| Point::new(input.f64(), input.f64()))
        .collect();
    let hull = convex_hull(&points);
    assert!(hull.len() <= points.len());
    for p in &hull {
        assert_finite_point(*p, "convex_hull");
        assert!(
            points.iter().any(|q| q.x == p.x && q.y == p.y),
            "{p:?} is no input point"
        );
    }
    let finite: Vec<Point> = points.iter().copied().filter(|p| p.is_finite()).collect();
    let scale = finite
        .iter()
        .fold(f64::MIN_POSITIVE, |m: f64, p| m.max(p.max_abs()));
    for p in &finite {
        assert!(
            hull_contains(&hull, *p, 1e-9 * scale),
            "{p:?} outside {hull:?} of {points:?}"
        );
    }
    let q = Point::new(input.f64(), input.f64());
    let _ = hull_contains(&hull, q, input.f64());
}

fn differences(input: &mut Input) {
    let p = [input.point(), input.point(), input.point(), input.point()];
    if p.iter()
        .any(|q| !q.is_finite() || q.max_abs() > bspline_core::MAX_ABS_COORDINATE)
    {
        return;
    }
    let segment = CubicSegment::from_control_points(p);
    let steps = input.index(1 << 20);
    let mut differences = ForwardDifferences::new(&segment, steps);
    let mut out = input.buffer();
    let count = differences.fill(&mut out);
    assert!(count <= out.len() / 2);
    assert_finite(&out[..2 * count], "ForwardDifferences::fill");
    assert_eq!(differences.len(), steps.saturating_add(1) - count);
}
