//! The core's limits and status codes as exports, read at build time from the package module
//! (scripts/core-tables.mjs writes web/src/generated/core-abi.ts from them), so that every limit
//! and code is written once, here in Rust. The standalone element's uniform cubic module is built
//! without them (feature "general").

use crate::session::{with_session, BINDING_CODES, CURVE_ERROR_CODES, RESULT_LEN};
use bspline_core::{
    MAX_ABS_COORDINATE, MAX_DEGREE, MAX_POINT_COUNT, MAX_SAMPLE_POINTS, MAX_WEIGHT, MIN_WEIGHT,
};
use wasm_bindgen::prelude::wasm_bindgen;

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
    use crate::session::{with_session_or, NO_CURVE};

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
