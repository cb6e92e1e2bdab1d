//! The uniform cubic B-spline curve: validated control points and cached segment coefficients.

use crate::basis::blending_functions;
use crate::error::{Axis, CurveError};
use crate::hull::convex_hull_of_four;
use crate::point::Point;
use crate::segment::CubicSegment;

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

/// Relative tolerance for a stationary point in [`UniformCubicBSpline::curvature_at`]: the
/// speed `|Q'|` counts as zero when `|Q'| ≤ CURVATURE_SPEED_TOLERANCE_REL · max(|Q'|∞, |Q''|∞)`.
pub const CURVATURE_SPEED_TOLERANCE_REL: f64 = 1e-12;

/// The control points and blending weights that make up the curve point at one parameter:
/// `Q(u) = Σ_j weights[j] · P_{indices[j]}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentWeights {
    /// The segment `k` containing `u` (0-based; the notes' `Q_{k+3}`).
    pub segment: usize,
    /// The local parameter `t = u − k ∈ [0, 1]`.
    pub t: f64,
    /// The control-point indices `[k, k+1, k+2, k+3]` (mod `n` when closed).
    pub indices: [usize; 4],
    /// The blending weights `[B_{i−3}(t), B_{i−2}(t), B_{i−1}(t), B_i(t)]`.
    pub weights: [f64; 4],
}

/// The two one-sided values of `Q, Q′, Q″, Q‴` at a join (knot) of a curve: what
/// [`UniformCubicBSpline::join_derivatives`] returns.
///
/// `left[r]` and `right[r]` are the derivatives of order `r` (0: the point itself) of the
/// segment that ends at the join (at its `t = 1`) and of the segment that starts there (at its
/// `t = 0`). Orders 0, 1 and 2 agree (C² continuity), order 3 jumps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JoinDerivatives {
    /// The join index `j`, also its parameter `u = j` (the notes' knot `t_{j+3}`).
    pub join: usize,
    /// The segment that ends at the join: `j − 1` (`n − 1` for join 0 of a closed curve).
    pub left_segment: usize,
    /// The segment that starts at the join: `j`.
    pub right_segment: usize,
    /// `[Q, Q′, Q″, Q‴]` of the left segment at `t = 1`.
    pub left: [Point; 4],
    /// `[Q, Q′, Q″, Q‴]` of the right segment at `t = 0`.
    pub right: [Point; 4],
}

impl JoinDerivatives {
    /// The jump of the third derivative, `Q‴_right − Q‴_left`. In closed form (join `j`, indices
    /// mod `n` when closed) it is the fourth difference of the control points,
    /// `P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3}`.
    pub fn third_derivative_jump(&self) -> Point {
        self.right[3] - self.left[3]
    }
}

/// At most four segment indices, ascending and distinct: the segments one control point
/// affects (see [`UniformCubicBSpline::affected_segments`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SegmentSet {
    items: [usize; 4],
    len: usize,
}

impl SegmentSet {
    /// The segment indices.
    pub fn as_slice(&self) -> &[usize] {
        &self.items[..self.len]
    }
}

/// A uniform cubic B-spline curve in the plane, open or closed.
///
/// With `n` control points, an open curve has `n − 3` segments (the notes' `Q_3 … Q_{n−1}`,
/// here `0 … n − 4`) and a closed one has `n` (indices taken mod `n`; this is the notes'
/// "make the last three control points coincide with the first three"). The curve parameter
/// is `u ∈ [0, segment_count]`; segment `k` covers `u ∈ [k, k + 1]` with the local parameter
/// `t = u − k`. The polynomial coefficients of every segment are cached and kept up to date by
/// [`set_point`](Self::set_point).
#[derive(Clone, Debug, PartialEq)]
pub struct UniformCubicBSpline {
    points: Vec<Point>,
    closed: bool,
    segments: Vec<CubicSegment>,
}

/// The fewest control points a curve needs: 4 open (one segment), 3 closed.
pub const fn minimum_points(closed: bool) -> usize {
    if closed {
        3
    } else {
        4
    }
}

/// `TooFewPoints` unless `count ≥ minimum_points(closed)`; `TooManyPoints` beyond
/// [`MAX_POINT_COUNT`].
pub(crate) fn validate_count(count: usize, closed: bool) -> Result<(), CurveError> {
    let minimum = minimum_points(closed);
    if count < minimum {
        return Err(CurveError::TooFewPoints { count, minimum });
    }
    if count > MAX_POINT_COUNT {
        return Err(CurveError::TooManyPoints {
            count,
            max: MAX_POINT_COUNT,
        });
    }
    Ok(())
}

/// `NonFiniteCoordinate` / `CoordinateTooLarge` for the first bad coordinate of point `index`.
pub(crate) fn validate_point(index: usize, p: Point) -> Result<(), CurveError> {
    for (axis, value) in [(Axis::X, p.x), (Axis::Y, p.y)] {
        if !value.is_finite() {
            return Err(CurveError::NonFiniteCoordinate { index, axis });
        }
        if value.abs() > MAX_ABS_COORDINATE {
            return Err(CurveError::CoordinateTooLarge { index, axis, value });
        }
    }
    Ok(())
}

/// The checks of [`UniformCubicBSpline::set_point`] for moving control point `i` of a curve of
/// `n` points to `p`, for callers that keep the points themselves.
///
/// # Errors
/// [`CurveError::IndexOutOfRange`] (`name: "i"`) if `i ≥ n`, then
/// [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] (with `index: i`).
pub fn check_point(i: usize, n: usize, p: Point) -> Result<(), CurveError> {
    if i >= n {
        return Err(CurveError::IndexOutOfRange {
            name: "i",
            index: i,
            len: n,
        });
    }
    validate_point(i, p)
}

/// [`validate_point`] for every point, in order.
pub(crate) fn validate_coordinates(points: &[Point]) -> Result<(), CurveError> {
    points
        .iter()
        .enumerate()
        .try_for_each(|(index, &p)| validate_point(index, p))
}

impl UniformCubicBSpline {
    /// Builds the curve and caches the coefficients of all its segments.
    ///
    /// # Errors
    /// - [`CurveError::TooFewPoints`] for fewer than 4 points (open) or 3 points (closed);
    /// - [`CurveError::NonFiniteCoordinate`] for a NaN or infinite coordinate, and
    ///   [`CurveError::CoordinateTooLarge`] for `|coordinate| > MAX_ABS_COORDINATE`; the first
    ///   offending coordinate (by point index, then x before y) is reported.
    ///
    /// ```
    /// use bspline_core::{CurveError, Point, UniformCubicBSpline};
    /// let pts = vec![Point::new(0.0, 0.0), Point::new(1.0, 2.0), Point::new(3.0, 2.0), Point::new(4.0, 0.0)];
    /// let curve = UniformCubicBSpline::new(pts.clone(), false)?;
    /// assert_eq!(curve.segment_count(), 1);
    /// assert_eq!(UniformCubicBSpline::new(pts.clone(), true)?.segment_count(), 4);
    /// let err = UniformCubicBSpline::new(pts[..3].to_vec(), false).unwrap_err();
    /// assert_eq!(err.to_string(), "an open curve needs at least 4 control points, got 3");
    /// # Ok::<(), CurveError>(())
    /// ```
    pub fn new(points: Vec<Point>, closed: bool) -> Result<Self, CurveError> {
        validate_count(points.len(), closed)?;
        validate_coordinates(&points)?;
        let mut curve = UniformCubicBSpline {
            points,
            closed,
            segments: Vec::new(),
        };
        curve.segments = (0..curve.segment_count())
            .map(|k| CubicSegment::from_control_points(curve.control_points(k)))
            .collect();
        Ok(curve)
    }

    /// Builds the curve from flat coordinates `[x0, y0, x1, y1, …]`.
    ///
    /// # Errors
    /// [`CurveError::OddCoordinateCount`] for an odd length, then as [`new`](Self::new)
    /// (indices in errors are point indices, `coordinate index / 2`).
    pub fn from_flat(coords: &[f64], closed: bool) -> Result<Self, CurveError> {
        if coords.len() % 2 != 0 {
            return Err(CurveError::OddCoordinateCount { len: coords.len() });
        }
        let points = coords
            .chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect();
        Self::new(points, closed)
    }

    /// Replaces the whole curve by the one [`from_flat`](Self::from_flat) would build, reusing
    /// the allocations (a long-lived curve that is reloaded with other points grows its memory to
    /// the largest curve and no further).
    ///
    /// # Errors
    /// As [`from_flat`](Self::from_flat); on error the curve is unchanged.
    pub fn reload(&mut self, coords: &[f64], closed: bool) -> Result<(), CurveError> {
        if coords.len() % 2 != 0 {
            return Err(CurveError::OddCoordinateCount { len: coords.len() });
        }
        validate_count(coords.len() / 2, closed)?;
        for (index, c) in coords.chunks_exact(2).enumerate() {
            validate_point(index, Point::new(c[0], c[1]))?;
        }
        self.points.clear();
        self.points
            .extend(coords.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
        self.closed = closed;
        self.segments.clear();
        for k in 0..self.segment_count() {
            let segment = CubicSegment::from_control_points(self.control_points(k));
            self.segments.push(segment);
        }
        Ok(())
    }

    /// The control points `P_0 … P_{n−1}`.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The number of control points `n`.
    pub fn point_count(&self) -> usize {
        self.points.len()
    }

    /// The number of segments: `n − 3` open, `n` closed.
    pub fn segment_count(&self) -> usize {
        if self.closed {
            self.points.len()
        } else {
            self.points.len() - 3
        }
    }

    /// Whether the curve is closed.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The parameter domain `(0, segment_count)`.
    pub fn domain(&self) -> (f64, f64) {
        (0.0, self.segment_count() as f64)
    }

    fn check_segment_index(&self, k: usize) -> Result<(), CurveError> {
        if k >= self.segment_count() {
            return Err(CurveError::IndexOutOfRange {
                name: "k",
                index: k,
                len: self.segment_count(),
            });
        }
        Ok(())
    }

    fn check_point_index(&self, i: usize) -> Result<(), CurveError> {
        if i >= self.points.len() {
            return Err(CurveError::IndexOutOfRange {
                name: "i",
                index: i,
                len: self.points.len(),
            });
        }
        Ok(())
    }

    /// Indices of segment `k`, which must be valid.
    fn indices(&self, k: usize) -> [usize; 4] {
        let n = self.points.len();
        [k, k + 1, k + 2, k + 3].map(|i| i % n)
    }

    /// Control points of segment `k`, which must be valid.
    pub(crate) fn control_points(&self, k: usize) -> [Point; 4] {
        match self.points.get(k..k + 4) {
            // No wrap (every open segment, most closed ones): no division for the modulo.
            Some(&[a, b, c, d]) => [a, b, c, d],
            _ => self.indices(k).map(|i| self.points[i]),
        }
    }

    /// The control-point indices `[k, k+1, k+2, k+3]` of segment `k` (0-based), taken mod `n`
    /// when closed. Segment 0 is the notes' `Q_3`, made of `P_0 … P_3`.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "k"`) if `k ≥ segment_count()`.
    pub fn segment_point_indices(&self, k: usize) -> Result<[usize; 4], CurveError> {
        self.check_segment_index(k)?;
        Ok(self.indices(k))
    }

    /// The cached coefficients of segment `k`.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "k"`) if `k ≥ segment_count()`.
    pub fn segment(&self, k: usize) -> Result<&CubicSegment, CurveError> {
        self.check_segment_index(k)?;
        Ok(&self.segments[k])
    }

    /// The cached coefficients of all segments, in order.
    pub fn segments(&self) -> &[CubicSegment] {
        &self.segments
    }

    /// The segment and local parameter of `u`: `k = min(⌊u⌋, segment_count − 1)`, `t = u − k`.
    /// An integer `u` (a knot) belongs to the segment that starts there, except `u =
    /// segment_count`, which is the end (`t = 1`) of the last segment.
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] (`name: "u"`) if `u` is NaN, infinite or outside
    /// `[0, segment_count]`.
    pub fn locate(&self, u: f64) -> Result<(usize, f64), CurveError> {
        let segments = self.segment_count();
        let max = segments as f64;
        if !(0.0..=max).contains(&u) {
            return Err(CurveError::ParameterOutOfDomain {
                name: "u",
                value: u,
                min: 0.0,
                max,
            });
        }
        // u is finite and in [0, segments], so the cast is exact for its integer part.
        let k = (u.floor() as usize).min(segments - 1);
        Ok((k, u - k as f64))
    }

    /// The curve point `Q(u) = Q_k(t)`, `(k, t) = locate(u)`, by Horner's rule.
    ///
    /// # Errors
    /// As [`locate`](Self::locate): `u` must be finite and in `[0, segment_count]`.
    ///
    /// ```
    /// use bspline_core::{Point, UniformCubicBSpline};
    /// let pts = vec![Point::new(0.0, 0.0), Point::new(6.0, 0.0), Point::new(6.0, 6.0), Point::new(0.0, 6.0)];
    /// let curve = UniformCubicBSpline::new(pts, false)?;
    /// // Q(0) = (P0 + 4 P1 + P2) / 6
    /// assert_eq!(curve.point_at(0.0)?, Point::new(5.0, 1.0));
    /// assert_eq!(curve.point_at(1.0)?, Point::new(5.0, 5.0));
    /// assert!(curve.point_at(1.5).is_err());
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn point_at(&self, u: f64) -> Result<Point, CurveError> {
        let (k, t) = self.locate(u)?;
        Ok(self.segments[k].eval(t))
    }

    /// The derivative `d^order Q / du^order` at `u` (equal to `d/dt` of the segment, the knots
    /// being unit-spaced): `Q' = 3a t² + 2b t + c`, `Q'' = 6a t + 2b`, `Q''' = 6a`.
    ///
    /// At a knot the segment that starts there is used (see [`locate`](Self::locate)); orders
    /// 1 and 2 are continuous there, the third derivative jumps.
    ///
    /// # Errors
    /// [`CurveError::InvalidDerivativeOrder`] unless `order ∈ {1, 2, 3}`, then as
    /// [`locate`](Self::locate).
    pub fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError> {
        if !(1..=3).contains(&order) {
            return Err(CurveError::InvalidDerivativeOrder { order });
        }
        let (k, t) = self.locate(u)?;
        Ok(self.segments[k].derivative(t, order))
    }

    /// `Q, Q′, Q″, Q‴` on both sides of join `j`, the knot at `u = j` where segment `j − 1`
    /// ends and segment `j` begins (the notes' knot `t_{j+3}`, where `Q_{j+2}` meets
    /// `Q_{j+3}`). For a closed curve join 0 is where the last segment `n − 1` meets segment 0.
    ///
    /// This makes the continuity conditions checkable with numbers. With the two segments'
    /// control points `P_{j−1} … P_{j+2}` (left) and `P_j … P_{j+3}` (right), indices mod `n`
    /// when closed, both sides give
    ///
    /// ```text
    /// Q  = (P_j + 4P_{j+1} + P_{j+2}) / 6
    /// Q′ = (P_{j+2} − P_j) / 2
    /// Q″ = P_j − 2P_{j+1} + P_{j+2}
    /// ```
    ///
    /// (equal up to rounding), while `Q‴ = 6a = −P_k + 3P_{k+1} − 3P_{k+2} + P_{k+3}` of segment
    /// `k` differs: the right value minus the left one is
    /// `P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3}` (see
    /// [`JoinDerivatives::third_derivative_jump`]), zero only where the five points are
    /// samples of a cubic.
    ///
    /// # Errors
    /// [`CurveError::JoinOutOfRange`] unless `1 ≤ j < segment_count()` (open; an open curve with
    /// one segment has no join) or `j < segment_count()` (closed).
    ///
    /// ```
    /// use bspline_core::{Point, UniformCubicBSpline};
    /// let pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0), (6.0, 1.0)];
    /// let curve = UniformCubicBSpline::new(pts.map(|(x, y)| Point::new(x, y)).to_vec(), false)?;
    /// let d = curve.join_derivatives(1)?; // the knot t₄ between Q₃ and Q₄
    /// assert_eq!((d.left_segment, d.right_segment), (0, 1));
    /// for r in 0..3 {
    ///     assert!((d.left[r] - d.right[r]).max_abs() < 1e-12);
    /// }
    /// // P0 − 4P1 + 6P2 − 4P3 + P4 = (0 − 4 + 18 − 16 + 6, 0 − 8 + 12 − 0 + 1)
    /// assert_eq!(d.third_derivative_jump(), Point::new(4.0, 5.0));
    /// assert!(curve.join_derivatives(0).is_err()); // u = 0 is an end, not a join
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn join_derivatives(&self, j: usize) -> Result<JoinDerivatives, CurveError> {
        let segments = self.segment_count();
        let first = if self.closed { 0 } else { 1 };
        if j < first || j >= segments {
            return Err(CurveError::JoinOutOfRange {
                index: j,
                segments,
                closed: self.closed,
            });
        }
        let left_segment = (j + segments - 1) % segments;
        let at = |k: usize, t: f64| [0, 1, 2, 3].map(|r| self.segments[k].derivative(t, r));
        Ok(JoinDerivatives {
            join: j,
            left_segment,
            right_segment: j,
            left: at(left_segment, 1.0),
            right: at(j, 0.0),
        })
    }

    /// The signed curvature `κ = (x'y'' − y'x'') / |Q'|³` at `u` (positive where the curve turns
    /// counter-clockwise in a y-up frame).
    ///
    /// Returns `0.0` where the speed is (near) zero, i.e.
    /// `|Q'| ≤ CURVATURE_SPEED_TOLERANCE_REL · max(|Q'|∞, |Q''|∞)` (the curvature is undefined
    /// there), and also where the exact value is too large to be a finite `f64`: never NaN or
    /// infinite. Computed on derivatives divided by `max(|Q'|∞, |Q''|∞)`, so no product
    /// overflows.
    ///
    /// # Errors
    /// As [`locate`](Self::locate).
    pub fn curvature_at(&self, u: f64) -> Result<f64, CurveError> {
        let (k, t) = self.locate(u)?;
        let segment = &self.segments[k];
        Ok(crate::point::curvature_of(
            segment.derivative(t, 1),
            segment.derivative(t, 2),
        ))
    }

    /// The piecewise Bézier form: `3 · segment_count + 1` control points
    /// `b0, b1, b2, b3 = b0', b1', b2', b3' = b0'', …`, each segment converted by
    /// [`CubicBez::from_bspline`](crate::CubicBez::from_bspline) and neighbours sharing their join point. For a closed curve
    /// the last point is exactly equal to the first.
    pub fn to_bezier(&self) -> Vec<Point> {
        let mut flat = vec![0.0; 2 * (3 * self.segment_count() + 1)];
        self.to_bezier_into(0, &mut flat);
        flat.chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect()
    }

    /// The segments whose four control points include `P_i`, ascending and without
    /// duplicates: `max(0, i − 3) … min(i, segment_count − 1)` when open, `i − 3 … i` (mod `n`)
    /// when closed. At most 4 entries (fewer near the ends of an open curve, and 3 for a closed
    /// curve with 3 points).
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "i"`) if `i ≥ point_count()`.
    pub fn segments_affected_by(&self, i: usize) -> Result<Vec<usize>, CurveError> {
        Ok(self.affected_segments(i)?.as_slice().to_vec())
    }

    /// [`segments_affected_by`](Self::segments_affected_by) without allocating.
    ///
    /// # Errors
    /// As [`segments_affected_by`](Self::segments_affected_by).
    pub fn affected_segments(&self, i: usize) -> Result<SegmentSet, CurveError> {
        self.check_point_index(i)?;
        let n = self.points.len();
        let mut set = SegmentSet {
            items: [0; 4],
            len: 0,
        };
        if self.closed {
            let mut ks = [0, 1, 2, 3].map(|j| (i + 4 * n - j) % n);
            crate::small_sort::sort_small_by(&mut ks, |a, b| a.cmp(b));
            for k in ks {
                if set.len == 0 || set.items[set.len - 1] != k {
                    set.items[set.len] = k;
                    set.len += 1;
                }
            }
        } else {
            for k in i.saturating_sub(3)..=i.min(self.segment_count() - 1) {
                set.items[set.len] = k;
                set.len += 1;
            }
        }
        Ok(set)
    }

    /// Moves `P_i` to `p` and recomputes the coefficients of the affected segments only (see
    /// [`segments_affected_by`](Self::segments_affected_by)).
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "i"`), [`CurveError::NonFiniteCoordinate`] or
    /// [`CurveError::CoordinateTooLarge`] (with `index: i`); on error nothing changes.
    pub fn set_point(&mut self, i: usize, p: Point) -> Result<(), CurveError> {
        self.check_point_index(i)?;
        validate_point(i, p)?;
        let affected = self.affected_segments(i)?;
        self.points[i] = p;
        for &k in affected.as_slice() {
            self.segments[k] = CubicSegment::from_control_points(self.control_points(k));
        }
        Ok(())
    }

    /// The convex hull (see [`convex_hull`](crate::convex_hull)) of the four control points of
    /// segment `k`; the segment lies inside it.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "k"`) if `k ≥ segment_count()`.
    pub fn segment_hull(&self, k: usize) -> Result<Vec<Point>, CurveError> {
        self.check_segment_index(k)?;
        Ok(convex_hull_of_four(&self.control_points(k)))
    }

    /// The weight `N_i(u)` of `P_i` in `Q(u)`: the sum of the blending weights of the slots of
    /// the segment at `u` that hold `P_i` (a closed 3-point curve uses one point twice in every
    /// segment), 0 if the segment does not use `P_i`. `Σ_i N_i(u) = 1` and `N_i(u) ≥ 0`.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "i"`), then as [`locate`](Self::locate).
    pub fn basis_weight(&self, i: usize, u: f64) -> Result<f64, CurveError> {
        self.check_point_index(i)?;
        let w = self.weights_at(u)?;
        Ok(w.indices
            .iter()
            .zip(w.weights)
            .filter(|(&index, _)| index == i)
            .map(|(_, weight)| weight)
            .sum())
    }

    /// The segment, local parameter, control-point indices and blending weights at `u`, so that
    /// `Q(u) = Σ_j weights[j] · P_{indices[j]}`.
    ///
    /// # Errors
    /// As [`locate`](Self::locate).
    pub fn weights_at(&self, u: f64) -> Result<SegmentWeights, CurveError> {
        let (k, t) = self.locate(u)?;
        Ok(SegmentWeights {
            segment: k,
            t,
            indices: self.indices(k),
            weights: blending_functions(t),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::{SampleMethod, MAX_SAMPLE_POINTS};

    #[test]
    fn basis_functions_sum_to_one_and_span_at_most_four_segments() {
        for closed in [false, true] {
            let points: Vec<Point> = (0..7)
                .map(|i| Point::new(i as f64, (i * i % 5) as f64))
                .collect();
            let curve = UniformCubicBSpline::new(points, closed).expect("valid curve");
            let per = 8;
            let bases: Vec<Vec<f64>> = (0..curve.point_count())
                .map(|i| curve.basis_function(i, per).expect("valid index and count"))
                .collect();
            let total = curve.segment_count() * per + 1;
            for j in 0..total {
                let sum: f64 = bases.iter().map(|b| b[j]).sum();
                assert!(
                    (sum - 1.0).abs() < 1e-12,
                    "closed {closed}, j {j}: sum {sum}"
                );
            }
            for (i, b) in bases.iter().enumerate() {
                let nonzero = b.iter().filter(|&&w| w > 0.0).count();
                assert!(nonzero <= 4 * per + 1, "closed {closed}: N_{i} is too wide");
                assert!(b.iter().all(|&w| w >= 0.0));
            }
        }
        let curve = UniformCubicBSpline::new(vec![Point::ZERO; 4], false).expect("valid curve");
        assert!(matches!(
            curve.basis_function(4, 8),
            Err(CurveError::IndexOutOfRange { .. })
        ));
    }

    #[test]
    fn curvature_comb_teeth_follow_the_normal_and_stay_finite() {
        // A circle-like closed curve: every tooth points the same way round (inwards, for a
        // counter-clockwise square of points in a y-up frame, κ > 0 and the normal points left).
        let square = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        let curve = UniformCubicBSpline::new(square, true).expect("valid curve");
        let comb = curve.curvature_comb(8, 0.1).expect("valid sample count");
        assert_eq!(comb.len(), 4 * 8 + 1);
        for (j, (base, tip)) in comb.iter().enumerate() {
            let u = (j as f64 / 8.0).min(4.0);
            let kappa = curve.curvature_at(u).expect("in domain");
            assert!(kappa > 0.0, "u = {u}: kappa = {kappa}");
            let centre = Point::new(0.5, 0.5);
            assert!(
                tip.distance(centre) < base.distance(centre),
                "u = {u}: the tooth {base:?} -> {tip:?} should point inwards"
            );
            assert!((tip.distance(*base) - 0.1 * kappa).abs() < 1e-12);
        }
        // An enormous scale gives no tooth rather than an infinite one.
        let huge = curve.curvature_comb(4, 1e308).expect("valid sample count");
        assert!(huge.iter().all(|(b, t)| b.is_finite() && t.is_finite()));
        assert!(matches!(
            curve.curvature_comb(0, 1.0),
            Err(CurveError::InvalidSampleCount { .. })
        ));
    }
    use crate::test_util::{assert_close, max_diff, point, points, scale_of, EVAL_REL};
    use crate::{de_boor, hull_contains};
    use proptest::prelude::*;

    fn curve(points: Vec<Point>, closed: bool) -> UniformCubicBSpline {
        match UniformCubicBSpline::new(points.clone(), closed) {
            Ok(c) => c,
            Err(e) => panic!("new({points:?}, {closed}) failed: {e}"),
        }
    }

    fn ok<T: std::fmt::Debug>(r: Result<T, CurveError>, context: &str) -> T {
        match r {
            Ok(v) => v,
            Err(e) => panic!("{context}: unexpected error {e}"),
        }
    }

    /// Random control polygons: (points, closed), at least 4 points open, 3 closed.
    fn polygon() -> impl Strategy<Value = (Vec<Point>, bool)> {
        any::<bool>().prop_flat_map(|closed| (points(if closed { 3 } else { 4 }, 10), Just(closed)))
    }

    fn sample_us(c: &UniformCubicBSpline, per_segment: usize) -> Vec<f64> {
        let n = c.segment_count() * per_segment;
        (0..=n).map(|j| j as f64 / per_segment as f64).collect()
    }

    fn square() -> Vec<Point> {
        vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ]
    }

    #[test]
    fn construction_errors() {
        let p = square();
        assert_eq!(
            UniformCubicBSpline::new(p[..3].to_vec(), false),
            Err(CurveError::TooFewPoints {
                count: 3,
                minimum: 4
            })
        );
        assert_eq!(
            UniformCubicBSpline::new(p[..2].to_vec(), true),
            Err(CurveError::TooFewPoints {
                count: 2,
                minimum: 3
            })
        );
        assert!(UniformCubicBSpline::new(p[..3].to_vec(), true).is_ok());
        let mut bad = p.clone();
        bad[3].y = f64::NAN;
        bad[2].x = 1e305;
        let err = UniformCubicBSpline::new(bad.clone(), false);
        assert_eq!(
            err,
            Err(CurveError::CoordinateTooLarge {
                index: 2,
                axis: Axis::X,
                value: 1e305
            })
        );
        bad[2].x = 0.0;
        let err = UniformCubicBSpline::new(bad.clone(), false);
        assert_eq!(
            err,
            Err(CurveError::NonFiniteCoordinate {
                index: 3,
                axis: Axis::Y
            })
        );
        assert_eq!(
            UniformCubicBSpline::from_flat(&[0.0; 7], false),
            Err(CurveError::OddCoordinateCount { len: 7 })
        );
        assert_eq!(
            UniformCubicBSpline::from_flat(&[0.0; 6], false),
            Err(CurveError::TooFewPoints {
                count: 3,
                minimum: 4
            })
        );
        let flat = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, f64::NEG_INFINITY];
        assert_eq!(
            UniformCubicBSpline::from_flat(&flat, true),
            Err(CurveError::NonFiniteCoordinate {
                index: 3,
                axis: Axis::Y
            })
        );
        let flat = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        assert_eq!(
            UniformCubicBSpline::from_flat(&flat, true),
            UniformCubicBSpline::new(p, true)
        );
        // The boundary value itself is accepted.
        let edge = vec![Point::new(MAX_ABS_COORDINATE, -MAX_ABS_COORDINATE); 4];
        assert!(UniformCubicBSpline::new(edge, false).is_ok());
    }

    #[test]
    fn counts_indices_and_domain() {
        let open = curve(
            (0..6).map(|i| Point::new(f64::from(i), 0.0)).collect(),
            false,
        );
        assert_eq!(open.point_count(), 6);
        assert_eq!(open.segment_count(), 3);
        assert_eq!(open.domain(), (0.0, 3.0));
        assert!(!open.is_closed());
        assert_eq!(open.segments().len(), 3);
        assert_eq!(open.segment_point_indices(2), Ok([2, 3, 4, 5]));
        assert_eq!(
            open.segment_point_indices(3),
            Err(CurveError::IndexOutOfRange {
                name: "k",
                index: 3,
                len: 3
            })
        );
        assert!(open.segment(3).is_err());
        assert!(open.segment_hull(3).is_err());
        let closed = curve(open.points().to_vec(), true);
        assert_eq!(closed.segment_count(), 6);
        assert_eq!(closed.domain(), (0.0, 6.0));
        assert_eq!(closed.segment_point_indices(4), Ok([4, 5, 0, 1]));
        assert_eq!(closed.segment_point_indices(5), Ok([5, 0, 1, 2]));
    }

    #[test]
    fn locate_and_domain_errors() {
        let c = curve(square(), true);
        assert_eq!(c.locate(0.0), Ok((0, 0.0)));
        assert_eq!(c.locate(2.0), Ok((2, 0.0)));
        assert_eq!(c.locate(2.25), Ok((2, 0.25)));
        assert_eq!(c.locate(4.0), Ok((3, 1.0)));
        for u in [
            -1e-300,
            4.000001,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert!(
                matches!(c.locate(u), Err(CurveError::ParameterOutOfDomain { name: "u", min, max, .. }) if min == 0.0 && max == 4.0),
                "u = {u}"
            );
            assert!(c.point_at(u).is_err(), "u = {u}");
            assert!(c.derivative_at(u, 1).is_err(), "u = {u}");
            assert!(c.curvature_at(u).is_err(), "u = {u}");
            assert!(c.weights_at(u).is_err(), "u = {u}");
            assert!(c.basis_weight(0, u).is_err(), "u = {u}");
        }
        assert_eq!(
            c.point_at(7.5).map_err(|e| e.to_string()),
            Err("u = 7.5 is outside the domain [0, 4]".to_string())
        );
        for order in [0, 4, 100] {
            assert_eq!(
                c.derivative_at(0.5, order),
                Err(CurveError::InvalidDerivativeOrder { order })
            );
        }
        assert!(matches!(
            c.basis_weight(4, 0.5),
            Err(CurveError::IndexOutOfRange {
                name: "i",
                index: 4,
                len: 4
            })
        ));
        assert!(c.segments_affected_by(4).is_err());
    }

    #[test]
    fn sample_counts_and_errors() {
        let c = curve(square(), false);
        for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
            let s = ok(c.sample(5, method), "sample");
            assert_eq!(s.len(), 6);
            assert_eq!(s[0], ok(c.point_at(0.0), "start"));
            assert_eq!(s[5], ok(c.segment(0), "segment").eval(1.0));
            assert_eq!(
                c.sample(0, method),
                Err(CurveError::InvalidSampleCount {
                    value: 0,
                    max: MAX_SAMPLE_POINTS
                })
            );
            assert!(c.sample(MAX_SAMPLE_POINTS, method).is_err());
            assert!(c.sample(usize::MAX, method).is_err());
        }
        let closed = curve(square(), true);
        // 3 segments · 1 333 333 + 1 = MAX_SAMPLE_POINTS exactly.
        let triangle = curve(square()[..3].to_vec(), true);
        let per = (MAX_SAMPLE_POINTS - 1) / 3;
        let s = triangle.sample(per, SampleMethod::ForwardDifferences);
        assert!(
            matches!(&s, Ok(s) if s.len() == MAX_SAMPLE_POINTS),
            "per = {per}"
        );
        assert!(triangle.sample(per + 1, SampleMethod::Direct).is_err());
        for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
            let s = ok(closed.sample(7, method), "closed sample");
            assert_eq!(s.len(), 29);
            assert_eq!(s[0], s[28], "closed: last == first exactly");
        }
    }

    #[test]
    fn to_bezier_shape() {
        let c = curve(square(), true);
        let b = c.to_bezier();
        assert_eq!(b.len(), 13);
        assert_eq!(b[0], b[12]);
        let open = curve(square(), false);
        let b = open.to_bezier();
        assert_eq!(b.len(), 4);
        // Q(0) = (P0 + 4P1 + P2)/6
        assert_close(b[0], Point::new(5.0 / 6.0, 1.0 / 6.0), 1e-15, "b0");
    }

    /// The notes' closed-curve recipe: repeating the first three points at the end of an open
    /// curve gives the same curve as indices mod n.
    #[test]
    fn closed_equals_open_with_first_three_repeated() {
        let pts = vec![
            Point::new(0.0, 0.0),
            Point::new(3.0, -1.0),
            Point::new(4.0, 2.0),
            Point::new(1.0, 4.0),
            Point::new(-2.0, 1.5),
        ];
        let closed = curve(pts.clone(), true);
        let mut extended = pts.clone();
        extended.extend_from_slice(&pts[..3]);
        let open = curve(extended, false);
        assert_eq!(closed.segment_count(), open.segment_count());
        assert_eq!(closed.segments(), open.segments());
    }

    #[test]
    fn curvature_sign_scaling_and_stationary_points() {
        // A CCW closed curve turns left everywhere.
        let ccw: Vec<Point> = (0..8)
            .map(|j| {
                let a = f64::from(j) * std::f64::consts::PI / 4.0;
                Point::new(a.cos(), a.sin())
            })
            .collect();
        let c = curve(ccw.clone(), true);
        let cw = curve(ccw.iter().rev().copied().collect(), true);
        let doubled = curve(ccw.iter().map(|&p| p * 2.0).collect(), true);
        for u in sample_us(&c, 10) {
            let k = ok(c.curvature_at(u), "ccw");
            assert!(k > 0.0, "u = {u}: {k}");
            assert!(ok(cw.curvature_at(u), "cw") < 0.0, "u = {u}");
            // Scaling by 2 is exact, so the curvature halves exactly.
            assert_eq!(ok(doubled.curvature_at(u), "doubled"), k / 2.0, "u = {u}");
            // Against the formula written with derivative_at.
            let d1 = ok(c.derivative_at(u, 1), "d1");
            let d2 = ok(c.derivative_at(u, 2), "d2");
            let expected = (d1.x * d2.y - d1.y * d2.x) / d1.x.hypot(d1.y).powi(3);
            assert!(
                (k - expected).abs() <= 1e-12 * expected.abs(),
                "u = {u}: {k} vs {expected}"
            );
        }
        // A straight line has zero curvature, a point has no tangent.
        let line = curve(
            (0..5)
                .map(|i| Point::new(f64::from(i), 2.0 * f64::from(i)))
                .collect(),
            false,
        );
        let dot = curve(vec![Point::new(3.0, 4.0); 5], false);
        for u in sample_us(&line, 4) {
            assert_eq!(ok(line.curvature_at(u), "line"), 0.0, "u = {u}");
            assert_eq!(ok(dot.curvature_at(u), "dot"), 0.0, "u = {u}");
        }
        // P0 = P2 makes Q'(0) = (P2 − P0)/2 = 0: a cusp.
        let cusp = curve(
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 1.0),
                Point::new(0.0, 0.0),
                Point::new(2.0, 0.0),
            ],
            false,
        );
        assert_eq!(ok(cusp.derivative_at(0.0, 1), "cusp"), Point::ZERO);
        assert_eq!(ok(cusp.curvature_at(0.0), "cusp"), 0.0);
    }

    #[test]
    fn basis_weights_of_a_closed_three_point_curve() {
        let c = curve(
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(0.0, 1.0),
            ],
            true,
        );
        let w = ok(c.weights_at(0.5), "weights");
        assert_eq!(w.indices, [0, 1, 2, 0]);
        assert_eq!(
            ok(c.basis_weight(0, 0.5), "w0"),
            w.weights[0] + w.weights[3]
        );
        assert_eq!(ok(c.basis_weight(0, 0.0), "w0"), 1.0 / 6.0);
        assert_eq!(ok(c.segments_affected_by(1), "affected"), vec![0, 1, 2]);
    }

    /// Cox–de Boor recursion for `N_{j,4}(x)`, knots `t_m = m`: an independent basis.
    fn cox_de_boor(j: f64, order: u32, x: f64) -> f64 {
        if order == 1 {
            return if (j..j + 1.0).contains(&x) { 1.0 } else { 0.0 };
        }
        let w = f64::from(order - 1);
        (x - j) / w * cox_de_boor(j, order - 1, x)
            + (j + f64::from(order) - x) / w * cox_de_boor(j + 1.0, order - 1, x)
    }

    #[test]
    fn basis_weight_is_the_cardinal_b_spline() {
        let c = curve(
            (0..7).map(|i| Point::new(f64::from(i), 0.0)).collect(),
            false,
        );
        for s in 0..80 {
            let u = f64::from(s) / 20.0;
            let mut sum = 0.0;
            for i in 0..7 {
                let w = ok(c.basis_weight(i, u), "weight");
                let expected = cox_de_boor(i as f64, 4, u + 3.0);
                assert!(
                    (w - expected).abs() <= 1e-14,
                    "i = {i}, u = {u}: {w} vs {expected}"
                );
                assert!(w >= 0.0);
                sum += w;
            }
            assert!((sum - 1.0).abs() <= 1e-14, "u = {u}: {sum}");
        }
    }

    /// Checks that every output is finite.
    fn assert_all_finite(c: &UniformCubicBSpline, context: &str) {
        for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
            let s = ok(c.sample(16, method), context);
            assert!(
                s.iter().all(|p| p.is_finite()),
                "{context}: sample {method:?}"
            );
        }
        for u in sample_us(c, 8) {
            assert!(ok(c.point_at(u), context).is_finite(), "{context}: u = {u}");
            for order in 1..=3 {
                let d = ok(c.derivative_at(u, order), context);
                assert!(d.is_finite(), "{context}: u = {u}, order {order}: {d:?}");
            }
            let k = ok(c.curvature_at(u), context);
            assert!(k.is_finite(), "{context}: curvature at {u} = {k}");
            let d = ok(de_boor(c.points(), c.is_closed(), u), context);
            assert!(d.is_finite(), "{context}: de Boor at {u}");
        }
        assert!(
            c.to_bezier().iter().all(|p| p.is_finite()),
            "{context}: to_bezier"
        );
        for k in 0..c.segment_count() {
            let h = ok(c.segment_hull(k), context);
            assert!(
                !h.is_empty() && h.iter().all(|p| p.is_finite()),
                "{context}: hull {k}"
            );
            let q = c.segments()[k].eval(0.5);
            assert!(
                hull_contains(&h, q, 1e-9 * scale_of(c.points())),
                "{context}: hull {k} misses {q:?}"
            );
        }
    }

    #[test]
    fn extreme_inputs_give_finite_outputs() {
        let m = MAX_ABS_COORDINATE;
        let alternating: Vec<Point> = (0..7)
            .map(|i| {
                if i % 2 == 0 {
                    Point::new(m, -m)
                } else {
                    Point::new(-m, m)
                }
            })
            .collect();
        let corners = vec![
            Point::new(m, m),
            Point::new(-m, m),
            Point::new(-m, -m),
            Point::new(m, -m),
            Point::new(m, m),
        ];
        let offset: Vec<Point> = square()
            .iter()
            .map(|&p| Point::new(1e9 + p.x * 1e-3, 1e9 - p.y * 1e-3))
            .collect();
        let tiny: Vec<Point> = square().iter().map(|&p| p * 1e-9).collect();
        let subnormal: Vec<Point> = square().iter().map(|&p| p * 1e-310).collect();
        let repeated = vec![Point::new(-2.5, 7.0); 4];
        for (name, pts) in [
            ("alternating ±MAX", alternating),
            ("corners ±MAX", corners),
            ("offset 1e9", offset),
            ("scale 1e-9", tiny),
            ("subnormal", subnormal),
            ("repeated", repeated),
        ] {
            for closed in [false, true] {
                let c = curve(pts.clone(), closed);
                assert_all_finite(&c, &format!("{name}, closed = {closed}"));
            }
        }
    }

    /// Curvature is invariant under translation and scales as 1/s: check with a 1e9 offset and
    /// a 1e-9 scale (the offset costs about 1e9·ε/1e-3 ≈ 1e-4 relative accuracy).
    #[test]
    fn curvature_under_offset_and_tiny_scale() {
        let base: Vec<Point> = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 2.0),
            Point::new(3.0, 2.5),
            Point::new(4.0, 0.0),
            Point::new(6.0, 1.0),
        ];
        let c = curve(base.clone(), false);
        let shifted = curve(
            base.iter().map(|&p| p + Point::new(1e9, -1e9)).collect(),
            false,
        );
        let small = curve(base.iter().map(|&p| p * 1e-9).collect(), false);
        for u in sample_us(&c, 8) {
            let k = ok(c.curvature_at(u), "base");
            let ks = ok(shifted.curvature_at(u), "shifted");
            let kt = ok(small.curvature_at(u), "small");
            assert!(
                (ks - k).abs() <= 1e-5 * k.abs().max(1.0),
                "u = {u}: {ks} vs {k}"
            );
            assert!(
                (kt * 1e-9 - k).abs() <= 1e-9 * k.abs().max(1.0),
                "u = {u}: {kt} vs {k}"
            );
        }
    }

    proptest! {
        /// C0, C1, C2 at every join (the wrap join included when closed); the third derivative
        /// jumps by P_k − 4P_{k+1} + 6P_{k+2} − 4P_{k+3} + P_{k+4}.
        #[test]
        fn joins_are_c2((pts, closed) in polygon()) {
            let c = curve(pts.clone(), closed);
            let n = pts.len();
            let segs = c.segments();
            let joins = if closed { segs.len() } else { segs.len() - 1 };
            let tol = EVAL_REL * scale_of(&pts);
            for k in 0..joins {
                let (left, right) = (segs[k], segs[(k + 1) % segs.len()]);
                for order in 0..=2 {
                    assert_close(left.derivative(1.0, order), right.derivative(0.0, order), tol,
                        &format!("points = {pts:?}, closed = {closed}, join {k}, order {order}"));
                }
                let p = |j: usize| pts[(k + j) % n];
                let jump = p(0) - p(1) * 4.0 + p(2) * 6.0 - p(3) * 4.0 + p(4);
                assert_close(right.derivative(0.0, 3) - left.derivative(1.0, 3), jump, 8.0 * tol,
                    &format!("points = {pts:?}, closed = {closed}, join {k}, third derivative"));
            }
        }

        /// `join_derivatives(j)` at every join: both sides agree in Q, Q′, Q″ (to a relative
        /// tolerance) with the closed forms (P_j + 4P_{j+1} + P_{j+2})/6, (P_{j+2} − P_j)/2 and
        /// P_j − 2P_{j+1} + P_{j+2}; Q‴ jumps by P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3};
        /// the right side is what `derivative_at(j, ·)` reports (a knot belongs to the segment
        /// that starts there).
        #[test]
        fn join_derivatives_are_c2_with_the_closed_forms((pts, closed) in polygon()) {
            let c = curve(pts.clone(), closed);
            let n = pts.len();
            let segments = c.segment_count();
            let tol = EVAL_REL * scale_of(&pts);
            let first = if closed { 0 } else { 1 };
            for j in first..segments {
                let ctx = |what: &str| format!("points = {pts:?}, closed = {closed}, join {j}, {what}");
                let d = ok(c.join_derivatives(j), &ctx("join_derivatives"));
                prop_assert_eq!(d.join, j);
                prop_assert_eq!(d.right_segment, j);
                prop_assert_eq!(d.left_segment, (j + segments - 1) % segments);
                // P(i) = P_{j+i}, indices mod n (i = −1 … 3).
                let p = |i: isize| pts[(j as isize + i).rem_euclid(n as isize) as usize];
                let expected = [
                    (p(0) + p(1) * 4.0 + p(2)) * (1.0 / 6.0),
                    (p(2) - p(0)) * 0.5,
                    p(0) - p(1) * 2.0 + p(2),
                ];
                for (r, e) in expected.into_iter().enumerate() {
                    assert_close(d.left[r], d.right[r], 4.0 * tol, &ctx(&format!("C{r}")));
                    assert_close(d.right[r], e, 4.0 * tol, &ctx(&format!("closed form of order {r}")));
                }
                let jump = p(-1) - p(0) * 4.0 + p(1) * 6.0 - p(2) * 4.0 + p(3);
                assert_close(d.third_derivative_jump(), jump, 16.0 * tol, &ctx("third derivative jump"));
                for r in 1..=3u32 {
                    let at = ok(c.derivative_at(j as f64, r), &ctx("derivative_at"));
                    prop_assert_eq!(at, d.right[r as usize]);
                }
                prop_assert_eq!(ok(c.point_at(j as f64), &ctx("point_at")), d.right[0]);
            }
        }

        #[test]
        fn derivatives_match_finite_differences((pts, closed) in polygon(), frac in 0.0..=1.0f64) {
            const H: f64 = 1e-5;
            const FD_REL: f64 = 1e-7; // relative to the coordinate scale
            let c = curve(pts.clone(), closed);
            let (_, max) = c.domain();
            // Stay away from the ends and evaluate symmetric differences inside the domain;
            // across a knot orders 1 and 2 are still fine (C2), order 3 is not compared there.
            let u = H + frac * (max - 2.0 * H);
            for order in 1..=3u32 {
                let f = |v: f64| if order == 1 { c.point_at(v) } else { c.derivative_at(v, order - 1) };
                let (a, b) = (ok(f(u + H), "u+h"), ok(f(u - H), "u-h"));
                let fd = (a - b) * (0.5 / H);
                let d = ok(c.derivative_at(u, order), "d");
                let crosses_knot = (u + H).floor() != (u - H).floor();
                if order == 3 && crosses_knot {
                    continue;
                }
                assert_close(fd, d, FD_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, u = {u}, order {order}"));
            }
        }

        #[test]
        fn curve_lies_in_each_segments_hull((pts, closed) in polygon(), t in 0.0..=1.0f64) {
            let c = curve(pts.clone(), closed);
            for k in 0..c.segment_count() {
                let hull = ok(c.segment_hull(k), "hull");
                let q = c.segments()[k].eval(t);
                prop_assert!(hull_contains(&hull, q, EVAL_REL * scale_of(&pts)),
                    "points = {:?}, closed = {}, k = {}, t = {}: {:?} outside {:?}", pts, closed, k, t, q, hull);
            }
        }

        #[test]
        fn affine_invariance(
            (pts, closed) in polygon(),
            m in prop::array::uniform4(-3.0..3.0f64),
            shift in point(),
            frac in 0.0..=1.0f64,
        ) {
            let map = |p: Point| Point::new(m[0] * p.x + m[1] * p.y + shift.x, m[2] * p.x + m[3] * p.y + shift.y);
            let c = curve(pts.clone(), closed);
            let mapped = curve(pts.iter().map(|&p| map(p)).collect(), closed);
            let u = frac * c.domain().1;
            let a = map(ok(c.point_at(u), "point"));
            let b = ok(mapped.point_at(u), "mapped point");
            assert_close(a, b, 10.0 * EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, m = {m:?}, shift = {shift:?}, u = {u}"));
        }

        #[test]
        fn sampling_methods_agree_with_point_at((pts, closed) in polygon(), per_segment in 1usize..40) {
            // Forward differences: error ~ per_segment · ε relative to the coefficient scale.
            const SAMPLE_REL: f64 = 1e-12;
            let c = curve(pts.clone(), closed);
            let direct = ok(c.sample(per_segment, SampleMethod::Direct), "direct");
            let fd = ok(c.sample(per_segment, SampleMethod::ForwardDifferences), "fd");
            prop_assert_eq!(direct.len(), c.segment_count() * per_segment + 1);
            prop_assert_eq!(fd.len(), direct.len());
            let tol = SAMPLE_REL * scale_of(&pts);
            for (j, (a, b)) in direct.iter().zip(&fd).enumerate() {
                let u = j as f64 / per_segment as f64;
                let ctx = format!("points = {pts:?}, closed = {closed}, per_segment = {per_segment}, j = {j}");
                assert_close(*a, *b, tol, &ctx);
                assert_close(*a, ok(c.point_at(u), "point_at"), tol, &ctx);
            }
            if closed {
                prop_assert_eq!(direct[0], direct[direct.len() - 1]);
                prop_assert_eq!(fd[0], fd[fd.len() - 1]);
            }
        }

        #[test]
        fn bezier_form_equals_direct_evaluation((pts, closed) in polygon(), t in 0.0..=1.0f64) {
            let c = curve(pts.clone(), closed);
            let b = c.to_bezier();
            prop_assert_eq!(b.len(), 3 * c.segment_count() + 1);
            if closed {
                prop_assert_eq!(b[0], b[b.len() - 1]);
            }
            for k in 0..c.segment_count() {
                let bez = crate::CubicBez { p0: b[3 * k], p1: b[3 * k + 1], p2: b[3 * k + 2], p3: b[3 * k + 3] };
                assert_close(bez.eval(t), c.segments()[k].eval(t), EVAL_REL * scale_of(&pts),
                    &format!("points = {pts:?}, closed = {closed}, k = {k}, t = {t}"));
            }
        }

        #[test]
        fn weights_reproduce_the_curve((pts, closed) in polygon(), frac in 0.0..=1.0f64) {
            let c = curve(pts.clone(), closed);
            let u = frac * c.domain().1;
            let w = ok(c.weights_at(u), "weights");
            let mut q = Point::ZERO;
            for j in 0..4 {
                q += pts[w.indices[j]] * w.weights[j];
            }
            let ctx = format!("points = {pts:?}, closed = {closed}, u = {u}");
            assert_close(q, ok(c.point_at(u), "point_at"), EVAL_REL * scale_of(&pts), &ctx);
            let total: f64 = (0..pts.len()).map(|i| ok(c.basis_weight(i, u), "weight")).sum();
            prop_assert!((total - 1.0).abs() <= 1e-14, "{}: sum = {}", ctx, total);
        }

        /// Notes: "reproduce a control point three times; the curve will then go through that
        /// point" — at u = j when P_j = P_{j+1} = P_{j+2}.
        #[test]
        fn triplicated_point_is_interpolated(mut pts in points(6, 10), x in point(), j_frac in 0.0..1.0f64, closed: bool) {
            let n = pts.len();
            let j = if closed { (j_frac * n as f64) as usize % n } else { (j_frac * (n - 3) as f64) as usize };
            for d in 0..3 {
                pts[(j + d) % n] = x;
            }
            let c = curve(pts.clone(), closed);
            let q = ok(c.point_at(j as f64), "point_at");
            assert_close(q, x, EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, j = {j}"));
            if j > 0 {
                // The segment ending there reaches it too.
                let q = c.segments()[j - 1].eval(1.0);
                assert_close(q, x, EVAL_REL * scale_of(&pts), &format!("points = {pts:?}, closed = {closed}, j = {j} (from the left)"));
            }
        }

        #[test]
        fn moving_a_point_changes_exactly_the_affected_segments(
            (pts, closed) in polygon(),
            i_frac in 0.0..1.0f64,
            delta in point(),
        ) {
            prop_assume!(delta.max_abs() > 1e-3);
            let mut c = curve(pts.clone(), closed);
            let i = ((i_frac * pts.len() as f64) as usize).min(pts.len() - 1);
            let affected = ok(c.segments_affected_by(i), "affected");
            prop_assert!(!affected.is_empty() && affected.len() <= 4, "{:?}", affected);
            prop_assert!(affected.windows(2).all(|w| w[0] < w[1]), "{:?}", affected);
            for &k in &affected {
                prop_assert!(ok(c.segment_point_indices(k), "indices").contains(&i));
            }
            let before = c.clone();
            let moved = pts[i] + delta;
            ok(c.set_point(i, moved), "set_point");
            for k in 0..c.segment_count() {
                let changed = c.segments()[k] != before.segments()[k];
                prop_assert_eq!(changed, affected.contains(&k), "i = {}, k = {}, affected = {:?}, points = {:?}", i, k, affected, pts);
            }
            // The incremental update equals a fresh build.
            let mut expected = pts.clone();
            expected[i] = moved;
            prop_assert_eq!(&c, &curve(expected, closed));
        }

        #[test]
        fn set_point_with_bad_input_changes_nothing((pts, closed) in polygon(), i_frac in 0.0..1.0f64) {
            let mut c = curve(pts.clone(), closed);
            let before = c.clone();
            let n = pts.len();
            let i = ((i_frac * n as f64) as usize).min(n - 1);
            let bad = [
                (i, Point::new(f64::NAN, 0.0)),
                (i, Point::new(0.0, f64::INFINITY)),
                (i, Point::new(2e300, 0.0)),
                (i, Point::new(0.0, -1e301)),
                (n, Point::ZERO),
                (usize::MAX, Point::ZERO),
            ];
            for (index, p) in bad {
                let r = c.set_point(index, p);
                prop_assert!(r.is_err(), "set_point({}, {:?}) accepted", index, p);
                prop_assert_eq!(&c, &before);
            }
            let r = c.set_point(i, Point::new(0.0, f64::NAN));
            prop_assert_eq!(r, Err(CurveError::NonFiniteCoordinate { index: i, axis: Axis::Y }));
        }
    }

    /// Regression (proptest `joins_are_c2`, shrunk): the expected third-derivative jump was
    /// first written with the wrong sign. Only P_4 non-zero: Q_1''' − Q_0''' = +P_4.
    #[test]
    fn third_derivative_jump_sign_regression() {
        let p4 = Point::new(0.0, -86.49934581704419);
        let c = curve(
            vec![Point::ZERO, Point::ZERO, Point::ZERO, Point::ZERO, p4],
            false,
        );
        let jump = c.segments()[1].derivative(0.0, 3) - c.segments()[0].derivative(1.0, 3);
        assert_close(jump, p4, 1e-12, "jump");
    }

    #[test]
    fn join_derivatives_index_range_and_wrap() {
        let seven: Vec<Point> = [
            (0.0, 0.0),
            (1.0, 3.0),
            (3.0, 4.0),
            (5.0, 1.0),
            (7.0, 0.0),
            (8.0, 3.0),
            (10.0, 2.0),
        ]
        .map(|(x, y)| Point::new(x, y))
        .to_vec();
        let open = curve(seven.clone(), false);
        assert_eq!(open.segment_count(), 4);
        for j in [0, 4, 5, usize::MAX] {
            assert_eq!(
                open.join_derivatives(j),
                Err(CurveError::JoinOutOfRange {
                    index: j,
                    segments: 4,
                    closed: false
                }),
                "open, j = {j}"
            );
        }
        assert!(open.join_derivatives(3).is_ok());
        // One segment: no interior join at all.
        let single = curve(square(), false);
        assert!(matches!(
            single.join_derivatives(1),
            Err(CurveError::JoinOutOfRange { segments: 1, .. })
        ));
        // Closed: join 0 is the wrap, from the last segment into the first.
        let closed = curve(seven.clone(), true);
        let d = ok(closed.join_derivatives(0), "closed join 0");
        assert_eq!((d.left_segment, d.right_segment), (6, 0));
        assert_eq!(d.left[1], closed.segments()[6].derivative(1.0, 1));
        assert_eq!(d.right[2], closed.segments()[0].derivative(0.0, 2));
        assert!(closed.join_derivatives(6).is_ok());
        assert_eq!(
            closed.join_derivatives(7).map_err(|e| e.kind()),
            Err(crate::ErrorKind::Range)
        );
        // A cubic's samples as control points: the third derivative does not jump.
        let cubic: Vec<Point> = (0..6)
            .map(|i| {
                let x = f64::from(i);
                Point::new(x, x * x * x - 2.0 * x)
            })
            .collect();
        let c = curve(cubic, false);
        for j in 1..c.segment_count() {
            let jump = ok(c.join_derivatives(j), "cubic").third_derivative_jump();
            assert_close(jump, Point::new(0.0, 0.0), 1e-12, "cubic samples");
        }
    }

    /// The notes' brute-force loop `for (t = 0; t <= 1; t += 0.05)` accumulates rounding:
    /// after 20 steps t = 1.0000000000000002 > 1, so the segment's end point is never drawn.
    /// `sample` uses t = i/n and appends Q_last(1) explicitly.
    #[test]
    fn notes_brute_force_loop_misses_the_end_point() {
        let mut t = 0.0f64;
        let mut drawn = 0;
        while t <= 1.0 {
            drawn += 1;
            t += 0.05;
        }
        assert_eq!(drawn, 20, "the loop draws t = 0, 0.05, ..., 0.95 only");
        let c = curve(square(), false);
        let s = ok(c.sample(20, SampleMethod::Direct), "sample");
        assert_eq!(s.len(), 21);
        assert_eq!(s[20], c.segments()[0].eval(1.0));
    }

    #[test]
    fn max_diff_helper_is_symmetric() {
        let (a, b) = (Point::new(1.0, -2.0), Point::new(0.5, 3.0));
        assert_eq!(max_diff(a, b), max_diff(b, a));
    }
}
