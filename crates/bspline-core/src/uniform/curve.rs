//! The uniform cubic B-spline curve: validated control points and cached segment coefficients.

use super::bezier::CubicBez;
use super::hull::convex_hull_of_four;
use super::segment::CubicSegment;
use crate::checks::{locate_in, validate_flat};
use crate::checks::{validate_coordinates, validate_count, validate_point};
use crate::curve::Curve;
use crate::error::CurveError;
use crate::point::Point;
use crate::sampling::{SampleCursor, SampleMethod};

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
        validate_flat(coords)?;
        let n = coords.len() / 2;
        self.points.clear();
        self.points.reserve_exact(n);
        self.points
            .extend(coords.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
        self.closed = closed;
        self.segments.clear();
        self.segments.reserve_exact(self.segment_count());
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

    pub(crate) fn check_point_index(&self, i: usize) -> Result<(), CurveError> {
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
    pub(crate) fn indices(&self, k: usize) -> [usize; 4] {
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
        locate_in(self.segment_count(), u)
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
    /// [`CubicBez::from_bspline`] and neighbours sharing their join point. For a closed curve
    /// the last point is exactly equal to the first.
    pub fn to_bezier(&self) -> Vec<Point> {
        let mut flat = vec![0.0; 2 * (3 * self.segment_count() + 1)];
        self.to_bezier_into(0, &mut flat);
        flat.chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect()
    }

    /// Points `first, first + 1, …` of [`to_bezier`](Self::to_bezier) into `out` (interleaved),
    /// as many as fit in `out.len() / 2` and remain; returns how many.
    pub fn to_bezier_into(&self, first: usize, out: &mut [f64]) -> usize {
        let total = 3 * self.segment_count() + 1;
        let count = (out.len() / 2).min(total.saturating_sub(first));
        let mut cached: Option<(usize, CubicBez)> = None;
        for (pair, p) in out.chunks_exact_mut(2).zip(first..first + count) {
            let point = if self.is_closed() && p == total - 1 {
                CubicBez::from_bspline(self.control_points(0)).p0
            } else {
                let (k, r) = if p == 0 {
                    (0, 0)
                } else {
                    ((p - 1) / 3, (p - 1) % 3 + 1)
                };
                let bez = match cached {
                    Some((ck, bez)) if ck == k => bez,
                    _ => CubicBez::from_bspline(self.control_points(k)),
                };
                cached = Some((k, bez));
                [bez.p0, bez.p1, bez.p2, bez.p3][r]
            };
            pair.copy_from_slice(&[point.x, point.y]);
        }
        count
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
            super::small_sort::sort_small_by(&mut ks, |a, b| a.cmp(b));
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
}

impl Curve for UniformCubicBSpline {
    fn degree(&self) -> usize {
        3
    }

    fn point_count(&self) -> usize {
        UniformCubicBSpline::point_count(self)
    }

    fn segment_count(&self) -> usize {
        UniformCubicBSpline::segment_count(self)
    }

    fn domain(&self) -> (f64, f64) {
        UniformCubicBSpline::domain(self)
    }

    fn point_at(&self, u: f64) -> Result<Point, CurveError> {
        UniformCubicBSpline::point_at(self, u)
    }

    fn derivative_at(&self, u: f64, order: u32) -> Result<Point, CurveError> {
        UniformCubicBSpline::derivative_at(self, u, order)
    }

    fn curvature_at(&self, u: f64) -> Result<f64, CurveError> {
        UniformCubicBSpline::curvature_at(self, u)
    }

    fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError> {
        UniformCubicBSpline::sample_total(self, per_segment)
    }

    fn sample_cursor(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<SampleCursor, CurveError> {
        UniformCubicBSpline::sample_cursor(self, per_segment, method)
    }

    fn sample_next(&self, cursor: &mut SampleCursor, out: &mut [f64]) -> usize {
        UniformCubicBSpline::sample_next(self, cursor, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{assert_close, curve, ok, sample_us, square};
    use crate::{Axis, MAX_ABS_COORDINATE};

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

    /// Reloading a slot with a curve of a few more segments (open → closed) grows the cached
    /// coefficients to exactly that size: pushing one by one doubled the capacity, and the wasm
    /// core's four slots of the largest curves took 566 MB of memory instead of 322 MB.
    #[test]
    fn reload_grows_to_the_exact_size() {
        let coords: Vec<f64> = (0..2000).map(|i| f64::from(i % 97)).collect();
        let mut c = ok(UniformCubicBSpline::from_flat(&coords, false), "open");
        assert_eq!(c.segments.capacity(), 997);
        ok(c.reload(&coords, true), "closed");
        assert_eq!(c.segments.len(), 1000);
        assert_eq!(c.segments.capacity(), 1000);
        ok(c.reload(&coords[..400], false), "smaller");
        assert_eq!(c.segments.capacity(), 1000, "the allocation is kept");
    }
}
