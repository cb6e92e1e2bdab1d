//! General B-spline curves: any degree, knot vectors, weights (NURBS) — the curve type
//! [`BSpline`], its basis functions, knot vectors, de Boor's algorithm, knot insertion and
//! Bézier segments.

mod basis;
mod bspline;
mod de_boor;
mod knot_insertion;
mod knots;
#[cfg(test)]
mod test_splines;

pub use self::basis::{basis_function_value, nonzero_basis, nonzero_basis_derivatives};
pub use self::bspline::{de_boor_triangle_len, BSpline};
pub use self::knot_insertion::{bezier_segment_count, BezierSegment};
pub use self::knots::{
    clamped_knots, closed_control_points, distinct_knots, find_span, find_span_on_side,
    knot_multiplicity, periodic_knots, uniform_knots, uniform_knots_from_zero, validate_knots,
    Side,
};
