//! Knot insertion (Boehm's algorithm) and the conversion of a B-spline curve into Bézier
//! segments.
//!
//! Inserting a knot `u` in the span `[t_s, t_{s+1})` of a curve of degree `p` gives the same
//! curve with `n + 1` control points and the knots `t_0 … t_s, u, t_{s+1} … t_{n+p}`:
//!
//! ```text
//! Q_i = P_i                                  i ≤ s − p
//! Q_i = (1 − α_i) P_{i−1} + α_i P_i,         s − p + 1 ≤ i ≤ s,   α_i = (u − t_i)/(t_{i+p} − t_i)
//! Q_i = P_{i−1}                              i ≥ s + 1
//! ```
//!
//! (rational curves: the same on `(w x, w y, w)`). Raising every knot of the domain to
//! multiplicity `p` leaves one Bézier curve per non-empty span.

use super::de_boor::{combine, Spline, Weighted};
use super::knots::{knot_multiplicity, validate_knot_vector, Side};
use crate::checks::check_parameter;
use crate::limits::MAX_DEGREE;
use crate::{CurveError, Point};

/// Writes the knot-inserted curve of a validated `spline` (no checks).
fn insert(
    spline: &Spline<'_>,
    u: f64,
    knots_out: &mut [f64],
    coords_out: &mut [f64],
    mut weights_out: Option<&mut [f64]>,
) -> usize {
    let (p, n) = (spline.degree, spline.n);
    let s = spline.span(u, Side::Right);
    knots_out[..=s].copy_from_slice(&spline.knots[..=s]);
    knots_out[s + 1] = u;
    knots_out[s + 2..].copy_from_slice(&spline.knots[s + 1..]);
    let rational = spline.rational();
    for i in 0..=n {
        let q: Weighted = if i + p <= s {
            spline.weighted(i)
        } else if i <= s {
            let (lo, hi) = (spline.knots[i], spline.knots[i + p]);
            // lo ≤ t_s ≤ u ≤ t_{s+1} ≤ hi and lo < hi (the span is not empty).
            let alpha = crate::point::clamp((u - lo) / (hi - lo), 0.0, 1.0);
            combine(spline.weighted(i - 1), spline.weighted(i), alpha, rational)
        } else {
            spline.weighted(i - 1)
        };
        coords_out[2 * i] = q.0.x;
        coords_out[2 * i + 1] = q.0.y;
        if let Some(w) = weights_out.as_deref_mut() {
            w[i] = q.1;
        }
    }
    s
}

/// Checks `u` and the multiplicity rule of [`BSpline::insert_knot`](crate::BSpline::insert_knot).
fn check_insertion(spline: &Spline<'_>, u: f64) -> Result<(), CurveError> {
    check_parameter("u", u, spline.domain())?;
    let multiplicity = knot_multiplicity(spline.knots, u);
    if multiplicity >= spline.degree {
        return Err(CurveError::InsertionMultiplicity {
            u,
            multiplicity,
            degree: spline.degree,
        });
    }
    Ok(())
}

/// The number of non-empty knot spans of the domain: the number of Bézier segments of
/// [`BSpline::bezier_segments`](crate::BSpline::bezier_segments), equal to the number of distinct knot values in
/// `[t_p, t_n]` minus one.
///
/// # Errors
/// The knot errors of [`validate_knots`](crate::validate_knots) (with
/// `n = knots.len() − degree − 1`).
pub fn bezier_segment_count(degree: usize, knots: &[f64]) -> Result<usize, CurveError> {
    let n = validate_knot_vector(degree, knots)?;
    Ok(nonempty_spans(degree, n, knots).count())
}

/// The spans `s` (`degree ≤ s < n`) with `t_s < t_{s+1}`, in order.
pub(super) fn nonempty_spans<'a>(
    degree: usize,
    n: usize,
    knots: &'a [f64],
) -> impl Iterator<Item = usize> + 'a {
    (degree..n).filter(move |&s| knots[s] < knots[s + 1])
}

/// The Bézier control points of span `s` (`[t_s, t_{s+1}] = [a, b]`) into `put(j, point)`:
/// `b_j = blossom(a, …, a, b, …, b)` with `p − j` times `a` and `j` times `b`.
fn bezier_of_span(spline: &Spline<'_>, s: usize, mut put: impl FnMut(usize, Weighted)) {
    let p = spline.degree;
    let (a, b) = (spline.knots[s], spline.knots[s + 1]);
    for j in 0..=p {
        let q = spline.triangle(s, |r| if r <= p - j { a } else { b }, |_, _| {});
        put(j, q);
    }
}

/// One Bézier segment of a [`BSpline`](crate::BSpline), from
/// [`BSpline::bezier_segments`](crate::BSpline::bezier_segments): the (rational)
/// Bézier curve of degree `p`
///
/// ```text
/// B(τ) = Σ_j C(p, j) (1 − τ)^{p−j} τ^j w_j b_j / Σ_j C(p, j) (1 − τ)^{p−j} τ^j w_j,   τ ∈ [0, 1]
/// ```
///
/// equal to the curve on its knot span: `B(τ) = C(start + τ (end − start))`.
#[derive(Clone, Debug, PartialEq)]
pub struct BezierSegment {
    start: f64,
    end: f64,
    points: Vec<Point>,
    weights: Option<Vec<f64>>,
}

impl BezierSegment {
    /// The knot span `(start, end)` of the B-spline curve that the segment covers.
    pub fn span(&self) -> (f64, f64) {
        (self.start, self.end)
    }

    /// The `p + 1` Bézier control points `b_0 … b_p`.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The weights `w_0 … w_p`, `None` for a non-rational curve.
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// `B(τ)` by de Casteljau's algorithm (rational: on the projected points, as the de Boor
    /// steps of [`BSpline::point_at`](crate::BSpline::point_at)).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] (`name: "t"`) unless `τ ∈ [0, 1]`.
    pub fn eval(&self, t: f64) -> Result<Point, CurveError> {
        crate::checks::check_parameter("t", t, (0.0, 1.0))?;
        let rational = self.weights.is_some();
        let mut d = [(Point::ZERO, 1.0); MAX_DEGREE + 1];
        let p = self.degree();
        for (j, slot) in d.iter_mut().enumerate().take(p + 1) {
            *slot = (self.points[j], self.weights.as_ref().map_or(1.0, |w| w[j]));
        }
        for r in 1..=p {
            for j in 0..=p - r {
                d[j] = combine(d[j], d[j + 1], t, rational);
            }
        }
        Ok(d[0].0)
    }
}

/// The knots, control points and weights of the validated `spline` with `u` inserted once
/// (see the module documentation).
///
/// # Errors
/// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`;
/// [`CurveError::InsertionMultiplicity`] if `u` already has multiplicity `≥ degree`.
#[allow(clippy::type_complexity)] // the three arrays of a curve
pub(super) fn inserted(
    spline: &Spline<'_>,
    u: f64,
) -> Result<(Vec<f64>, Vec<f64>, Option<Vec<f64>>), CurveError> {
    check_insertion(spline, u)?;
    let n = spline.n;
    let mut knots = vec![0.0; n + spline.degree + 2];
    let mut coords = vec![0.0; 2 * (n + 1)];
    let mut weights = spline.weights.map(|_| vec![0.0; n + 1]);
    insert(spline, u, &mut knots, &mut coords, weights.as_deref_mut());
    Ok((knots, coords, weights))
}

/// The Bézier segments of the validated `spline`, one per non-empty knot span of the domain, in
/// order: for span `s`, `b_j = blossom(t_s, …, t_s, t_{s+1}, …, t_{s+1})` (`p − j` times
/// `t_s`), which is what inserting every knot of the domain up to multiplicity `p` amounts to.
pub(super) fn bezier_segments(spline: &Spline<'_>) -> Vec<BezierSegment> {
    let p = spline.degree;
    nonempty_spans(p, spline.n, spline.knots)
        .map(|s| {
            let mut points = vec![Point::ZERO; p + 1];
            let mut weights = vec![1.0; p + 1];
            bezier_of_span(spline, s, |j, (point, w)| {
                points[j] = point;
                weights[j] = w;
            });
            BezierSegment {
                start: spline.knots[s],
                end: spline.knots[s + 1],
                points,
                weights: spline.rational().then_some(weights),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::test_splines::{spline, KnotKind, TestSpline};
    use crate::test_util::assert_close;
    use crate::{distinct_knots, BSpline};
    use proptest::prelude::*;

    /// Relative tolerance (relative to the coordinate scale) for points of the same curve
    /// computed through different control polygons (a few dozen convex combinations).
    const SHAPE_REL: f64 = 1e-12;

    /// How many ulps of the knot magnitude a parameter computed as `lo + τ (hi − lo)` may be
    /// off by.
    const PARAMETER_ULPS: f64 = 4.0;

    /// Weights of the same homogeneous points computed two ways, relative.
    const WEIGHT_REL: f64 = 1e-12;

    fn build(s: &TestSpline) -> BSpline {
        BSpline::new(
            s.degree,
            s.knots.clone(),
            s.coords.clone(),
            s.weights.clone(),
        )
        .unwrap_or_else(|e| panic!("{s:?}: {e}"))
    }

    fn ok<T>(r: Result<T, CurveError>, ctx: &str) -> T {
        r.unwrap_or_else(|e| panic!("{ctx}: {e}"))
    }

    /// Asserts that two curves over the same domain agree at 33 parameters.
    fn assert_same_shape(a: &BSpline, b: &BSpline, tol: f64, ctx: &str) {
        assert_eq!(a.domain(), b.domain(), "{ctx}");
        let (lo, hi) = a.domain();
        for j in 0..=32 {
            let u = (lo + (hi - lo) * f64::from(j) / 32.0).min(hi);
            let (p, q) = (ok(a.point_at(u), ctx), ok(b.point_at(u), ctx));
            assert_close(p, q, tol, &format!("{ctx}, u = {u}"));
        }
    }

    #[test]
    fn errors() {
        let knots = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0];
        let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0, 3.0, 1.0];
        let curve = build(&TestSpline {
            degree: 2,
            knots: knots.to_vec(),
            coords: coords.to_vec(),
            weights: None,
        });
        let once = ok(curve.insert_knot(1.0), "insert");
        assert_eq!(once.knots(), [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 2.0]);
        assert_eq!(once.weights(), None);
        assert_eq!(ok(curve.insert_knot(0.5), "insert").knots()[3], 0.5);
        // Multiplicity 2 = degree now: once more is refused; so are the clamped ends.
        let e = once.insert_knot(1.0);
        assert_eq!(
            e,
            Err(CurveError::InsertionMultiplicity {
                u: 1.0,
                multiplicity: 2,
                degree: 2
            })
        );
        assert_eq!(
            e.map_err(|e| e.to_string()),
            Err(
                "cannot insert u = 1: the knot already has multiplicity 2 and may have at \
                 most the degree 2"
                    .to_string()
            )
        );
        for u in [0.0, 2.0] {
            assert!(matches!(
                curve.insert_knot(u),
                Err(CurveError::InsertionMultiplicity {
                    multiplicity: 3,
                    ..
                })
            ));
        }
        assert!(matches!(
            curve.insert_knot(2.5),
            Err(CurveError::ParameterOutOfDomain { .. })
        ));
        let weighted = build(&TestSpline {
            degree: 2,
            knots: knots.to_vec(),
            coords: coords.to_vec(),
            weights: Some(vec![1.0, 2.0, 1.0, 1.0]),
        });
        let inserted = ok(weighted.insert_knot(0.5), "insert");
        assert_eq!(inserted.weights().map(<[f64]>::len), Some(5));
        assert_eq!(bezier_segment_count(2, &knots), Ok(2));
        let seg = curve.bezier_segments();
        assert_eq!(seg.len(), 2);
        assert_eq!(seg[1].span(), (1.0, 2.0));
        assert_eq!(seg[0].degree(), 2);
        assert!(seg[0].eval(1.5).is_err());
    }

    proptest! {
        /// Inserting a knot keeps the shape: n + 1 points, one more knot (after the span of u),
        /// the same curve.
        #[test]
        fn shape_unchanged_by_knot_insertion(s in spline(KnotKind::Any, true), rational: bool, frac in 0.0..=1.0f64, on_knot: bool, knot_index in 0usize..64) {
            let s = if rational { s } else { TestSpline { weights: None, ..s } };
            let c = build(&s);
            let p = s.degree;
            let n = s.n();
            let u = if on_knot { s.knots[p + knot_index % (n - p + 1)] } else { s.param(frac) };
            let ctx = format!("{s:?}, u = {u}");
            let m = crate::knot_multiplicity(&s.knots, u);
            let inserted = c.insert_knot(u);
            if m >= p {
                prop_assert_eq!(inserted, Err(CurveError::InsertionMultiplicity { u, multiplicity: m, degree: p }));
                return Ok(());
            }
            let inserted = ok(inserted, &ctx);
            prop_assert_eq!(inserted.point_count(), n + 1);
            prop_assert_eq!(inserted.knots().len(), s.knots.len() + 1);
            prop_assert_eq!(crate::knot_multiplicity(inserted.knots(), u), m + 1);
            prop_assert!(inserted.knots().windows(2).all(|w| w[0] <= w[1]));
            assert_same_shape(&c, &inserted, SHAPE_REL * s.scale(), &ctx);
            let span = ok(c.find_span(u), &ctx);
            prop_assert_eq!(inserted.knots()[span + 1], u);
            prop_assert_eq!(&inserted.knots()[..=span], &s.knots[..=span]);
            prop_assert_eq!(&inserted.knots()[span + 2..], &s.knots[span + 1..]);
        }

        /// Inserting u until it has multiplicity p makes the curve pass through a control point
        /// there (the reason clamped ends touch P_0 and P_{n−1}).
        #[test]
        fn multiplicity_degree_interpolates_a_control_point(s in spline(KnotKind::Any, true), frac in 0.0..=1.0f64) {
            let mut c = build(&s);
            let u = s.param(frac);
            let target = ok(c.point_at(u), "point");
            while crate::knot_multiplicity(c.knots(), u) < s.degree {
                c = ok(c.insert_knot(u), "insert");
            }
            let best = c.control_points().iter().map(|q| q.distance(target)).fold(f64::INFINITY, f64::min);
            prop_assert!(best <= SHAPE_REL * s.scale(), "{:?}, u = {}: nearest control point at {}", s, u, best);
        }

        /// The Bézier segments reproduce the curve on their spans, join up where the curve is
        /// continuous, and are exactly what inserting every knot of the domain up to
        /// multiplicity p gives.
        #[test]
        fn bezier_decomposition_equals_the_curve(s in spline(KnotKind::Any, true), rational: bool, tau in 0.0..=1.0f64) {
            let s = if rational { s } else { TestSpline { weights: None, ..s } };
            let c = build(&s);
            let p = s.degree;
            let segments = c.bezier_segments();
            prop_assert_eq!(Ok(segments.len()), bezier_segment_count(p, &s.knots));
            let (a, b) = s.domain();
            let inside = distinct_knots(&s.knots).iter().filter(|(t, _)| *t >= a && *t <= b).count();
            prop_assert_eq!(segments.len(), inside - 1);
            let tol = SHAPE_REL * s.scale();
            for (k, seg) in segments.iter().enumerate() {
                let (lo, hi) = seg.span();
                let u = (lo + tau * (hi - lo)).min(hi);
                let q = ok(seg.eval(tau), "eval");
                // Evaluate on the segment's own span (at its end, from the left).
                let side = if tau == 1.0 { crate::Side::Left } else { crate::Side::Right };
                let expected = ok(c.derivative_limit(u, 0, side), "curve");
                // u = lo + τ (hi − lo) is rounded: allow |C′| times a few ulps of the knots.
                let speed = ok(c.derivative_limit(u, 1, side), "speed").max_abs();
                let param_tol = PARAMETER_ULPS * f64::EPSILON * (lo.abs() + hi.abs()) * speed;
                assert_close(q, expected, tol + param_tol, &format!("{s:?}, segment {k}, tau = {tau}"));
            }
            // Literal knot insertion: every knot value of the domain to multiplicity p.
            let mut refined = c.clone();
            for (t, _) in distinct_knots(&s.knots) {
                if t < a || t > b {
                    continue;
                }
                while crate::knot_multiplicity(refined.knots(), t) < p {
                    refined = ok(refined.insert_knot(t), "refine");
                }
            }
            let rk = refined.knots().to_vec();
            let rn = refined.point_count();
            let pts = refined.control_points();
            let spans: Vec<usize> = (p..rn).filter(|&i| rk[i] < rk[i + 1]).collect();
            prop_assert_eq!(spans.len(), segments.len());
            for (seg, &i) in segments.iter().zip(&spans) {
                for (j, q) in seg.points().iter().enumerate() {
                    assert_close(*q, pts[i - p + j], tol, &format!("{s:?}: refined span {i}, point {j}"));
                    if let (Some(ws), Some(rw)) = (seg.weights(), refined.weights()) {
                        prop_assert!((ws[j] - rw[i - p + j]).abs() <= WEIGHT_REL * rw[i - p + j], "{:?}: weight {} vs {}", s, ws[j], rw[i - p + j]);
                    }
                }
            }
            // Neighbours join: the end of one segment is the start of the next at every knot
            // of multiplicity ≤ p (all interior knots here).
            for pair in segments.windows(2) {
                let (end, start) = (pair[0].points()[p], pair[1].points()[0]);
                assert_close(end, start, tol, &format!("{s:?}: join at {}", pair[0].span().1));
            }
        }
    }
}
