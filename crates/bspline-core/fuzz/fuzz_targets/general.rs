//! General B-splines (any degree, knot vector and weights) and interpolation with hostile data:
//! degrees, knots (generated or arbitrary, sorted or not), weights, parameters, sides and
//! sampling windows of any length. Never a panic, every `Ok` result finite, and the `Curve`
//! trait gives what the type's methods give.
#![no_main]

use bspline_core::{
    bezier_segment_count, clamped_knots, de_boor_triangle_len, interpolate_uniform_cubic_into,
    interpolation_point_count, interpolation_scratch_len, periodic_knots, uniform_knots, BSpline,
    Curve, Point, SampleMethod, Side, MAX_DEGREE,
};
use bspline_core_fuzz::{assert_finite, assert_finite_point, describe, Input};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut input = Input::new(data);
    if input.byte().is_multiple_of(4) {
        interpolation(&mut input);
        return;
    }
    let spline = Spline::read(&mut input);
    match bezier_segment_count(spline.degree, &spline.knots) {
        Ok(count) => assert!(count >= 1, "a valid knot vector has a segment"),
        Err(e) => describe(&e),
    }
    let owned = BSpline::new(
        spline.degree,
        spline.knots.clone(),
        spline.coords.clone(),
        spline.weights.clone(),
    );
    let curve = match owned {
        Ok(curve) => curve,
        Err(e) => {
            describe(&e);
            return;
        }
    };
    while !input.is_empty() {
        spline.step(&mut input, &curve);
    }
});

/// The data of a general B-spline, before `BSpline::new` checks it.
struct Spline {
    degree: usize,
    knots: Vec<f64>,
    coords: Vec<f64>,
    weights: Option<Vec<f64>>,
}

impl Spline {
    fn read(input: &mut Input) -> Self {
        let degree = match input.byte() % 8 {
            0 => input.index(MAX_DEGREE + 2),
            _ => usize::from(input.byte() % 6),
        };
        let coords = input.coords();
        let n = coords.len() / 2;
        let len = n.saturating_add(degree).saturating_add(1);
        let knots = match input.byte() % 5 {
            0 => uniform_knots(n, degree),
            1 => clamped_knots(n, degree),
            2 => periodic_knots(n, degree),
            3 => Ok(arbitrary_knots(input, len, true)),
            _ => Ok(arbitrary_knots(input, len, false)),
        }
        .unwrap_or_else(|e| {
            describe(&e);
            arbitrary_knots(input, len, true)
        });
        let weights = match input.byte() % 3 {
            0 => Some((0..n).map(|_| weight(input)).collect()),
            1 if input.bool() => Some(
                (0..input.index(n + 1) % (n + 2))
                    .map(|_| weight(input))
                    .collect(),
            ),
            _ => None,
        };
        Spline {
            degree,
            knots,
            coords,
            weights,
        }
    }

    fn domain(&self) -> (f64, f64) {
        let n = self.coords.len() / 2;
        let at = |i: usize| self.knots.get(i).copied().unwrap_or(0.0);
        (at(self.degree), at(n))
    }

    fn parameter(&self, input: &mut Input) -> f64 {
        let (a, b) = self.domain();
        match input.byte() % 4 {
            0 => a,
            1 => b,
            2 => self
                .knots
                .get(input.index(self.knots.len()))
                .copied()
                .unwrap_or(a),
            _ => a + input.parameter(1.0) * (b - a),
        }
    }

    fn step(&self, input: &mut Input, curve: &BSpline) {
        let u = self.parameter(input);
        match input.byte() % 6 {
            0 => match curve.point_at(u) {
                Ok(q) => {
                    assert_finite_point(q, "point_at");
                    let dynamic: &dyn Curve = curve;
                    assert_eq!(dynamic.point_at(u), Ok(q), "Curve::point_at");
                }
                Err(e) => describe(&e),
            },
            1 => {
                let order = u32::from(input.byte() % 8);
                let side = if input.bool() {
                    Side::Left
                } else {
                    Side::Right
                };
                for r in [
                    curve.derivative_at(u, order),
                    curve.derivative_limit(u, order, side),
                ] {
                    match r {
                        Ok(q) => assert_finite_point(q, "derivative"),
                        Err(e) => describe(&e),
                    }
                }
                match curve.curvature_at(u) {
                    Ok(k) => assert!(k.is_finite(), "curvature {k}"),
                    Err(e) => describe(&e),
                }
            }
            2 => match curve.de_boor_triangle(u) {
                Ok(levels) => {
                    let points: Vec<Point> = levels.into_iter().flatten().collect();
                    assert_eq!(points.len(), de_boor_triangle_len(curve.degree()));
                    for p in points {
                        assert_finite_point(p, "de Boor triangle");
                    }
                }
                Err(e) => describe(&e),
            },
            3 => {
                let mut out = vec![Point::ZERO; usize::from(input.byte())];
                curve.sample_into(&mut out);
                for p in out {
                    assert_finite_point(p, "sample_into");
                }
                let per = usize::from(input.byte() % 32);
                let window = usize::from(input.byte()) + 1;
                match curve.sample_cursor(per, SampleMethod::Direct) {
                    Ok(mut cursor) => {
                        let total = cursor.total().min(1 << 14);
                        let mut buffer = vec![f64::NAN; 2 * window];
                        let mut seen = 0;
                        while seen < total {
                            let n = curve.sample_next(&mut cursor, &mut buffer);
                            assert!(n > 0 && n <= window, "window of {n}");
                            assert_finite(&buffer[..2 * n], "sample_next");
                            seen += n;
                        }
                    }
                    Err(e) => describe(&e),
                }
            }
            4 => match curve.insert_knot(u) {
                Ok(inserted) => {
                    assert_eq!(inserted.point_count(), curve.point_count() + 1);
                    assert_finite(inserted.knots(), "inserted knots");
                    assert_finite(inserted.coords(), "inserted coordinates");
                    if let Some(ws) = inserted.weights() {
                        assert_finite(ws, "inserted weights");
                    }
                }
                Err(e) => describe(&e),
            },
            _ => {
                let segments = curve.bezier_segments();
                assert_eq!(
                    Ok(segments.len()),
                    bezier_segment_count(self.degree, &self.knots)
                );
                for segment in &segments {
                    for &p in segment.points() {
                        assert_finite_point(p, "Bézier point");
                    }
                    if let Some(ws) = segment.weights() {
                        assert_finite(ws, "Bézier weights");
                    }
                }
            }
        }
    }
}

/// `len` knots: hostile values, sorted (as a knot vector must be) or as they come.
fn arbitrary_knots(input: &mut Input, len: usize, sorted: bool) -> Vec<f64> {
    let mut knots: Vec<f64> = (0..len.min(1024))
        .map(|_| match input.byte() % 4 {
            0 => input.f64(),
            _ => f64::from(input.byte() % 16) / 4.0,
        })
        .collect();
    if sorted {
        knots.sort_by(f64::total_cmp);
    }
    knots
}

fn weight(input: &mut Input) -> f64 {
    match input.byte() % 3 {
        0 => input.f64(),
        _ => f64::from(input.byte() % 32 + 1) / 8.0,
    }
}

fn interpolation(input: &mut Input) {
    let data = input.coords();
    let closed = input.bool();
    let n = data.len() / 2;
    let exact = input.bool();
    let out_len = 2 * interpolation_point_count(n, closed);
    let scratch_len = interpolation_scratch_len(n, closed);
    let mut out = vec![
        f64::NAN;
        if exact {
            out_len
        } else {
            input.index(out_len + 1) % (out_len + 4)
        }
    ];
    let mut scratch = vec![
        f64::NAN;
        if exact {
            scratch_len
        } else {
            input.index(scratch_len + 1) % (scratch_len + 4)
        }
    ];
    match interpolate_uniform_cubic_into(&data, closed, &mut out, &mut scratch) {
        Ok(()) => assert_finite(&out, "interpolate_uniform_cubic_into"),
        Err(e) => describe(&e),
    }
}
