//! The exports of the uniform cubic curve (the notes' curve, with cached coefficients).

use crate::index::index_from_f64;
use crate::session::{
    on_curve, status, with_session, with_session_or, write_point, Failure, Resident, Session,
};
use bspline_core::{
    bezier_of_polygon_into, checked_blending_derivatives, CurveError, UniformCubicBSpline,
    BASIS_MATRIX,
};
use wasm_bindgen::prelude::wasm_bindgen;

/// Join j: `result` = `[left segment, right segment, left Q, Q′, Q″, Q‴ (x, y each), right Q,
/// Q′, Q″, Q‴]` (18 numbers).
#[wasm_bindgen]
pub fn bs_join(j: f64) -> i32 {
    on_curve(|c, r| {
        let d = c.join_derivatives(index_from_f64("j", j)?)?;
        r[0] = d.left_segment as f64;
        r[1] = d.right_segment as f64;
        for order in 0..4 {
            write_point(r, 2 + 2 * order, d.left[order]);
            write_point(r, 10 + 2 * order, d.right[order]);
        }
        Ok(())
    })
}

/// `result[0..8]` = `[ax, bx, cx, dx, ay, by, cy, dy]` of segment k.
#[wasm_bindgen]
pub fn bs_segment_coefficients(k: f64) -> i32 {
    on_curve(|c, r| {
        let s = c.segment(index_from_f64("k", k)?)?;
        r[..4].copy_from_slice(&s.x);
        r[4..8].copy_from_slice(&s.y);
        Ok(())
    })
}

/// `result[0..4]` = the control-point indices of segment k.
#[wasm_bindgen]
pub fn bs_segment_indices(k: f64) -> i32 {
    on_curve(|c, r| {
        let indices = c.segment_point_indices(index_from_f64("k", k)?)?;
        for (slot, i) in r.iter_mut().zip(indices) {
            *slot = i as f64;
        }
        Ok(())
    })
}

/// `result[0]` = count, `result[1..]` = the segments that control point i affects.
#[wasm_bindgen]
pub fn bs_segments_affected_by(i: f64) -> i32 {
    on_curve(|c, r| {
        let set = c.affected_segments(index_from_f64("i", i)?)?;
        let segments = set.as_slice();
        r[0] = segments.len() as f64;
        for (slot, k) in r[1..].iter_mut().zip(segments) {
            *slot = *k as f64;
        }
        Ok(())
    })
}

/// `result[0]` = count, `result[1..]` = the hull of segment k, interleaved.
#[wasm_bindgen]
pub fn bs_segment_hull(k: f64) -> i32 {
    on_curve(|c, r| {
        let hull = c.segment_hull(index_from_f64("k", k)?)?;
        r[0] = hull.len() as f64;
        for (at, p) in hull.iter().enumerate() {
            write_point(r, 1 + 2 * at, *p);
        }
        Ok(())
    })
}

/// `result` = `[segment, t, i0, i1, i2, i3, w0, w1, w2, w3]` at u.
#[wasm_bindgen]
pub fn bs_weights_at(u: f64) -> i32 {
    on_curve(|c, r| {
        let w = c.weights_at(u)?;
        r[0] = w.segment as f64;
        r[1] = w.t;
        for j in 0..4 {
            r[2 + j] = w.indices[j] as f64;
            r[6 + j] = w.weights[j];
        }
        Ok(())
    })
}

/// Moves control point i of the current curve to (x, y).
#[wasm_bindgen]
pub fn bs_set_point(i: f64, x: f64, y: f64) -> i32 {
    with_session(|s| {
        let current = s.current;
        s.cursor = None;
        status(s, |s| match &mut s.slots[current] {
            Some(Resident::Uniform(curve)) => {
                let i = index_from_f64("i", i)?;
                Ok(curve.set_point(i, bspline_core::Point::new(x, y))?)
            }
            #[cfg(feature = "general")]
            Some(Resident::General(_)) => Err(Failure::NotUniform),
            None => Err(Failure::NoCurve),
        })
    })
}

/// Writes the coefficients of segments `first…` into staging (8 numbers each); returns how many.
#[wasm_bindgen]
pub fn bs_coefficients(first: usize) -> usize {
    with_session_or(0, |s| match &s.slots[s.current] {
        Some(Resident::Uniform(curve)) => curve.coefficients_into(first, &mut s.staging),
        #[allow(unreachable_patterns)]
        _ => 0,
    })
}

/// Writes Bézier points `first…` into staging; returns how many.
#[wasm_bindgen]
pub fn bs_bezier(first: usize) -> usize {
    with_session_or(0, |s| match &s.slots[s.current] {
        Some(Resident::Uniform(curve)) => curve.to_bezier_into(first, &mut s.staging),
        #[allow(unreachable_patterns)]
        _ => 0,
    })
}

/// Runs `f` on the current uniform cubic curve with the staging area for its window, then
/// writes `result[0]` = the items written and `result[1]` = the total that `f` returns.
fn window(
    f: impl FnOnce(&UniformCubicBSpline, &mut [f64]) -> Result<(usize, usize), CurveError>,
) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let curve = match &s.slots[current] {
                Some(Resident::Uniform(curve)) => curve,
                #[cfg(feature = "general")]
                Some(Resident::General(_)) => return Err(Failure::NotUniform),
                None => return Err(Failure::NoCurve),
            };
            let (count, total) = f(curve, &mut s.staging)?;
            s.result[0] = count as f64;
            s.result[1] = total as f64;
            Ok(())
        })
    })
}

/// Writes comb teeth `first…` (4 numbers each) into staging; `result[0]` = how many,
/// `result[1]` = the total.
#[wasm_bindgen]
pub fn bs_comb(per_segment: f64, scale: f64, first: usize) -> i32 {
    window(|curve, staging| {
        let per = index_from_f64("samplesPerSegment", per_segment)?;
        let count = curve.curvature_comb_into(per, scale, first, staging)?;
        Ok((count, curve.sample_total(per)?))
    })
}

/// Writes basis-function values `first…` of point i into staging; `result[0]` = how many,
/// `result[1]` = the total.
#[wasm_bindgen]
pub fn bs_basis(i: f64, per_segment: f64, first: usize) -> i32 {
    window(|curve, staging| {
        let i = index_from_f64("i", i)?;
        let per = index_from_f64("samplesPerSegment", per_segment)?;
        let count = curve.basis_function_into(i, per, first, staging)?;
        Ok((count, curve.sample_total(per)?))
    })
}

/// `result[0..4]` = the blending functions' derivatives of the given order (0–3) at t.
#[wasm_bindgen]
pub fn bs_blending(t: f64, order: f64) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let w = checked_blending_derivatives(t, index_from_f64("order", order)?)?;
            s.result[..4].copy_from_slice(&w);
            Ok(())
        })
    })
}

/// Samples `first…` of the single Bézier curve of the polygon in the first `len` input numbers
/// into staging; `result[0]` = how many, `result[1]` = the total (`samples + 1`).
#[wasm_bindgen]
pub fn bs_polygon_bezier(len: usize, samples: f64, first: usize) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let Session {
                input,
                staging,
                scratch,
                result,
                ..
            } = s;
            let coords = input.get(..len).unwrap_or(&[]);
            if scratch.len() < coords.len() {
                scratch
                    .try_reserve_exact(coords.len() - scratch.len())
                    .map_err(|_| CurveError::OutOfMemory {
                        bytes: coords.len() * 8,
                    })?;
                scratch.resize(coords.len(), 0.0);
            }
            let samples = index_from_f64("samples", samples)?;
            let count = bezier_of_polygon_into(coords, samples, first, staging, scratch)?;
            result[0] = count as f64;
            result[1] = samples as f64 + 1.0;
            Ok(())
        })
    })
}

/// `result[0..16]` = M_BS row by row, the 1/6 factor included.
#[wasm_bindgen]
pub fn bs_basis_matrix() {
    with_session_or((), |s| {
        for (slot, v) in s.result.iter_mut().zip(BASIS_MATRIX.iter().flatten()) {
            *slot = *v;
        }
    });
}
