//! General B-splines (any degree, knot vector and weights) and interpolation with hostile data:
//! degrees, knots (generated or arbitrary, sorted or not), weights, parameters, sides and
//! output buffers of any length. Never a panic, every `Ok` result finite, and the owning
//! `BSpline` agrees with the flat functions.
#![no_main]

use bspline_core::{
    bezier_segment_count, bspline_bezier_segments_into, bspline_de_boor_triangle,
    bspline_derivative_at, bspline_derivative_limit, bspline_insert_knot_into, bspline_point_at,
    bspline_sample_into, clamped_knots, de_boor_triangle_len, interpolate_uniform_cubic_into,
    interpolation_point_count, interpolation_scratch_len, periodic_knots, uniform_knots,
    validate_bspline, BSpline, Side, MAX_DEGREE,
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
    let valid = validate_bspline(
        spline.degree,
        &spline.knots,
        &spline.coords,
        spline.weights(),
    );
    if let Err(e) = &valid {
        describe(e);
    }
    let owned = BSpline::new(
        spline.degree,
        spline.knots.clone(),
        spline.coords.clone(),
        spline.weights.clone(),
    );
    assert_eq!(
        owned.is_ok(),
        valid.is_ok(),
        "BSpline::new and validate_bspline agree"
    );
    while !input.is_empty() {
        spline.step(&mut input, owned.as_ref().ok());
    }
});

/// The data of a general B-spline as the flat functions take it.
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

    fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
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

    fn step(&self, input: &mut Input, owned: Option<&BSpline>) {
        let (p, k, c, w) = (
            self.degree,
            &self.knots[..],
            &self.coords[..],
            self.weights(),
        );
        let u = self.parameter(input);
        match input.byte() % 6 {
            0 => {
                let r = bspline_point_at(p, k, c, w, u);
                if let Ok(q) = &r {
                    assert_finite_point(*q, "bspline_point_at");
                }
                if let Some(s) = owned {
                    assert_eq!(
                        format!("{:?}", s.point_at(u)),
                        format!("{r:?}"),
                        "owned point_at"
                    );
                }
                r.map_err(|e| describe(&e)).ok();
            }
            1 => {
                let order = u32::from(input.byte() % 8);
                let side = if input.bool() {
                    Side::Left
                } else {
                    Side::Right
                };
                for r in [
                    bspline_derivative_at(p, k, c, w, u, order),
                    bspline_derivative_limit(p, k, c, w, u, order, side),
                ] {
                    match r {
                        Ok(q) => assert_finite_point(q, "bspline derivative"),
                        Err(e) => describe(&e),
                    }
                }
            }
            2 => {
                let exact = 2 * de_boor_triangle_len(p.min(MAX_DEGREE + 1));
                let mut out = vec![
                    f64::NAN;
                    if input.bool() {
                        exact
                    } else {
                        input.index(exact) % (exact + 8)
                    }
                ];
                match bspline_de_boor_triangle(p, k, c, w, u, &mut out) {
                    Ok(_) => assert_finite(&out, "bspline_de_boor_triangle"),
                    Err(e) => describe(&e),
                }
            }
            3 => {
                let count = usize::from(input.byte());
                let mut out = vec![
                    f64::NAN;
                    if input.bool() {
                        2 * count
                    } else {
                        usize::from(input.byte())
                    }
                ];
                match bspline_sample_into(p, k, c, w, count, &mut out) {
                    Ok(()) => assert_finite(&out, "bspline_sample_into"),
                    Err(e) => describe(&e),
                }
            }
            4 => self.insert(input, u),
            _ => self.bezier(input),
        }
    }

    fn insert(&self, input: &mut Input, u: f64) {
        let (p, k, c, w) = (
            self.degree,
            &self.knots[..],
            &self.coords[..],
            self.weights(),
        );
        let n = c.len() / 2;
        let exact = input.bool();
        let mut knots_out = vec![
            f64::NAN;
            if exact {
                k.len() + 1
            } else {
                input.index(k.len() + 2) % (k.len() + 3)
            }
        ];
        let mut coords_out = vec![
            f64::NAN;
            if exact {
                2 * n + 2
            } else {
                input.index(2 * n + 3) % (2 * n + 4)
            }
        ];
        let mut weights_out = w.map(|_| {
            vec![
                f64::NAN;
                if exact {
                    n + 1
                } else {
                    input.index(n + 2) % (n + 3)
                }
            ]
        });
        match bspline_insert_knot_into(
            p,
            k,
            c,
            w,
            u,
            &mut knots_out,
            &mut coords_out,
            weights_out.as_deref_mut(),
        ) {
            Ok(_) => {
                assert_finite(&knots_out, "inserted knots");
                assert_finite(&coords_out, "inserted coordinates");
                if let Some(ws) = &weights_out {
                    assert_finite(ws, "inserted weights");
                }
            }
            Err(e) => describe(&e),
        }
    }

    fn bezier(&self, input: &mut Input) {
        let (p, k, c, w) = (
            self.degree,
            &self.knots[..],
            &self.coords[..],
            self.weights(),
        );
        let segments = match bezier_segment_count(p, k) {
            Ok(s) => s.min(4096),
            Err(e) => {
                describe(&e);
                input.index(8) % 8
            }
        };
        let exact = input.bool();
        let points = segments * (p.min(MAX_DEGREE) + 1);
        let mut coords_out = vec![
            f64::NAN;
            if exact {
                2 * points
            } else {
                input.index(2 * points + 1) % (2 * points + 4)
            }
        ];
        let mut weights_out = w.map(|_| {
            vec![
                f64::NAN;
                if exact {
                    points
                } else {
                    input.index(points + 1) % (points + 4)
                }
            ]
        });
        match bspline_bezier_segments_into(p, k, c, w, &mut coords_out, weights_out.as_deref_mut())
        {
            Ok(_) => {
                assert_finite(&coords_out, "Bézier segments");
                if let Some(ws) = &weights_out {
                    assert_finite(ws, "Bézier weights");
                }
            }
            Err(e) => describe(&e),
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
