//! [`BSpline`], the general B-spline curve in the plane: any degree, any knot vector, optional
//! weights (NURBS), validated once by its constructors.
//!
//! ```text
//! C(u) = Σ_i N_{i,p}(u) P_i                                 (non-rational)
//! C(u) = Σ_i N_{i,p}(u) w_i P_i / Σ_i N_{i,p}(u) w_i        (rational, weights w_i > 0)
//! u ∈ [t_p, t_n]
//! ```
//!
//! The algorithms (de Boor's, the derivatives, knot insertion, Bézier segments) run on a
//! borrowed view of the validated data, with stack buffers of [`MAX_DEGREE`](crate::MAX_DEGREE)` + 1` entries.

use super::de_boor::Spline;
use super::knot_insertion::{self, BezierSegment};
use super::knots::{
    check_degree, clamped_knots, closed_control_points, periodic_knots, uniform_knots,
    uniform_knots_from_zero, validate_knots, Side,
};
use crate::checks::{check_parameter, validate_point};
use crate::curve::Curve;
use crate::limits::{MAX_WEIGHT, MIN_WEIGHT};
use crate::sampling::{sample_total, SampleCursor, SampleMethod};
use crate::{CurveError, Point, UniformCubicBSpline, MAX_POINT_COUNT};

/// A general B-spline curve that owns its data: degree `p`, knots `t_0 … t_{n+p}`, control
/// points `P_0 … P_{n−1}` (flat coordinates) and optional weights, validated once by the
/// constructor, so that no method fails on the data (only on its own arguments).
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
    /// Builds the curve of degree `degree` from flat coordinates `coords = [x0, y0, x1, y1, …]`
    /// (`n = coords.len() / 2` control points), knots `knots` and optional weights.
    ///
    /// # Errors
    /// The checks, in order (the first failure is reported):
    /// 1. [`CurveError::OddCoordinateCount`] for an odd `coords.len()`, and
    ///    [`CurveError::TooManyPoints`] for more than [`MAX_POINT_COUNT`] points;
    /// 2. [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] for the first
    ///    coordinate that is not finite or exceeds [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE)
    ///    (the checks of [`UniformCubicBSpline::new`]);
    /// 3. the degree and knot checks of [`validate_knots`] (`1 ≤ degree < n`, `n + degree + 1`
    ///    finite non-decreasing knots, multiplicities `≤ degree + 1`, `t_p < t_n`);
    /// 4. with weights: [`CurveError::WeightCount`] unless there is one per point, and
    ///    [`CurveError::InvalidWeight`] for the first weight that is not a finite number in
    ///    `[MIN_WEIGHT, MAX_WEIGHT]` (so zero and negative weights are rejected).
    ///
    /// Coordinate errors have [`ErrorKind::Type`](crate::ErrorKind::Type), all others
    /// [`ErrorKind::Range`](crate::ErrorKind::Range).
    pub fn new(
        degree: usize,
        knots: Vec<f64>,
        coords: Vec<f64>,
        weights: Option<Vec<f64>>,
    ) -> Result<Self, CurveError> {
        validate(degree, &knots, &coords, weights.as_deref())?;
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
    /// As [`BSpline::new`].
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
    /// [`CurveError::OddCoordinateCount`], then as [`uniform_knots`] and [`BSpline::new`].
    pub fn uniform(degree: usize, coords: Vec<f64>) -> Result<Self, CurveError> {
        let n = point_count_of(&coords)?;
        Self::new(degree, uniform_knots(n, degree)?, coords, None)
    }

    /// The non-rational curve with [`clamped_knots`]`(n, degree)`: domain `[0, n − degree]`,
    /// from `P_0` to `P_{n−1}`.
    ///
    /// # Errors
    /// [`CurveError::OddCoordinateCount`], then as [`clamped_knots`] and [`BSpline::new`].
    pub fn clamped(degree: usize, coords: Vec<f64>) -> Result<Self, CurveError> {
        let n = point_count_of(&coords)?;
        Self::new(degree, clamped_knots(n, degree)?, coords, None)
    }

    /// The closed (periodic) non-rational curve through the `n` control points `coords`:
    /// [`closed_control_points`] (`n + degree` points, wrapped) with [`periodic_knots`]
    /// (domain `[degree, n + degree]`).
    ///
    /// # Errors
    /// As [`closed_control_points`] and [`BSpline::new`].
    pub fn closed(degree: usize, coords: &[f64]) -> Result<Self, CurveError> {
        let wrapped = closed_control_points(coords, degree)?;
        Self::new(
            degree,
            periodic_knots(coords.len() / 2, degree)?,
            wrapped,
            None,
        )
    }

    /// The uniform curve of `degree` through the control points `coords` (and `weights`) with
    /// the default parametrisation `u ∈ [0, segment count]`:
    /// - open: [`uniform_knots_from_zero`], domain `[0, n − degree]`;
    /// - closed: the `n + degree` wrapped points `P_0 … P_{n−1}, P_0 … P_{degree−1}` (weights
    ///   wrapped alike) with knots `t_j = j − degree`, domain `[0, n]`: segment `k` on
    ///   `[k, k + 1]` is made of `P_k … P_{k+degree}` (mod `n`), as for the uniform cubic curve.
    ///
    /// # Errors
    /// As [`BSpline::new`], [`uniform_knots`] and [`closed_control_points`].
    pub fn with_default_knots(
        degree: usize,
        coords: &[f64],
        weights: Option<&[f64]>,
        closed: bool,
    ) -> Result<Self, CurveError> {
        if !closed {
            let knots = uniform_knots_from_zero(coords.len() / 2, degree)?;
            return BSpline::new(degree, knots, coords.to_vec(), weights.map(<[f64]>::to_vec));
        }
        let wrapped = closed_control_points(coords, degree)?;
        let n = coords.len() / 2;
        let weights = match weights {
            Some(w) if w.len() == n => Some((0..n + degree).map(|i| w[i % n]).collect()),
            Some(w) => {
                return Err(CurveError::WeightCount {
                    len: w.len(),
                    point_count: n,
                })
            }
            None => None,
        };
        let knots = uniform_knots_from_zero(n + degree, degree)?;
        BSpline::new(degree, knots, wrapped, weights)
    }

    /// The borrowed view that the algorithms run on.
    fn spline(&self) -> Spline<'_> {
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
        check_parameter("u", u, spline.domain())?;
        Ok(spline.span(u, Side::Right))
    }

    /// The curve point `C(u)` by de Boor's algorithm: with `s` the knot span of `u`
    /// ([`find_span`](Self::find_span)) and `d_i^0 = P_i`,
    ///
    /// ```text
    /// d_i^r = (1 − α) d_{i−1}^{r−1} + α d_i^{r−1},  α = (u − t_i)/(t_{i+p+1−r} − t_i),
    /// r = 1 … p,  i = s − p + r … s;    C(u) = d_s^p
    /// ```
    ///
    /// (rational: the same on `(w x, w y, w)`, divided by `w`). Every step is a convex
    /// combination, so the point lies in the convex hull of `P_{s−p} … P_s`. At a knot the span
    /// that starts there is used; this only matters where the curve is discontinuous (a knot of
    /// multiplicity `degree + 1`). `O(p²)`, no allocation.
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] (`name: "u"`) unless `u ∈ [t_p, t_n]`.
    ///
    /// ```
    /// use bspline_core::{BSpline, Point};
    /// // The quadratic Bézier curve (0,0), (1,2), (2,0) as a clamped B-spline.
    /// let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    /// let coords = vec![0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
    /// let curve = BSpline::new(2, knots.clone(), coords.clone(), None)?;
    /// assert_eq!(curve.point_at(0.5)?, Point::new(1.0, 1.0));
    /// // A weight of 3 on the middle point pulls the curve towards it: (0 + 2·3·2 + 0)/(1 + 2·3 + 1).
    /// let rational = BSpline::new(2, knots, coords, Some(vec![1.0, 3.0, 1.0]))?;
    /// assert!((rational.point_at(0.5)?.y - 1.5).abs() < 1e-15);
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn point_at(&self, u: f64) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, 0, Side::Right)
    }

    /// The derivative `d^order C / du^order` at `u`, for `order = 0 … degree` (0 is the point).
    ///
    /// Non-rational: `C^{(k)}(u) = Σ_i N^{(k)}_{i,p}(u) (P_i − P_s)` over the span's points (the
    /// basis derivatives sum to zero, so subtracting `P_s` changes nothing but the rounding).
    /// Rational, with `A = Σ N_{i,p} w_i P_i` and `w = Σ N_{i,p} w_i`: from `A = w C`,
    ///
    /// ```text
    /// C^{(k)} = (A^{(k)} − Σ_{i=1}^{k} C(k, i) w^{(i)} C^{(k−i)}) / w
    /// ```
    ///
    /// At a knot of multiplicity `m` derivatives of order `> degree − m` jump; the right-hand
    /// one is returned (at the end of the domain, the left-hand one). See
    /// [`derivative_limit`](Self::derivative_limit) for either side.
    ///
    /// # Errors
    /// As [`point_at`](Self::point_at); [`CurveError::DerivativeOrderAboveDegree`] for
    /// `order > degree`; [`CurveError::DerivativeOverflow`] if the result is not finite (knot
    /// spans so short or weights so uneven that the true value exceeds the `f64` range).
    ///
    /// ```
    /// use bspline_core::{BSpline, Point};
    /// let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    /// let curve = BSpline::new(2, knots, vec![0.0, 0.0, 1.0, 2.0, 2.0, 0.0], None)?;
    /// // B'(0) = 2 (P1 − P0), B'' = 2 (P0 − 2 P1 + P2).
    /// assert_eq!(curve.derivative_at(0.0, 1)?, Point::new(2.0, 4.0));
    /// assert_eq!(curve.derivative_at(0.3, 2)?, Point::new(0.0, -8.0));
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, order, Side::Right)
    }

    /// The one-sided derivative `lim_{v → u±} C^{(order)}(v)` ([`Side::Left`]: from below, with
    /// the knot span that ends at `u`; [`Side::Right`]: from above, as
    /// [`derivative_at`](Self::derivative_at)). Away from knots both sides agree; at a knot of
    /// multiplicity `m` they agree for `order ≤ degree − m` (the curve is `C^{degree−m}` there),
    /// which is how continuity is shown. At the start of the domain `Left` uses the first span,
    /// at its end `Right` uses the last.
    ///
    /// # Errors
    /// As [`derivative_at`](Self::derivative_at).
    pub fn derivative_limit(&self, u: f64, order: u32, side: Side) -> Result<Point, CurveError> {
        self.spline().derivative_on_side(u, order, side)
    }

    /// The de Boor triangle at `u`, one vector per level: level `r` (`r = 0 … p`) holds the
    /// `p + 1 − r` points `d_{s−p+r}^r … d_s^r` of [`point_at`](Self::point_at); level 0 is
    /// `P_{s−p} … P_s` (`s` = [`find_span`](Self::find_span)), the last level's single point is
    /// `C(u)`. [`de_boor_triangle_len`] counts its points.
    ///
    /// For a rational curve the triangle is computed on the homogeneous points `(w x, w y, w)`
    /// and every point is given projected (divided by its weight): level 0 is then again the
    /// control points, and each intermediate point lies on the segment between its two parents
    /// (at the parameter `β = α w_b / w` rather than `α`).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`.
    ///
    /// ```
    /// use bspline_core::{BSpline, Point};
    /// let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    /// let curve = BSpline::new(2, knots, vec![0.0, 0.0, 1.0, 2.0, 2.0, 0.0], None)?;
    /// let levels = curve.de_boor_triangle(0.5)?;
    /// // level 0: the three control points; level 1: midpoints; level 2: the curve point.
    /// assert_eq!(levels[1], [Point::new(0.5, 1.0), Point::new(1.5, 1.0)]);
    /// assert_eq!(levels[2], [Point::new(1.0, 1.0)]);
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn de_boor_triangle(&self, u: f64) -> Result<Vec<Vec<Point>>, CurveError> {
        let spline = self.spline();
        check_parameter("u", u, spline.domain())?;
        let s = spline.span(u, Side::Right);
        let mut levels = Vec::with_capacity(self.degree + 1);
        spline.triangle(
            s,
            |_| u,
            |_, level| levels.push(level.iter().map(|&(p, _)| p).collect()),
        );
        Ok(levels)
    }

    /// Samples the curve at `count = out.len()` evenly spaced parameters
    /// `u_j = (1 − f_j) t_p + f_j t_n`, `f_j = j/(count − 1)`, `j = 0 … count − 1` (the first
    /// exactly `t_p`, the last exactly `t_n`; `count = 1` gives `t_p` alone), writing
    /// `out[j] = C(u_j)`, bit for bit what [`point_at`](Self::point_at) gives at `u_j`. The knot
    /// span is walked forwards rather than searched, so the cost is `O(n + count·p²)`, with no
    /// allocation.
    ///
    /// ```
    /// use bspline_core::{BSpline, Point};
    /// // Degree 1: the polygon itself.
    /// let curve = BSpline::new(1, vec![0.0, 0.0, 1.0, 2.0, 2.0], vec![0.0, 0.0, 2.0, 2.0, 4.0, 0.0], None)?;
    /// let mut out = [Point::ZERO; 5];
    /// curve.sample_into(&mut out);
    /// assert_eq!(out[1], Point::new(1.0, 1.0));
    /// assert_eq!(out[3], Point::new(3.0, 1.0));
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn sample_into(&self, out: &mut [Point]) {
        let count = out.len();
        self.spline().sample(count, |j, p| out[j] = p);
    }

    /// The non-empty knot spans `[t_s, t_{s+1}]` of the domain, in order: the curve's segments.
    pub fn spans(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let knots = self.knots();
        knot_insertion::nonempty_spans(self.degree, self.point_count(), knots)
            .map(move |s| (knots[s], knots[s + 1]))
    }

    /// The number of segments (non-empty spans of the domain).
    pub fn segment_count(&self) -> usize {
        self.spans().count()
    }

    /// `segment_count · per_segment + 1`, the number of points of
    /// [`sample_spans_into`](Self::sample_spans_into).
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the count exceeds
    /// [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS).
    pub fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError> {
        sample_total(self.segment_count(), per_segment)
    }

    /// Points `first, first + 1, …` of the sampling with `per_segment` equal steps in every
    /// segment `[a, b]` (`u = (1 − i/per) a + (i/per) b`, `i = 0 … per − 1`, then the domain's
    /// end), interleaved into `out`, as many as fit and remain; returns how many. For uniform
    /// knots this is `u = j / per_segment`, as for the uniform cubic curve.
    ///
    /// # Errors
    /// As [`sample_total`](Self::sample_total).
    pub fn sample_spans_into(
        &self,
        per_segment: usize,
        first: usize,
        out: &mut [f64],
    ) -> Result<usize, CurveError> {
        let total = self.sample_total(per_segment)?;
        let count = (out.len() / 2).min(total.saturating_sub(first));
        let mut spans = self.spans().skip(first / per_segment);
        let mut span = spans.next();
        let mut local = first % per_segment;
        for (pair, j) in out.chunks_exact_mut(2).zip(first..first + count) {
            let u = match span {
                Some((a, b)) if j + 1 < total => {
                    let f = local as f64 / per_segment as f64;
                    (1.0 - f) * a + f * b
                }
                _ => self.domain().1,
            };
            let p = self.point_at(u)?;
            pair.copy_from_slice(&[p.x, p.y]);
            local += 1;
            if local == per_segment {
                local = 0;
                span = spans.next();
            }
        }
        Ok(count)
    }

    /// Starts the sampling of [`sample_spans_into`](Self::sample_spans_into) as a cursor, for
    /// callers that serve both kinds of curve through [`Curve`] (de Boor's algorithm whatever
    /// the `method`).
    ///
    /// # Errors
    /// As [`sample_total`](Self::sample_total).
    pub fn sample_cursor(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<SampleCursor, CurveError> {
        crate::curve::start_sampling(self, per_segment, method, Vec::new())
    }

    /// Writes the next points of `cursor`'s sampling into `out` (interleaved, as many as fit and
    /// remain) and returns how many; 0 for a cursor made for a curve with another number of
    /// segments.
    pub fn sample_next(&self, cursor: &mut SampleCursor, out: &mut [f64]) -> usize {
        if cursor.segments != self.segment_count() {
            return 0;
        }
        let written = self
            .sample_spans_into(cursor.per_segment, cursor.next, out)
            .unwrap_or(0);
        cursor.next += written;
        written
    }

    /// The signed curvature `κ = (x′y″ − y′x″) / |C′|³` at `u`, computed on derivatives scaled
    /// by their largest coordinate so nothing overflows; 0 where the speed vanishes (as
    /// [`UniformCubicBSpline::curvature_at`]) and for degree 1 (straight pieces).
    ///
    /// # Errors
    /// As [`BSpline::derivative_at`].
    pub fn curvature_at(&self, u: f64) -> Result<f64, CurveError> {
        if self.degree() < 2 {
            self.point_at(u)?;
            return Ok(0.0);
        }
        Ok(crate::point::curvature_of(
            self.derivative_at(u, 1)?,
            self.derivative_at(u, 2)?,
        ))
    }

    /// The same curve with the knot `u` inserted once (Boehm's algorithm): `n + 1` control
    /// points, `n + degree + 2` knots (and weights if the curve has them). With `s` the span of
    /// `u`, the new knot is `knots()[s + 1]` and only the control points `s − p + 1 … s` are
    /// new (`Q_i = P_i` before them and `P_{i−1}` after).
    ///
    /// `u` may be any parameter of the domain `[t_p, t_n]` whose multiplicity stays at most the
    /// degree (multiplicity `p` already makes the curve pass through a control point there: at a
    /// clamped end, or an interior knot inserted `p` times).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`;
    /// [`CurveError::InsertionMultiplicity`] if `u` already has multiplicity `≥ degree`.
    ///
    /// ```
    /// use bspline_core::BSpline;
    /// let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    /// let curve = BSpline::new(2, knots, vec![0.0, 0.0, 1.0, 2.0, 2.0, 0.0], None)?;
    /// let finer = curve.insert_knot(0.5)?;
    /// assert_eq!(finer.knots(), [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]);
    /// assert_eq!(finer.coords(), [0.0, 0.0, 0.5, 1.0, 1.5, 1.0, 2.0, 0.0]);
    /// assert!(finer.point_at(0.3)?.distance(curve.point_at(0.3)?) < 1e-15);
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn insert_knot(&self, u: f64) -> Result<BSpline, CurveError> {
        let (knots, coords, weights) = knot_insertion::inserted(&self.spline(), u)?;
        // The result satisfies every check again (same shape, one more knot of multiplicity
        // ≤ degree, weights convex combinations of valid weights).
        BSpline::new(self.degree, knots, coords, weights)
    }

    /// The curve as Bézier segments, one per non-empty knot span `[t_s, t_{s+1}]` of the domain,
    /// in order: the `degree + 1` control points (rational: with their weights) of the Bézier
    /// curve `B(τ) = C(t_s + τ (t_{s+1} − t_s))`, `τ ∈ [0, 1]`. Neighbouring segments share
    /// their end point (up to rounding) wherever the curve is continuous; their number is
    /// [`bezier_segment_count`](crate::bezier_segment_count) of the knots.
    ///
    /// These are the control points that inserting every knot of the domain until it has
    /// multiplicity `degree` produces; they are computed span by span as blossom values
    /// `b_j = C[t_s^{p−j}, t_{s+1}^j]`, `O(p³)` per span.
    ///
    /// ```
    /// use bspline_core::{BSpline, Point};
    /// // A uniform quadratic with 3 points has one span, [2, 3]: its Bézier points are the
    /// // midpoints of the polygon's legs around the middle point.
    /// let knots = vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
    /// let curve = BSpline::new(2, knots, vec![0.0, 0.0, 2.0, 2.0, 4.0, 0.0], None)?;
    /// let segments = curve.bezier_segments();
    /// assert_eq!(segments.len(), 1);
    /// assert_eq!(segments[0].points(), [Point::new(1.0, 1.0), Point::new(2.0, 2.0), Point::new(3.0, 1.0)]);
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn bezier_segments(&self) -> Vec<BezierSegment> {
        knot_insertion::bezier_segments(&self.spline())
    }
}

/// The checks of [`BSpline::new`], in its order.
fn validate(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
) -> Result<(), CurveError> {
    if coords.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: coords.len() });
    }
    let n = coords.len() / 2;
    if n > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count: n,
            max: MAX_POINT_COUNT,
        });
    }
    for (i, c) in coords.chunks_exact(2).enumerate() {
        validate_point(i, Point::new(c[0], c[1]))?;
    }
    check_degree(degree, n)?;
    validate_knots(degree, n, knots)?;
    if let Some(w) = weights {
        if w.len() != n {
            return Err(CurveError::WeightCount {
                len: w.len(),
                point_count: n,
            });
        }
        for (index, &value) in w.iter().enumerate() {
            if !(MIN_WEIGHT..=MAX_WEIGHT).contains(&value) {
                return Err(CurveError::InvalidWeight { index, value });
            }
        }
    }
    Ok(())
}

/// `coords.len() / 2`, or `OddCoordinateCount`.
fn point_count_of(coords: &[f64]) -> Result<usize, CurveError> {
    if coords.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: coords.len() });
    }
    Ok(coords.len() / 2)
}

/// The number of points of a de Boor triangle of degree `degree`
/// ([`BSpline::de_boor_triangle`]): `(p + 1) + p + … + 1 = (p + 1)(p + 2)/2`; `usize::MAX`
/// where that does not fit (no curve has such a degree, see [`MAX_DEGREE`](crate::MAX_DEGREE)).
pub fn de_boor_triangle_len(degree: usize) -> usize {
    let len = degree
        .checked_add(2)
        .and_then(|two| two.checked_mul(degree + 1));
    len.map_or(usize::MAX, |v| v / 2)
}

impl Curve for BSpline {
    fn degree(&self) -> usize {
        self.degree
    }

    fn point_count(&self) -> usize {
        BSpline::point_count(self)
    }

    fn segment_count(&self) -> usize {
        BSpline::segment_count(self)
    }

    fn domain(&self) -> (f64, f64) {
        BSpline::domain(self)
    }

    fn point_at(&self, u: f64) -> Result<Point, CurveError> {
        BSpline::point_at(self, u)
    }

    fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError> {
        BSpline::derivative_at(self, u, order)
    }

    fn curvature_at(&self, u: f64) -> Result<f64, CurveError> {
        BSpline::curvature_at(self, u)
    }

    fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError> {
        BSpline::sample_total(self, per_segment)
    }

    fn sample_cursor(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<SampleCursor, CurveError> {
        BSpline::sample_cursor(self, per_segment, method)
    }

    fn sample_next(&self, cursor: &mut SampleCursor, out: &mut [f64]) -> usize {
        BSpline::sample_next(self, cursor, out)
    }
}

impl UniformCubicBSpline {
    /// The same curve as a general [`BSpline`] of degree 3 with
    /// [`BSpline::with_default_knots`] (same parameter `u`, same points).
    ///
    /// # Errors
    /// None in practice (the curve's points were validated); the signature follows
    /// [`BSpline::new`].
    pub fn to_bspline(&self) -> Result<BSpline, CurveError> {
        let coords: Vec<f64> = self.points().iter().flat_map(|p| [p.x, p.y]).collect();
        BSpline::with_default_knots(3, &coords, None, self.is_closed())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::test_splines::{spline, KnotKind, TestSpline};
    use crate::test_util::{assert_close, max_diff};
    use crate::{convex_hull, hull_contains, ErrorKind};
    use proptest::prelude::*;

    /// Relative tolerance (relative to the coordinate scale) for points: de Boor is a chain of
    /// convex combinations, so the error is a few ulps of the scale per level.
    const POINT_REL: f64 = 1e-13;

    /// Relative tolerance for derivatives, relative to [`derivative_scale`].
    const DERIVATIVE_REL: f64 = 1e-12;

    /// Relative tolerance of central differences against derivatives, relative to
    /// [`derivative_scale`] (truncation `h²` and rounding `ε/h` for `h = 1e-5` of the domain).
    const FD_REL: f64 = 1e-6;

    /// The exact circle: every sample at distance 1 from the centre, absolute.
    const CIRCLE_ABS: f64 = 1e-12;

    /// The circle's tangent is perpendicular to the radius: `|C·C′| ≤ TANGENT_REL·|C′|`.
    const TANGENT_REL: f64 = 1e-12;

    /// General uniform cubic against `UniformCubicBSpline` (de Boor vs the matrix form),
    /// relative to the coordinate scale.
    const MATRIX_FORM_REL: f64 = 1e-12;

    /// A de Boor point on the segment between its parents: cross product relative to the
    /// squared scale, distances relative to the scale.
    const COLLINEAR_REL: f64 = 1e-12;

    /// A bound for the size of the `k`-th derivative: `scale · (2p/h_min)^k · ρ^k`, `h_min` the
    /// smallest positive knot spacing, `ρ` the ratio of the largest to the smallest weight.
    fn derivative_scale(s: &TestSpline, k: u32) -> f64 {
        let h = s
            .knots
            .windows(2)
            .map(|w| w[1] - w[0])
            .filter(|&d| d > 0.0)
            .fold(f64::INFINITY, f64::min);
        let ratio = s.weights.as_ref().map_or(1.0, |w| {
            let max = w.iter().fold(0.0f64, |m, &v| m.max(v));
            let min = w.iter().fold(f64::INFINITY, |m, &v| m.min(v));
            max / min
        });
        s.scale() * (2.0 * s.degree as f64 / h * ratio).powi(k as i32)
    }

    fn point(s: &TestSpline, u: f64) -> Point {
        match build(s).point_at(u) {
            Ok(p) => p,
            Err(e) => panic!("point_at({u}) of {s:?}: {e}"),
        }
    }

    fn derivative(s: &TestSpline, u: f64, order: u32, side: Side) -> Point {
        match build(s).derivative_limit(u, order, side) {
            Ok(p) => p,
            Err(e) => panic!("derivative({u}, {order}, {side:?}) of {s:?}: {e}"),
        }
    }

    fn build(s: &TestSpline) -> BSpline {
        match BSpline::new(
            s.degree,
            s.knots.clone(),
            s.coords.clone(),
            s.weights.clone(),
        ) {
            Ok(c) => c,
            Err(e) => panic!("{s:?}: {e}"),
        }
    }

    /// The 9-point quadratic rational circle: the unit square's corners with weight √2/2, the
    /// midpoints of its sides (on the circle) with weight 1, double interior knots.
    fn nine_point_circle() -> BSpline {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let pts = [
            (1.0, 0.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
            (-1.0, -1.0),
            (0.0, -1.0),
            (1.0, -1.0),
            (1.0, 0.0),
        ];
        let coords = pts.iter().flat_map(|&(x, y)| [x, y]).collect();
        let weights = vec![1.0, h, 1.0, h, 1.0, h, 1.0, h, 1.0];
        let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0];
        BSpline::new(2, knots, coords, Some(weights)).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The 7-point circle: an equilateral triangle around the unit circle, its vertices (at
    /// distance 2, weight cos 60° = 1/2) and the points where its sides touch the circle.
    fn seven_point_circle() -> BSpline {
        let mut coords = Vec::new();
        for k in 0..7 {
            let angle = f64::from(k) * std::f64::consts::PI / 3.0;
            let r = if k % 2 == 0 { 1.0 } else { 2.0 };
            coords.extend([r * angle.cos(), r * angle.sin()]);
        }
        let weights = vec![1.0, 0.5, 1.0, 0.5, 1.0, 0.5, 1.0];
        let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.0];
        BSpline::new(2, knots, coords, Some(weights)).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn exact_circles() {
        for (name, circle) in [
            ("9-point", nine_point_circle()),
            ("7-point", seven_point_circle()),
        ] {
            let mut samples = vec![Point::ZERO; 1001];
            circle.sample_into(&mut samples);
            let (a, b) = circle.domain();
            for (j, p) in samples.iter().enumerate() {
                let r = p.x.hypot(p.y);
                assert!(
                    (r - 1.0).abs() <= CIRCLE_ABS,
                    "{name}: sample {j}: {p:?}, |p| = {r}"
                );
                // The tangent is perpendicular to the radius.
                let u = a + (b - a) * j as f64 / 1000.0;
                let d = circle
                    .derivative_at(u.min(b), 1)
                    .unwrap_or_else(|e| panic!("{e}"));
                let dot = p.x * d.x + p.y * d.y;
                assert!(
                    dot.abs() <= TANGENT_REL * d.x.hypot(d.y),
                    "{name}: u = {u}: C·C' = {dot}"
                );
            }
            assert_eq!(samples[0], Point::new(1.0, 0.0), "{name}");
            assert_close(samples[1000], Point::new(1.0, 0.0), CIRCLE_ABS, name);
        }
    }

    #[test]
    fn errors_in_order() {
        let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
        let v = |degree, knots: &[f64], coords: &[f64], w: Option<&[f64]>| {
            BSpline::new(
                degree,
                knots.to_vec(),
                coords.to_vec(),
                w.map(<[f64]>::to_vec),
            )
            .map(|_| ())
        };
        let curve = BSpline::new(2, knots.to_vec(), coords.to_vec(), None)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(v(2, &knots, &coords, None), Ok(()));
        assert_eq!(
            v(2, &knots, &coords[..5], None),
            Err(CurveError::OddCoordinateCount { len: 5 })
        );
        let huge = vec![0.0; 2 * (MAX_POINT_COUNT + 1)];
        assert_eq!(
            v(3, &[], &huge, None),
            Err(CurveError::TooManyPoints {
                count: MAX_POINT_COUNT + 1,
                max: MAX_POINT_COUNT
            })
        );
        let mut bad = coords;
        bad[3] = f64::NAN;
        let e = v(9, &[], &bad, None);
        assert!(matches!(
            e,
            Err(CurveError::NonFiniteCoordinate { index: 1, .. })
        ));
        assert_eq!(e.map_err(|e| e.kind()), Err(ErrorKind::Type));
        assert_eq!(
            v(3, &knots, &coords, None),
            Err(CurveError::InvalidDegree {
                degree: 3,
                point_count: 3
            })
        );
        assert_eq!(
            v(2, &knots[..5], &coords, None),
            Err(CurveError::KnotCount {
                len: 5,
                point_count: 3,
                degree: 2
            })
        );
        let cases: [(&[f64], &str); 6] = [
            (
                &[1.0, 1.0],
                "weights must have one entry per control point (3), got 2",
            ),
            (&[1.0, 0.0, 1.0], "weights[1] = 0 must be positive"),
            (&[1.0, 1.0, -2.0], "weights[2] = -2 must be positive"),
            (
                &[f64::NAN, 1.0, 1.0],
                "weights[0] = NaN is not a finite number",
            ),
            (
                &[1.0, f64::INFINITY, 1.0],
                "weights[1] = Infinity is not a finite number",
            ),
            (
                &[1.0, 1e-101, 1.0],
                "weights[1] = 1e-101 is outside the accepted range [1e-100, 1e+100]",
            ),
        ];
        for (w, message) in cases {
            let e = v(2, &knots, &coords, Some(w));
            assert_eq!(
                e.as_ref().map_err(|e| e.to_string()),
                Err(message.to_string())
            );
            assert_eq!(e.map_err(|e| e.kind()), Err(ErrorKind::Range), "{w:?}");
        }
        assert_eq!(
            curve.derivative_at(0.5, 3),
            Err(CurveError::DerivativeOrderAboveDegree {
                order: 3,
                degree: 2
            })
        );
        assert_eq!(
            curve.point_at(1.5),
            Err(CurveError::ParameterOutOfDomain {
                name: "u",
                value: 1.5,
                min: 0.0,
                max: 1.0
            })
        );
        assert_eq!(
            curve.sample_total(usize::MAX).map_err(|e| e.kind()),
            Err(ErrorKind::Range)
        );
    }

    /// A knot of multiplicity degree + 1 inside the domain breaks the curve into two: the
    /// point at the knot belongs to the span that starts there, the left limit to the other.
    #[test]
    fn multiplicity_degree_plus_one_breaks_the_curve() {
        let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0];
        let coords: Vec<f64> = (0..6)
            .flat_map(|i| [f64::from(i), f64::from(i % 2)])
            .collect();
        let c = BSpline::new(2, knots.to_vec(), coords, None).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(c.point_at(1.0), Ok(Point::new(3.0, 1.0)));
        assert_eq!(
            c.derivative_limit(1.0, 0, Side::Left),
            Ok(Point::new(2.0, 0.0))
        );
        assert_eq!(c.bezier_segments().len(), 2);
        assert!(matches!(
            c.insert_knot(1.0),
            Err(CurveError::InsertionMultiplicity {
                multiplicity: 3,
                ..
            })
        ));
    }

    /// Extreme but accepted inputs stay finite, or fail with `DerivativeOverflow`.
    #[test]
    fn extremes() {
        let m = crate::MAX_ABS_COORDINATE;
        let coords = [-m, m, m, -m, -m, -m, m, m];
        let knots = [-m, -m, -m, 0.0, m, m, m];
        let weights = [MIN_WEIGHT, MAX_WEIGHT, MIN_WEIGHT, MAX_WEIGHT];
        for w in [None, Some(weights.to_vec())] {
            let curve = BSpline::new(2, knots.to_vec(), coords.to_vec(), w.clone())
                .unwrap_or_else(|e| panic!("{e}"));
            for u in [-m, -1.0, 0.0, 0.5 * m, m] {
                let p = curve.point_at(u);
                assert!(
                    p.as_ref().is_ok_and(|p| p.is_finite() && p.max_abs() <= m),
                    "{w:?} {u}: {p:?}"
                );
                for order in 1..=2 {
                    let d = curve.derivative_at(u, order);
                    assert!(
                        d.as_ref().is_ok_and(|d| d.is_finite())
                            || d == Err(CurveError::DerivativeOverflow { order, u }),
                        "{w:?} {u} {order}: {d:?}"
                    );
                }
            }
        }
        // Tiny knot spans: the true derivative overflows.
        let knots = [0.0, 0.0, 1e-300, 1e-300];
        let coords = [-m, 0.0, m, 0.0];
        let steep = BSpline::new(1, knots.to_vec(), coords.to_vec(), None)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            steep.derivative_at(0.0, 1),
            Err(CurveError::DerivativeOverflow { order: 1, u: 0.0 })
        );
    }

    fn uniform_cubic_pair(pts: &[Point], closed: bool) -> (BSpline, UniformCubicBSpline) {
        let coords: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
        let general = if closed {
            BSpline::closed(3, &coords)
        } else {
            BSpline::uniform(3, coords)
        };
        let general = general.unwrap_or_else(|e| panic!("{pts:?}: {e}"));
        let cubic = UniformCubicBSpline::new(pts.to_vec(), closed)
            .unwrap_or_else(|e| panic!("{pts:?}: {e}"));
        (general, cubic)
    }

    proptest! {
        /// The uniform cubic case of the general curve is the crate's `UniformCubicBSpline`
        /// with the parameter shifted by 3 (open and closed), in points and all derivatives.
        #[test]
        fn uniform_cubic_equals_the_matrix_form(
            pts in crate::test_util::points(4, 12),
            closed: bool,
            frac in 0.0..=1.0f64,
        ) {
            let (general, cubic) = uniform_cubic_pair(&pts, closed);
            let (_, max) = cubic.domain();
            prop_assert_eq!(general.domain(), (3.0, max + 3.0));
            let u = (frac * max).min(max);
            let ctx = format!("points = {pts:?}, closed = {closed}, u = {u}");
            let tol = MATRIX_FORM_REL * crate::test_util::scale_of(&pts);
            let a = general.point_at(u + 3.0).unwrap_or_else(|e| panic!("{ctx}: {e}"));
            assert_close(a, cubic.point_at(u).unwrap_or_else(|e| panic!("{e}")), tol, &ctx);
            for order in 1..=3 {
                let a = general.derivative_at(u + 3.0, order).unwrap_or_else(|e| panic!("{e}"));
                let b = cubic.derivative_at(u, order).unwrap_or_else(|e| panic!("{e}"));
                assert_close(a, b, 8.0 * tol, &format!("{ctx}, order {order}"));
            }
            let mut samples = vec![Point::ZERO; cubic.segment_count() * 5 + 1];
            general.sample_into(&mut samples);
            let direct = cubic.sample(5, SampleMethod::Direct).unwrap_or_else(|e| panic!("{e}"));
            for (j, (a, b)) in samples.iter().zip(&direct).enumerate() {
                assert_close(*a, *b, tol, &format!("{ctx}, sample {j}"));
            }
        }

        /// The triangle has degree + 1 levels of degree + 1 − r points; level 0 is the span's
        /// control points, the last level C(u), and every point lies between its parents.
        #[test]
        fn de_boor_triangle_levels(s in spline(KnotKind::Any, false), rational: bool, frac in 0.0..=1.0f64) {
            let mut s = s;
            if rational {
                s.weights = Some((0..s.n()).map(|i| 0.5 + (i % 3) as f64).collect());
            }
            let c = build(&s);
            let u = s.param(frac);
            let levels = c.de_boor_triangle(u).unwrap_or_else(|e| panic!("{e}"));
            let span = c.find_span(u).unwrap_or_else(|e| panic!("{e}"));
            let p = s.degree;
            prop_assert_eq!(levels.len(), p + 1);
            let ctx = format!("{s:?}, u = {u}");
            for (r, level) in levels.iter().enumerate() {
                prop_assert_eq!(level.len(), p + 1 - r, "{}", ctx);
            }
            let points = c.control_points();
            prop_assert_eq!(&levels[0][..], &points[span - p..=span]);
            prop_assert_eq!(levels[p][0], c.point_at(u).unwrap_or_else(|e| panic!("{e}")));
            for r in 1..=p {
                for (j, &q) in levels[r].iter().enumerate() {
                    let (a, b) = (levels[r - 1][j], levels[r - 1][j + 1]);
                    // q = a + β (b − a) with β ∈ [0, 1]: on the segment.
                    let cross = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
                    let len = a.distance(b);
                    let tol = COLLINEAR_REL * s.scale() * s.scale();
                    let slack = COLLINEAR_REL * s.scale();
                    prop_assert!(cross.abs() <= tol, "{}: level {}, {}: off the line by {}", ctx, r, j, cross);
                    prop_assert!(a.distance(q) <= len + slack && b.distance(q) <= len + slack,
                        "{}: level {}, {}: outside the segment", ctx, r, j);
                }
            }
        }

        /// Convex hull property: C(u) lies in the hull of P_{s−p} … P_s (rational too).
        #[test]
        fn convex_hull_of_the_span(s in spline(KnotKind::Any, true), frac in 0.0..=1.0f64) {
            let u = s.param(frac);
            let c = build(&s);
            let span = c.find_span(u).unwrap_or_else(|e| panic!("{e}"));
            let pts = c.control_points();
            let hull = convex_hull(&pts[span - s.degree..=span]);
            let q = point(&s, u);
            prop_assert!(hull_contains(&hull, q, POINT_REL * s.scale()), "{:?}, u = {}: {:?} outside {:?}", s, u, q, hull);
        }

        /// Equal weights give the non-rational curve, in points and derivatives.
        #[test]
        fn equal_weights_are_the_non_rational_curve(s in spline(KnotKind::Any, false), w in 0.2..5.0f64, frac in 0.0..=1.0f64) {
            let u = s.param(frac);
            let rational = TestSpline { weights: Some(vec![w; s.n()]), ..s.clone() };
            let ctx = format!("{s:?}, w = {w}, u = {u}");
            assert_close(point(&rational, u), point(&s, u), POINT_REL * s.scale(), &ctx);
            for order in 1..=s.degree as u32 {
                let tol = DERIVATIVE_REL * derivative_scale(&s, order);
                let a = derivative(&rational, u, order, Side::Right);
                let b = derivative(&s, u, order, Side::Right);
                assert_close(a, b, tol, &format!("{ctx}, order {order}"));
            }
        }

        /// Derivatives against central differences of the next lower order, inside a span.
        #[test]
        fn derivatives_match_finite_differences(s in spline(KnotKind::Any, true), rational: bool, frac in 0.0..=1.0f64) {
            let s = if rational { s } else { TestSpline { weights: None, ..s } };
            let (a, b) = s.domain();
            let h = 1e-5 * (b - a);
            let u = s.param(frac);
            prop_assume!(s.knots.iter().all(|&t| (t - u).abs() > 2.0 * h));
            for order in 1..=s.degree as u32 {
                // Richardson's extrapolation of two central differences: truncation error O(h⁴),
                // so that steep rational curves (large higher derivatives) do not need a looser
                // tolerance (regression: a degree-5 rational span, seeds in the regression file).
                let central = |h: f64| (derivative(&s, u + h, order - 1, Side::Right) - derivative(&s, u - h, order - 1, Side::Right)) * (0.5 / h);
                let fd = central(h * 0.5) * (4.0 / 3.0) - central(h) * (1.0 / 3.0);
                let d = derivative(&s, u, order, Side::Right);
                assert_close(d, fd, FD_REL * derivative_scale(&s, order), &format!("{s:?}, u = {u}, order {order}"));
            }
        }

        /// C^{p−m} at a knot of multiplicity m: the one-sided limits of orders 0 … p − m agree.
        #[test]
        fn continuity_at_knots(s in spline(KnotKind::Any, true), rational: bool) {
            let s = if rational { s } else { TestSpline { weights: None, ..s } };
            let (a, b) = s.domain();
            for (value, m) in crate::distinct_knots(&s.knots) {
                if value <= a || value >= b || m > s.degree {
                    continue;
                }
                for order in 0..=(s.degree - m) as u32 {
                    let left = derivative(&s, value, order, Side::Left);
                    let right = derivative(&s, value, order, Side::Right);
                    let tol = DERIVATIVE_REL * derivative_scale(&s, order);
                    assert_close(left, right, tol, &format!("{s:?}, knot {value} (multiplicity {m}), order {order}"));
                }
            }
        }

        /// Clamped knots: the curve starts at P_0 and ends at P_{n−1}, tangent to the first and
        /// last legs, C′(t_p) = p/(t_{p+1} − t_p) (P_1 − P_0) (non-rational).
        #[test]
        fn clamped_curves_touch_their_end_points(s in spline(KnotKind::Clamped, false)) {
            let (a, b) = s.domain();
            let n = s.n();
            let p = s.degree;
            let pt = |i: usize| Point::new(s.coords[2 * i], s.coords[2 * i + 1]);
            let tol = POINT_REL * s.scale();
            assert_close(point(&s, a), pt(0), tol, &format!("{s:?}: start"));
            assert_close(point(&s, b), pt(n - 1), tol, &format!("{s:?}: end"));
            let d = derivative(&s, a, 1, Side::Right);
            let expected = (pt(1) - pt(0)) * (p as f64 / (s.knots[p + 1] - s.knots[p]));
            assert_close(d, expected, DERIVATIVE_REL * derivative_scale(&s, 1), &format!("{s:?}: C'(start)"));
        }

        /// Sampling equals point_at at the same parameters, bit for bit (regression: the test
        /// first computed u as a + (b − a) f, an ulp away from the sampler's (1 − f) a + f b,
        /// which a degree-7 rational curve turned into a 1e-11 difference at the clamped end).
        #[test]
        fn sampling_equals_point_at(s in spline(KnotKind::Any, true), count in 0usize..40) {
            let mut out = vec![Point::ZERO; count];
            build(&s).sample_into(&mut out);
            let (a, b) = s.domain();
            for (j, &q) in out.iter().enumerate() {
                let u = if j + 1 == count && count > 1 {
                    b
                } else if count > 1 {
                    let f = j as f64 / (count - 1) as f64;
                    ((1.0 - f) * a + f * b).clamp(a, b)
                } else {
                    a
                };
                prop_assert_eq!(q, point(&s, u), "{:?}, count {}, j = {}", s, count, j);
            }
            if count >= 2 {
                prop_assert_eq!(out[count - 1], point(&s, b));
            }
        }

        /// Affine maps commute with evaluation (rational too: weights are not mapped).
        #[test]
        fn affine_invariance(s in spline(KnotKind::Any, true), m in prop::array::uniform4(-3.0..3.0f64), shift in crate::test_util::point(), frac in 0.0..=1.0f64) {
            let map = |p: Point| Point::new(m[0] * p.x + m[1] * p.y + shift.x, m[2] * p.x + m[3] * p.y + shift.y);
            let mapped_coords = s.coords.chunks_exact(2).flat_map(|c| { let q = map(Point::new(c[0], c[1])); [q.x, q.y] }).collect();
            let mapped = TestSpline { coords: mapped_coords, ..s.clone() };
            let u = s.param(frac);
            let d = max_diff(map(point(&s, u)), point(&mapped, u));
            prop_assert!(d <= 20.0 * POINT_REL * s.scale().max(mapped.scale()), "{:?}, m = {:?}, u = {}: {}", s, m, u, d);
        }
    }

    fn coords(n: usize) -> Vec<f64> {
        (0..n)
            .flat_map(|i| [i as f64 * 3.0, ((i * 5) % 7) as f64])
            .collect()
    }

    #[test]
    fn the_default_knots_reproduce_the_uniform_cubic_curve() {
        for closed in [false, true] {
            let c = coords(8);
            let points = c.chunks_exact(2).map(|p| Point::new(p[0], p[1])).collect();
            let uniform = UniformCubicBSpline::new(points, closed).expect("valid");
            let general = uniform.to_bspline().expect("valid");
            assert_eq!(general.domain(), (0.0, uniform.segment_count() as f64));
            assert_eq!(general.segment_count(), uniform.segment_count());
            for j in 0..=40 {
                let u = j as f64 / 40.0 * uniform.segment_count() as f64;
                let (a, b) = (
                    uniform.point_at(u).expect("in domain"),
                    general.point_at(u).expect("in domain"),
                );
                assert!(
                    a.distance(b) < 1e-12,
                    "closed {closed}, u {u}: {a:?} vs {b:?}"
                );
            }
        }
    }

    #[test]
    fn span_sampling_matches_point_at_and_streams() {
        let knots = vec![0.0, 0.0, 0.0, 0.5, 2.0, 2.0, 3.0, 3.0, 3.0];
        let curve = BSpline::new(2, knots, coords(6), None).expect("valid");
        assert_eq!(curve.segment_count(), 3);
        let total = curve.sample_total(4).expect("valid");
        assert_eq!(total, 13);
        let mut whole = vec![0.0; 2 * total];
        assert_eq!(
            curve.sample_spans_into(4, 0, &mut whole).expect("valid"),
            total
        );
        let mut window = [0.0; 6];
        let mut streamed = Vec::new();
        let mut first = 0;
        while first < total {
            let n = curve
                .sample_spans_into(4, first, &mut window)
                .expect("valid");
            streamed.extend_from_slice(&window[..2 * n]);
            first += n;
        }
        assert_eq!(streamed, whole);
        // Point 6 is the third of segment 1 ([0.5, 2]): u = 0.5 · 0.5 + 0.5 · 2.
        let p = curve.point_at(0.5 * 0.5 + 0.5 * 2.0).expect("in domain");
        assert_eq!([whole[12], whole[13]], [p.x, p.y]);
        let end = curve.point_at(3.0).expect("in domain");
        assert_eq!([whole[24], whole[25]], [end.x, end.y]);
        assert!(curve.sample_total(0).is_err());
    }

    #[test]
    fn curvature_of_a_circle_is_one_over_its_radius() {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let coords = [1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let arc = BSpline::new(2, knots, coords.to_vec(), Some(vec![1.0, s, 1.0])).expect("valid");
        for u in [0.0, 0.3, 0.5, 1.0] {
            let kappa = arc.curvature_at(u).expect("in domain");
            assert!((kappa - 1.0).abs() < 1e-12, "u {u}: κ = {kappa}");
        }
    }

    #[test]
    fn the_trait_gives_what_the_type_gives() {
        let curve = BSpline::clamped(3, coords(6)).unwrap_or_else(|e| panic!("{e}"));
        let dynamic: &dyn Curve = &curve;
        assert_eq!(dynamic.degree(), 3);
        assert_eq!(dynamic.point_count(), 6);
        assert_eq!(dynamic.segment_count(), curve.segment_count());
        assert_eq!(dynamic.domain(), curve.domain());
        assert_eq!(dynamic.point_at(1.5), curve.point_at(1.5));
        assert_eq!(dynamic.derivative_at(1.5, 2), curve.derivative_at(1.5, 2));
        assert_eq!(dynamic.curvature_at(1.5), curve.curvature_at(1.5));
        let total = dynamic.sample_total(7).unwrap_or_else(|e| panic!("{e}"));
        let mut cursor = dynamic
            .sample_cursor(7, SampleMethod::ForwardDifferences)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(cursor.total(), total);
        let mut streamed = Vec::new();
        let mut window = [0.0; 10];
        loop {
            let n = dynamic.sample_next(&mut cursor, &mut window);
            if n == 0 {
                break;
            }
            streamed.extend_from_slice(&window[..2 * n]);
        }
        assert!(cursor.is_done());
        let mut whole = vec![0.0; 2 * total];
        assert_eq!(curve.sample_spans_into(7, 0, &mut whole), Ok(total));
        assert_eq!(streamed, whole);
    }
}
