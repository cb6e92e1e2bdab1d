//! Evaluation of a segment at equally spaced parameters by forward differences.

use crate::{CubicSegment, Point};

/// An iterator over the `steps + 1` points `Q(j/steps)`, `j = 0..=steps`, of one segment,
/// computed by forward differences: with `h = 1/steps` and `Q(t) = a t³ + b t² + c t + d`,
///
/// ```text
/// Q₀ = d,   Δ₁ = a h³ + b h² + c h,   Δ₂ = 6a h³ + 2b h²,   Δ₃ = 6a h³
/// Q_{j+1} = Q_j + Δ₁,  Δ₁ += Δ₂,  Δ₂ += Δ₃
/// ```
///
/// i.e. three additions per coordinate per point after the setup. The sums run relative to the
/// start point, `Q_j = d + (Δ-sum)`, which costs one more addition per output point but keeps
/// small steps from being rounded away against a large `d` (a curve of size 1000 at offset
/// 1e12 sampled with 2 000 000 steps would otherwise drift by dozens of units). The first
/// point is exactly `Q(0)`; the others are exact up to rounding, and the last one is *not*
/// snapped to `Q(1)`: it is what the differences give (the rounding error grows about linearly
/// with `steps`, `steps · ε` relative to the scale of `a`, `b`, `c`, plus `ε |d|`).
///
/// `steps == 0` yields only the start point `Q(0)`.
#[derive(Clone, Debug)]
pub struct ForwardDifferences {
    /// `Q(0) = d`.
    origin: Point,
    /// `Q(t_j) − d`, accumulated from the differences (starts at −0 so that `origin + offset`
    /// is bit-for-bit `origin` at j = 0, whatever the sign of a zero coordinate).
    offset: Point,
    d1: Point,
    d2: Point,
    d3: Point,
    remaining: usize,
}

impl ForwardDifferences {
    /// Prepares the differences for `steps` equal steps over `t ∈ [0, 1]` (`steps + 1` points;
    /// `steps == 0` gives the single point `Q(0)`).
    pub fn new(segment: &CubicSegment, steps: usize) -> Self {
        let h = if steps == 0 { 0.0 } else { 1.0 / steps as f64 };
        let (h2, h3) = (h * h, h * h * h);
        let diffs = |c: &[f64; 4]| {
            (
                c[0] * h3 + c[1] * h2 + c[2] * h,
                6.0 * c[0] * h3 + 2.0 * c[1] * h2,
                6.0 * c[0] * h3,
            )
        };
        let (x1, x2, x3) = diffs(&segment.x);
        let (y1, y2, y3) = diffs(&segment.y);
        ForwardDifferences {
            origin: Point::new(segment.x[3], segment.y[3]),
            offset: Point::new(-0.0, -0.0),
            d1: Point::new(x1, y1),
            d2: Point::new(x2, y2),
            d3: Point::new(x3, y3),
            remaining: steps.saturating_add(1),
        }
    }
}

impl ForwardDifferences {
    /// Writes the next points into `out` (interleaved `[x, y, …]`, as many as fit in
    /// `out.len() / 2` and remain) and returns how many: the same points, bit for bit, as that
    /// many calls of [`next`](Iterator::next), in a loop that keeps x and y in one SIMD register
    /// where the target has them.
    pub fn fill(&mut self, out: &mut [f64]) -> usize {
        let count = (out.len() / 2).min(self.remaining);
        if count == 0 {
            return 0;
        }
        // All but the last point advance the differences; the last one advances them only if
        // more points remain after it (exactly as `next` does).
        let advancing = if count < self.remaining {
            count
        } else {
            count - 1
        };
        let (head, tail) = out[..2 * count].split_at_mut(2 * advancing);
        self.fill_advancing(head);
        if !tail.is_empty() {
            let p = self.origin + self.offset;
            tail.copy_from_slice(&[p.x, p.y]);
        }
        self.remaining -= count;
        count
    }

    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    fn fill_advancing(&mut self, out: &mut [f64]) {
        use core::arch::wasm32::{f64x2, f64x2_add, f64x2_extract_lane as lane};
        let v = |p: Point| f64x2(p.x, p.y);
        let (origin, d3) = (v(self.origin), v(self.d3));
        let (mut offset, mut d1, mut d2) = (v(self.offset), v(self.d1), v(self.d2));
        for pair in out.chunks_exact_mut(2) {
            let p = f64x2_add(origin, offset);
            pair[0] = lane::<0>(p);
            pair[1] = lane::<1>(p);
            offset = f64x2_add(offset, d1);
            d1 = f64x2_add(d1, d2);
            d2 = f64x2_add(d2, d3);
        }
        let p = |v| Point::new(lane::<0>(v), lane::<1>(v));
        (self.offset, self.d1, self.d2) = (p(offset), p(d1), p(d2));
    }

    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    fn fill_advancing(&mut self, out: &mut [f64]) {
        for pair in out.chunks_exact_mut(2) {
            let p = self.origin + self.offset;
            pair[0] = p.x;
            pair[1] = p.y;
            self.offset += self.d1;
            self.d1 += self.d2;
            self.d2 += self.d3;
        }
    }
}

impl Iterator for ForwardDifferences {
    type Item = Point;

    fn next(&mut self) -> Option<Point> {
        if self.remaining == 0 {
            return None;
        }
        self.remaining -= 1;
        let out = self.origin + self.offset;
        if self.remaining > 0 {
            self.offset += self.d1;
            self.d1 += self.d2;
            self.d2 += self.d3;
        }
        Some(out)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.remaining, Some(self.remaining))
    }
}

impl ExactSizeIterator for ForwardDifferences {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts() {
        let s = CubicSegment::from_control_points([
            Point::new(0.0, 0.0),
            Point::new(1.0, 2.0),
            Point::new(3.0, 1.0),
            Point::new(4.0, 4.0),
        ]);
        assert_eq!(
            ForwardDifferences::new(&s, 0).collect::<Vec<_>>(),
            vec![s.eval(0.0)]
        );
        assert_eq!(ForwardDifferences::new(&s, 1).count(), 2);
        let it = ForwardDifferences::new(&s, 10);
        assert_eq!(it.len(), 11);
        assert_eq!(it.count(), 11);
    }

    #[test]
    fn small_steps_are_not_lost_against_a_huge_offset() {
        let offset = 1e12;
        let s = CubicSegment::from_control_points(
            [(0.0, 0.0), (1.0, 0.3), (0.2, 1.0), (1.0, 1.0)]
                .map(|(x, y)| Point::new(offset + 1e3 * x, offset + 1e3 * y)),
        );
        let steps = 2_000_000;
        let worst = ForwardDifferences::new(&s, steps)
            .enumerate()
            .map(|(j, q)| crate::test_util::max_diff(q, s.eval(j as f64 / steps as f64)))
            .fold(0.0, f64::max);
        // A few ulps of 1e12 (1.2e-4 each); accumulating on d directly drifted by about 44.
        assert!(worst <= 1e-3, "worst = {worst:e}");
    }

    #[test]
    fn exact_for_a_cubic_with_dyadic_steps() {
        // Integer control points times 6 and h = 1/4: every value is a dyadic rational, so
        // the differences are exact.
        let s = CubicSegment::from_control_points([
            Point::new(0.0, 6.0),
            Point::new(6.0, -12.0),
            Point::new(18.0, 0.0),
            Point::new(24.0, 30.0),
        ]);
        for (j, p) in ForwardDifferences::new(&s, 4).enumerate() {
            assert_eq!(p, s.eval(j as f64 / 4.0), "j = {j}");
        }
    }
}
