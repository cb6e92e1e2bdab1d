//! The exports that serve every kind of curve: each calls through the resident's
//! [`Curve`](bspline_core::Curve), once per call (a sampling window is one call, not one per
//! point).

use crate::index::index_from_f64;
use crate::session::{on_resident, status, with_session, with_session_or, write_point, Failure};
use bspline_core::SampleMethod;
use wasm_bindgen::prelude::wasm_bindgen;

/// `result` = `[kind (0 uniform cubic, 1 general), segment count, domain start, domain end,
/// degree, control points held]`.
#[wasm_bindgen]
pub fn bs_info() -> i32 {
    on_resident(|resident, r| {
        let c = resident.curve();
        let (a, b) = c.domain();
        r[..6].copy_from_slice(&[
            resident.kind(),
            c.segment_count() as f64,
            a,
            b,
            c.degree() as f64,
            c.point_count() as f64,
        ]);
        Ok(())
    })
}

/// `result[0]` = the number of segments of the current curve.
#[wasm_bindgen]
pub fn bs_segment_count() -> i32 {
    on_resident(|resident, r| {
        r[0] = resident.curve().segment_count() as f64;
        Ok(())
    })
}

/// `result[0..2]` = the curve point at u.
#[wasm_bindgen]
pub fn bs_point_at(u: f64) -> i32 {
    on_resident(|resident, r| {
        write_point(r, 0, resident.curve().point_at(u)?);
        Ok(())
    })
}

/// `result[0..2]` = the derivative of the given order at u (1–3 for the uniform cubic curve,
/// 0 to the degree for a general one).
#[wasm_bindgen]
pub fn bs_derivative_at(u: f64, order: f64) -> i32 {
    on_resident(|resident, r| {
        let order = u32::try_from(index_from_f64("order", order)?).unwrap_or(u32::MAX);
        write_point(r, 0, resident.curve().derivative_at(u, order)?);
        Ok(())
    })
}

/// `result[0]` = the signed curvature at u.
#[wasm_bindgen]
pub fn bs_curvature_at(u: f64) -> i32 {
    on_resident(|resident, r| {
        r[0] = resident.curve().curvature_at(u)?;
        Ok(())
    })
}

/// Starts sampling the current curve (`method` 0 direct, 1 forward differences; general
/// curves are evaluated by de Boor's algorithm either way); `result[0]` = the number of points.
#[wasm_bindgen]
pub fn bs_sample_begin(per_segment: f64, method: u32) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let per_segment = index_from_f64("samplesPerSegment", per_segment)?;
            let method = if method == 1 {
                SampleMethod::ForwardDifferences
            } else {
                SampleMethod::Direct
            };
            let resident = s.slots[current].as_ref().ok_or(Failure::NoCurve)?;
            let cursor = resident.curve().sample_cursor(per_segment, method)?;
            s.result[0] = cursor.total() as f64;
            s.cursor = Some(cursor);
            Ok(())
        })
    })
}

/// Writes the next points of the sampling into staging; returns how many (0 when done).
#[wasm_bindgen]
pub fn bs_sample_next() -> usize {
    with_session_or(0, |s| match (&s.slots[s.current], &mut s.cursor) {
        (Some(resident), Some(cursor)) => resident.curve().sample_next(cursor, &mut s.staging),
        _ => 0,
    })
}
