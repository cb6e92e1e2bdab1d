//! The two sides of a join (knot) of a curve: `Q, Q′, Q″, Q‴` of the segment that ends there and
//! of the one that starts there, the continuity conditions in numbers.

use crate::error::CurveError;
use crate::point::Point;
use crate::UniformCubicBSpline;

/// The two one-sided values of `Q, Q′, Q″, Q‴` at a join (knot) of a curve: what
/// [`UniformCubicBSpline::join_derivatives`] returns.
///
/// `left[r]` and `right[r]` are the derivatives of order `r` (0: the point itself) of the
/// segment that ends at the join (at its `t = 1`) and of the segment that starts there (at its
/// `t = 0`). Orders 0, 1 and 2 agree (C² continuity), order 3 jumps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JoinDerivatives {
    /// The join index `j`, also its parameter `u = j` (the notes' knot `t_{j+3}`).
    pub join: usize,
    /// The segment that ends at the join: `j − 1` (`n − 1` for join 0 of a closed curve).
    pub left_segment: usize,
    /// The segment that starts at the join: `j`.
    pub right_segment: usize,
    /// `[Q, Q′, Q″, Q‴]` of the left segment at `t = 1`.
    pub left: [Point; 4],
    /// `[Q, Q′, Q″, Q‴]` of the right segment at `t = 0`.
    pub right: [Point; 4],
}

impl JoinDerivatives {
    /// The jump of the third derivative, `Q‴_right − Q‴_left`. In closed form (join `j`, indices
    /// mod `n` when closed) it is the fourth difference of the control points,
    /// `P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3}`.
    pub fn third_derivative_jump(&self) -> Point {
        self.right[3] - self.left[3]
    }
}

impl UniformCubicBSpline {
    /// `Q, Q′, Q″, Q‴` on both sides of join `j`, the knot at `u = j` where segment `j − 1`
    /// ends and segment `j` begins (the notes' knot `t_{j+3}`, where `Q_{j+2}` meets
    /// `Q_{j+3}`). For a closed curve join 0 is where the last segment `n − 1` meets segment 0.
    ///
    /// This makes the continuity conditions checkable with numbers. With the two segments'
    /// control points `P_{j−1} … P_{j+2}` (left) and `P_j … P_{j+3}` (right), indices mod `n`
    /// when closed, both sides give
    ///
    /// ```text
    /// Q  = (P_j + 4P_{j+1} + P_{j+2}) / 6
    /// Q′ = (P_{j+2} − P_j) / 2
    /// Q″ = P_j − 2P_{j+1} + P_{j+2}
    /// ```
    ///
    /// (equal up to rounding), while `Q‴ = 6a = −P_k + 3P_{k+1} − 3P_{k+2} + P_{k+3}` of segment
    /// `k` differs: the right value minus the left one is
    /// `P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3}` (see
    /// [`JoinDerivatives::third_derivative_jump`]), zero only where the five points are
    /// samples of a cubic.
    ///
    /// # Errors
    /// [`CurveError::JoinOutOfRange`] unless `1 ≤ j < segment_count()` (open; an open curve with
    /// one segment has no join) or `j < segment_count()` (closed).
    ///
    /// ```
    /// use bspline_core::{Point, UniformCubicBSpline};
    /// let pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0), (6.0, 1.0)];
    /// let curve = UniformCubicBSpline::new(pts.map(|(x, y)| Point::new(x, y)).to_vec(), false)?;
    /// let d = curve.join_derivatives(1)?; // the knot t₄ between Q₃ and Q₄
    /// assert_eq!((d.left_segment, d.right_segment), (0, 1));
    /// for r in 0..3 {
    ///     assert!((d.left[r] - d.right[r]).max_abs() < 1e-12);
    /// }
    /// // P0 − 4P1 + 6P2 − 4P3 + P4 = (0 − 4 + 18 − 16 + 6, 0 − 8 + 12 − 0 + 1)
    /// assert_eq!(d.third_derivative_jump(), Point::new(4.0, 5.0));
    /// assert!(curve.join_derivatives(0).is_err()); // u = 0 is an end, not a join
    /// # Ok::<(), bspline_core::CurveError>(())
    /// ```
    pub fn join_derivatives(&self, j: usize) -> Result<JoinDerivatives, CurveError> {
        let segments = self.segment_count();
        let first = if self.is_closed() { 0 } else { 1 };
        if j < first || j >= segments {
            return Err(CurveError::JoinOutOfRange {
                index: j,
                segments,
                closed: self.is_closed(),
            });
        }
        let left_segment = (j + segments - 1) % segments;
        let at = |k: usize, t: f64| [0, 1, 2, 3].map(|r| self.segments()[k].derivative(t, r));
        Ok(JoinDerivatives {
            join: j,
            left_segment,
            right_segment: j,
            left: at(left_segment, 1.0),
            right: at(j, 0.0),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::test_util::{assert_close, curve, ok, square};
    use crate::{CurveError, Point};

    #[test]
    fn join_derivatives_index_range_and_wrap() {
        let seven: Vec<Point> = [
            (0.0, 0.0),
            (1.0, 3.0),
            (3.0, 4.0),
            (5.0, 1.0),
            (7.0, 0.0),
            (8.0, 3.0),
            (10.0, 2.0),
        ]
        .map(|(x, y)| Point::new(x, y))
        .to_vec();
        let open = curve(seven.clone(), false);
        assert_eq!(open.segment_count(), 4);
        for j in [0, 4, 5, usize::MAX] {
            assert_eq!(
                open.join_derivatives(j),
                Err(CurveError::JoinOutOfRange {
                    index: j,
                    segments: 4,
                    closed: false
                }),
                "open, j = {j}"
            );
        }
        assert!(open.join_derivatives(3).is_ok());
        // One segment: no interior join at all.
        let single = curve(square(), false);
        assert!(matches!(
            single.join_derivatives(1),
            Err(CurveError::JoinOutOfRange { segments: 1, .. })
        ));
        // Closed: join 0 is the wrap, from the last segment into the first.
        let closed = curve(seven.clone(), true);
        let d = ok(closed.join_derivatives(0), "closed join 0");
        assert_eq!((d.left_segment, d.right_segment), (6, 0));
        assert_eq!(d.left[1], closed.segments()[6].derivative(1.0, 1));
        assert_eq!(d.right[2], closed.segments()[0].derivative(0.0, 2));
        assert!(closed.join_derivatives(6).is_ok());
        assert_eq!(
            closed.join_derivatives(7).map_err(|e| e.kind()),
            Err(crate::ErrorKind::Range)
        );
        // A cubic's samples as control points: the third derivative does not jump.
        let cubic: Vec<Point> = (0..6)
            .map(|i| {
                let x = f64::from(i);
                Point::new(x, x * x * x - 2.0 * x)
            })
            .collect();
        let c = curve(cubic, false);
        for j in 1..c.segment_count() {
            let jump = ok(c.join_derivatives(j), "cubic").third_derivative_jump();
            assert_close(jump, Point::new(0.0, 0.0), 1e-12, "cubic samples");
        }
    }
}
