//! General B-spline curves in the plane: any degree, any knot vector, optional weights (NURBS).
//!
//! ```text
//! C(u) = Σ_i N_{i,p}(u) P_i                                 (non-rational)
//! C(u) = Σ_i N_{i,p}(u) w_i P_i / Σ_i N_{i,p}(u) w_i        (rational, weights w_i > 0)
//! u ∈ [t_p, t_n]
//! ```
//!
//! Two layers:
//! - free functions over flat slices (`coords = [x0, y0, x1, y1, …]`, `weights: Option<&[f64]>`)
//!   for a stateless boundary: each call validates its inputs, uses stack buffers of
//!   [`MAX_DEGREE`]` + 1` entries and writes into the caller's output slices, so nothing in the
//!   evaluation allocates; [`bspline_point_at`], [`bspline_derivative_at`],
//!   [`bspline_derivative_limit`], [`bspline_de_boor_triangle`], [`bspline_sample_into`],
//!   [`bspline_insert_knot_into`](crate::bspline_insert_knot_into),
//!   [`bspline_bezier_segments_into`](crate::bspline_bezier_segments_into);
//! - the owning [`BSpline`], validated once, for Rust users.
//!
//! Rational curves are evaluated on the projected points: a de Boor step on the homogeneous
//! points `(w x, w y, w)` is, after division by the new weight,
//!
//! ```text
//! w = (1 − α) w_a + α w_b,    P = (1 − β) P_a + β P_b,    β = α w_b / w ∈ [0, 1]
//! ```
//!
//! a convex combination of the projected points, so no homogeneous coordinate `w·x` is ever
//! formed (no overflow) and every intermediate point lies in the convex hull of the input.

use crate::bspline_basis::{basis_derivatives_in_span, Row};
use crate::curve::validate_point;
use crate::knots::{
    check_degree, check_parameter, domain_of, span_of, validate_knots, Side, MAX_DEGREE,
};
use crate::{CurveError, Point, MAX_POINT_COUNT};

/// The smallest accepted weight, `1e-100`.
///
/// A rational curve depends only on the ratios of its weights (scaling all of them changes
/// nothing), so any weights can be rescaled into `[MIN_WEIGHT, MAX_WEIGHT]`. The bounds keep
/// every ratio below `1e200`, so that derivatives (computed with weights divided by the largest
/// weight of the span) never divide by an underflowed weight.
pub const MIN_WEIGHT: f64 = 1e-100;

/// The largest accepted weight, `1e100` (see [`MIN_WEIGHT`]).
pub const MAX_WEIGHT: f64 = 1e100;

/// Validated borrowed data of one curve (the checks of [`validate_bspline`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Spline<'a> {
    pub(crate) degree: usize,
    pub(crate) n: usize,
    pub(crate) knots: &'a [f64],
    pub(crate) coords: &'a [f64],
    pub(crate) weights: Option<&'a [f64]>,
}

/// A point with its weight (1 for a non-rational curve).
pub(crate) type Weighted = (Point, f64);

/// One de Boor / knot-insertion step between the projected weighted points `a` and `b`, the
/// homogeneous `(1 − α) a + α b` projected again (see the module documentation). `alpha` must
/// be in `[0, 1]`.
#[inline]
pub(crate) fn combine(a: Weighted, b: Weighted, alpha: f64, rational: bool) -> Weighted {
    if !rational {
        return (a.0.lerp(b.0, alpha), 1.0);
    }
    let w = (1.0 - alpha) * a.1 + alpha * b.1;
    let beta = crate::point::clamp(alpha * b.1 / w, 0.0, 1.0);
    (a.0.lerp(b.0, beta), w)
}

impl<'a> Spline<'a> {
    /// Validates everything, in the order of [`validate_bspline`].
    pub(crate) fn new(
        degree: usize,
        knots: &'a [f64],
        coords: &'a [f64],
        weights: Option<&'a [f64]>,
    ) -> Result<Self, CurveError> {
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
        Ok(Spline {
            degree,
            n,
            knots,
            coords,
            weights,
        })
    }

    pub(crate) fn rational(&self) -> bool {
        self.weights.is_some()
    }

    pub(crate) fn point(&self, i: usize) -> Point {
        Point::new(self.coords[2 * i], self.coords[2 * i + 1])
    }

    pub(crate) fn weight(&self, i: usize) -> f64 {
        self.weights.map_or(1.0, |w| w[i])
    }

    pub(crate) fn weighted(&self, i: usize) -> Weighted {
        (self.point(i), self.weight(i))
    }

    pub(crate) fn domain(&self) -> (f64, f64) {
        domain_of(self.degree, self.n, self.knots)
    }

    /// The span of a checked `u`.
    pub(crate) fn span(&self, u: f64, side: Side) -> usize {
        span_of(self.degree, self.n, self.knots, u, side)
    }

    /// The generalised de Boor triangle of span `s`: level `r` (`1 … p`) combines with the
    /// parameter `x(r)`; `visit(r, level)` sees every level, `level[j]` for
    /// `j = 0 … p − r`. With `x(r) = u` this is de Boor's algorithm (the last level is
    /// `C(u)`); with other arguments it evaluates the blossom. Every `x(r)` must lie in
    /// `[t_s, t_{s+1}]`.
    pub(crate) fn triangle(
        &self,
        s: usize,
        x: impl Fn(usize) -> f64,
        mut visit: impl FnMut(usize, &[Weighted]),
    ) -> Weighted {
        let p = self.degree;
        let rational = self.rational();
        let mut d: [Weighted; MAX_DEGREE + 1] = [(Point::ZERO, 1.0); MAX_DEGREE + 1];
        for (j, slot) in d.iter_mut().enumerate().take(p + 1) {
            *slot = self.weighted(s - p + j);
        }
        visit(0, &d[..=p]);
        for r in 1..=p {
            let u = x(r);
            for j in (r..=p).rev() {
                let i = s - p + j;
                let (lo, hi) = (self.knots[i], self.knots[i + p + 1 - r]);
                // lo ≤ t_s ≤ u ≤ t_{s+1} ≤ hi and lo < hi: α ∈ [0, 1].
                let alpha = crate::point::clamp((u - lo) / (hi - lo), 0.0, 1.0);
                d[j] = combine(d[j - 1], d[j], alpha, rational);
            }
            visit(r, &d[r..=p]);
        }
        d[p]
    }

    /// `C(u)` on span `s` by de Boor's algorithm.
    pub(crate) fn eval(&self, s: usize, u: f64) -> Point {
        self.triangle(s, |_| u, |_, _| {}).0
    }

    /// `C^{(order)}(u)` on span `s`, `1 ≤ order ≤ p` (see [`bspline_derivative_at`]).
    pub(crate) fn derivative(&self, s: usize, u: f64, order: usize) -> Result<Point, CurveError> {
        let p = self.degree;
        let first = s - p;
        // Differences from one control point of the span: derivatives are translation
        // invariant, so rounding follows the spread of the points, not their offset.
        let origin = self.point(s);
        let mut row: Row = [0.0; MAX_DEGREE + 1];
        let result = if let Some(weights) = self.weights {
            let span_weights = &weights[first..=s];
            let wmax = span_weights.iter().fold(0.0f64, |m, &w| m.max(w));
            // a[m] = A^{(m)}(u) − origin·w^{(m)}(u), w[m] = w^{(m)}(u), weights divided by wmax.
            let mut a = [Point::ZERO; MAX_DEGREE + 1];
            let mut w: Row = [0.0; MAX_DEGREE + 1];
            for m in 0..=order {
                basis_derivatives_in_span(self.knots, p, s, u, m, &mut row);
                for (j, &b) in row.iter().enumerate().take(p + 1) {
                    let wj = span_weights[j] / wmax;
                    a[m] += (self.point(first + j) - origin) * (b * wj);
                    w[m] += b * wj;
                }
            }
            // A = w C  ⇒  A^{(m)} = Σ_{i=0}^{m} C(m, i) w^{(i)} C^{(m−i)}
            //          ⇒  C^{(m)} = (A^{(m)} − Σ_{i=1}^{m} C(m, i) w^{(i)} C^{(m−i)}) / w.
            let mut c = [Point::ZERO; MAX_DEGREE + 1];
            c[0] = a[0] * (1.0 / w[0]);
            for m in 1..=order {
                let mut v = a[m];
                let mut binomial = 1.0;
                for i in 1..=m {
                    binomial = binomial * (m + 1 - i) as f64 / i as f64;
                    v = v - c[m - i] * (binomial * w[i]);
                }
                c[m] = v * (1.0 / w[0]);
            }
            c[order]
        } else {
            basis_derivatives_in_span(self.knots, p, s, u, order, &mut row);
            let mut v = Point::ZERO;
            for (j, &b) in row.iter().enumerate().take(p + 1) {
                v += (self.point(first + j) - origin) * b;
            }
            v
        };
        if !result.is_finite() {
            return Err(CurveError::DerivativeOverflow {
                order: order as u32,
                u,
            });
        }
        Ok(result)
    }

    /// `C^{(order)}(u)` on the given side (order 0: the point), `u` checked.
    pub(crate) fn derivative_on_side(
        &self,
        u: f64,
        order: u32,
        side: Side,
    ) -> Result<Point, CurveError> {
        if order as usize > self.degree {
            return Err(CurveError::DerivativeOrderAboveDegree {
                order,
                degree: self.degree,
            });
        }
        check_parameter(u, self.domain())?;
        let s = self.span(u, side);
        if order == 0 {
            Ok(self.eval(s, u))
        } else {
            self.derivative(s, u, order as usize)
        }
    }

    /// Points at `count` evenly spaced parameters, each passed to `put(j, point)`.
    pub(crate) fn sample(&self, count: usize, mut put: impl FnMut(usize, Point)) {
        let (a, b) = self.domain();
        let mut s = self.span(a, Side::Right);
        for j in 0..count {
            let u = if j + 1 == count && count > 1 {
                b
            } else if count > 1 {
                let f = j as f64 / (count - 1) as f64;
                crate::point::clamp((1.0 - f) * a + f * b, a, b)
            } else {
                a
            };
            // The parameters increase: walk the spans forwards instead of searching.
            while s + 1 < self.n && self.knots[s + 1] <= u {
                s += 1;
            }
            let s_here = if u >= b { self.span(u, Side::Right) } else { s };
            put(j, self.eval(s_here, u));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bspline_slices::*;
    use crate::test_splines::{spline, KnotKind, TestSpline};
    use crate::test_util::{assert_close, max_diff};
    use crate::{
        convex_hull, hull_contains, BSpline, ErrorKind, SampleMethod, UniformCubicBSpline,
    };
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
        match bspline_point_at(s.degree, &s.knots, &s.coords, s.weights.as_deref(), u) {
            Ok(p) => p,
            Err(e) => panic!("point_at({u}) of {s:?}: {e}"),
        }
    }

    fn derivative(s: &TestSpline, u: f64, order: u32, side: Side) -> Point {
        let w = s.weights.as_deref();
        match bspline_derivative_limit(s.degree, &s.knots, &s.coords, w, u, order, side) {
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
            validate_bspline(degree, knots, coords, w)
        };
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
                "weights[1] = 1e-101 is outside the accepted range [1e-100, 1e100]",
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
            bspline_derivative_at(2, &knots, &coords, None, 0.5, 3),
            Err(CurveError::DerivativeOrderAboveDegree {
                order: 3,
                degree: 2
            })
        );
        assert_eq!(
            bspline_point_at(2, &knots, &coords, None, 1.5),
            Err(CurveError::ParameterOutOfDomain {
                name: "u",
                value: 1.5,
                min: 0.0,
                max: 1.0
            })
        );
        let mut small = [0.0; 11];
        assert_eq!(
            bspline_de_boor_triangle(2, &knots, &coords, None, 0.5, &mut small),
            Err(CurveError::BufferLength {
                name: "out",
                len: 11,
                expected: 12
            })
        );
        assert_eq!(
            bspline_sample_into(2, &knots, &coords, None, 3, &mut small),
            Err(CurveError::BufferLength {
                name: "out",
                len: 11,
                expected: 6
            })
        );
        assert_eq!(
            bspline_sample_into(2, &knots, &coords, None, usize::MAX, &mut small)
                .map_err(|e| e.kind()),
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
        for w in [None, Some(&weights[..])] {
            for u in [-m, -1.0, 0.0, 0.5 * m, m] {
                let p = bspline_point_at(2, &knots, &coords, w, u);
                assert!(
                    p.as_ref().is_ok_and(|p| p.is_finite() && p.max_abs() <= m),
                    "{w:?} {u}: {p:?}"
                );
                for order in 1..=2 {
                    let d = bspline_derivative_at(2, &knots, &coords, w, u, order);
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
        assert_eq!(
            bspline_derivative_at(1, &knots, &coords, None, 0.0, 1),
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
            // The flat form is the same triangle.
            let mut flat = vec![0.0; 2 * de_boor_triangle_len(p)];
            let w = s.weights.as_deref();
            prop_assert_eq!(bspline_de_boor_triangle(p, &s.knots, &s.coords, w, u, &mut flat), Ok(span));
            let expected: Vec<f64> = levels.iter().flatten().flat_map(|q| [q.x, q.y]).collect();
            prop_assert_eq!(flat, expected);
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
            let mut out = vec![0.0; 2 * count];
            let w = s.weights.as_deref();
            prop_assert_eq!(bspline_sample_into(s.degree, &s.knots, &s.coords, w, count, &mut out), Ok(()));
            let (a, b) = s.domain();
            for j in 0..count {
                let u = if j + 1 == count && count > 1 {
                    b
                } else if count > 1 {
                    let f = j as f64 / (count - 1) as f64;
                    ((1.0 - f) * a + f * b).clamp(a, b)
                } else {
                    a
                };
                let q = Point::new(out[2 * j], out[2 * j + 1]);
                prop_assert_eq!(q, point(&s, u), "{:?}, count {}, j = {}", s, count, j);
            }
            if count >= 2 {
                prop_assert_eq!(Point::new(out[2 * count - 2], out[2 * count - 1]), point(&s, b));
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
}
