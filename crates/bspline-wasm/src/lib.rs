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
#[cfg(feature = "general")]
mod tables;
#[cfg(feature = "general")]
pub use tables::{bs_error_codes, bs_limits, bs_result_len};
mod uniform;

use bspline_core::{CurveError, UniformCubicBSpline, MAX_POINT_COUNT};
use session::{ensure_staging, status, with_session, with_session_or, Resident, NO_CURVE};

// A small free-list allocator instead of the standard dlmalloc (about 6 KB less code). The core
// allocates little and rarely: the slots and areas grow to their working size once.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
// SAFETY: this module is built without threads (no `atomics` target feature), so the allocator
// is never used from two threads at once.
static ALLOCATOR: lol_alloc::AssumeSingleThreaded<lol_alloc::FreeListAllocator> =
    unsafe { lol_alloc::AssumeSingleThreaded::new(lol_alloc::FreeListAllocator::new()) };

pub use session::{ABI_VERSION, RESULT_LEN, SLOTS, STAGING_LEN};

/// The interface version in a custom section of the module, `bspline-abi` (four bytes,
/// little-endian): JavaScript reads it from the compiled module
/// (`WebAssembly.Module.customSections`) and refuses a module of another version before any
/// glue instantiates it.
#[link_section = "bspline-abi"]
#[used]
static ABI_SECTION: [u8; 4] = ABI_VERSION.to_le_bytes();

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
            // The area holds a call's whole input: coordinates, knots and weights of the largest
            // curve together. What a count may be is the core's to say, with the user's own count,
            // when the curve is made; this bound only keeps a request from reserving more.
            if len > MAX_INPUT_LEN {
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

/// The most numbers one call's input holds: the coordinates (2 per point), the knots (at most
/// points + degree + 1) and the weights (1 per point) of a curve of [`MAX_POINT_COUNT`] points and
/// the largest degree, with room for a closed curve's wrapped points.
const MAX_INPUT_LEN: usize = 4 * (MAX_POINT_COUNT + 2 * bspline_core::MAX_DEGREE + 2);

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
