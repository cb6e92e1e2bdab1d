//! What the integration tests share: the helpers of `src/test_util.rs` (tolerances, proptest
//! strategies, the Cox–de Boor reference), included from that same file so that they exist once
//! for unit and integration tests, and the reader of the committed JSON fixtures.

#![allow(dead_code, unused_imports)] // each test binary uses part of it

pub use bspline_core::{CurveError, Point, UniformCubicBSpline};

#[path = "../../src/test_util.rs"]
mod test_util;

pub use test_util::*;

/// Reads `tests/fixtures/<name>` into `T` (`serde_json`, whose `float_roundtrip` reads
/// Python's shortest round-trip `repr` back to the same `f64`).
pub fn fixture<T: serde::de::DeserializeOwned>(name: &str) -> T {
    let path = format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}
