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

use crate::bspline::{combine, Spline, Weighted};
use crate::bspline_basis::check_len;
use crate::knots::{check_parameter, knot_multiplicity, validate_knot_vector, Side, MAX_DEGREE};
use crate::BSpline;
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

/// Checks `u` and the multiplicity rule of [`bspline_insert_knot_into`].
fn check_insertion(spline: &Spline<'_>, u: f64) -> Result<(), CurveError> {
    check_parameter(u, spline.domain())?;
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

/// Inserts the knot `u` once (Boehm's algorithm, see the module documentation): the same
/// curve, with `n + 1` control points into `coords_out` (`2(n + 1)` coordinates),
/// `n + degree + 2` knots into `knots_out`, and `n + 1` weights into `weights_out` (all 1 for
/// a non-rational curve). Returns the span `s` of `u`; the new knot is `knots_out[s + 1]` and
/// only the control points `s − p + 1 … s` are new (`Q_i = P_i` before them and `P_{i−1}`
/// after).
///
/// `u` may be any parameter of the domain `[t_p, t_n]` whose multiplicity stays at most the
/// degree (multiplicity `p` already makes the curve pass through a control point there: at a
/// clamped end, or an interior knot inserted `p` times).
///
/// # Errors
/// As [`validate_bspline`](crate::validate_bspline);
/// [`CurveError::ParameterOutOfDomain`] (`name: "u"`) unless `u ∈ [t_p, t_n]`;
/// [`CurveError::InsertionMultiplicity`] if `u` already is a knot of multiplicity `≥ degree`;
/// [`CurveError::BufferLength`] for an output of the wrong length (`weights_out` must be
/// given, with `n + 1` entries, when the curve has weights).
///
/// ```
/// use bspline_core::{bspline_insert_knot_into, bspline_point_at};
/// let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
/// let coords = [0.0, 0.0, 1.0, 2.0, 2.0, 0.0];
/// let (mut k, mut c) = ([0.0; 7], [0.0; 8]);
/// bspline_insert_knot_into(2, &knots, &coords, None, 0.5, &mut k, &mut c, None)?;
/// assert_eq!(k, [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]);
/// assert_eq!(c, [0.0, 0.0, 0.5, 1.0, 1.5, 1.0, 2.0, 0.0]);
/// let (a, b) = (bspline_point_at(2, &knots, &coords, None, 0.3)?, bspline_point_at(2, &k, &c, None, 0.3)?);
/// assert!(a.distance(b) < 1e-15);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
#[allow(clippy::too_many_arguments)] // positional slices, one per array of the boundary
pub fn bspline_insert_knot_into(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    u: f64,
    knots_out: &mut [f64],
    coords_out: &mut [f64],
    weights_out: Option<&mut [f64]>,
) -> Result<usize, CurveError> {
    let spline = Spline::new(degree, knots, coords, weights)?;
    check_insertion(&spline, u)?;
    let n = spline.n;
    check_len("knots_out", knots_out.len(), n + degree + 2)?;
    check_len("coords_out", coords_out.len(), 2 * (n + 1))?;
    match (&weights_out, spline.rational()) {
        (Some(w), _) => check_len("weights_out", w.len(), n + 1)?,
        (None, true) => check_len("weights_out", 0, n + 1)?,
        (None, false) => {}
    }
    Ok(insert(&spline, u, knots_out, coords_out, weights_out))
}

/// The non-empty knot spans of the domain: the number of Bézier segments of
/// [`bspline_bezier_segments_into`], equal to the number of distinct knot values in
/// `[t_p, t_n]` minus one.
///
/// # Errors
/// The knot errors of [`validate_knots`](crate::validate_knots) (with
/// `n = knots.len() − degree − 1`).
pub fn bezier_segment_count(degree: usize, knots: &[f64]) -> Result<usize, CurveError> {
    let n = validate_knot_vector(degree, knots)?;
    Ok(nonempty_spans(degree, n, knots).count())
}

fn nonempty_spans<'a>(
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

/// The curve as Bézier segments: for each non-empty knot span `[t_s, t_{s+1}]` of the domain, in
/// order, the `degree + 1` control points of the Bézier curve (rational: with its weights)
/// `B(τ) = C(t_s + τ (t_{s+1} − t_s))`, `τ ∈ [0, 1]`; segment `k` occupies points
/// `k(p + 1) … k(p + 1) + p` of `coords_out` and entries `k(p + 1) …` of `weights_out` (all 1
/// for a non-rational curve). Neighbouring segments share their end point (up to rounding)
/// wherever the curve is continuous. Returns the number of segments,
/// [`bezier_segment_count`].
///
/// These are the control points that inserting every knot of the domain until it has
/// multiplicity `degree` produces; they are computed span by span as blossom values
/// `b_j = C[t_s^{p−j}, t_{s+1}^j]` (the de Boor triangle with `p − j` levels at `t_s` and `j`
/// at `t_{s+1}`, which is what those insertions amount to), `O(p³)` per span, no allocation.
///
/// # Errors
/// As [`validate_bspline`](crate::validate_bspline), and [`CurveError::BufferLength`] unless
/// `coords_out.len() == 2·S·(p + 1)` and `weights_out` (required when the curve has weights)
/// has `S·(p + 1)` entries, `S` = [`bezier_segment_count`].
///
/// ```
/// use bspline_core::bspline_bezier_segments_into;
/// // A uniform quadratic with 3 points has one span, [2, 3]: its Bézier points are the
/// // midpoints of the polygon's legs around the middle point.
/// let knots = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
/// let coords = [0.0, 0.0, 2.0, 2.0, 4.0, 0.0];
/// let mut out = [0.0; 6];
/// assert_eq!(bspline_bezier_segments_into(2, &knots, &coords, None, &mut out, None)?, 1);
/// assert_eq!(out, [1.0, 1.0, 2.0, 2.0, 3.0, 1.0]);
/// # Ok::<(), bspline_core::CurveError>(())
/// ```
pub fn bspline_bezier_segments_into(
    degree: usize,
    knots: &[f64],
    coords: &[f64],
    weights: Option<&[f64]>,
    coords_out: &mut [f64],
    mut weights_out: Option<&mut [f64]>,
) -> Result<usize, CurveError> {
    let spline = Spline::new(degree, knots, coords, weights)?;
    let segments = nonempty_spans(degree, spline.n, knots).count();
    let len = segments * (degree + 1);
    check_len("coords_out", coords_out.len(), 2 * len)?;
    match (&weights_out, spline.rational()) {
        (Some(w), _) => check_len("weights_out", w.len(), len)?,
        (None, true) => check_len("weights_out", 0, len)?,
        (None, false) => {}
    }
    for (k, s) in nonempty_spans(degree, spline.n, knots).enumerate() {
        bezier_of_span(&spline, s, |j, (point, w)| {
            let i = k * (degree + 1) + j;
            coords_out[2 * i] = point.x;
            coords_out[2 * i + 1] = point.y;
            if let Some(out) = weights_out.as_deref_mut() {
                out[i] = w;
            }
        });
    }
    Ok(segments)
}

/// One Bézier segment of a [`BSpline`], from [`BSpline::bezier_segments`]: the (rational)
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
    /// steps of [`bspline_point_at`](crate::bspline_point_at)).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] (`name: "t"`) unless `τ ∈ [0, 1]`.
    pub fn eval(&self, t: f64) -> Result<Point, CurveError> {
        crate::point::check_unit_parameter(t)?;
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

impl BSpline {
    /// The same curve with the knot `u` inserted once, as [`bspline_insert_knot_into`]:
    /// `n + 1` control points, `n + degree + 2` knots (and weights if the curve has them).
    ///
    /// # Errors
    /// [`CurveError::ParameterOutOfDomain`] unless `u ∈ [t_p, t_n]`;
    /// [`CurveError::InsertionMultiplicity`] if `u` already has multiplicity `≥ degree`.
    pub fn insert_knot(&self, u: f64) -> Result<BSpline, CurveError> {
        let spline = self.spline();
        check_insertion(&spline, u)?;
        let n = spline.n;
        let mut knots = vec![0.0; n + self.degree() + 2];
        let mut coords = vec![0.0; 2 * (n + 1)];
        let mut weights = self.weights().map(|_| vec![0.0; n + 1]);
        insert(&spline, u, &mut knots, &mut coords, weights.as_deref_mut());
        // The result satisfies every check again (same shape, one more knot of multiplicity
        // ≤ degree, weights convex combinations of valid weights).
        BSpline::new(self.degree(), knots, coords, weights)
    }

    /// The curve as Bézier segments, one per non-empty knot span of the domain, in order (see
    /// [`bspline_bezier_segments_into`]).
    pub fn bezier_segments(&self) -> Vec<BezierSegment> {
        let spline = self.spline();
        let p = self.degree();
        nonempty_spans(p, spline.n, self.knots())
            .map(|s| {
                let mut points = vec![Point::ZERO; p + 1];
                let mut weights = vec![1.0; p + 1];
                bezier_of_span(&spline, s, |j, (point, w)| {
                    points[j] = point;
                    weights[j] = w;
                });
                BezierSegment {
                    start: self.knots()[s],
                    end: self.knots()[s + 1],
                    points,
                    weights: spline.rational().then_some(weights),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::distinct_knots;
    use crate::test_splines::{spline, KnotKind, TestSpline};
    use crate::test_util::assert_close;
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
        let (mut k, mut c, mut w) = ([0.0; 8], [0.0; 10], [0.0; 5]);
        let insert = |u, k: &mut [f64], c: &mut [f64], w: Option<&mut [f64]>, weights| {
            bspline_insert_knot_into(2, &knots, &coords, weights, u, k, c, w)
        };
        assert_eq!(insert(0.5, &mut k, &mut c, None, None), Ok(2));
        assert_eq!(insert(1.0, &mut k, &mut c, Some(&mut w), None), Ok(3));
        assert_eq!(w, [1.0; 5]);
        assert_eq!(insert(1.0, &mut k, &mut c, None, None), Ok(3));
        assert_eq!(k, [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 2.0]);
        // Multiplicity 2 = degree now: once more is refused; so are the clamped ends.
        let mut k2 = [0.0; 9];
        let mut c2 = [0.0; 12];
        let e = bspline_insert_knot_into(2, &k, &c, None, 1.0, &mut k2, &mut c2, None);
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
                insert(u, &mut k, &mut c, None, None),
                Err(CurveError::InsertionMultiplicity {
                    multiplicity: 3,
                    ..
                })
            ));
        }
        assert!(matches!(
            insert(2.5, &mut k, &mut c, None, None),
            Err(CurveError::ParameterOutOfDomain { .. })
        ));
        assert_eq!(
            insert(0.5, &mut k[..7], &mut c, None, None),
            Err(CurveError::BufferLength {
                name: "knots_out",
                len: 7,
                expected: 8
            })
        );
        assert_eq!(
            insert(0.5, &mut k, &mut c[..9], None, None),
            Err(CurveError::BufferLength {
                name: "coords_out",
                len: 9,
                expected: 10
            })
        );
        let weights = [1.0, 2.0, 1.0, 1.0];
        assert_eq!(
            insert(0.5, &mut k, &mut c, None, Some(&weights)),
            Err(CurveError::BufferLength {
                name: "weights_out",
                len: 0,
                expected: 5
            })
        );
        let mut out = [0.0; 11];
        assert_eq!(bezier_segment_count(2, &knots), Ok(2));
        assert_eq!(
            bspline_bezier_segments_into(2, &knots, &coords, None, &mut out, None),
            Err(CurveError::BufferLength {
                name: "coords_out",
                len: 11,
                expected: 12
            })
        );
        let seg = build(&TestSpline {
            degree: 2,
            knots: knots.to_vec(),
            coords: coords.to_vec(),
            weights: None,
        })
        .bezier_segments();
        assert_eq!(seg.len(), 2);
        assert_eq!(seg[1].span(), (1.0, 2.0));
        assert_eq!(seg[0].degree(), 2);
        assert!(seg[0].eval(1.5).is_err());
    }

    proptest! {
        /// Inserting a knot keeps the shape: n + 1 points, one more knot, the same curve; the
        /// slice function and the struct method agree.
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
            let mut k = vec![0.0; n + p + 2];
            let mut xy = vec![0.0; 2 * (n + 1)];
            let mut w = vec![0.0; n + 1];
            let span = bspline_insert_knot_into(p, &s.knots, &s.coords, s.weights.as_deref(), u, &mut k, &mut xy, Some(&mut w));
            prop_assert_eq!(span, c.find_span(u));
            prop_assert_eq!(&k[..], inserted.knots());
            prop_assert_eq!(&xy[..], inserted.coords());
            prop_assert_eq!(Some(&w[..]), inserted.weights().or(Some(&[1.0; 64][..n + 1])));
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
            // The flat form holds the same points and weights.
            let len = segments.len() * (p + 1);
            let mut xy = vec![0.0; 2 * len];
            let mut w = vec![0.0; len];
            let w_in = s.weights.as_deref();
            prop_assert_eq!(bspline_bezier_segments_into(p, &s.knots, &s.coords, w_in, &mut xy, Some(&mut w)), Ok(segments.len()));
            for (k, seg) in segments.iter().enumerate() {
                for (j, q) in seg.points().iter().enumerate() {
                    let i = k * (p + 1) + j;
                    prop_assert_eq!(Point::new(xy[2 * i], xy[2 * i + 1]), *q);
                    prop_assert_eq!(w[i], seg.weights().map_or(1.0, |ws| ws[j]));
                }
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
