//! Uniform cubic B-spline curves in the plane: the basis matrix and blending functions,
//! segment evaluation (Horner, forward differences, Bézier form, de Boor), convex hulls, and a
//! validated curve type with cached coefficients.
//!
//! A segment with control points `P_{i−3}, P_{i−2}, P_{i−1}, P_i` is
//!
//! ```text
//! Q_i(t) = ⅙[(1−t)³ P_{i−3} + (3t³−6t²+4) P_{i−2} + (−3t³+3t²+3t+1) P_{i−1} + t³ P_i],  t ∈ [0, 1]
//!        = a t³ + b t² + c t + d,   [a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ
//! ```
//!
//! Neighbouring segments join with C² continuity. The curve type [`UniformCubicBSpline`]
//! numbers its segments from 0 (the notes' `Q_3`) and uses the parameter
//! `u ∈ [0, segment_count]`.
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
//! All fallible operations return [`CurveError`]; nothing panics on user input.

mod basis;
mod bezier;
mod bspline;
mod bspline_basis;
mod bspline_curve;
mod bspline_owned;
mod bspline_slices;
mod curve;
mod de_boor;
mod error;
mod error_display;
mod forward_diff;
mod hull;
mod index;
mod interpolate;
mod join;
mod knot_insertion;
mod knots;
mod limits;
mod point;
mod sampling;
mod segment;
mod small_sort;
mod weights;

#[cfg(test)]
mod test_splines;
#[cfg(test)]
mod test_util;

pub use crate::basis::{
    blending_derivatives, blending_functions, checked_blending_derivatives, BASIS_MATRIX,
};
pub use crate::bezier::{
    bezier_of_polygon, bezier_of_polygon_into, CubicBez, MAX_BEZIER_POLYGON_WORK,
};
pub use crate::curve::{SegmentSet, UniformCubicBSpline, CURVATURE_SPEED_TOLERANCE_REL};
pub use crate::de_boor::de_boor;
pub use crate::error::{Axis, CurveError, ErrorKind};
pub use crate::forward_diff::ForwardDifferences;
pub use crate::hull::{convex_hull, hull_contains};
pub use crate::index::{index_from_f64, MAX_INDEX};
pub use crate::join::JoinDerivatives;
pub use crate::limits::{check_point, minimum_points, MAX_ABS_COORDINATE, MAX_POINT_COUNT};
pub use crate::point::Point;
pub use crate::sampling::{SampleCursor, SampleMethod, MAX_SAMPLE_POINTS};
pub use crate::segment::CubicSegment;
pub use crate::weights::SegmentWeights;

// General B-splines: any degree, knot vectors, weights (NURBS), knot insertion, Bézier
// segments, interpolation.
pub use crate::bspline::{MAX_WEIGHT, MIN_WEIGHT};
pub use crate::bspline_basis::{basis_function_value, nonzero_basis, nonzero_basis_derivatives};
pub use crate::bspline_curve::uniform_knots_from_zero;
pub use crate::bspline_owned::BSpline;
pub use crate::bspline_slices::{
    bspline_de_boor_triangle, bspline_derivative_at, bspline_derivative_limit, bspline_point_at,
    bspline_sample_into, de_boor_triangle_len, validate_bspline,
};
pub use crate::interpolate::{
    interpolate_uniform_cubic, interpolate_uniform_cubic_into, interpolation_point_count,
    interpolation_scratch_len, MAX_ABS_INTERPOLATION_DATA,
};
pub use crate::knot_insertion::{
    bezier_segment_count, bspline_bezier_segments_into, bspline_insert_knot_into, BezierSegment,
};
pub use crate::knots::{
    clamped_knots, closed_control_points, distinct_knots, find_span, find_span_on_side,
    knot_multiplicity, periodic_knots, uniform_knots, validate_knots, Side, MAX_DEGREE,
};
