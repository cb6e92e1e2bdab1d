//! Cubic Bézier form of a B-spline segment, and de Casteljau evaluation.

use crate::checks::{validate_coordinates, validate_flat};
use crate::{CurveError, Point};

/// A cubic Bézier curve `B(t) = (1−t)³p0 + 3(1−t)²t p1 + 3(1−t)t² p2 + t³p3`, `t ∈ [0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicBez {
    /// The start point `B(0)`.
    pub p0: Point,
    /// The first inner control point; `B'(0) = 3(p1 − p0)`.
    pub p1: Point,
    /// The second inner control point; `B'(1) = 3(p3 − p2)`.
    pub p2: Point,
    /// The end point `B(1)`.
    pub p3: Point,
}

impl CubicBez {
    /// The Bézier form of the uniform cubic B-spline segment with control points
    /// `p = [P_{i−3}, P_{i−2}, P_{i−1}, P_i]` (written `[P0, P1, P2, P3]` below):
    ///
    /// ```text
    /// b0 = (P0 + 4P1 + P2)/6      (= Q(0))
    /// b1 = (2P1 + P2)/3           (b0 + Q'(0)/3, Q'(0) = (P2 − P0)/2)
    /// b2 = (P1 + 2P2)/3           (b3 − Q'(1)/3, Q'(1) = (P3 − P1)/2)
    /// b3 = (P1 + 4P2 + P3)/6      (= Q(1))
    /// ```
    ///
    /// The Bézier curve equals the segment for every `t` (both are the same cubic). All outputs
    /// are convex combinations of the inputs, so they never overflow.
    pub fn from_bspline(p: [Point; 4]) -> Self {
        CubicBez {
            p0: (p[0] + p[1] * 4.0 + p[2]) * (1.0 / 6.0),
            p1: (p[1] * 2.0 + p[2]) * (1.0 / 3.0),
            p2: (p[1] + p[2] * 2.0) * (1.0 / 3.0),
            p3: (p[1] + p[2] * 4.0 + p[3]) * (1.0 / 6.0),
        }
    }

    /// `B(t)` by de Casteljau's algorithm (three rounds of [`Point::lerp`]).
    ///
    /// Meaningful for `t ∈ [0, 1]` (exactly `p0` at 0 and `p3` at 1); other `t` extrapolate.
    pub fn eval(&self, t: f64) -> Point {
        let a = self.p0.lerp(self.p1, t);
        let b = self.p1.lerp(self.p2, t);
        let c = self.p2.lerp(self.p3, t);
        let d = a.lerp(b, t);
        let e = b.lerp(c, t);
        d.lerp(e, t)
    }
}

/// Evaluates, by de Casteljau's algorithm, the single Bézier curve of degree `n − 1` whose
/// control polygon is `points` (`n = points.len()`):
/// `B(t) = Σ_k C(n−1, k) (1−t)^{n−1−k} t^k points[k]`, `t ∈ [0, 1]`.
///
/// This is the "one polynomial for the whole polygon" counterpart of a B-spline, used for the
/// notes' Bézier vs B-spline comparison: every point moves the whole curve.
///
/// # Errors
/// - [`CurveError::TooFewPoints`] (`minimum: 2`) for fewer than 2 points;
/// - [`CurveError::NonFiniteCoordinate`] / [`CurveError::CoordinateTooLarge`] for a coordinate
///   that is not finite or exceeds [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE);
/// - [`CurveError::ParameterOutOfDomain`] (`name: "t"`) if `t` is NaN, infinite or outside
///   `[0, 1]`.
///
/// ```
/// use bspline_core::{bezier_of_polygon, Point};
/// let polygon = [Point::new(0.0, 0.0), Point::new(1.0, 2.0), Point::new(2.0, 0.0)];
/// assert_eq!(bezier_of_polygon(&polygon, 0.5)?, Point::new(1.0, 1.0));
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bezier_of_polygon(points: &[Point], t: f64) -> Result<Point, CurveError> {
    if points.len() < 2 {
        return Err(CurveError::TooFewPoints {
            count: points.len(),
            minimum: 2,
        });
    }
    validate_coordinates(points)?;
    crate::checks::check_parameter("t", t, (0.0, 1.0))?;
    let mut work = points.to_vec();
    for len in (1..work.len()).rev() {
        for k in 0..len {
            work[k] = work[k].lerp(work[k + 1], t);
        }
    }
    Ok(work[0])
}

/// The largest `points² × (samples + 1)` that [`bezier_of_polygon_into`] accepts (de Casteljau
/// costs `O(points²)` per sample; this is about a second of work).
pub const MAX_BEZIER_POLYGON_WORK: f64 = 1e9;

/// Samples `first, first + 1, …` of the single Bézier curve of degree `n − 1` whose control
/// polygon is `coords` (interleaved), at `t = j / samples`, `j = 0 … samples`, written into `out`
/// as `[x, y, …]`, as many as fit and remain; returns how many. `scratch` must hold at least
/// `coords.len()` numbers (de Casteljau works in place there).
///
/// # Errors
/// - [`CurveError::OddCoordinateCount`], then as [`bezier_of_polygon`] for the points;
/// - [`CurveError::InvalidPolygonSampleCount`] if `samples == 0` or `samples + 1` exceeds
///   [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS);
/// - [`CurveError::PolygonTooLarge`] if `points² × (samples + 1)` exceeds
///   [`MAX_BEZIER_POLYGON_WORK`];
/// - [`CurveError::OutOfMemory`] if `scratch` is too short.
pub fn bezier_of_polygon_into(
    coords: &[f64],
    samples: usize,
    first: usize,
    out: &mut [f64],
    scratch: &mut [f64],
) -> Result<usize, CurveError> {
    if coords.len() % 2 != 0 {
        return Err(CurveError::OddCoordinateCount { len: coords.len() });
    }
    let n = coords.len() / 2;
    if n < 2 {
        return Err(CurveError::TooFewPoints {
            count: n,
            minimum: 2,
        });
    }
    validate_flat(coords)?;
    if samples == 0 || samples >= crate::MAX_SAMPLE_POINTS {
        return Err(CurveError::InvalidPolygonSampleCount {
            value: samples,
            max: crate::MAX_SAMPLE_POINTS - 1,
        });
    }
    let work = (n as f64) * (n as f64) * (samples as f64 + 1.0);
    if work > MAX_BEZIER_POLYGON_WORK {
        return Err(CurveError::PolygonTooLarge {
            work,
            max: MAX_BEZIER_POLYGON_WORK,
        });
    }
    let Some(work_area) = scratch.get_mut(..coords.len()) else {
        return Err(CurveError::OutOfMemory {
            bytes: coords.len() * 8,
        });
    };
    let count = (out.len() / 2).min((samples + 1).saturating_sub(first));
    for (pair, j) in out.chunks_exact_mut(2).zip(first..first + count) {
        let t = j as f64 / samples as f64;
        let s = 1.0 - t;
        work_area.copy_from_slice(coords);
        for len in (1..n).rev() {
            for k in 0..len {
                let (a, b) = (2 * k, 2 * k + 2);
                // The same operations as Point::lerp, so both routes round alike.
                work_area[a] = s * work_area[a] + t * work_area[b];
                work_area[a + 1] = s * work_area[a + 1] + t * work_area[b + 1];
            }
        }
        pair[0] = work_area[0];
        pair[1] = work_area[1];
    }
    Ok(count)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CubicSegment, MAX_ABS_COORDINATE};

    #[test]
    fn polygon_errors() {
        assert_eq!(
            bezier_of_polygon(&[Point::ZERO], 0.5),
            Err(CurveError::TooFewPoints {
                count: 1,
                minimum: 2
            })
        );
        let two = [Point::ZERO, Point::new(1.0, 1.0)];
        for t in [-0.1, 1.1, f64::NAN, f64::INFINITY] {
            match bezier_of_polygon(&two, t) {
                Err(CurveError::ParameterOutOfDomain { name: "t", .. }) => {}
                other => panic!("t = {t}: {other:?}"),
            }
        }
        let bad = [Point::ZERO, Point::new(1.0, f64::NAN)];
        assert!(matches!(
            bezier_of_polygon(&bad, 0.5),
            Err(CurveError::NonFiniteCoordinate { index: 1, .. })
        ));
        assert_eq!(bezier_of_polygon(&two, 0.25), Ok(Point::new(0.25, 0.25)));
        let huge = [Point::new(MAX_ABS_COORDINATE, -MAX_ABS_COORDINATE); 5];
        let huge_alt: Vec<Point> = huge
            .iter()
            .enumerate()
            .map(|(k, p)| if k % 2 == 0 { *p } else { -*p })
            .collect();
        let r = bezier_of_polygon(&huge_alt, 0.3);
        assert!(matches!(r, Ok(p) if p.is_finite()), "{r:?}");
    }

    /// The notes' comparison: the Bézier curve interpolates the ends of its polygon, the
    /// B-spline of the same polygon starts at (P0 + 4P1 + P2)/6 instead.
    #[test]
    fn bezier_vs_bspline() {
        let poly = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 3.0),
            Point::new(3.0, 3.0),
            Point::new(4.0, 0.0),
        ];
        assert_eq!(bezier_of_polygon(&poly, 0.0), Ok(poly[0]));
        assert_eq!(bezier_of_polygon(&poly, 1.0), Ok(poly[3]));
        let bspline_start = CubicSegment::from_control_points(poly).eval(0.0);
        assert!(bspline_start.distance(poly[0]) > 1.0, "{bspline_start:?}");
    }
}
