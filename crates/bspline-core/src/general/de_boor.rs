//! De Boor's algorithm and the derivatives of a general B-spline curve, on a borrowed view of
//! data validated by [`BSpline::new`](crate::BSpline::new): stack buffers of
//! [`MAX_DEGREE`]` + 1` entries, so nothing in the evaluation allocates.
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

use super::basis::{basis_derivatives_in_span, Row};
use super::knots::{domain_of, span_of, Side};
use crate::checks::check_parameter;
use crate::limits::MAX_DEGREE;
use crate::{CurveError, Point};

/// The borrowed data of one curve that [`BSpline::new`](crate::BSpline::new) validated: what
/// the algorithms of this module (and of knot insertion) run on, without further checks.
#[derive(Clone, Copy, Debug)]
pub(super) struct Spline<'a> {
    pub(super) degree: usize,
    pub(super) n: usize,
    pub(super) knots: &'a [f64],
    pub(super) coords: &'a [f64],
    pub(super) weights: Option<&'a [f64]>,
}

/// A point with its weight (1 for a non-rational curve).
pub(super) type Weighted = (Point, f64);

/// One de Boor / knot-insertion step between the projected weighted points `a` and `b`, the
/// homogeneous `(1 − α) a + α b` projected again (see the module documentation). `alpha` must
/// be in `[0, 1]`.
#[inline]
pub(super) fn combine(a: Weighted, b: Weighted, alpha: f64, rational: bool) -> Weighted {
    if !rational {
        return (a.0.lerp(b.0, alpha), 1.0);
    }
    let w = (1.0 - alpha) * a.1 + alpha * b.1;
    let beta = crate::point::clamp(alpha * b.1 / w, 0.0, 1.0);
    (a.0.lerp(b.0, beta), w)
}

impl<'a> Spline<'a> {
    pub(super) fn rational(&self) -> bool {
        self.weights.is_some()
    }

    pub(super) fn point(&self, i: usize) -> Point {
        Point::new(self.coords[2 * i], self.coords[2 * i + 1])
    }

    pub(super) fn weight(&self, i: usize) -> f64 {
        self.weights.map_or(1.0, |w| w[i])
    }

    pub(super) fn weighted(&self, i: usize) -> Weighted {
        (self.point(i), self.weight(i))
    }

    pub(super) fn domain(&self) -> (f64, f64) {
        domain_of(self.degree, self.n, self.knots)
    }

    /// The span of a checked `u`.
    pub(super) fn span(&self, u: f64, side: Side) -> usize {
        span_of(self.degree, self.n, self.knots, u, side)
    }

    /// The generalised de Boor triangle of span `s`: level `r` (`1 … p`) combines with the
    /// parameter `x(r)`; `visit(r, level)` sees every level, `level[j]` for
    /// `j = 0 … p − r`. With `x(r) = u` this is de Boor's algorithm (the last level is
    /// `C(u)`); with other arguments it evaluates the blossom. Every `x(r)` must lie in
    /// `[t_s, t_{s+1}]`.
    pub(super) fn triangle(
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
    pub(super) fn eval(&self, s: usize, u: f64) -> Point {
        self.triangle(s, |_| u, |_, _| {}).0
    }

    /// `C^{(order)}(u)` on span `s`, `1 ≤ order ≤ p` (see [`BSpline::derivative_at`](crate::BSpline::derivative_at)).
    pub(super) fn derivative(&self, s: usize, u: f64, order: usize) -> Result<Point, CurveError> {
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
    pub(super) fn derivative_on_side(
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
        check_parameter("u", u, self.domain())?;
        let s = self.span(u, side);
        if order == 0 {
            Ok(self.eval(s, u))
        } else {
            self.derivative(s, u, order as usize)
        }
    }

    /// Points at `count` evenly spaced parameters, each passed to `put(j, point)`.
    pub(super) fn sample(&self, count: usize, mut put: impl FnMut(usize, Point)) {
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
