//! Property tests and regression cases of `bspline-core`, against its public API: one module per
//! source module whose laws it checks, the extreme inputs, and the named regressions (from these
//! properties and from the fuzz target in `crates/bspline-core/fuzz`).
//!
//! Proptest keeps the seeds of new failures in `tests/proptest-regressions/<module>.txt`; each
//! failure found is also written down as a named test in `regressions.rs`.

#[path = "../common/mod.rs"]
mod common;

mod basis;
mod bezier;
mod curve;
mod de_boor;
mod extreme_inputs;
mod forward_diff;
mod hull;
mod regressions;
mod segment;
