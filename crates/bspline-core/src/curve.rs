//! [`Curve`], what both kinds of curve offer: the notes' [`UniformCubicBSpline`](crate::UniformCubicBSpline) and the general
//! [`BSpline`](crate::BSpline).
//!
//! A caller that serves either kind (the wasm bindings hold both in one slot) goes through
//! `&dyn Curve`; the trait's methods each do a whole operation (one point, or a window of
//! samples), so a dynamic call costs once per operation, never per sampled point.

use crate::sampling::{SampleCursor, SampleMethod};
use crate::{CurveError, Point};

/// A B-spline curve in the plane on the parameter domain [`domain`](Curve::domain), made of
/// [`segment_count`](Curve::segment_count) polynomial (or rational) segments.
///
/// Every method is the inherent method of the same name of [`UniformCubicBSpline`](crate::UniformCubicBSpline) and
/// [`BSpline`](crate::BSpline), which document the details (and need no import of the trait).
///
/// ```
/// use bspline_core::{BSpline, Curve, Point, UniformCubicBSpline};
/// let pts = vec![Point::new(0.0, 0.0), Point::new(1.0, 2.0), Point::new(3.0, 2.0), Point::new(4.0, 0.0)];
/// let cubic = UniformCubicBSpline::new(pts, false)?;
/// let general = cubic.to_bspline()?;
/// let curves: [&dyn Curve; 2] = [&cubic, &general];
/// for c in curves {
///     assert_eq!((c.degree(), c.segment_count(), c.domain()), (3, 1, (0.0, 1.0)));
///     assert!(c.point_at(0.5)?.distance(Point::new(2.0, 23.0 / 12.0)) < 1e-12);
/// }
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub trait Curve {
    /// The degree `p` (3 for the uniform cubic curve).
    fn degree(&self) -> usize;

    /// The number of control points the curve holds.
    fn point_count(&self) -> usize;

    /// The number of segments (non-empty knot spans of the domain), at least 1.
    fn segment_count(&self) -> usize;

    /// The parameter domain `(start, end)`, `start < end`.
    fn domain(&self) -> (f64, f64);

    /// The curve point at `u`.
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u` lies in [`domain`](Curve::domain).
    fn point_at(&self, u: f64) -> Result<Point, CurveError>;

    /// The derivative of order `order` at `u` (orders 1–3 for the uniform cubic curve, 0 to the
    /// degree for a general one).
    ///
    /// # Errors
    /// As [`point_at`](Curve::point_at), and an order error for an order the curve has not.
    fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError>;

    /// The signed curvature at `u` (0 where the speed vanishes).
    ///
    /// # Errors
    /// As [`point_at`](Curve::point_at).
    fn curvature_at(&self, u: f64) -> Result<f64, CurveError>;

    /// `segment_count · per_segment + 1`, the number of points of a sampling.
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the count exceeds
    /// [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS).
    fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError>;

    /// Starts a sampling with `per_segment` equal steps in every segment, then the domain's end
    /// (`method` chooses how the uniform cubic curve evaluates its segments; a general curve uses
    /// de Boor's algorithm either way).
    ///
    /// # Errors
    /// As [`sample_total`](Curve::sample_total).
    fn sample_cursor(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<SampleCursor, CurveError>;

    /// Writes the next points of `cursor`'s sampling into `out` (interleaved `[x, y, …]`, as
    /// many as fit and remain) and returns how many (0 when done, or for a cursor made for a
    /// curve with another number of segments). The points do not depend on how the sampling is
    /// split into calls.
    fn sample_next(&self, cursor: &mut SampleCursor, out: &mut [f64]) -> usize;
}

/// A cursor at the start of a sampling of `curve` with `per_segment` steps in each segment
/// (`parameters`: a table of the steps' local parameters, or empty): what both kinds of curve's
/// `sample_cursor` make.
///
/// # Errors
/// As [`Curve::sample_total`].
pub(crate) fn start_sampling(
    curve: &(impl Curve + ?Sized),
    per_segment: usize,
    method: SampleMethod,
    parameters: Vec<f64>,
) -> Result<SampleCursor, CurveError> {
    let total = curve.sample_total(per_segment)?;
    Ok(SampleCursor::new(
        curve.segment_count(),
        per_segment,
        method,
        total,
        parameters,
    ))
}
