//! The exports of general curves (any degree, knots, weights): de Boor's triangle, knot
//! insertion, Bézier segments, knot vectors. Built with the `general` feature (the package's
//! module); the standalone element's module leaves them out.

use crate::index::index_from_f64;
use crate::session::{status, with_session, write_point, Failure, Resident};
use bspline_core::{
    clamped_knots, de_boor_triangle_len, periodic_knots, uniform_knots_from_zero, BSpline,
    CurveError, Point, UniformCubicBSpline,
};
use wasm_bindgen::prelude::wasm_bindgen;

/// The current curve as a general one (the uniform cubic curve with its default knots).
fn as_general(resident: &Resident) -> Result<std::borrow::Cow<'_, BSpline>, CurveError> {
    match resident {
        Resident::Uniform(c) => Ok(std::borrow::Cow::Owned(c.to_bspline()?)),
        Resident::General(c) => Ok(std::borrow::Cow::Borrowed(c)),
    }
}

/// The de Boor triangle at u into staging, level by level (see
/// [`BSpline::de_boor_triangle`]); `result` = `[span, degree, points]`.
#[wasm_bindgen]
pub fn bs_de_boor(u: f64) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let resident = s.slots[current].as_ref().ok_or(Failure::NoCurve)?;
            let curve = match resident {
                // Only the four points and six knots around u matter: a local curve suffices.
                Resident::Uniform(c) => local_cubic(c, u)?,
                Resident::General(c) => c.clone(),
            };
            let u = match resident {
                Resident::Uniform(c) => c.locate(u)?.1,
                Resident::General(_) => u,
            };
            let levels = curve.de_boor_triangle(u)?;
            for (k, p) in levels.iter().flatten().enumerate() {
                write_point(&mut s.staging, 2 * k, *p);
            }
            s.result[0] = curve.find_span(u)? as f64;
            s.result[1] = curve.degree() as f64;
            s.result[2] = de_boor_triangle_len(curve.degree()) as f64;
            Ok(())
        })
    })
}

/// Segment `k ∋ u` of a uniform cubic curve as a curve of its own: `P_k … P_{k+3}` with knots
/// `−3 … 4`, so that its domain `[0, 1]` is the segment's local parameter `t`.
fn local_cubic(c: &UniformCubicBSpline, u: f64) -> Result<BSpline, CurveError> {
    let (k, _) = c.locate(u)?;
    let indices = c.segment_point_indices(k)?;
    let points = c.points();
    let coords: Vec<f64> = indices
        .iter()
        .flat_map(|&i| [points[i].x, points[i].y])
        .collect();
    let knots = (-3..=4).map(f64::from).collect();
    BSpline::new(3, knots, coords, None)
}

/// Writes `curve`'s control points, knots and weights into the output area;
/// `result` = `[address, coords, knots, weights, degree]` (lengths in numbers).
fn write_curve(output: &mut Vec<f64>, result: &mut [f64], curve: &BSpline) {
    output.clear();
    output.extend_from_slice(curve.coords());
    output.extend_from_slice(curve.knots());
    let weights = curve.weights().unwrap_or(&[]);
    output.extend_from_slice(weights);
    result[0] = output.as_ptr() as usize as f64;
    result[1] = curve.coords().len() as f64;
    result[2] = curve.knots().len() as f64;
    result[3] = weights.len() as f64;
    result[4] = curve.degree() as f64;
}

/// The current curve with the knot u inserted once, into the output area (see `write_curve`).
#[wasm_bindgen]
pub fn bs_insert_knot(u: f64) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let resident = s.slots[current].as_ref().ok_or(Failure::NoCurve)?;
            let inserted = as_general(resident)?.insert_knot(u)?;
            write_curve(&mut s.output, &mut s.result, &inserted);
            Ok(())
        })
    })
}

/// The current curve as Bézier segments, one per non-empty span, into the output area: every
/// segment's `degree + 1` points (interleaved), then, for a rational curve, their weights;
/// `result` = `[address, segments, degree, rational]`.
#[wasm_bindgen]
pub fn bs_bezier_segments() -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let resident = s.slots[current].as_ref().ok_or(Failure::NoCurve)?;
            let curve = as_general(resident)?;
            let segments = curve.bezier_segments();
            s.output.clear();
            for segment in &segments {
                s.output
                    .extend(segment.points().iter().flat_map(|p| [p.x, p.y]));
            }
            for segment in &segments {
                s.output.extend_from_slice(segment.weights().unwrap_or(&[]));
            }
            s.result[0] = s.output.as_ptr() as usize as f64;
            s.result[1] = segments.len() as f64;
            s.result[2] = curve.degree() as f64;
            s.result[3] = f64::from(u8::from(curve.is_rational()));
            Ok(())
        })
    })
}

/// A knot vector for `n` control points into the output area: `kind` 0 uniform (domain
/// `[0, n − degree]`), 1 clamped, 2 periodic (for the `n + degree` wrapped points of a closed
/// curve); `result` = `[address, length]`.
#[wasm_bindgen]
pub fn bs_knot_vector(kind: u32, n: f64, degree: f64) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let n = index_from_f64("n", n)?;
            let degree = index_from_f64("degree", degree)?;
            s.output = match kind {
                1 => clamped_knots(n, degree)?,
                2 => periodic_knots(n, degree)?,
                _ => uniform_knots_from_zero(n, degree)?,
            };
            s.result[0] = s.output.as_ptr() as usize as f64;
            s.result[1] = s.output.len() as f64;
            Ok(())
        })
    })
}

/// Checks that `(x, y)` may become control point `i` of a curve of `n` points (the checks of
/// `set_point`), for curves whose points JavaScript updates itself.
#[wasm_bindgen]
pub fn bs_check_point(i: f64, x: f64, y: f64, n: usize) -> i32 {
    with_session(|s| {
        status(s, |_| {
            let i = index_from_f64("i", i)?;
            Ok(bspline_core::check_point(i, n, Point::new(x, y))?)
        })
    })
}

/// Loads a general curve into `slot` and makes it current. The input holds, in this order, the
/// control points (`coords_len` numbers, interleaved), the knots (`knots_len`; 0 for the
/// default uniform knots of [`BSpline::with_default_knots`]) and, if `weighted`, the
/// `weights_len` weights (one per point). `closed` wraps the points (and weights); it cannot be combined with knots.
/// On error the slot is emptied.
#[wasm_bindgen]
pub fn bs_load_general(
    slot: usize,
    coords_len: usize,
    degree: f64,
    knots_len: usize,
    weighted: u32,
    weights_len: usize,
    closed: u32,
) -> i32 {
    with_session(|s| {
        let slot = slot.min(crate::SLOTS - 1);
        s.current = slot;
        s.cursor = None;
        s.slots[slot] = None;
        status(s, |s| {
            let degree = index_from_f64("degree", degree)?;
            let expected = coords_len + knots_len + weights_len;
            let Some(data) = s.input.get(..expected) else {
                let len = s.input.len();
                return Err(CurveError::BufferLength {
                    name: "input",
                    len,
                    expected,
                }
                .into());
            };
            let (coords, rest) = data.split_at(coords_len);
            let (knots, weights) = rest.split_at(knots_len);
            let weights = (weighted != 0).then_some(weights);
            let curve = if knots_len == 0 {
                BSpline::with_default_knots(degree, coords, weights, closed != 0)?
            } else {
                BSpline::new(
                    degree,
                    knots.to_vec(),
                    coords.to_vec(),
                    weights.map(<[f64]>::to_vec),
                )?
            };
            s.slots[slot] = Some(Resident::General(curve));
            Ok(())
        })
    })
}

/// The control points of the uniform cubic curve through the `len / 2` data points in the
/// input area, into the output area; `result` = `[address, length]`.
#[wasm_bindgen]
pub fn bs_interpolate(len: usize, closed: u32) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let data = s.input.get(..len).unwrap_or(&[]);
            let closed = closed != 0;
            let n = data.len() / 2;
            let points = bspline_core::interpolation_point_count(n, closed);
            s.output.clear();
            s.output.resize(2 * points, 0.0);
            s.scratch.clear();
            s.scratch
                .resize(bspline_core::interpolation_scratch_len(n, closed), 0.0);
            bspline_core::interpolate_uniform_cubic_into(
                data,
                closed,
                &mut s.output,
                &mut s.scratch,
            )?;
            s.result[0] = s.output.as_ptr() as usize as f64;
            s.result[1] = s.output.len() as f64;
            Ok(())
        })
    })
}
