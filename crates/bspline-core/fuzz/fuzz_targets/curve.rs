//! A curve built from hostile coordinates, then a sequence of hostile calls on it: never a
//! panic, every `Ok` result finite, and a refused edit or reload leaves the curve unchanged.
#![no_main]

use bspline_core::{
    CurveError, Point, SampleCursor, SampleMethod, UniformCubicBSpline, MAX_SAMPLE_POINTS,
};
use bspline_core_fuzz::{assert_finite, assert_finite_point, describe, Input};
use libfuzzer_sys::fuzz_target;

/// The most curve points one call of the sampling op may write (bounds the time per input).
const MAX_SAMPLED: usize = 50_000;

fuzz_target!(|data: &[u8]| {
    let mut input = Input::new(data);
    let closed = input.bool();
    let coords = input.coords();
    let Some(mut curve) = build(&coords, closed) else {
        return;
    };
    check_curve(&curve);
    let mut cursor: Option<SampleCursor> = None;
    while !input.is_empty() {
        step(&mut input, &mut curve, &mut cursor);
    }
});

/// `from_flat` and `new` agree; `None` if they refuse the coordinates.
fn build(coords: &[f64], closed: bool) -> Option<UniformCubicBSpline> {
    let flat = UniformCubicBSpline::from_flat(coords, closed);
    if coords.len().is_multiple_of(2) {
        let points = coords
            .chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect();
        assert_eq!(UniformCubicBSpline::new(points, closed), flat);
    }
    flat.map_err(|e| describe(&e)).ok()
}

/// The cached coefficients are finite and the counts consistent.
fn check_curve(curve: &UniformCubicBSpline) {
    let n = curve.point_count();
    let expected = if curve.is_closed() { n } else { n - 3 };
    assert_eq!(curve.segment_count(), expected);
    assert_eq!(curve.segments().len(), expected);
    for s in curve.segments() {
        assert_finite(&s.x, "coefficients x");
        assert_finite(&s.y, "coefficients y");
    }
}

/// `Ok` values pass `check`; errors must have a message.
fn expect<T>(r: Result<T, CurveError>, check: impl FnOnce(T)) {
    match r {
        Ok(v) => check(v),
        Err(e) => describe(&e),
    }
}

fn step(input: &mut Input, curve: &mut UniformCubicBSpline, cursor: &mut Option<SampleCursor>) {
    let max = curve.segment_count() as f64;
    match input.byte() % 12 {
        0 => edit(input, curve),
        1 => evaluate(input, curve, max),
        2 => {
            let j = input.index(curve.segment_count());
            expect(curve.join_derivatives(j), |d| {
                for p in d.left.iter().chain(&d.right) {
                    assert_finite_point(*p, "join_derivatives");
                }
                assert_finite_point(d.third_derivative_jump(), "third derivative jump");
            });
        }
        3 => indices(input, curve),
        4 => begin_sampling(input, curve, cursor),
        5 => continue_sampling(input, curve, cursor),
        6 => comb(input, curve),
        7 => basis(input, curve),
        8 => bulk(input, curve),
        9 => weights(input, curve, max),
        10 => {
            let per = input.per_segment();
            expect(curve.sample_total(per), |total| {
                assert!(total <= MAX_SAMPLE_POINTS && per > 0);
                assert_eq!(total, curve.segment_count() * per + 1);
            });
        }
        _ => reload(input, curve, cursor),
    }
}

fn edit(input: &mut Input, curve: &mut UniformCubicBSpline) {
    let i = input.index(curve.point_count());
    let p = input.point();
    let before = curve.clone();
    match curve.set_point(i, p) {
        Ok(()) => {
            assert_eq!(curve.points()[i], p);
            check_curve(curve);
            let rebuilt = UniformCubicBSpline::new(curve.points().to_vec(), curve.is_closed());
            assert_eq!(
                rebuilt.as_ref(),
                Ok(&*curve),
                "set_point equals a fresh build"
            );
        }
        Err(e) => {
            describe(&e);
            assert_eq!(*curve, before, "a refused set_point changed the curve");
        }
    }
}

fn reload(input: &mut Input, curve: &mut UniformCubicBSpline, cursor: &mut Option<SampleCursor>) {
    let coords = input.coords();
    let closed = input.bool();
    let before = curve.clone();
    let fresh = UniformCubicBSpline::from_flat(&coords, closed);
    match curve.reload(&coords, closed) {
        Ok(()) => {
            assert_eq!(fresh.as_ref(), Ok(&*curve), "reload equals from_flat");
            check_curve(curve);
        }
        Err(e) => {
            describe(&e);
            assert_eq!(
                fresh.map_err(|f| format!("{f:?}")),
                Err(format!("{e:?}")),
                "reload and from_flat refuse alike"
            );
            assert_eq!(*curve, before, "a refused reload changed the curve");
        }
    }
    if input.bool() {
        *cursor = None;
    }
}

fn evaluate(input: &mut Input, curve: &UniformCubicBSpline, max: f64) {
    let u = input.parameter(max);
    expect(curve.locate(u), |(k, t)| {
        assert!(
            k < curve.segment_count() && (0.0..=1.0).contains(&t),
            "locate({u}) = ({k}, {t})"
        );
    });
    expect(curve.point_at(u), |p| assert_finite_point(p, "point_at"));
    let order = match input.byte() % 4 {
        0 => input.index(4) as u32,
        _ => u32::from(input.byte() % 5),
    };
    expect(curve.derivative_at(u, order), |p| {
        assert_finite_point(p, "derivative_at")
    });
    expect(curve.curvature_at(u), |k| {
        assert!(k.is_finite(), "curvature_at({u}) = {k}")
    });
}

fn weights(input: &mut Input, curve: &UniformCubicBSpline, max: f64) {
    let u = input.parameter(max);
    expect(curve.weights_at(u), |w| {
        assert!(w.segment < curve.segment_count());
        assert!((0.0..=1.0).contains(&w.t));
        assert!(w.indices.iter().all(|&i| i < curve.point_count()));
        assert_finite(&w.weights, "weights_at");
        assert!(w.weights.iter().all(|&v| v >= 0.0), "{w:?}");
        assert!((w.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{w:?}");
    });
    let i = input.index(curve.point_count());
    expect(curve.basis_weight(i, u), |v| {
        assert!(
            (0.0..=1.0 + 1e-12).contains(&v),
            "basis_weight({i}, {u}) = {v}"
        );
    });
}

fn indices(input: &mut Input, curve: &UniformCubicBSpline) {
    let k = input.index(curve.segment_count());
    expect(curve.segment(k), |s| {
        assert_finite(&s.x, "segment");
        assert_finite(&s.y, "segment");
    });
    expect(curve.segment_point_indices(k), |ix| {
        assert!(ix.iter().all(|&i| i < curve.point_count()));
    });
    expect(curve.segment_hull(k), |hull| {
        assert!((1..=4).contains(&hull.len()), "{hull:?}");
        let corners = curve
            .segment_point_indices(k)
            .map(|ix| ix.map(|i| curve.points()[i]));
        for p in &hull {
            assert_finite_point(*p, "segment_hull");
            assert!(
                corners.as_ref().is_ok_and(|c| c.contains(p)),
                "{p:?} is no control point"
            );
        }
    });
    let i = input.index(curve.point_count());
    expect(curve.affected_segments(i), |set| {
        let s = set.as_slice();
        assert!(!s.is_empty() && s.len() <= 4 && s.windows(2).all(|w| w[0] < w[1]));
        assert!(s.iter().all(|&k| k < curve.segment_count()));
        assert_eq!(curve.segments_affected_by(i).as_deref(), Ok(s));
    });
}

fn begin_sampling(
    input: &mut Input,
    curve: &UniformCubicBSpline,
    cursor: &mut Option<SampleCursor>,
) {
    let per = input.per_segment();
    let method = if input.bool() {
        SampleMethod::ForwardDifferences
    } else {
        SampleMethod::Direct
    };
    match curve.sample_cursor(per, method) {
        Ok(c) => {
            assert_eq!(Ok(c.total()), curve.sample_total(per));
            *cursor = Some(c);
        }
        Err(e) => describe(&e),
    }
}

/// Streams windows of arbitrary sizes from the cursor (possibly one made before a reload or an
/// edit, which the docs call stale but which must not panic).
fn continue_sampling(
    input: &mut Input,
    curve: &UniformCubicBSpline,
    cursor: &mut Option<SampleCursor>,
) {
    let Some(c) = cursor.as_mut() else {
        return;
    };
    let mut sampled = 0;
    while !c.is_done() && sampled < MAX_SAMPLED && !input.is_empty() {
        let mut out = input.buffer();
        let before = c.position();
        let written = curve.sample_next(c, &mut out);
        assert!(written <= out.len() / 2);
        assert_eq!(c.position(), before + written);
        assert!(c.position() <= c.total());
        assert_finite(&out[..2 * written], "sample_next");
        if written == 0 && out.len() >= 2 {
            break;
        }
        sampled += written.max(1);
    }
}

fn comb(input: &mut Input, curve: &UniformCubicBSpline) {
    let per = input.per_segment();
    let scale = input.f64();
    let first = input.index(curve.sample_total(per).unwrap_or(0));
    let mut out = input.buffer();
    expect(
        curve.curvature_comb_into(per, scale, first, &mut out),
        |count| {
            assert!(count <= out.len() / 4);
            assert_finite(&out[..4 * count], "curvature_comb_into");
        },
    );
}

fn basis(input: &mut Input, curve: &UniformCubicBSpline) {
    let i = input.index(curve.point_count());
    let per = input.per_segment();
    let first = input.index(curve.sample_total(per).unwrap_or(0));
    let mut out = input.buffer();
    expect(
        curve.basis_function_into(i, per, first, &mut out),
        |count| {
            assert!(count <= out.len());
            assert_finite(&out[..count], "basis_function_into");
            assert!(out[..count]
                .iter()
                .all(|&v| (0.0..=1.0 + 1e-12).contains(&v)));
        },
    );
}

fn bulk(input: &mut Input, curve: &UniformCubicBSpline) {
    let mut out = input.buffer();
    let first = input.index(3 * curve.segment_count() + 1);
    let count = curve.to_bezier_into(first, &mut out);
    assert!(count <= out.len() / 2);
    assert_finite(&out[..2 * count], "to_bezier_into");
    let first = input.index(curve.segment_count());
    let count = curve.coefficients_into(first, &mut out);
    assert!(count <= out.len() / 8);
    assert_finite(&out[..8 * count], "coefficients_into");
}
