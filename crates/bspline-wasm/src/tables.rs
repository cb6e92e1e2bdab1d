//! The core's limits and status codes as exports, so that the TypeScript build generates its
//! copies from them (scripts/core-tables.mjs) and every limit is written once, here in Rust.

use crate::session::{with_session, BUSY, NO_CURVE};
use bspline_core::{
    MAX_ABS_COORDINATE, MAX_DEGREE, MAX_POINT_COUNT, MAX_SAMPLE_POINTS, MAX_WEIGHT, MIN_WEIGHT,
};
use wasm_bindgen::prelude::wasm_bindgen;

/// The core's limits, in the order [`bs_limits`] writes them.
const LIMITS: [f64; 6] = [
    MAX_ABS_COORDINATE,
    MAX_POINT_COUNT as f64,
    MAX_DEGREE as f64,
    MIN_WEIGHT,
    MAX_WEIGHT,
    MAX_SAMPLE_POINTS as f64,
];

/// Every status besides 0 that an export can return: 1–15 and 17–31 the core's errors, then the
/// bindings' own (see `error_record` and `status`).
const STATUS_CODES: [i32; 33] = [
    1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, NO_CURVE, 17, 18, 19, 20, 21, 22, 23, 24,
    25, 26, 27, 28, 29, 30, 31, 254, BUSY,
];

/// `result` = `[MAX_ABS_COORDINATE, MAX_POINT_COUNT, MAX_DEGREE, MIN_WEIGHT, MAX_WEIGHT,
/// MAX_SAMPLE_POINTS]`.
#[wasm_bindgen]
pub fn bs_limits() -> i32 {
    with_session(|s| {
        for (slot, limit) in s.result.iter_mut().zip(LIMITS) {
            *slot = limit;
        }
        0
    })
}

/// `result[0]` = the number of status codes, `result[1 + k]` = code `k` for `k` from `first`
/// (as many as fit): every status besides 0 that an export can return.
#[wasm_bindgen]
pub fn bs_error_codes(first: usize) -> i32 {
    with_session(|s| {
        s.result[0] = STATUS_CODES.len() as f64;
        let codes = STATUS_CODES.get(first..).unwrap_or(&[]);
        for (slot, code) in s.result[1..].iter_mut().zip(codes) {
            *slot = f64::from(*code);
        }
        0
    })
}
