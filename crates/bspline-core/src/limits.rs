//! What the core accepts: every limit on its inputs, in one place (the checks that enforce them
//! are in `checks.rs`; the wasm bindings hand these values to JavaScript).

/// The largest accepted coordinate magnitude, `1e300`.
///
/// Every accepted input gives finite results. With `M = MAX_ABS_COORDINATE` and every
/// `|coordinate| ≤ M`:
/// - the coefficients `M_BS · P` satisfy `|a| ≤ 8M/6`, `|b| ≤ 2M`, `|c| ≤ M`, `|d| ≤ M`
///   (row sums of `|M_BS|`), and the differences they are computed from stay below `8M`;
/// - on `t ∈ [0, 1]` (Horner and its partial results): `|Q| ≤ |a|+|b|+|c|+|d| ≤ 16M/3`,
///   `|Q'| ≤ 3|a| + 2|b| + |c| ≤ 9M`, `|Q''| ≤ 6|a| + 2|b| ≤ 12M`, `|Q'''| = 6|a| ≤ 8M`;
/// - forward differences stay below a small multiple of these bounds;
/// - Bézier points, de Boor and de Casteljau steps are convex combinations (`≤ M`);
/// - curvature and convex hulls are computed on rescaled values.
///
/// The largest intermediate, `12M = 1.2e301`, is far below `f64::MAX ≈ 1.8e308`; the margin of
/// about `1e7` also leaves room for callers' own arithmetic on the results (e.g. sums of a few
/// points or differences of neighbouring samples).
pub const MAX_ABS_COORDINATE: f64 = 1e300;

/// The largest accepted number of control points, 1 000 000: every operation on a curve of this
/// size fits in a few hundred MB of (wasm) memory, so no accepted input can exhaust it.
pub const MAX_POINT_COUNT: usize = 1_000_000;

/// The fewest control points a curve needs: 4 open (one segment), 3 closed.
pub const fn minimum_points(closed: bool) -> usize {
    if closed {
        3
    } else {
        4
    }
}

/// The largest supported degree, `32`.
///
/// Evaluation keeps its working arrays (`degree + 1` entries) on the stack, so no call
/// allocates; 32 is far above what a drawing needs (the demo offers 1 to 7).
pub const MAX_DEGREE: usize = 32;

/// The smallest accepted weight, `1e-100`.
///
/// A rational curve depends only on the ratios of its weights (scaling all of them changes
/// nothing), so any weights can be rescaled into `[MIN_WEIGHT, MAX_WEIGHT]`. The bounds keep
/// every ratio below `1e200`, so that derivatives (computed with weights divided by the largest
/// weight of the span) never divide by an underflowed weight.
pub const MIN_WEIGHT: f64 = 1e-100;

/// The largest accepted weight, `1e100` (see [`MIN_WEIGHT`]).
pub const MAX_WEIGHT: f64 = 1e100;

/// The largest data coordinate magnitude for which interpolation never fails for size,
/// `MAX_ABS_COORDINATE / 8 = 1.25e299`.
///
/// The systems are strictly diagonally dominant with margin 2 (`4 − 1 − 1`), so
/// `‖A⁻¹‖∞ ≤ 1/2` and the solved control points are at most `4 · max|D|` (open: right-hand
/// sides up to `8 max|D|`), the end points `P_0 = 2D_0 − P_2` at most `6 · max|D|`. Data up to
/// this bound therefore give control points within
/// [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE); larger data (still accepted up to
/// `MAX_ABS_COORDINATE`) fail with [`CurveError::InterpolatedPointTooLarge`](crate::CurveError::InterpolatedPointTooLarge) only if a
/// control point actually exceeds it.
pub const MAX_ABS_INTERPOLATION_DATA: f64 = MAX_ABS_COORDINATE / 8.0;

/// The largest number of entries of one sampling (`segment_count · per_segment + 1`), for
/// points, comb teeth and basis functions alike: 4 000 000 points = 64 MB of `f64` coordinates.
pub const MAX_SAMPLE_POINTS: usize = 4_000_000;
