//! The uniform cubic B-spline basis: the matrix `M_BS` and the four blending functions.

use crate::CurveError;

/// The uniform cubic B-spline basis matrix `M_BS`, with the factor `1/6` included:
///
/// ```text
/// [a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ,
///
///              ⎡ −1   3  −3   1 ⎤
/// M_BS = 1/6 · ⎢  3  −6   3   0 ⎥
///              ⎢ −3   0   3   0 ⎥
///              ⎣  1   4   1   0 ⎦
/// ```
///
/// so that the segment is `Q_i(t) = a t³ + b t² + c t + d` for the local parameter
/// `t = u − t_i ∈ [0, 1]`. Row `r` holds the coefficient of `t^{3−r}`; column `j` holds the
/// coefficients of the blending function of the `j`-th point.
///
/// The rows `a`, `b`, `c` follow from the four continuity conditions
/// `Q'(0) = (P_{i−1} − P_{i−3})/2`, `Q'(1) = (P_i − P_{i−2})/2`,
/// `Q''(0) = P_{i−3} − 2P_{i−2} + P_{i−1}`, `Q''(1) = P_{i−2} − 2P_{i−1} + P_i`, and the row `d`
/// from `Q(0) = (P_{i−3} + 4P_{i−2} + P_{i−1})/6`. (The lecture notes print the last row as
/// `[−1 4 1 0]`; that is a typo: the weights of `Q(0)` would then sum to `2/3`.)
pub const BASIS_MATRIX: [[f64; 4]; 4] = [
    [-1.0 / 6.0, 3.0 / 6.0, -3.0 / 6.0, 1.0 / 6.0],
    [3.0 / 6.0, -6.0 / 6.0, 3.0 / 6.0, 0.0],
    [-3.0 / 6.0, 0.0, 3.0 / 6.0, 0.0],
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
];

/// The blending functions `[B_{i−3}(t), B_{i−2}(t), B_{i−1}(t), B_i(t)]` of one segment:
///
/// ```text
/// B_{i−3}(t) = (1 − t)³ / 6
/// B_{i−2}(t) = (3t³ − 6t² + 4) / 6
/// B_{i−1}(t) = (−3t³ + 3t² + 3t + 1) / 6      (= B_{i−2}(1 − t))
/// B_i(t)     = t³ / 6
/// ```
///
/// so `Q_i(t) = Σ_j B_{i−j}(t) P_{i−j}`. Only `t ∈ [0, 1]` is meaningful: there the weights are
/// non-negative and sum to one. These are polynomials, so any other `t` is accepted and
/// extrapolates (weights can then be negative); NaN gives NaN.
///
/// `B_{i−1}` is evaluated as `B_{i−2}(1 − t)`, which makes the basis exactly symmetric
/// (`blending_functions(1 − t)` is `blending_functions(t)` reversed).
///
/// ```
/// use bspline_core::blending_functions;
/// let w = blending_functions(0.0);
/// assert_eq!(w, [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0]);
/// let w = blending_functions(0.3);
/// assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
/// ```
pub fn blending_functions(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [
        s * s * s / 6.0,
        (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0,
        (3.0 * s * s * s - 6.0 * s * s + 4.0) / 6.0,
        t * t * t / 6.0,
    ]
}

/// The derivative of the given order of the blending functions with respect to `t`:
///
/// ```text
/// order 0: blending_functions(t)
/// order 1: [−(1 − t)²/2, (3t² − 4t)/2, (−3t² + 2t + 1)/2, t²/2]
/// order 2: [1 − t, 3t − 2, 1 − 3t, t]
/// order 3: [−1, 3, −3, 1]
/// order > 3: [0, 0, 0, 0]
/// ```
///
/// Defined for every `t` (polynomials); only `t ∈ [0, 1]` is meaningful. For `order ≥ 1` the
/// four values sum to zero. Since the knots are unit-spaced, `d/dt = d/du`.
pub fn blending_derivatives(t: f64, order: u32) -> [f64; 4] {
    let s = 1.0 - t;
    match order {
        0 => blending_functions(t),
        1 => [
            -s * s / 2.0,
            (3.0 * t * t - 4.0 * t) / 2.0,
            (3.0 * s * s - 4.0 * s) / -2.0,
            t * t / 2.0,
        ],
        2 => [s, 3.0 * t - 2.0, 3.0 * s - 2.0, t],
        3 => [-1.0, 3.0, -3.0, 1.0],
        _ => [0.0; 4],
    }
}

/// [`blending_derivatives`] for the meaningful arguments only: `t ∈ [0, 1]` and `order ≤ 3`.
///
/// # Errors
/// [`CurveError::ParameterOutOfDomain`] (`name: "t"`) for `t` outside `[0, 1]` or not finite;
/// [`CurveError::InvalidBlendingOrder`] for `order > 3`.
pub fn checked_blending_derivatives(t: f64, order: usize) -> Result<[f64; 4], CurveError> {
    crate::checks::check_parameter("t", t, (0.0, 1.0))?;
    match u32::try_from(order) {
        Ok(order) if order <= 3 => Ok(blending_derivatives(t, order)),
        _ => Err(CurveError::InvalidBlendingOrder { order }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{close, cubic_d2, cubic_value, matrix_times, TIGHT_ABS};

    #[test]
    fn known_values() {
        assert_eq!(
            blending_functions(0.0),
            [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0]
        );
        assert_eq!(
            blending_functions(1.0),
            [0.0, 1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0]
        );
        let half = blending_functions(0.5);
        let expected = [1.0 / 48.0, 23.0 / 48.0, 23.0 / 48.0, 1.0 / 48.0];
        for j in 0..4 {
            assert!(close(half[j], expected[j], TIGHT_ABS), "j = {j}: {half:?}");
        }
        assert_eq!(blending_derivatives(0.0, 1), [-0.5, 0.0, 0.5, 0.0]);
        assert_eq!(blending_derivatives(1.0, 1), [0.0, -0.5, 0.0, 0.5]);
        assert_eq!(blending_derivatives(0.0, 2), [1.0, -2.0, 1.0, 0.0]);
        assert_eq!(blending_derivatives(1.0, 2), [0.0, 1.0, -2.0, 1.0]);
        assert_eq!(blending_derivatives(0.4, 3), [-1.0, 3.0, -3.0, 1.0]);
        assert_eq!(blending_derivatives(0.4, 4), [0.0; 4]);
        assert_eq!(blending_derivatives(0.4, u32::MAX), [0.0; 4]);
        assert_eq!(blending_derivatives(0.4, 0), blending_functions(0.4));
    }

    #[test]
    fn blending_functions_are_the_columns_of_the_matrix() {
        for i in 0..=20 {
            let t = f64::from(i) / 20.0;
            let powers = [t * t * t, t * t, t, 1.0];
            let w = blending_functions(t);
            for j in 0..4 {
                let from_matrix: f64 = (0..4).map(|r| powers[r] * BASIS_MATRIX[r][j]).sum();
                assert!(close(w[j], from_matrix, TIGHT_ABS), "t = {t}, j = {j}");
            }
        }
    }

    /// Solves `A x = y` (4×4) by Gaussian elimination with partial pivoting.
    fn solve4(mut a: [[f64; 4]; 4], mut y: [f64; 4]) -> [f64; 4] {
        for col in 0..4 {
            let pivot = (col..4)
                .max_by(|&r, &s| a[r][col].abs().total_cmp(&a[s][col].abs()))
                .unwrap_or(col);
            a.swap(col, pivot);
            y.swap(col, pivot);
            let pivot_row = a[col];
            for r in col + 1..4 {
                let f = a[r][col] / pivot_row[col];
                for (v, p) in a[r].iter_mut().zip(pivot_row).skip(col) {
                    *v -= f * p;
                }
                y[r] -= f * y[col];
            }
        }
        let mut x = [0.0; 4];
        for r in (0..4).rev() {
            let s: f64 = (r + 1..4).map(|c| a[r][c] * x[c]).sum();
            x[r] = (y[r] - s) / a[r][r];
        }
        x
    }

    /// Derives `M_BS` column by column (control values = unit vectors) from continuity
    /// conditions 1, 2, 3 and the `d` condition, then checks that condition 4 (the dependent
    /// one) holds too.
    #[test]
    fn matrix_is_derived_from_the_continuity_conditions() {
        // Unknowns [a, b, c, d]; rows: Q'(0), Q'(1), Q''(0), Q(0).
        let lhs = [
            [0.0, 0.0, 1.0, 0.0],
            [3.0, 2.0, 1.0, 0.0],
            [0.0, 2.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        for j in 0..4 {
            let mut p = [0.0; 4];
            p[j] = 1.0;
            let rhs = [
                (p[2] - p[0]) / 2.0,
                (p[3] - p[1]) / 2.0,
                p[0] - 2.0 * p[1] + p[2],
                (p[0] + 4.0 * p[1] + p[2]) / 6.0,
            ];
            let x = solve4(lhs, rhs);
            for r in 0..4 {
                assert!(
                    close(x[r], BASIS_MATRIX[r][j], TIGHT_ABS),
                    "column {j}, row {r}: solved {x:?}"
                );
            }
            // Condition 4: Q''(1) = 6a + 2b = P_{i-2} - 2 P_{i-1} + P_i.
            assert!(close(
                6.0 * x[0] + 2.0 * x[1],
                p[1] - 2.0 * p[2] + p[3],
                TIGHT_ABS
            ));
        }
    }

    /// The printed last row `[-1 4 1 0]/6` breaks partition of unity at `t = 0` and C0
    /// continuity at the joins; the corrected `[1 4 1 0]/6` satisfies both.
    #[test]
    fn notes_typo_matrix_last_row_sign() {
        let mut printed = BASIS_MATRIX;
        printed[3] = [-1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0];
        let weight_sum = |m: &[[f64; 4]; 4], t: f64| -> f64 {
            let powers = [t * t * t, t * t, t, 1.0];
            (0..4)
                .map(|j| (0..4).map(|r| powers[r] * m[r][j]).sum::<f64>())
                .sum()
        };
        assert!(close(weight_sum(&BASIS_MATRIX, 0.0), 1.0, TIGHT_ABS));
        assert!(close(weight_sum(&printed, 0.0), 4.0 / 6.0, TIGHT_ABS));

        // C0 at the join of Q_i (P0..P3) and Q_{i+1} (P1..P4).
        let p = [0.3, -1.2, 2.5, 0.7, 4.1];
        let join = |m: &[[f64; 4]; 4]| {
            let left = cubic_value(matrix_times(m, [p[0], p[1], p[2], p[3]]), 1.0);
            let right = cubic_value(matrix_times(m, [p[1], p[2], p[3], p[4]]), 0.0);
            (left - right).abs()
        };
        assert!(join(&BASIS_MATRIX) <= TIGHT_ABS, "{}", join(&BASIS_MATRIX));
        assert!(join(&printed) > 0.1, "{}", join(&printed));
    }

    /// The printed `B_{i-1} = (−3t³ + 3t² − 3t + 1)/6` sums with the others to `1 − t` instead
    /// of 1 and is negative near `t = 1`; the corrected `(−3t³ + 3t² + 3t + 1)/6` is fine. It
    /// also breaks C0: at `t = 1` the printed weights do not match the next segment's at `t = 0`.
    #[test]
    fn notes_typo_blending_b_i_minus_1() {
        let printed = |t: f64| {
            let mut w = blending_functions(t);
            w[2] = (-3.0 * t * t * t + 3.0 * t * t - 3.0 * t + 1.0) / 6.0;
            w
        };
        for i in 0..=10 {
            let t = f64::from(i) / 10.0;
            let correct = blending_functions(t);
            assert!(close(correct.iter().sum(), 1.0, TIGHT_ABS), "t = {t}");
            let sum: f64 = printed(t).iter().sum();
            assert!(close(sum, 1.0 - t, TIGHT_ABS), "t = {t}: {sum}");
        }
        assert!(printed(1.0)[2] < 0.0);
        // C0 at the join: the point P_{i-1} has weight B_{i-1}(1) in Q_i and B_{i-2}(0) in
        // Q_{i+1}; these must agree (both 4/6).
        assert!(close(
            blending_functions(1.0)[2],
            blending_functions(0.0)[1],
            TIGHT_ABS
        ));
        assert!(!close(printed(1.0)[2], blending_functions(0.0)[1], 0.1));
    }

    /// Condition 3's prose reads `(slope of [P_{i-3} − P_{i-2}] − slope of [P_{i-2} − P_i])/Δt`;
    /// with the differences taken literally, the correct term is `[P_{i-2} − P_{i-1}]`, which
    /// gives the notes' own equation `2b = (P_{i-1} − P_{i-2}) − (P_{i-2} − P_{i-3})`. With
    /// `P_i` the condition contradicts `Q_i''(0)` from `M_BS`, and C2 continuity with the
    /// previous segment's condition 4.
    #[test]
    fn notes_typo_condition_3_slope_points() {
        let p = [0.3, -1.2, 2.5, 0.7, 4.1]; // P_{i-4}, P_{i-3}, P_{i-2}, P_{i-1}, P_i
        let (pm3, pm2, pm1, pi) = (p[1], p[2], p[3], p[4]);
        let q_i = matrix_times(&BASIS_MATRIX, [pm3, pm2, pm1, pi]);
        let q_prev = matrix_times(&BASIS_MATRIX, [p[0], pm3, pm2, pm1]);
        let corrected = (pm3 - pm2) - (pm2 - pm1);
        let printed = (pm3 - pm2) - (pm2 - pi);
        assert!(close(cubic_d2(q_i, 0.0), corrected, TIGHT_ABS));
        assert!(!close(cubic_d2(q_i, 0.0), printed, 0.1));
        // C2: Q_{i-1}''(1) (its condition 4) must equal Q_i''(0).
        assert!(close(cubic_d2(q_prev, 1.0), corrected, TIGHT_ABS));
        assert!(!close(cubic_d2(q_prev, 1.0), printed, 0.1));
    }
}
