//! The raw WebAssembly exports of [`bspline_core`] for the `bspline-lab` npm package.
//!
//! This layer converts and holds no rules: every check and limit is the core's. It has no
//! imports and needs no JavaScript glue; `web/src/core/raw.ts` is its only caller.
//!
//! ## Memory: who owns what
//! - Every curve's data belongs to JavaScript (a `Float64Array` per curve), so dropping a curve
//!   leaves nothing behind here and `free()` is optional.
//! - The core computes on *resident* copies: [`SLOTS`] curve slots, each a
//!   [`UniformCubicBSpline`] with cached coefficients. JavaScript tracks which curve (and which
//!   version of it) a slot holds and reloads a slot when needed: an LRU cache, bounded by
//!   `SLOTS × MAX_POINT_COUNT` points, not a per-curve allocation.
//! - Three fixed areas cross the boundary, their addresses exported: `input` (coordinates that
//!   JavaScript writes before [`bs_load`], grown on request by [`bs_input`]), `staging`
//!   ([`STAGING_LEN`] numbers: bulk outputs stream through it window by window and JavaScript
//!   copies each window out with one `set()`), and `result` (small records, and the error record).
//!   A view of wasm memory is invalid after the memory grows, which only [`bs_input`] and
//!   [`bs_load`] can cause: JavaScript re-creates its views after them.
//!
//! ## Calls
//! Fallible exports return a status: 0 for success, otherwise an error code (see
//! `error_record`), with the details in `result`. Numbers that are indices or counts arrive as
//! `f64` and are converted by the core's [`index_from_f64`], which names the argument.
//!
//! The crate allows `unsafe_code` because `#[no_mangle]` (exporting a symbol) is flagged by that
//! lint, and for one `unsafe` block: declaring the single-threaded global allocator.
#![allow(unsafe_code)]

use bspline_core::{
    bezier_of_polygon_into, checked_blending_derivatives, index_from_f64, Axis, CurveError,
    ErrorKind, SampleCursor, SampleMethod, UniformCubicBSpline, BASIS_MATRIX, MAX_POINT_COUNT,
};
use std::cell::RefCell;

// A small free-list allocator instead of the standard dlmalloc (about 6 KB less code). The core
// allocates little and rarely: the slots and areas grow to their working size once.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
// SAFETY: this module is built without threads (no `atomics` target feature), so the allocator
// is never used from two threads at once.
static ALLOCATOR: lol_alloc::AssumeSingleThreaded<lol_alloc::FreeListAllocator> =
    unsafe { lol_alloc::AssumeSingleThreaded::new(lol_alloc::FreeListAllocator::new()) };

/// The number of resident curve slots.
pub const SLOTS: usize = 4;
/// The size of the staging area in numbers (32 KiB: stays in the L1 cache while it is copied).
pub const STAGING_LEN: usize = 4096;
/// The size of the result area in numbers.
pub const RESULT_LEN: usize = 32;
/// The version of this interface; `raw.ts` refuses a module of another version.
pub const ABI_VERSION: u32 = 1;

struct Session {
    slots: [Option<UniformCubicBSpline>; SLOTS],
    /// The slot that curve operations apply to (set by [`bs_select`] and [`bs_load`]).
    current: usize,
    input: Vec<f64>,
    staging: Vec<f64>,
    result: [f64; RESULT_LEN],
    cursor: Option<SampleCursor>,
    scratch: Vec<f64>,
}

thread_local! {
    // A constant initialiser: no lazy-initialisation code, and `staging` is allocated on first use.
    static SESSION: RefCell<Session> = const {
        RefCell::new(Session {
            slots: [None, None, None, None],
            current: 0,
            input: Vec::new(),
            staging: Vec::new(),
            result: [0.0; RESULT_LEN],
            cursor: None,
            scratch: Vec::new(),
        })
    };
}

/// The status of a call made while another one is running (impossible from JavaScript, which
/// cannot re-enter the module; answered with an error rather than a panic).
const BUSY: i32 = 17;

/// Runs `f` on the session; `busy` is what a re-entrant call returns instead.
fn with_session_or<R>(busy: R, f: impl FnOnce(&mut Session) -> R) -> R {
    SESSION.with(|s| match s.try_borrow_mut() {
        Ok(mut session) => f(&mut session),
        Err(_) => busy,
    })
}

fn with_session(f: impl FnOnce(&mut Session) -> i32) -> i32 {
    with_session_or(BUSY, f)
}

/// The name codes of the arguments that errors name (`raw.ts` has the same table).
const NAMES: [&str; 10] = [
    "u",
    "t",
    "k",
    "i",
    "j",
    "order",
    "samplesPerSegment",
    "samples",
    "scale",
    "x",
];

fn name_code(name: &str) -> f64 {
    NAMES.iter().position(|&n| n == name).unwrap_or(NAMES.len()) as f64
}

fn axis_code(axis: Axis) -> f64 {
    match axis {
        Axis::X => 0.0,
        Axis::Y => 1.0,
    }
}

/// Encodes an error as `[code, …numbers]` (and `result[5]` = its kind: 0 type, 1 range) and
/// returns the code. Codes: 1 TooFewPoints [count,
/// minimum], 2 OddCoordinateCount [len], 3 NonFiniteCoordinate [index, axis], 4
/// CoordinateTooLarge [index, axis, value], 5 ParameterOutOfDomain [name, value, min, max], 6
/// IndexOutOfRange [name, index, len], 7 InvalidSampleCount [value, max], 8
/// InvalidDerivativeOrder [order], 9 JoinOutOfRange [index, segments, closed], 10 TooManyPoints
/// [count, max], 11 NotAnIndex [name, value], 12 InvalidBlendingOrder [order], 13
/// InvalidPolygonSampleCount [value, max], 14 PolygonTooLarge [work, max], 15 OutOfMemory
/// [bytes], 16 no curve loaded in the slot (a bug of the caller).
fn error_record(error: &CurveError) -> (i32, [f64; 4]) {
    use CurveError as E;
    let u = |v: usize| v as f64;
    match *error {
        E::TooFewPoints { count, minimum } => (1, [u(count), u(minimum), 0.0, 0.0]),
        E::OddCoordinateCount { len } => (2, [u(len), 0.0, 0.0, 0.0]),
        E::NonFiniteCoordinate { index, axis } => (3, [u(index), axis_code(axis), 0.0, 0.0]),
        E::CoordinateTooLarge { index, axis, value } => {
            (4, [u(index), axis_code(axis), value, 0.0])
        }
        E::ParameterOutOfDomain {
            name,
            value,
            min,
            max,
        } => (5, [name_code(name), value, min, max]),
        E::IndexOutOfRange { name, index, len } => (6, [name_code(name), u(index), u(len), 0.0]),
        E::InvalidSampleCount { value, max } => (7, [u(value), u(max), 0.0, 0.0]),
        E::InvalidDerivativeOrder { order } => (8, [order as f64, 0.0, 0.0, 0.0]),
        E::JoinOutOfRange {
            index,
            segments,
            closed,
        } => (9, [u(index), u(segments), f64::from(u8::from(closed)), 0.0]),
        E::TooManyPoints { count, max } => (10, [u(count), u(max), 0.0, 0.0]),
        E::NotAnIndex { name, value } => (11, [name_code(name), value, 0.0, 0.0]),
        E::InvalidBlendingOrder { order } => (12, [u(order), 0.0, 0.0, 0.0]),
        E::InvalidPolygonSampleCount { value, max } => (13, [u(value), u(max), 0.0, 0.0]),
        E::PolygonTooLarge { work, max } => (14, [work, max, 0.0, 0.0]),
        E::OutOfMemory { bytes } => (15, [u(bytes), 0.0, 0.0, 0.0]),
    }
}

/// The status of a call on an empty slot: a bug of the caller, not of its data.
const NO_CURVE: i32 = 16;

/// Why a call failed: the core refused its arguments, or the slot holds no curve.
enum Failure {
    Curve(CurveError),
    NoCurve,
}

impl From<CurveError> for Failure {
    fn from(error: CurveError) -> Self {
        Failure::Curve(error)
    }
}

/// Runs `f`, writing its error (if any) into the result area; returns the status.
fn status(session: &mut Session, f: impl FnOnce(&mut Session) -> Result<(), Failure>) -> i32 {
    match f(session) {
        Ok(()) => 0,
        Err(Failure::NoCurve) => NO_CURVE,
        Err(Failure::Curve(error)) => {
            let (code, numbers) = error_record(&error);
            session.result[0] = f64::from(code);
            session.result[1..5].copy_from_slice(&numbers);
            session.result[5] = match error.kind() {
                ErrorKind::Type => 0.0,
                ErrorKind::Range => 1.0,
            };
            code
        }
    }
}

/// Runs `f` on the current slot's curve, writing its outputs into `result`.
fn on_curve(
    f: impl FnOnce(&UniformCubicBSpline, &mut [f64; RESULT_LEN]) -> Result<(), CurveError>,
) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let curve = s.slots[s.current].as_ref().ok_or(Failure::NoCurve)?;
            Ok(f(curve, &mut s.result)?)
        })
    })
}

fn write_point(result: &mut [f64], at: usize, p: bspline_core::Point) {
    result[at] = p.x;
    result[at + 1] = p.y;
}

/// The interface version, [`ABI_VERSION`].
#[no_mangle]
pub extern "C" fn bs_abi_version() -> u32 {
    ABI_VERSION
}

/// Allocates the staging area on first use (a constant initialiser cannot).
fn ensure_staging(session: &mut Session) {
    if session.staging.len() != STAGING_LEN {
        session.staging.resize(STAGING_LEN, 0.0);
    }
}

/// The address of the result area ([`RESULT_LEN`] numbers). The first call of this or
/// [`bs_staging`] allocates the staging area: JavaScript calls both before any other.
#[no_mangle]
pub extern "C" fn bs_result() -> usize {
    with_session_or(0, |s| {
        ensure_staging(s);
        s.result.as_ptr() as usize
    })
}

/// The address of the staging area ([`STAGING_LEN`] numbers).
#[no_mangle]
pub extern "C" fn bs_staging() -> usize {
    with_session_or(0, |s| {
        ensure_staging(s);
        s.staging.as_ptr() as usize
    })
}

/// The size of the staging area, [`STAGING_LEN`].
#[no_mangle]
pub extern "C" fn bs_staging_len() -> usize {
    STAGING_LEN
}

/// Makes the input area hold `len` numbers and returns its address, or 0 if `len` exceeds what
/// any curve accepts or the memory cannot grow (with the error record in `result`). The area
/// shrinks again when a much smaller input follows, so a huge curve leaves no lasting cost.
#[no_mangle]
pub extern "C" fn bs_input(len: usize) -> usize {
    with_session_or(0, |s| {
        let code = status(s, |s| {
            if len > 2 * (MAX_POINT_COUNT + 1) {
                return Err(CurveError::TooManyPoints {
                    count: len / 2,
                    max: MAX_POINT_COUNT,
                }
                .into());
            }
            if s.input.capacity() > 4 * len.max(1024) {
                s.input = Vec::new();
            }
            s.input.clear();
            s.input
                .try_reserve_exact(len)
                .map_err(|_| CurveError::OutOfMemory { bytes: len * 8 })?;
            s.input.resize(len, 0.0);
            Ok(())
        });
        if code == 0 {
            s.input.as_ptr() as usize
        } else {
            0
        }
    })
}

/// Loads the curve of the first `len` input numbers (interleaved coordinates) into `slot` and
/// makes it current. On error the slot is emptied.
#[no_mangle]
pub extern "C" fn bs_load(slot: usize, len: usize, closed: u32) -> i32 {
    with_session(|s| {
        let slot = slot.min(SLOTS - 1);
        s.current = slot;
        s.cursor = None;
        status(s, |s| {
            let coords = s.input.get(..len).unwrap_or(&[]);
            let outcome = match &mut s.slots[slot] {
                Some(curve) => curve.reload(coords, closed != 0),
                None => UniformCubicBSpline::from_flat(coords, closed != 0).map(|curve| {
                    s.slots[slot] = Some(curve);
                }),
            };
            if outcome.is_err() {
                s.slots[slot] = None;
            }
            Ok(outcome?)
        })
    })
}

/// Makes `slot` current; 0 if it holds a curve, 16 (no curve) otherwise.
#[no_mangle]
pub extern "C" fn bs_select(slot: usize) -> i32 {
    with_session(|s| {
        s.current = slot.min(SLOTS - 1);
        s.cursor = None;
        if s.slots[s.current].is_some() {
            0
        } else {
            NO_CURVE
        }
    })
}

/// Empties `slot` (its memory is released).
#[no_mangle]
pub extern "C" fn bs_release(slot: usize) {
    with_session_or((), |s| {
        if let Some(entry) = s.slots.get_mut(slot) {
            *entry = None;
        }
    });
}

/// `result[0]` = the number of segments of the current curve.
#[no_mangle]
pub extern "C" fn bs_segment_count() -> i32 {
    on_curve(|c, r| {
        r[0] = c.segment_count() as f64;
        Ok(())
    })
}

/// `result[0..2]` = Q(u).
#[no_mangle]
pub extern "C" fn bs_point_at(u: f64) -> i32 {
    on_curve(|c, r| {
        write_point(r, 0, c.point_at(u)?);
        Ok(())
    })
}

/// `result[0..2]` = the derivative of the given order at u.
#[no_mangle]
pub extern "C" fn bs_derivative_at(u: f64, order: f64) -> i32 {
    on_curve(|c, r| {
        let order = index_from_f64("order", order)?;
        let order = u32::try_from(order).unwrap_or(u32::MAX);
        write_point(r, 0, c.derivative_at(u, order)?);
        Ok(())
    })
}

/// Join j: `result` = `[left segment, right segment, left Q, Q′, Q″, Q‴ (x, y each), right Q,
/// Q′, Q″, Q‴]` (18 numbers).
#[no_mangle]
pub extern "C" fn bs_join(j: f64) -> i32 {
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

/// `result[0]` = the signed curvature at u.
#[no_mangle]
pub extern "C" fn bs_curvature_at(u: f64) -> i32 {
    on_curve(|c, r| {
        r[0] = c.curvature_at(u)?;
        Ok(())
    })
}

/// `result[0..8]` = `[ax, bx, cx, dx, ay, by, cy, dy]` of segment k.
#[no_mangle]
pub extern "C" fn bs_segment_coefficients(k: f64) -> i32 {
    on_curve(|c, r| {
        let s = c.segment(index_from_f64("k", k)?)?;
        r[..4].copy_from_slice(&s.x);
        r[4..8].copy_from_slice(&s.y);
        Ok(())
    })
}

/// `result[0..4]` = the control-point indices of segment k.
#[no_mangle]
pub extern "C" fn bs_segment_indices(k: f64) -> i32 {
    on_curve(|c, r| {
        let indices = c.segment_point_indices(index_from_f64("k", k)?)?;
        for (slot, i) in r.iter_mut().zip(indices) {
            *slot = i as f64;
        }
        Ok(())
    })
}

/// `result[0]` = count, `result[1..]` = the segments that control point i affects.
#[no_mangle]
pub extern "C" fn bs_segments_affected_by(i: f64) -> i32 {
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
#[no_mangle]
pub extern "C" fn bs_segment_hull(k: f64) -> i32 {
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
#[no_mangle]
pub extern "C" fn bs_weights_at(u: f64) -> i32 {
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
#[no_mangle]
pub extern "C" fn bs_set_point(i: f64, x: f64, y: f64) -> i32 {
    with_session(|s| {
        let current = s.current;
        s.cursor = None;
        status(s, |s| match &mut s.slots[current] {
            Some(curve) => {
                let i = index_from_f64("i", i)?;
                Ok(curve.set_point(i, bspline_core::Point::new(x, y))?)
            }
            None => Err(Failure::NoCurve),
        })
    })
}

/// Starts sampling the current curve (`method` 0 direct, 1 forward differences);
/// `result[0]` = the number of points.
#[no_mangle]
pub extern "C" fn bs_sample_begin(per_segment: f64, method: u32) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let Some(curve) = &s.slots[current] else {
                return Err(Failure::NoCurve);
            };
            let method = if method == 1 {
                SampleMethod::ForwardDifferences
            } else {
                SampleMethod::Direct
            };
            let cursor =
                curve.sample_cursor(index_from_f64("samplesPerSegment", per_segment)?, method)?;
            s.result[0] = cursor.total() as f64;
            s.cursor = Some(cursor);
            Ok(())
        })
    })
}

/// Writes the next points of the sampling into staging; returns how many (0 when done).
#[no_mangle]
pub extern "C" fn bs_sample_next() -> usize {
    with_session_or(0, |s| {
        let Session {
            slots,
            current,
            staging,
            cursor,
            ..
        } = s;
        match (&slots[*current], cursor) {
            (Some(curve), Some(cursor)) => curve.sample_next(cursor, staging),
            _ => 0,
        }
    })
}

/// Writes the coefficients of segments `first…` into staging (8 numbers each); returns how many.
#[no_mangle]
pub extern "C" fn bs_coefficients(first: usize) -> usize {
    with_session_or(0, |s| match &s.slots[s.current] {
        Some(curve) => curve.coefficients_into(first, &mut s.staging),
        None => 0,
    })
}

/// Writes Bézier points `first…` into staging; returns how many.
#[no_mangle]
pub extern "C" fn bs_bezier(first: usize) -> usize {
    with_session_or(0, |s| match &s.slots[s.current] {
        Some(curve) => curve.to_bezier_into(first, &mut s.staging),
        None => 0,
    })
}

/// Writes comb teeth `first…` (4 numbers each) into staging; `result[0]` = how many,
/// `result[1]` = the total.
#[no_mangle]
pub extern "C" fn bs_comb(per_segment: f64, scale: f64, first: usize) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let Some(curve) = &s.slots[current] else {
                return Err(Failure::NoCurve);
            };
            let per = index_from_f64("samplesPerSegment", per_segment)?;
            let count = curve.curvature_comb_into(per, scale, first, &mut s.staging)?;
            s.result[0] = count as f64;
            s.result[1] = curve.sample_total(per)? as f64;
            Ok(())
        })
    })
}

/// Writes basis-function values `first…` of point i into staging; `result[0]` = how many,
/// `result[1]` = the total.
#[no_mangle]
pub extern "C" fn bs_basis(i: f64, per_segment: f64, first: usize) -> i32 {
    with_session(|s| {
        let current = s.current;
        status(s, |s| {
            let Some(curve) = &s.slots[current] else {
                return Err(Failure::NoCurve);
            };
            let i = index_from_f64("i", i)?;
            let per = index_from_f64("samplesPerSegment", per_segment)?;
            let count = curve.basis_function_into(i, per, first, &mut s.staging)?;
            s.result[0] = count as f64;
            s.result[1] = curve.sample_total(per)? as f64;
            Ok(())
        })
    })
}

/// `result[0..4]` = the blending functions' derivatives of the given order (0–3) at t.
#[no_mangle]
pub extern "C" fn bs_blending(t: f64, order: f64) -> i32 {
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
#[no_mangle]
pub extern "C" fn bs_polygon_bezier(len: usize, samples: f64, first: usize) -> i32 {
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
#[no_mangle]
pub extern "C" fn bs_basis_matrix() {
    with_session_or((), |s| {
        for (slot, v) in s.result.iter_mut().zip(BASIS_MATRIX.iter().flatten()) {
            *slot = *v;
        }
    });
}
