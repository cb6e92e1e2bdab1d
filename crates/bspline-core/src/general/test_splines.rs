//! Proptest strategies for general B-spline curves: degrees 1 to 7, uniform, clamped and
//! arbitrary non-uniform knot vectors (with repeated interior knots), optional weights.

use super::knots::validate_knots;
use proptest::prelude::*;

/// The highest degree the strategies generate.
pub const MAX_TEST_DEGREE: usize = 7;

/// Which knot vectors a strategy generates.
#[derive(Clone, Copy, Debug)]
pub enum KnotKind {
    /// `t_j = c + h j`.
    Uniform,
    /// `p + 1` equal knots at each end, random (possibly repeated) interior knots.
    Clamped,
    /// Any of the above, or random increments (zero with probability ~1/4) everywhere.
    Any,
}

/// A generated curve: degree, knots, flat coordinates in [-100, 100], optional weights in
/// [0.2, 5].
#[derive(Clone, Debug)]
pub struct TestSpline {
    /// The degree.
    pub degree: usize,
    /// The knots.
    pub knots: Vec<f64>,
    /// Flat control point coordinates.
    pub coords: Vec<f64>,
    /// Weights, if rational.
    pub weights: Option<Vec<f64>>,
}

impl TestSpline {
    /// The number of control points.
    pub fn n(&self) -> usize {
        self.coords.len() / 2
    }

    /// The domain `(t_p, t_n)`.
    pub fn domain(&self) -> (f64, f64) {
        (self.knots[self.degree], self.knots[self.n()])
    }

    /// `t_p + frac (t_n − t_p)`, clamped to the domain.
    pub fn param(&self, frac: f64) -> f64 {
        let (a, b) = self.domain();
        (a + frac * (b - a)).clamp(a, b)
    }

    /// The largest coordinate magnitude, at least 1.
    pub fn scale(&self) -> f64 {
        self.coords.iter().fold(1.0f64, |m, c| m.max(c.abs()))
    }
}

/// An increment: 0 with probability 1/4, else in [0.25, 2].
fn increment() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 3 => 0.25..2.0f64]
}

/// Cumulative sums of `increments` from `start`, with any run of equal knots longer than
/// `max_run` broken up (a zero increment replaced by 0.5).
fn accumulate(start: f64, increments: &[f64], max_run: usize) -> Vec<f64> {
    let mut knots = Vec::with_capacity(increments.len() + 1);
    knots.push(start);
    let mut run = 1;
    for &d in increments {
        let d = if d == 0.0 && run >= max_run { 0.5 } else { d };
        run = if d == 0.0 { run + 1 } else { 1 };
        let last = knots[knots.len() - 1];
        knots.push(last + d);
    }
    knots
}

/// A degree in 1..=7 with a point count in degree + 1 ..= degree + 8 and a valid knot vector
/// of the given kind.
pub fn knot_vector(kind: KnotKind) -> impl Strategy<Value = (usize, Vec<f64>)> {
    (1..=MAX_TEST_DEGREE, 1usize..=8)
        .prop_flat_map(move |(p, extra)| {
            let n = p + extra;
            let len = n + p + 1;
            let which = match kind {
                KnotKind::Uniform => Just(0u8).boxed(),
                KnotKind::Clamped => Just(1u8).boxed(),
                KnotKind::Any => (0u8..4).boxed(),
            };
            (
                Just(p),
                Just(n),
                which,
                -5.0..5.0f64,
                0.25..2.0f64,
                prop::collection::vec(increment(), len - 1),
            )
        })
        .prop_filter_map("degenerate domain", |(p, n, which, start, h, inc)| {
            let len = n + p + 1;
            let knots = match which {
                0 => (0..len).map(|j| start + h * j as f64).collect(),
                1 => {
                    // p + 1 equal knots at each end; interior runs ≤ p, strictly inside.
                    let mut k = vec![start; p + 1];
                    let (mut last, mut run) = (start, 0usize);
                    for &d in &inc[..n - p - 1] {
                        let d = if d == 0.0 && (run == 0 || run >= p) {
                            0.5
                        } else {
                            d
                        };
                        run = if d == 0.0 { run + 1 } else { 1 };
                        last += d;
                        k.push(last);
                    }
                    k.resize(k.len() + p + 1, last + h);
                    k
                }
                // Runs ≤ p + 1 at the ends are possible, ≤ p elsewhere.
                _ => accumulate(start, &inc, p),
            };
            validate_knots(p, n, &knots).ok().map(|()| (p, knots))
        })
}

/// A curve over [`knot_vector`]`(kind)`, rational when `rational`.
pub fn spline(kind: KnotKind, rational: bool) -> impl Strategy<Value = TestSpline> {
    knot_vector(kind).prop_flat_map(move |(degree, knots)| {
        let n = knots.len() - degree - 1;
        let weights = if rational {
            prop::collection::vec(0.2..5.0f64, n).prop_map(Some).boxed()
        } else {
            Just(None).boxed()
        };
        (
            Just(degree),
            Just(knots),
            prop::collection::vec(-100.0..100.0f64, 2 * n),
            weights,
        )
            .prop_map(|(degree, knots, coords, weights)| TestSpline {
                degree,
                knots,
                coords,
                weights,
            })
    })
}
