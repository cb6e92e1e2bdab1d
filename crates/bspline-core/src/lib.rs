//! B-spline curves in the plane: the notes' uniform cubic curve ([`UniformCubicBSpline`]: the
//! basis matrix and blending functions, segment evaluation by Horner, forward differences, the
//! Bézier form and de Boor, convex hulls, interpolation) and the general curve ([`BSpline`]:
//! any degree, knot vector and weights, knot insertion, Bézier segments), both behind the
//! [`Curve`] trait.
//!
//! A segment of the uniform cubic curve with control points `P_{i−3}, P_{i−2}, P_{i−1}, P_i` is
//!
//! ```text
//! Q_i(t) = ⅙[(1−t)³ P_{i−3} + (3t³−6t²+4) P_{i−2} + (−3t³+3t²+3t+1) P_{i−1} + t³ P_i],  t ∈ [0, 1]
//!        = a t³ + b t² + c t + d,   [a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ
//! ```
//!
//! Neighbouring segments join with C² continuity. [`UniformCubicBSpline`] numbers its segments
//! from 0 (the notes' `Q_3`) and uses the parameter `u ∈ [0, segment_count]`; a general curve
//! built with [`BSpline::with_default_knots`] is parametrised the same way.
//!
//! ```
//! use bspline_core::{Point, SampleMethod, UniformCubicBSpline};
//! let square = vec![
//!     Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0),
//! ];
//! let curve = UniformCubicBSpline::new(square, true)?;
//! let pts = curve.sample(8, SampleMethod::ForwardDifferences)?;
//! assert_eq!(pts.len(), 4 * 8 + 1);
//! assert_eq!(pts[0], pts[32]);
//! # Ok::<(), bspline_core::CurveError>(())
//! ```
//!
//! All fallible operations return [`CurveError`]; nothing panics on user input. Every limit on
//! the inputs ([`MAX_ABS_COORDINATE`], [`MAX_POINT_COUNT`], [`MAX_DEGREE`], [`MIN_WEIGHT`] …
//! [`MAX_WEIGHT`], [`MAX_SAMPLE_POINTS`], …) is a constant of this crate.
//!
//! ## Layout
//! Every module is private; the public items are re-exported here, flat.
//! - At the top level, what both curves share: `point` ([`Point`], curvature), `error`
//!   ([`CurveError`] and its messages), `limits` (every limit), `checks` (the checks that
//!   enforce them, among them the one parameter check), `curve` (the [`Curve`] trait) and
//!   `sampling` ([`SampleCursor`], [`SampleMethod`]).
//! - `uniform/`: the uniform cubic curve and what only it uses (`curve`, `segment`,
//!   `forward_diff`, `basis` (the basis matrix), `join`, `hull`, `bezier`, `weights`, `de_boor`
//!   (the reference evaluator), `interpolate`, `sampling`).
//! - `general/`: the general curve (`bspline`, the one [`BSpline`] type) and what only it uses
//!   (`basis` (the functions `N_{i,p}`), `knots`, `de_boor` (de Boor's algorithm and the
//!   derivatives on validated data), `knot_insertion`).
//!
//! No module imports one that imports it (`tests/module_graph.rs` checks the graph).

mod checks;
mod curve;
mod error;
mod general;
mod limits;
mod point;
mod sampling;
mod uniform;

#[cfg(test)]
mod test_util;

pub use crate::checks::check_point;
pub use crate::curve::Curve;
pub use crate::error::{Axis, CurveError, ErrorKind};
pub use crate::limits::{
    minimum_points, MAX_ABS_COORDINATE, MAX_ABS_INTERPOLATION_DATA, MAX_DEGREE, MAX_POINT_COUNT,
    MAX_SAMPLE_POINTS, MAX_WEIGHT, MIN_WEIGHT,
};
pub use crate::point::{Point, CURVATURE_SPEED_TOLERANCE_REL};
pub use crate::sampling::{SampleCursor, SampleMethod};

// The notes' uniform cubic curve.
pub use crate::uniform::{
    bezier_of_polygon, bezier_of_polygon_into, blending_derivatives, blending_functions,
    checked_blending_derivatives, convex_hull, de_boor, hull_contains, interpolate_uniform_cubic,
    interpolate_uniform_cubic_into, interpolation_point_count, interpolation_scratch_len, CubicBez,
    CubicSegment, ForwardDifferences, JoinDerivatives, SegmentSet, SegmentWeights,
    UniformCubicBSpline, BASIS_MATRIX, MAX_BEZIER_POLYGON_WORK,
};

// General B-splines: any degree, knot vectors, weights (NURBS), knot insertion, Bézier
// segments.
pub use crate::general::{
    basis_function_value, bezier_segment_count, clamped_knots, closed_control_points,
    de_boor_triangle_len, distinct_knots, find_span, find_span_on_side, knot_multiplicity,
    nonzero_basis, nonzero_basis_derivatives, periodic_knots, uniform_knots,
    uniform_knots_from_zero, validate_knots, BSpline, BezierSegment, Side,
};
