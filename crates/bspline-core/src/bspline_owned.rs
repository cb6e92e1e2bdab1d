//! [`BSpline`], the general curve that owns its data: the slice functions of `bspline.rs` on
//! data validated once.

use crate::bspline::Spline;
#[allow(unused_imports)] // the doc links name the slice functions
use crate::bspline_slices::{
    bspline_de_boor_triangle, bspline_derivative_at, bspline_derivative_limit, bspline_point_at,
    bspline_sample_into, validate_bspline,
};
use crate::knots::{check_parameter, closed_control_points, periodic_knots, Side};
use crate::{clamped_knots, uniform_knots, CurveError, Point};

/// A general B-spline curve that owns its data: degree `p`, knots `t_0 … t_{n+p}`, control
/// points `P_0 … P_{n−1}` (flat coordinates) and optional weights, validated once by the
/// constructor; every method is the slice function of the same name on its data.
///
/// ```
/// use bspline_core::{BSpline, Point};
/// let pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0), (5.0, 1.0)];
/// let coords: Vec<f64> = pts.iter().flat_map(|&(x, y)| [x, y]).collect();
/// let curve = BSpline::clamped(3, coords)?;
/// assert_eq!(curve.domain(), (0.0, 2.0));
/// assert_eq!(curve.point_at(0.0)?, Point::new(0.0, 0.0)); // clamped: starts at P0
/// assert_eq!(curve.point_at(2.0)?, Point::new(5.0, 1.0)); // and ends at P4
/// let finer = curve.insert_knot(0.5)?;
/// assert_eq!(finer.point_count(), 6);
/// assert!(finer.point_at(1.3)?.distance(curve.point_at(1.3)?) < 1e-12);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BSpline {
    degree: usize,
    knots: Vec<f64>,
    coords: Vec<f64>,
    weights: Option<Vec<f64>>,
}

impl BSpline {
    /// Builds the curve from flat coordinates `[x0, y0, x1, y1, …]`.
    ///
    /// # Errors
    /// As [`validate_bspline`].
    pub fn new(
        degree: usize,
        knots: Vec<f64>,
        coords: Vec<f64>,
        weights: Option<Vec<f64>>,
    ) -> Result<Self, CurveError> {
        validate_bspline(degree, &knots, &coords, weights.as_deref())?;
        Ok(BSpline {
            degree,
            knots,
            coords,
            weights,
        })
    }

    /// Builds the curve from points.
    ///
    /// # Errors
    /// As [`validate_bspline`].
    pub fn from_points(
        degree: usize,
        knots: Vec<f64>,
        points: &[Point],
        weights: Option<Vec<f64>>,
    ) -> Result<Self, CurveError> {
        let coords = points.iter().flat_map(|p| [p.x, p.y]).collect();
        Self::new(degree, knots, coords, weights)
    }

    /// The non-rational curve with [`uniform_knots`]`(n, degree)`: domain `[degree, n]`.
    ///
    /// # Errors
    /// [`CurveError::OddCoordinateCount`], then as [`uniform_knots`] and [`validate_bspline`].
    pub fn uniform(degree: usize, coords: Vec<f64>) -> Result<Self, CurveError> {
        let n = point_count_of(&coords)?;
        Self::new(degree, uniform_knots(n, degree)?, coords, None)
    }

    /// The non-rational curve with [`clamped_knots`]`(n, degree)`: domain `[0, n − degree]`,
    /// from `P_0` to `P_{n−1}`.
    ///
    /// # Errors
    /// [`CurveError::OddCoordinateCount`], then as [`clamped_knots`] and [`validate_bspline`].
    pub fn clamped(degree: usize, coords: Vec<f64>) -> Result<Self, CurveError> {
        let n = point_count_of(&coords)?;
        Self::new(degree, clamped_knots(n, degree)?, coords, None)
    }

    /// The closed (periodic) non-rational curve through the `n` control points `coords`:
    /// [`closed_control_points`] (`n + degree` points, wrapped) with [`periodic_knots`]
    /// (domain `[degree, n + degree]`).
    ///
    /// # Errors
    /// As [`closed_control_points`] and [`validate_bspline`].
    pub fn closed(degree: usize, coords: &[f64]) -> Result<Self, CurveError> {
        let wrapped = closed_control_points(coords, degree)?;
        Self::new(
            degree,
            periodic_knots(coords.len() / 2, degree)?,
            wrapped,
            None,
        )
    }

    pub(crate) fn spline(&self) -> Spline<'_> {
        Spline {
            degree: self.degree,
            n: self.coords.len() / 2,
            knots: &self.knots,
            coords: &self.coords,
            weights: self.weights.as_deref(),
        }
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The knots `t_0 … t_{n+p}`.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The control points as flat coordinates `[x0, y0, x1, y1, …]`.
    pub fn coords(&self) -> &[f64] {
        &self.coords
    }

    /// The weights, `None` for a non-rational curve.
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// Whether the curve has weights.
    pub fn is_rational(&self) -> bool {
        self.weights.is_some()
    }

    /// The number of control points `n`.
    pub fn point_count(&self) -> usize {
        self.coords.len() / 2
    }

    /// The control points `P_0 … P_{n−1}`.
    pub fn control_points(&self) -> Vec<Point> {
        self.coords
            .chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect()
    }

    /// The domain `(t_p, t_n)`.
    pub fn domain(&self) -> (f64, f64) {
        self.spline().domain()
    }

    /// The knot span of `u`, as [`find_span`](crate::find_span).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`.
    pub fn find_span(&self, u: f64) -> Result<usize, CurveError> {
        let spline = self.spline();
        check_parameter(u, spline.domain())?;
        Ok(spline.span(u, Side::Right))
    }

    /// `C(u)`, as [`bspline_point_at`].
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`.
    pub fn point_at(&self, u: f64) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, 0, Side::Right)
    }

    /// `C^{(order)}(u)`, as [`bspline_derivative_at`].
    ///
    /// # Errors
    /// As [`bspline_derivative_at`] (the data errors cannot occur).
    pub fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, order, Side::Right)
    }

    /// The one-sided derivative, as [`bspline_derivative_limit`].
    ///
    /// # Errors
    /// As [`bspline_derivative_at`] (the data errors cannot occur).
    pub fn derivative_limit(&self, u: f64, order: u32, side: Side) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, order, side)
    }

    /// The de Boor triangle at `u` as [`bspline_de_boor_triangle`], one vector per level:
    /// `degree + 1` levels, level `r` holding `degree + 1 − r` points, the last one `[C(u)]`.
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`.
    pub fn de_boor_triangle(&self, u: f64) -> Result<Vec<Vec<Point>>, CurveError> {
        let spline = self.spline();
        check_parameter(u, spline.domain())?;
        let s = spline.span(u, Side::Right);
        let mut levels = Vec::with_capacity(self.degree + 1);
        spline.triangle(
            s,
            |_| u,
            |_, level| levels.push(level.iter().map(|&(p, _)| p).collect()),
        );
        Ok(levels)
    }

    /// Samples the curve at `out.len()` evenly spaced parameters from `t_p` to `t_n`, as
    /// [`bspline_sample_into`].
    pub fn sample_into(&self, out: &mut [Point]) {
        let count = out.len();
        self.spline().sample(count, |j, p| out[j] = p);
    }
}

/// `coords.len() / 2`, or `OddCoordinateCount`.
fn point_count_of(coords: &[f64]) -> Result<usize, CurveError> {
    if coords.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: coords.len() });
    }
    Ok(coords.len() / 2)
}
