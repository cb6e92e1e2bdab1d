//! What the JavaScript `BSplineCurve` needs of a general [`BSpline`] beyond evaluation: the
//! default (uniform, domain from 0) and closed representations, the non-empty spans as
//! segments, sampling span by span into windows, curvature, and moving a control point.

use crate::error::CurveError;
use crate::knots::{closed_control_points, uniform_knots};
use crate::{BSpline, UniformCubicBSpline};

/// The knots `t_j = j − degree`, `j = 0 … n + degree`: uniform, with the domain
/// `[t_p, t_n] = [0, n − degree]`, so that a curve of any degree is parametrised like the
/// uniform cubic one (`u ∈ [0, segment count]`).
///
/// # Errors
/// As [`uniform_knots`].
///
/// ```
/// use bspline_core::uniform_knots_from_zero;
/// assert_eq!(uniform_knots_from_zero(4, 2)?, vec![-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn uniform_knots_from_zero(n: usize, degree: usize) -> Result<Vec<f64>, CurveError> {
    let mut knots = uniform_knots(n, degree)?;
    for t in &mut knots {
        *t -= degree as f64;
    }
    Ok(knots)
}

impl BSpline {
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

    /// The non-empty knot spans `[t_s, t_{s+1}]` of the domain, in order: the curve's segments.
    pub fn spans(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let (p, n, knots) = (self.degree(), self.point_count(), self.knots());
        (p..n)
            .filter(move |&s| knots[s] < knots[s + 1])
            .map(move |s| (knots[s], knots[s + 1]))
    }

    /// The number of segments (non-empty spans of the domain).
    pub fn segment_count(&self) -> usize {
        self.spans().count()
    }

    /// `segment_count · per_segment + 1`, the number of points of [`sample_spans_into`](Self::sample_spans_into).
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the count exceeds
    /// [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS).
    pub fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError> {
        crate::sampling::sample_total(self.segment_count(), per_segment)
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
    use crate::Point;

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
}
