//! One cubic polynomial segment in power (monomial) form.

use crate::Point;

/// One segment `Q_i(t) = a t³ + b t² + c t + d` of a uniform cubic B-spline, with
/// `t = u − t_i ∈ [0, 1]`; `x` and `y` hold the coefficient arrays `[a, b, c, d]` of each
/// coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicSegment {
    /// `[a, b, c, d]` of the x coordinate.
    pub x: [f64; 4],
    /// `[a, b, c, d]` of the y coordinate.
    pub y: [f64; 4],
}

/// `M_BS · v` for one coordinate, evaluated through differences of the points (see
/// [`CubicSegment::from_control_points`]).
fn times_matrix(v: [f64; 4]) -> [f64; 4] {
    let [p0, p1, p2, p3] = v;
    // Second differences: exact, or rounded relative to the spread of the points rather than to
    // their magnitude (for nearby points far from the origin the subtractions are exact).
    let e0 = (p2 - p1) - (p1 - p0);
    let e1 = (p3 - p2) - (p2 - p1);
    [(e1 - e0) / 6.0, e0 * 0.5, (p2 - p0) * 0.5, p1 + e0 / 6.0]
}

impl CubicSegment {
    /// The coefficients `[a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ` (see
    /// [`BASIS_MATRIX`](crate::BASIS_MATRIX)), i.e.
    ///
    /// ```text
    /// a = (−P_{i−3} + 3P_{i−2} − 3P_{i−1} + P_i)/6
    /// b = (3P_{i−3} − 6P_{i−2} + 3P_{i−1})/6
    /// c = (−3P_{i−3} + 3P_{i−1})/6
    /// d = (P_{i−3} + 4P_{i−2} + P_{i−1})/6
    /// ```
    ///
    /// with `p = [P_{i−3}, P_{i−2}, P_{i−1}, P_i]`, evaluated in the equivalent difference form
    ///
    /// ```text
    /// e0 = (P_{i−1} − P_{i−2}) − (P_{i−2} − P_{i−3}),  e1 = (P_i − P_{i−1}) − (P_{i−1} − P_{i−2})
    /// a = (e1 − e0)/6,   b = e0/2,   c = (P_{i−1} − P_{i−3})/2,   d = P_{i−2} + e0/6
    /// ```
    ///
    /// so that `a`, `b`, `c` (and with them the derivatives) are translation invariant: their
    /// rounding errors scale with the spread of the four points, not with their distance from
    /// the origin (a polygon of size 1 at offset 1e12 keeps full relative accuracy in every
    /// derivative, where the plain matrix product loses about 12 digits). Any finite points are
    /// accepted; for `|coordinates| ≤ M` every coefficient and every intermediate value is at
    /// most `8M` in magnitude.
    pub fn from_control_points(p: [Point; 4]) -> Self {
        CubicSegment {
            x: times_matrix([p[0].x, p[1].x, p[2].x, p[3].x]),
            y: times_matrix([p[0].y, p[1].y, p[2].y, p[3].y]),
        }
    }

    /// `Q(t) = ((a t + b) t + c) t + d` by Horner's rule.
    ///
    /// Meaningful for `t ∈ [0, 1]`; other `t` extrapolate the polynomial.
    pub fn eval(&self, t: f64) -> Point {
        let h = |c: &[f64; 4]| ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
        Point::new(h(&self.x), h(&self.y))
    }

    /// The derivative of the given order with respect to `t` (which equals `d/du`, because the
    /// knots are unit-spaced):
    ///
    /// ```text
    /// order 0: Q(t)
    /// order 1: Q'(t)   = (3a t + 2b) t + c
    /// order 2: Q''(t)  = 6a t + 2b
    /// order 3: Q'''(t) = 6a
    /// order > 3: (0, 0)
    /// ```
    ///
    /// Meaningful for `t ∈ [0, 1]`; other `t` extrapolate the polynomial.
    pub fn derivative(&self, t: f64, order: u32) -> Point {
        let f = |c: &[f64; 4]| match order {
            0 => ((c[0] * t + c[1]) * t + c[2]) * t + c[3],
            1 => (3.0 * c[0] * t + 2.0 * c[1]) * t + c[2],
            2 => 6.0 * c[0] * t + 2.0 * c[1],
            3 => 6.0 * c[0],
            _ => 0.0,
        };
        Point::new(f(&self.x), f(&self.y))
    }

    /// The largest coefficient magnitude `max(|a|, |b|, |c|, |d|)` over both coordinates; an
    /// upper bound for `|Q(t)|∞ / 4` on `[0, 1]`, used to scale tolerances.
    pub fn coefficient_scale(&self) -> f64 {
        self.x
            .iter()
            .chain(&self.y)
            .fold(0.0, |m: f64, c| m.max(c.abs()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_do_not_depend_on_a_huge_offset() {
        // Translating the points by a power of two far from the origin changes nothing but d: the
        // differences are exact, so a, b, c equal those of the untranslated polygon bit for bit.
        let p = [
            Point::new(0.125, -0.5),
            Point::new(0.75, 0.3),
            Point::new(-0.2, 0.9),
            Point::new(0.6, 0.1),
        ];
        let offset = 2f64.powi(40); // about 1.1e12
        let moved = p.map(|q| Point::new(q.x + offset, q.y + offset));
        // The moved points are rounded to multiples of 2^-12; compare with those, at the origin.
        let back = moved.map(|q| Point::new(q.x - offset, q.y - offset));
        let (s, t) = (
            CubicSegment::from_control_points(moved),
            CubicSegment::from_control_points(back),
        );
        assert_eq!(s.x[..3], t.x[..3]);
        assert_eq!(s.y[..3], t.y[..3]);
        for order in 1..=3 {
            assert_eq!(s.derivative(0.3, order), t.derivative(0.3, order));
        }
        assert!((s.x[3] - offset - t.x[3]).abs() <= 1e-3);
    }

    #[test]
    fn coefficients_of_a_known_segment() {
        let p = [
            Point::new(0.0, 0.0),
            Point::new(6.0, 0.0),
            Point::new(6.0, 6.0),
            Point::new(0.0, 6.0),
        ];
        let s = CubicSegment::from_control_points(p);
        // a = (-0 + 18 - 18 + 0)/6 = 0, b = (0 - 36 + 18)/6 = -3, c = (0 + 18)/6 = 3,
        // d = (0 + 24 + 6)/6 = 5 for x.
        assert_eq!(s.x, [0.0, -3.0, 3.0, 5.0]);
        // y: a = (0 + 0 - 18 + 6)/6 = -2, b = 18/6 = 3, c = 18/6 = 3, d = 6/6 = 1.
        assert_eq!(s.y, [-2.0, 3.0, 3.0, 1.0]);
        assert_eq!(s.eval(0.0), Point::new(5.0, 1.0));
        assert_eq!(s.eval(1.0), Point::new(5.0, 5.0));
        assert_eq!(s.derivative(0.5, 3), Point::new(0.0, -12.0));
        assert_eq!(s.derivative(0.5, 4), Point::ZERO);
    }
}
