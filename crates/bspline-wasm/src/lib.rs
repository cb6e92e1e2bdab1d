//! The raw WebAssembly exports of [`bspline_core`] for the `bspline-lab` npm package.
//!
//! This layer converts and holds no rules: every check and limit is the core's. It has no
//! imports and needs no JavaScript glue; `web/src/core/raw.ts` is its only caller.
//!
//! ## Memory: who owns what
//! - Every curve's data belongs to JavaScript (a `Float64Array` per curve), so dropping a curve
//!   leaves nothing behind here and `free()` is optional.
//! - The core computes on *resident* copies: [`SLOTS`] curve slots, each a
//!   [`UniformCubicBSpline`] with cached coefficients or a general
//!   [`BSpline`](bspline_core::BSpline). JavaScript tracks which curve (and which version of
//!   it) a slot holds and reloads a slot when needed: an LRU cache, bounded by
//!   `SLOTS × MAX_POINT_COUNT` points, not a per-curve allocation.
//! - Three fixed areas cross the boundary, their addresses exported: `input` (coordinates that
//!   JavaScript writes before [`bs_load`], grown on request by [`bs_input`]), `staging`
//!   ([`STAGING_LEN`] numbers: bulk outputs stream through it window by window and JavaScript
//!   copies each window out with one `set()`), and `result` ([`RESULT_LEN`] numbers: small
//!   records, and the error record).
//!   A view of wasm memory is invalid after the memory grows, which only [`bs_input`] and
//!   [`bs_load`] can cause: JavaScript re-creates its views after them.
//!
//! ## Calls
//! Fallible exports return a status: 0 for success, otherwise an error code (see
//! `error_record` in `session.rs`; [`bs_error_codes`] lists every code), with the details in
//! `result`. Numbers that are indices or counts arrive as `f64` and are converted here
//! (`index::index_from_f64`: non-negative integers up to `u32::MAX`), naming the argument in
//! the error. [`bs_limits`] hands JavaScript the core's limits, so it states none itself.
//!
//! ## Layout
//! - `lib.rs`: the session's areas, loading and selecting slots, limits and codes;
//! - `dispatch.rs`: the exports that serve both kinds of curve, through
//!   [`Curve`](bspline_core::Curve) (one dynamic call per export call);
//! - `uniform.rs`: the exports of the uniform cubic curve only; `general.rs` (the `general`
//!   feature): those of general curves;
//! - `session.rs`: the state between calls, the error records and codes; `index.rs`: numbers
//!   as indices.
//!
//! The crate allows `unsafe_code` for the exported symbols that `#[wasm_bindgen]` generates
//! and for one `unsafe` block: declaring the single-threaded global allocator.
#![allow(unsafe_code)]

use wasm_bindgen::prelude::wasm_bindgen;

mod dispatch;
#[cfg(feature = "general")]
mod general;
mod index;
mod session;
// Read at build time from the package module only (scripts/core-tables.mjs): the standalone
// element's module stays without them.
#[cfg(feature = "general")]
mod tables;
mod uniform;

use bspline_core::{
    CurveError, UniformCubicBSpline, MAX_ABS_COORDINATE, MAX_DEGREE, MAX_POINT_COUNT,
    MAX_SAMPLE_POINTS, MAX_WEIGHT, MIN_WEIGHT,
};
use session::{
    ensure_staging, status, with_session, with_session_or, Resident, BINDING_CODES,
    CURVE_ERROR_CODES, NO_CURVE,
};

// A small free-list allocator instead of the standard dlmalloc (about 6 KB less code). The core
// allocates little and rarely: the slots and areas grow to their working size once.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
// SAFETY: this module is built without threads (no `atomics` target feature), so the allocator
// is never used from two threads at once.
static ALLOCATOR: lol_alloc::AssumeSingleThreaded<lol_alloc::FreeListAllocator> =
    unsafe { lol_alloc::AssumeSingleThreaded::new(lol_alloc::FreeListAllocator::new()) };

pub use session::{ABI_VERSION, RESULT_LEN, SLOTS, STAGING_LEN};

/// The interface version, [`ABI_VERSION`].
#[wasm_bindgen]
pub fn bs_abi_version() -> u32 {
    ABI_VERSION
}

/// The address of the result area ([`RESULT_LEN`] numbers). The first call of this or
/// [`bs_staging`] allocates the staging area: JavaScript calls both before any other.
#[wasm_bindgen]
pub fn bs_result() -> usize {
    with_session_or(0, |s| {
        ensure_staging(s);
        s.result.as_ptr() as usize
    })
}

/// The address of the staging area ([`STAGING_LEN`] numbers).
#[wasm_bindgen]
pub fn bs_staging() -> usize {
    with_session_or(0, |s| {
        ensure_staging(s);
        s.staging.as_ptr() as usize
    })
}

/// The size of the staging area, [`STAGING_LEN`].
#[wasm_bindgen]
pub fn bs_staging_len() -> usize {
    STAGING_LEN
}

/// Makes the input area hold `len` numbers and returns its address, or 0 if `len` exceeds what
/// any curve accepts or the memory cannot grow (with the error record in `result`). The area
/// shrinks again when a much smaller input follows, so a huge curve leaves no lasting cost.
#[wasm_bindgen]
pub fn bs_input(len: usize) -> usize {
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
#[wasm_bindgen]
pub fn bs_load(slot: usize, len: usize, closed: u32) -> i32 {
    with_session(|s| {
        let slot = slot.min(SLOTS - 1);
        s.current = slot;
        s.cursor = None;
        status(s, |s| {
            let coords = s.input.get(..len).unwrap_or(&[]);
            let outcome = match &mut s.slots[slot] {
                Some(Resident::Uniform(curve)) => curve.reload(coords, closed != 0),
                #[allow(unreachable_patterns)]
                _ => UniformCubicBSpline::from_flat(coords, closed != 0).map(|curve| {
                    s.slots[slot] = Some(Resident::Uniform(curve));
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
#[wasm_bindgen]
pub fn bs_select(slot: usize) -> i32 {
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
#[wasm_bindgen]
pub fn bs_release(slot: usize) {
    with_session_or((), |s| {
        if let Some(entry) = s.slots.get_mut(slot) {
            *entry = None;
        }
    });
}

/// The size of the result area, [`RESULT_LEN`].
#[wasm_bindgen]
pub fn bs_result_len() -> usize {
    RESULT_LEN
}

/// The core's limits, so that JavaScript states none of them itself: `result` =
/// `[MAX_ABS_COORDINATE, MAX_POINT_COUNT, MAX_DEGREE, MIN_WEIGHT, MAX_WEIGHT,
/// MAX_SAMPLE_POINTS]` (6 numbers, in this order: the largest coordinate magnitude, the most
/// control points of a curve, the highest degree of a general curve, the accepted weight range,
/// the most points of one sampling). Returns 0.
#[wasm_bindgen]
pub fn bs_limits() -> i32 {
    with_session(|s| {
        s.result[..6].copy_from_slice(&LIMITS);
        0
    })
}

/// The numbers of [`bs_limits`], in its order.
const LIMITS: [f64; 6] = [
    MAX_ABS_COORDINATE,
    MAX_POINT_COUNT as f64,
    MAX_DEGREE as f64,
    MIN_WEIGHT,
    MAX_WEIGHT,
    MAX_SAMPLE_POINTS as f64,
];

/// Every status other than 0 that an export can return: `result` = `[count, code_1, …,
/// code_count]`, the codes of the core's errors (1–15 and 17–31, see `error_record` in
/// `session.rs`) ascending, then the bindings' own ascending (16 no curve in the slot, 254 an
/// operation of the uniform cubic curve on a general one in a build with general curves, 255 a
/// re-entrant call). At most 34 numbers. Returns 0.
#[wasm_bindgen]
pub fn bs_error_codes() -> i32 {
    with_session(|s| {
        let codes = CURVE_ERROR_CODES.iter().chain(BINDING_CODES.iter());
        let count = CURVE_ERROR_CODES.len() + BINDING_CODES.len();
        s.result[0] = count as f64;
        for (slot, &code) in s.result[1..=count].iter_mut().zip(codes) {
            *slot = f64::from(code);
        }
        0
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_written_in_the_documented_order() {
        assert_eq!(bs_limits(), 0);
        let written = with_session_or([0.0; 6], |s| {
            let mut r = [0.0; 6];
            r.copy_from_slice(&s.result[..6]);
            r
        });
        assert_eq!(written, [1e300, 1e6, 32.0, 1e-100, 1e100, 4e6]);
    }

    #[test]
    fn error_codes_are_counted_and_distinct() {
        assert_eq!(bs_error_codes(), 0);
        let codes = with_session_or(Vec::new(), |s| {
            let count = s.result[0] as usize;
            s.result[1..=count].to_vec()
        });
        assert_eq!(codes.len(), CURVE_ERROR_CODES.len() + BINDING_CODES.len());
        assert!(codes.contains(&f64::from(NO_CURVE)) && codes.contains(&255.0));
        let mut sorted = codes.clone();
        sorted.sort_by(f64::total_cmp);
        sorted.dedup();
        assert_eq!(sorted.len(), codes.len());
    }
}
