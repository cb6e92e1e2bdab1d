//! The exports that serve every kind of curve, dispatching on the resident's kind.

use crate::session::{
    on_resident, status, with_session, with_session_or, write_point, Cursor, Failure, Resident,
};
use bspline_core::{index_from_f64, SampleMethod};
use wasm_bindgen::prelude::wasm_bindgen;

/// `result` = `[kind (0 uniform cubic, 1 general), segment count, domain start, domain end,
/// degree, control points held]`.
#[wasm_bindgen]
pub fn bs_info() -> i32 {
    on_resident(|resident, r| {
        let info = match resident {
            Resident::Uniform(c) => {
                let (a, b) = c.domain();
                [
                    0.0,
                    c.segment_count() as f64,
                    a,
                    b,
                    3.0,
                    c.point_count() as f64,
                ]
            }
            #[cfg(feature = "general")]
            Resident::General(c) => {
                let (a, b) = c.domain();
                let segments = c.segment_count() as f64;
                [
                    1.0,
                    segments,
                    a,
                    b,
                    c.degree() as f64,
                    c.point_count() as f64,
                ]
            }
        };
        r[..6].copy_from_slice(&info);
        Ok(())
    })
}

/// `result[0]` = the number of segments of the current curve.
#[wasm_bindgen]
pub fn bs_segment_count() -> i32 {
    on_resident(|resident, r| {
        r[0] = match resident {
            Resident::Uniform(c) => c.segment_count(),
            #[cfg(feature = "general")]
            Resident::General(c) => c.segment_count(),
        } as f64;
        Ok(())
    })
}

/// `result[0..2]` = the curve point at u.
#[wasm_bindgen]
pub fn bs_point_at(u: f64) -> i32 {
    on_resident(|resident, r| {
        let p = match resident {
            Resident::Uniform(c) => c.point_at(u)?,
            #[cfg(feature = "general")]
            Resident::General(c) => c.point_at(u)?,
        };
        write_point(r, 0, p);
        Ok(())
    })
}

/// `result[0..2]` = the derivative of the given order at u (1–3 for the uniform cubic curve,
/// 0 to the degree for a general one).
#[wasm_bindgen]
pub fn bs_derivative_at(u: f64, order: f64) -> i32 {
    on_resident(|resident, r| {
        let order = u32::try_from(index_from_f64("order", order)?).unwrap_or(u32::MAX);
        let p = match resident {
            Resident::Uniform(c) => c.derivative_at(u, order)?,
            #[cfg(feature = "general")]
            Resident::General(c) => c.derivative_at(u, order)?,
        };
        write_point(r, 0, p);
        Ok(())
    })
}

/// `result[0]` = the signed curvature at u.
#[wasm_bindgen]
pub fn bs_curvature_at(u: f64) -> i32 {
    on_resident(|resident, r| {
        r[0] = match resident {
            Resident::Uniform(c) => c.curvature_at(u)?,
            #[cfg(feature = "general")]
            Resident::General(c) => c.curvature_at(u)?,
        };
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
            let (cursor, total) = match &s.slots[current] {
                Some(Resident::Uniform(curve)) => {
                    let method = if method == 1 {
                        SampleMethod::ForwardDifferences
                    } else {
                        SampleMethod::Direct
                    };
                    let cursor = curve.sample_cursor(per_segment, method)?;
                    let total = cursor.total();
                    (Cursor::Uniform(cursor), total)
                }
                #[cfg(feature = "general")]
                Some(Resident::General(curve)) => {
                    let total = curve.sample_total(per_segment)?;
                    (
                        Cursor::General {
                            per_segment,
                            next: 0,
                        },
                        total,
                    )
                }
                None => return Err(Failure::NoCurve),
            };
            s.result[0] = total as f64;
            s.cursor = Some(cursor);
            Ok(())
        })
    })
}

/// Writes the next points of the sampling into staging; returns how many (0 when done).
#[wasm_bindgen]
pub fn bs_sample_next() -> usize {
    with_session_or(0, |s| {
        let (slot, staging) = (&s.slots[s.current], &mut s.staging);
        match (slot, &mut s.cursor) {
            (Some(Resident::Uniform(curve)), Some(Cursor::Uniform(cursor))) => {
                curve.sample_next(cursor, staging)
            }
            #[cfg(feature = "general")]
            (Some(Resident::General(curve)), Some(Cursor::General { per_segment, next })) => {
                let written = curve
                    .sample_spans_into(*per_segment, *next, staging)
                    .unwrap_or(0);
                *next += written;
                written
            }
            _ => 0,
        }
    })
}
