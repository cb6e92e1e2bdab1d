//! The notes' curve: the uniform cubic B-spline ([`UniformCubicBSpline`]) and what only it uses —
//! the basis matrix and blending functions, segments in power form, forward differences, joins,
//! convex hulls, the Bézier form, de Boor's algorithm as a reference, sampling, and
//! interpolation through data points.

mod basis;
mod bezier;
mod curve;
mod de_boor;
mod forward_diff;
mod hull;
mod interpolate;
mod join;
mod sampling;
mod segment;
mod small_sort;
mod weights;

pub use self::basis::{
    blending_derivatives, blending_functions, checked_blending_derivatives, BASIS_MATRIX,
};
pub use self::bezier::{
    bezier_of_polygon, bezier_of_polygon_into, CubicBez, MAX_BEZIER_POLYGON_WORK,
};
pub use self::curve::{SegmentSet, UniformCubicBSpline};
pub use self::de_boor::de_boor;
pub use self::forward_diff::ForwardDifferences;
pub use self::hull::{convex_hull, hull_contains};
pub use self::interpolate::{
    interpolate_uniform_cubic, interpolate_uniform_cubic_into, interpolation_point_count,
    interpolation_scratch_len,
};
pub use self::join::JoinDerivatives;
pub use self::segment::CubicSegment;
pub use self::weights::SegmentWeights;
