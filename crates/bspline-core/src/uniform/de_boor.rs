//! De Boor's algorithm for the uniform cubic B-spline: an independent reference evaluator.

use crate::checks::{locate_in, validate_coordinates, validate_count};
use crate::{CurveError, Point};

/// Evaluates the uniform cubic B-spline with knots `t_j = j` at `u` by de Boor's algorithm
/// (repeated convex combinations; the basis matrix is not involved).
///
/// - Open (`closed == false`): control points `P_0 … P_{n−1}`, `n ≥ 4`, `u ∈ [0, n − 3]`. The
///   notes' parameter is `t = u + 3 ∈ [t_3, t_n]`, and segment `k = min(⌊u⌋, n − 4)` (the
///   notes' `Q_{k+3}`) uses `P_k … P_{k+3}`.
/// - Closed: indices are taken mod `n`, `n ≥ 3`, `u ∈ [0, n]`; segment `k` uses
///   `P_k, P_{k+1}, P_{k+2}, P_{k+3}` (mod `n`).
///
/// With `t = u − k` the local parameter, the three rounds are
/// `d_j ← (1 − α) d_{j−1} + α d_j`, `α = (t + 3 − j)/(4 − r)`, for `r = 1, 2, 3` and
/// `j = 3, …, r`, starting from `d_j = P_{k+j}`.
///
/// # Errors
/// [`CurveError::TooFewPoints`], [`CurveError::NonFiniteCoordinate`],
/// [`CurveError::CoordinateTooLarge`] as for
/// [`UniformCubicBSpline::new`](crate::UniformCubicBSpline::new), and
/// [`CurveError::ParameterOutOfDomain`] (`name: "u"`) if `u` is NaN, infinite or outside the
/// domain.
///
/// ```
/// use bspline_core::{de_boor, Point, UniformCubicBSpline};
/// let pts = vec![Point::new(0.0, 0.0), Point::new(1.0, 2.0), Point::new(3.0, 2.0), Point::new(4.0, 0.0)];
/// let q = de_boor(&pts, false, 0.5)?;
/// let curve = UniformCubicBSpline::new(pts, false)?;
/// assert!(q.distance(curve.point_at(0.5)?) < 1e-12);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn de_boor(points: &[Point], closed: bool, u: f64) -> Result<Point, CurveError> {
    validate_count(points.len(), closed)?;
    validate_coordinates(points)?;
    let n = points.len();
    let (k, t) = locate_in(if closed { n } else { n - 3 }, u)?;
    let mut d = [0, 1, 2, 3].map(|j| points[(k + j) % n]);
    for r in 1..=3usize {
        for j in (r..=3).rev() {
            let alpha = (t + (3 - j) as f64) / (4 - r) as f64;
            d[j] = d[j - 1].lerp(d[j], alpha);
        }
    }
    Ok(d[3])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{assert_close, cox_de_boor};

    #[test]
    fn errors() {
        let p = vec![Point::ZERO; 3];
        assert_eq!(
            de_boor(&p, false, 0.0),
            Err(CurveError::TooFewPoints {
                count: 3,
                minimum: 4
            })
        );
        assert!(de_boor(&p, true, 3.0).is_ok());
        assert_eq!(
            de_boor(&p, true, 3.5),
            Err(CurveError::ParameterOutOfDomain {
                name: "u",
                value: 3.5,
                min: 0.0,
                max: 3.0
            })
        );
        assert!(de_boor(&p, true, f64::NAN).is_err());
        let mut bad = p.clone();
        bad[1].x = f64::INFINITY;
        assert!(matches!(
            de_boor(&bad, true, 0.0),
            Err(CurveError::NonFiniteCoordinate { index: 1, .. })
        ));
    }

    #[test]
    fn matches_cox_de_boor() {
        let pts: Vec<Point> = (0..7)
            .map(|j| Point::new(f64::from(j), f64::from((j * j) % 5)))
            .collect();
        for s in 0..=80 {
            let u = f64::from(s) / 20.0; // [0, 4] = [0, n-3]
            let x = u + 3.0;
            // Evaluate half-open on the last knot from the left, as de Boor does.
            let x = if u == 4.0 { x - 1e-15 * 8.0 } else { x };
            let mut expected = Point::ZERO;
            for (j, p) in pts.iter().enumerate() {
                expected += *p * cox_de_boor(j as f64, 4, x);
            }
            let got = de_boor(&pts, false, u);
            assert!(got.is_ok(), "{got:?}");
            if let Ok(got) = got {
                assert_close(got, expected, 1e-12, &format!("u = {u}"));
            }
        }
    }
}
