//! Which control points make up the curve at one parameter, and with what weights: the basis
//! functions `N_i(u)` of the curve, evaluated one parameter at a time.

use super::basis::blending_functions;
use crate::error::CurveError;
use crate::UniformCubicBSpline;

/// The control points and blending weights that make up the curve point at one parameter:
/// `Q(u) = Σ_j weights[j] · P_{indices[j]}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentWeights {
    /// The segment `k` containing `u` (0-based; the notes' `Q_{k+3}`).
    pub segment: usize,
    /// The local parameter `t = u − k ∈ [0, 1]`.
    pub t: f64,
    /// The control-point indices `[k, k+1, k+2, k+3]` (mod `n` when closed).
    pub indices: [usize; 4],
    /// The blending weights `[B_{i−3}(t), B_{i−2}(t), B_{i−1}(t), B_i(t)]`.
    pub weights: [f64; 4],
}

impl UniformCubicBSpline {
    /// The weight `N_i(u)` of `P_i` in `Q(u)`: the sum of the blending weights of the slots of
    /// the segment at `u` that hold `P_i` (a closed 3-point curve uses one point twice in every
    /// segment), 0 if the segment does not use `P_i`. `Σ_i N_i(u) = 1` and `N_i(u) ≥ 0`.
    ///
    /// # Errors
    /// [`CurveError::IndexOutOfRange`] (`name: "i"`), then as [`locate`](Self::locate).
    pub fn basis_weight(&self, i: usize, u: f64) -> Result<f64, CurveError> {
        self.check_point_index(i)?;
        let w = self.weights_at(u)?;
        Ok(w.indices
            .iter()
            .zip(w.weights)
            .filter(|(&index, _)| index == i)
            .map(|(_, weight)| weight)
            .sum())
    }

    /// The segment, local parameter, control-point indices and blending weights at `u`, so that
    /// `Q(u) = Σ_j weights[j] · P_{indices[j]}`.
    ///
    /// # Errors
    /// As [`locate`](Self::locate).
    pub fn weights_at(&self, u: f64) -> Result<SegmentWeights, CurveError> {
        let (k, t) = self.locate(u)?;
        Ok(SegmentWeights {
            segment: k,
            t,
            indices: self.indices(k),
            weights: blending_functions(t),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::test_util::{cox_de_boor, curve, ok};
    use crate::Point;

    #[test]
    fn basis_weights_of_a_closed_three_point_curve() {
        let c = curve(
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(0.0, 1.0),
            ],
            true,
        );
        let w = ok(c.weights_at(0.5), "weights");
        assert_eq!(w.indices, [0, 1, 2, 0]);
        assert_eq!(
            ok(c.basis_weight(0, 0.5), "w0"),
            w.weights[0] + w.weights[3]
        );
        assert_eq!(ok(c.basis_weight(0, 0.0), "w0"), 1.0 / 6.0);
        assert_eq!(ok(c.segments_affected_by(1), "affected"), vec![0, 1, 2]);
    }

    #[test]
    fn basis_weight_is_the_cardinal_b_spline() {
        let c = curve(
            (0..7).map(|i| Point::new(f64::from(i), 0.0)).collect(),
            false,
        );
        for s in 0..80 {
            let u = f64::from(s) / 20.0;
            let mut sum = 0.0;
            for i in 0..7 {
                let w = ok(c.basis_weight(i, u), "weight");
                let expected = cox_de_boor(i as f64, 4, u + 3.0);
                assert!(
                    (w - expected).abs() <= 1e-14,
                    "i = {i}, u = {u}: {w} vs {expected}"
                );
                assert!(w >= 0.0);
                sum += w;
            }
            assert!((sum - 1.0).abs() <= 1e-14, "u = {u}: {sum}");
        }
    }
}
