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
mod curve;
mod de_boor;
mod error;
mod forward_diff;
mod hull;
mod index;
mod point;
mod sampling;
mod segment;
mod small_sort;

#[cfg(test)]
mod test_util;

pub use crate::basis::{
    blending_derivatives, blending_functions, checked_blending_derivatives, BASIS_MATRIX,
};
pub use crate::bezier::{
    bezier_of_polygon, bezier_of_polygon_into, CubicBez, MAX_BEZIER_POLYGON_WORK,
};
pub use crate::curve::{
    minimum_points, JoinDerivatives, SegmentSet, SegmentWeights, UniformCubicBSpline,
    CURVATURE_SPEED_TOLERANCE_REL, MAX_ABS_COORDINATE, MAX_POINT_COUNT,
};
pub use crate::de_boor::de_boor;
pub use crate::error::{Axis, CurveError, ErrorKind};
pub use crate::forward_diff::ForwardDifferences;
pub use crate::hull::{convex_hull, hull_contains};
pub use crate::index::{index_from_f64, MAX_INDEX};
pub use crate::point::Point;
pub use crate::sampling::{SampleCursor, SampleMethod, MAX_SAMPLE_POINTS};
pub use crate::segment::CubicSegment;
