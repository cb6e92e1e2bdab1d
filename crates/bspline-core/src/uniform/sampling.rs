//! Evaluating the uniform cubic curve at the evenly spaced parameters `u = j / per_segment`: points (by
//! Horner's rule or forward differences), curvature-comb teeth and basis functions.
//!
//! Every sampling has `segment_count · per_segment + 1` entries. Besides the `Vec`-returning
//! methods there are `…_into` methods that write any window of entries into a caller's slice, so
//! that a caller (the wasm bindings) can stream a large output through a small buffer that stays
//! in cache; [`SampleCursor`] does the same for curve points, keeping the state of the forward
//! differences between windows so that the result does not depend on the window size.

use super::forward_diff::ForwardDifferences;
use super::segment::CubicSegment;
use crate::checks::check_parameter;
use crate::error::CurveError;
use crate::point::Point;
use crate::sampling::{sample_total, SampleCursor, SampleMethod};
use crate::UniformCubicBSpline;

/// The largest `per_segment` whose parameters `t = j / per_segment` a cursor tabulates (32 KiB);
/// beyond it each `t` is divided out where it is used.
const PARAMETER_TABLE_MAX: usize = 4096;

/// Writes `Q(t)` for each `t` of `ts` into `out` (interleaved), by Horner's rule with the same
/// operations (and so the same rounding) as [`CubicSegment::eval`], x and y in one SIMD
/// register where the target has them.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
fn horner_run(segment: &CubicSegment, ts: impl Iterator<Item = f64>, out: &mut [f64]) {
    use core::arch::wasm32::{
        f64x2, f64x2_add, f64x2_extract_lane as lane, f64x2_mul, f64x2_splat,
    };
    let [ax, bx, cx, dx] = segment.x;
    let [ay, by, cy, dy] = segment.y;
    let (a, b, c, d) = (f64x2(ax, ay), f64x2(bx, by), f64x2(cx, cy), f64x2(dx, dy));
    for (pair, t) in out.chunks_exact_mut(2).zip(ts) {
        let t = f64x2_splat(t);
        let p = f64x2_add(
            f64x2_mul(f64x2_add(f64x2_mul(f64x2_add(f64x2_mul(a, t), b), t), c), t),
            d,
        );
        pair[0] = lane::<0>(p);
        pair[1] = lane::<1>(p);
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
fn horner_run(segment: &CubicSegment, ts: impl Iterator<Item = f64>, out: &mut [f64]) {
    let [ax, bx, cx, dx] = segment.x;
    let [ay, by, cy, dy] = segment.y;
    for (pair, t) in out.chunks_exact_mut(2).zip(ts) {
        pair[0] = ((ax * t + bx) * t + cx) * t + dx;
        pair[1] = ((ay * t + by) * t + cy) * t + dy;
    }
}

/// `Q(j / per)` for `j = first, first + 1, …` into `out`, the parameters from `table` when it
/// holds them.
fn horner_at(segment: &CubicSegment, table: &[f64], first: usize, per: usize, out: &mut [f64]) {
    if table.len() == per {
        horner_run(segment, table[first..].iter().copied(), out);
    } else {
        let step = per as f64;
        horner_run(segment, (first..).map(|j| j as f64 / step), out);
    }
}

fn differences_run(differences: &mut ForwardDifferences, out: &mut [f64]) {
    differences.fill(out);
}

impl UniformCubicBSpline {
    /// `segment_count · per_segment + 1`, the number of entries of every sampling at
    /// `u = j / per_segment` (points, comb, basis functions).
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the count exceeds
    /// [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS).
    pub fn sample_total(&self, per_segment: usize) -> Result<usize, CurveError> {
        sample_total(self.segment_count(), per_segment)
    }

    /// The parameter `u_j = j / per_segment` (the last one, `j = segment_count · per_segment`,
    /// exactly `segment_count`).
    fn sample_parameter(&self, j: usize, per_segment: usize) -> f64 {
        (j as f64 / per_segment as f64).min(self.segment_count() as f64)
    }

    /// The parameters `u = j / per_segment`, `j = 0 … segment_count · per_segment` (the last one
    /// exactly `segment_count`).
    ///
    /// # Errors
    /// As [`sample`](Self::sample) for `per_segment`.
    pub fn sample_parameters(
        &self,
        per_segment: usize,
    ) -> Result<impl Iterator<Item = f64> + '_, CurveError> {
        let total = self.sample_total(per_segment)?;
        Ok((0..total).map(move |j| self.sample_parameter(j, per_segment)))
    }

    /// Starts a sampling of `segment_count · per_segment + 1` curve points at
    /// `u = j / per_segment` (see [`sample`](Self::sample) for the method and the end point).
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] as for [`sample`](Self::sample).
    pub fn sample_cursor(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<SampleCursor, CurveError> {
        let parameters = if method == SampleMethod::Direct && per_segment <= PARAMETER_TABLE_MAX {
            (0..per_segment)
                .map(|j| j as f64 / per_segment as f64)
                .collect()
        } else {
            Vec::new()
        };
        crate::curve::start_sampling(self, per_segment, method, parameters)
    }

    /// Writes the next points of `cursor`'s sampling into `out` (interleaved `[x, y, …]`, as many
    /// as fit in `out.len() / 2` and remain) and returns how many it wrote. The points do not
    /// depend on how the sampling is split into calls. A cursor made for a curve with another
    /// number of segments writes nothing (returns 0).
    pub fn sample_next(&self, cursor: &mut SampleCursor, out: &mut [f64]) -> usize {
        let segments = self.segments();
        if segments.len() != cursor.segments {
            return 0;
        }
        let per = cursor.per_segment;
        let capacity = out.len() / 2;
        let mut written = 0;
        while written < capacity && cursor.next < cursor.total {
            let index = cursor.next;
            if index == cursor.total - 1 {
                // The end point: Q_last(1), or for a closed curve exactly the first point.
                let dst = &mut out[2 * written..2 * written + 2];
                match (self.is_closed(), cursor.method) {
                    (true, SampleMethod::Direct) => horner_at(&segments[0], &[], 0, per, dst),
                    (true, SampleMethod::ForwardDifferences) => {
                        differences_run(&mut ForwardDifferences::new(&segments[0], per), dst);
                    }
                    (false, _) => {
                        let last = segments[segments.len() - 1].eval(1.0);
                        dst.copy_from_slice(&[last.x, last.y]);
                    }
                }
                written += 1;
                cursor.next += 1;
                continue;
            }
            let (k, j) = (index / per, index % per);
            // From the four points rather than the cached coefficients: the same numbers (the
            // cache is made this way), but a quarter of the memory read when few samples per
            // segment make the sampling memory-bound.
            let segment = CubicSegment::from_control_points(self.control_points(k));
            let count = (per - j).min(capacity - written);
            let dst = &mut out[2 * written..2 * (written + count)];
            match cursor.method {
                SampleMethod::Direct => {
                    horner_at(&segment, &cursor.parameters, j, per, dst);
                }
                SampleMethod::ForwardDifferences => {
                    let differences = cursor.differences.get_or_insert_with(|| {
                        let mut d = ForwardDifferences::new(&segment, per);
                        // Only a cursor resumed mid-segment without its state gets here with j > 0.
                        for _ in 0..j {
                            d.next();
                        }
                        d
                    });
                    differences_run(differences, dst);
                    if j + count == per {
                        cursor.differences = None;
                    }
                }
            }
            written += count;
            cursor.next += count;
        }
        written
    }

    /// `segment_count · per_segment + 1` curve points at `u = j / per_segment`,
    /// `j = 0 … segment_count · per_segment`.
    ///
    /// Each segment is evaluated from its own coefficients at `t = i / per_segment`,
    /// `i = 0 … per_segment − 1`, by Horner's rule ([`SampleMethod::Direct`]) or by
    /// [`ForwardDifferences`] restarted at every segment; the final point is `Q_last(1)` by
    /// Horner's rule, and for a closed curve it is set exactly equal to the first point.
    ///
    /// # Errors
    /// [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the output would have more
    /// than [`MAX_SAMPLE_POINTS`](crate::MAX_SAMPLE_POINTS) points.
    pub fn sample(
        &self,
        per_segment: usize,
        method: SampleMethod,
    ) -> Result<Vec<Point>, CurveError> {
        let mut cursor = self.sample_cursor(per_segment, method)?;
        let mut flat = vec![0.0; 2 * cursor.total()];
        self.sample_next(&mut cursor, &mut flat);
        Ok(flat
            .chunks_exact(2)
            .map(|c| Point::new(c[0], c[1]))
            .collect())
    }

    /// The basis function `N_i` of control point `i` (its weight [`basis_weight`](Self::basis_weight))
    /// at every `u` of [`sample_parameters`](Self::sample_parameters): a bump over the (at most
    /// four) segments that `P_i` affects, zero elsewhere.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] for `i`; as [`sample`](Self::sample) for `per_segment`.
    pub fn basis_function(&self, i: usize, per_segment: usize) -> Result<Vec<f64>, CurveError> {
        let mut out = vec![0.0; self.sample_total(per_segment)?];
        self.basis_function_into(i, per_segment, 0, &mut out)?;
        Ok(out)
    }

    /// Entries `first, first + 1, …` of [`basis_function`](Self::basis_function) into `out`, as
    /// many as fit and remain; returns how many.
    ///
    /// # Errors
    /// As [`basis_function`](Self::basis_function).
    pub fn basis_function_into(
        &self,
        i: usize,
        per_segment: usize,
        first: usize,
        out: &mut [f64],
    ) -> Result<usize, CurveError> {
        let total = self.sample_total(per_segment)?;
        let count = out.len().min(total.saturating_sub(first));
        for (slot, j) in out.iter_mut().zip(first..first + count) {
            *slot = self.basis_weight(i, self.sample_parameter(j, per_segment))?;
        }
        Ok(count)
    }

    /// The teeth of a curvature comb: for each `u = j / per_segment`, `j = 0 … segment_count ·
    /// per_segment`, the curve point `Q(u)` and the tip `Q(u) + scale · κ(u) · N(u)`, where `N` is
    /// the unit normal (`Q′` turned a quarter turn counter-clockwise in a y-up frame) and `κ` is
    /// [`curvature_at`](Self::curvature_at). A comb that changes smoothly across the knots shows
    /// C² continuity (κ depends on Q′ and Q″). Where `Q′` vanishes, or where the tip would not be a
    /// finite number (an enormous `scale`), the tip is the curve point itself (no tooth).
    ///
    /// # Errors
    /// As [`sample`](Self::sample) for `per_segment`.
    pub fn curvature_comb(
        &self,
        per_segment: usize,
        scale: f64,
    ) -> Result<Vec<(Point, Point)>, CurveError> {
        let mut flat = vec![0.0; 4 * self.sample_total(per_segment)?];
        self.curvature_comb_into(per_segment, scale, 0, &mut flat)?;
        Ok(flat
            .chunks_exact(4)
            .map(|c| (Point::new(c[0], c[1]), Point::new(c[2], c[3])))
            .collect())
    }

    /// Teeth `first, first + 1, …` of [`curvature_comb`](Self::curvature_comb) into `out` as
    /// `[x, y, tipX, tipY, …]`, as many as fit in `out.len() / 4` and remain; returns how many.
    ///
    /// # Errors
    /// As [`curvature_comb`](Self::curvature_comb); [`CurveError::ParameterOutOfDomain`]
    /// (`name: "scale"`) for a scale that is not finite.
    pub fn curvature_comb_into(
        &self,
        per_segment: usize,
        scale: f64,
        first: usize,
        out: &mut [f64],
    ) -> Result<usize, CurveError> {
        let total = self.sample_total(per_segment)?;
        check_parameter("scale", scale, (-f64::MAX, f64::MAX))?;
        let count = (out.len() / 4).min(total.saturating_sub(first));
        for (tooth, j) in out.chunks_exact_mut(4).zip(first..first + count) {
            let u = self.sample_parameter(j, per_segment);
            let (p, tip) = self.comb_tooth(u, scale)?;
            tooth.copy_from_slice(&[p.x, p.y, tip.x, tip.y]);
        }
        Ok(count)
    }

    /// The coefficients of segments `first, first + 1, …` into `out`, 8 numbers each
    /// (`[ax, bx, cx, dx, ay, by, cy, dy]`, see [`CubicSegment`]), as many as fit and remain;
    /// returns how many segments (0 when `first ≥ segment_count`).
    pub fn coefficients_into(&self, first: usize, out: &mut [f64]) -> usize {
        let rest = self.segments().get(first..).unwrap_or(&[]);
        let count = (out.len() / 8).min(rest.len());
        for (slot, segment) in out.chunks_exact_mut(8).zip(rest) {
            slot[..4].copy_from_slice(&segment.x);
            slot[4..].copy_from_slice(&segment.y);
        }
        count
    }

    fn comb_tooth(&self, u: f64, scale: f64) -> Result<(Point, Point), CurveError> {
        let p = self.point_at(u)?;
        let d = self.derivative_at(u, 1)?;
        let kappa = self.curvature_at(u)?;
        let speed = d.x.hypot(d.y);
        if !(speed > 0.0 && speed.is_finite()) {
            return Ok((p, p));
        }
        let length = kappa * scale;
        let tip = Point::new(p.x - d.y / speed * length, p.y + d.x / speed * length);
        Ok((p, if tip.is_finite() { tip } else { p }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{curve, ok, square};
    use crate::MAX_SAMPLE_POINTS;

    fn wavy(n: usize, closed: bool) -> UniformCubicBSpline {
        let points = (0..n)
            .map(|i| Point::new(i as f64 * 10.0, ((i * 7) % 5) as f64 * 3.0 - 1e-3))
            .collect();
        UniformCubicBSpline::new(points, closed).expect("valid curve")
    }

    /// Streaming through windows of any size gives exactly the points of one big window.
    #[test]
    fn sample_next_does_not_depend_on_the_window_size() {
        for closed in [false, true] {
            let curve = wavy(9, closed);
            for method in [SampleMethod::Direct, SampleMethod::ForwardDifferences] {
                for per in [1, 3, 7, 16] {
                    let whole = curve.sample(per, method).expect("valid count");
                    for window in [1, 2, 5, 16, 1000] {
                        let mut cursor = curve.sample_cursor(per, method).expect("valid");
                        let mut got = Vec::new();
                        let mut buffer = vec![f64::NAN; 2 * window];
                        while !cursor.is_done() {
                            let n = curve.sample_next(&mut cursor, &mut buffer);
                            assert!(n > 0, "no progress");
                            got.extend_from_slice(&buffer[..2 * n]);
                        }
                        let flat: Vec<f64> = whole.iter().flat_map(|p| [p.x, p.y]).collect();
                        assert_eq!(got.len(), flat.len());
                        for (a, b) in got.iter().zip(&flat) {
                            assert_eq!(
                                a.to_bits(),
                                b.to_bits(),
                                "closed {closed} {method:?} per {per} window {window}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn windows_of_comb_and_basis_match_the_whole() {
        let curve = wavy(8, false);
        let comb = curve.curvature_comb(5, 2.0).expect("valid");
        let mut window = [0.0; 12];
        let n = curve
            .curvature_comb_into(5, 2.0, 4, &mut window)
            .expect("valid");
        assert_eq!(n, 3);
        assert_eq!(window[0], comb[4].0.x);
        assert_eq!(window[11], comb[6].1.y);
        let basis = curve.basis_function(3, 5).expect("valid");
        let mut tail = [0.0; 8];
        let n = curve
            .basis_function_into(3, 5, basis.len() - 2, &mut tail)
            .expect("valid");
        assert_eq!(n, 2);
        assert_eq!(&tail[..2], &basis[basis.len() - 2..]);
        assert!(curve
            .curvature_comb_into(5, f64::NAN, 0, &mut window)
            .is_err());
    }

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
}
