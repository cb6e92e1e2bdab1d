//! General B-splines and interpolation against scipy (fixtures written by
//! `scripts/fixtures/generate_scipy_fixtures.py`, read with `serde_json`; no Python at test
//! time).

mod common;

use bspline_core::{interpolate_uniform_cubic, nonzero_basis, BSpline, Point};
use common::fixture;
use serde::Deserialize;

/// A fixture file: what generated it, and its cases.
#[derive(Deserialize)]
struct Fixture<Case> {
    cases: Vec<Case>,
}

/// A curve of `scipy_bspline.json` with scipy's values at the parameters `u`.
#[derive(Deserialize)]
struct BSplineCase {
    #[serde(flatten)]
    curve: Curve,
    u: Vec<f64>,
    point: Vec<f64>,
    d1: Vec<f64>,
    basis_first: Vec<usize>,
    basis: Vec<f64>,
    insert: Option<Insertion>,
}

/// One knot insertion by scipy: the knot and the resulting curve.
#[derive(Deserialize)]
struct Insertion {
    u: f64,
    knots: Vec<f64>,
    coords: Vec<f64>,
    weights: Option<Vec<f64>>,
}

/// A case of `scipy_interpolation.json`: data points and scipy's spline at `u`.
#[derive(Deserialize)]
struct InterpolationCase {
    name: String,
    closed: bool,
    data: Vec<f64>,
    u: Vec<f64>,
    point: Vec<f64>,
    d1: Vec<f64>,
}

/// Points, relative to the coordinate scale `max(1, max |P|)`: both sides are a few dozen
/// roundings away from the exact value.
const POINT_REL: f64 = 1e-13;

/// First derivatives, relative to `scale · p / h_min · ρ` (`h_min` the smallest positive knot
/// spacing, `ρ` the ratio of the largest to the smallest weight), a bound of their size.
const DERIVATIVE_REL: f64 = 1e-13;

/// Basis values (order one), absolute.
const BASIS_ABS: f64 = 1e-14;

/// Interpolation: points and derivatives relative to the data scale (scipy solves a different
/// but equally well-conditioned system, in the piecewise-polynomial basis).
const INTERPOLATION_REL: f64 = 1e-13;

fn scale(coords: &[f64]) -> f64 {
    coords.iter().fold(1.0f64, |m, c| m.max(c.abs()))
}

fn point(v: &[f64], j: usize) -> Point {
    Point::new(v[2 * j], v[2 * j + 1])
}

fn diff(a: Point, b: Point) -> f64 {
    (a.x - b.x).abs().max((a.y - b.y).abs())
}

fn ok<T>(r: Result<T, bspline_core::CurveError>, ctx: &str) -> T {
    r.unwrap_or_else(|e| panic!("{ctx}: {e}"))
}

#[derive(Deserialize)]
struct Curve {
    name: String,
    degree: usize,
    knots: Vec<f64>,
    coords: Vec<f64>,
    weights: Option<Vec<f64>>,
}

impl Curve {
    fn context(&self) -> String {
        format!(
            "{}: degree {}, knots = {:?}, coords = {:?}, weights = {:?}",
            self.name, self.degree, self.knots, self.coords, self.weights
        )
    }

    fn derivative_scale(&self) -> f64 {
        let h = self
            .knots
            .windows(2)
            .map(|w| w[1] - w[0])
            .filter(|&d| d > 0.0)
            .fold(f64::INFINITY, f64::min);
        let ratio = self.weights.as_ref().map_or(1.0, |w| {
            let max = w.iter().fold(0.0f64, |m, &v| m.max(v));
            let min = w.iter().fold(f64::INFINITY, |m, &v| m.min(v));
            max / min
        });
        scale(&self.coords) * self.degree as f64 / h * ratio
    }
}

#[test]
fn points_derivatives_and_basis_match_scipy() {
    let doc: Fixture<BSplineCase> = fixture("scipy_bspline.json");
    let cases = doc.cases;
    assert!(cases.len() >= 50, "only {} fixture curves", cases.len());
    let (mut worst_point, mut worst_d1, mut worst_basis) = (0.0f64, 0.0f64, 0.0f64);
    let mut checked = 0;
    for case in &cases {
        let c = &case.curve;
        let ctx = c.context();
        let p = c.degree;
        let owned = ok(
            BSpline::new(p, c.knots.clone(), c.coords.clone(), c.weights.clone()),
            &ctx,
        );
        let (us, points, d1) = (&case.u, &case.point, &case.d1);
        let (first, basis) = (&case.basis_first, &case.basis);
        let (ps, ds) = (
            POINT_REL * scale(&c.coords),
            DERIVATIVE_REL * c.derivative_scale(),
        );
        let mut values = vec![0.0; p + 1];
        for (j, &u) in us.iter().enumerate() {
            let at = format!("{ctx}, u = {u}");
            let q = ok(owned.point_at(u), &at);
            let e = diff(q, point(points, j));
            assert!(
                e <= ps,
                "{at}: point {q:?} vs scipy {:?} ({e:e})",
                point(points, j)
            );
            worst_point = worst_point.max(e / ps);
            let d = ok(owned.derivative_at(u, 1), &at);
            let e = diff(d, point(d1, j));
            assert!(
                e <= ds,
                "{at}: C' {d:?} vs scipy {:?} ({e:e})",
                point(d1, j)
            );
            worst_d1 = worst_d1.max(e / ds);
            let f = ok(nonzero_basis(p, &c.knots, u, &mut values), &at);
            assert_eq!(f, first[j], "{at}: first non-zero basis function");
            for (k, v) in values.iter().enumerate() {
                let e = (v - basis[j * (p + 1) + k]).abs();
                assert!(
                    e <= BASIS_ABS,
                    "{at}: N_{} = {v} vs scipy {}",
                    f + k,
                    basis[j * (p + 1) + k]
                );
                worst_basis = worst_basis.max(e / BASIS_ABS);
            }
            checked += 1;
        }
    }
    println!(
        "{checked} parameters; worst error / tolerance: points {worst_point:.3}, \
         derivatives {worst_d1:.3}, basis {worst_basis:.3}"
    );
}

#[test]
fn knot_insertion_matches_scipy() {
    let doc: Fixture<BSplineCase> = fixture("scipy_bspline.json");
    let mut checked = 0;
    for case in &doc.cases {
        let Some(ins) = &case.insert else {
            continue;
        };
        let c = &case.curve;
        let u = ins.u;
        let ctx = format!("{}, inserting u = {u}", c.context());
        let n = c.coords.len() / 2;
        let curve = ok(
            BSpline::new(
                c.degree,
                c.knots.clone(),
                c.coords.clone(),
                c.weights.clone(),
            ),
            &ctx,
        );
        let inserted = ok(curve.insert_knot(u), &ctx);
        let (knots, coords) = (inserted.knots(), inserted.coords());
        let ones = vec![1.0; n + 1];
        let weights = inserted.weights().unwrap_or(&ones);
        assert_eq!(knots, ins.knots, "{ctx}: knots");
        let expected = &ins.coords;
        // scipy inserts into (w x, w y, w) and divides afterwards; a little more rounding.
        let tol = 4.0 * POINT_REL * scale(&c.coords);
        for i in 0..=n {
            let e = diff(point(coords, i), point(expected, i));
            assert!(
                e <= tol,
                "{ctx}: Q_{i} = {:?} vs scipy {:?}",
                point(coords, i),
                point(expected, i)
            );
        }
        if let Some(expected) = &ins.weights {
            for (i, (a, b)) in weights.iter().zip(expected).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-14 * b,
                    "{ctx}: w_{i} = {a} vs scipy {b}"
                );
            }
        } else {
            assert!(weights.iter().all(|&w| w == 1.0), "{ctx}: {weights:?}");
        }
        checked += 1;
    }
    assert!(checked >= 50, "only {checked} insertions checked");
}

#[test]
fn interpolation_matches_scipy_natural_and_periodic_splines() {
    let doc: Fixture<InterpolationCase> = fixture("scipy_interpolation.json");
    let cases = doc.cases;
    let mut worst = 0.0f64;
    for case in &cases {
        let (name, closed, data) = (&case.name, case.closed, &case.data);
        let pts: Vec<Point> = (0..data.len() / 2).map(|j| point(data, j)).collect();
        let ctx = format!("{name}: data = {data:?}, closed = {closed}");
        let curve = ok(interpolate_uniform_cubic(&pts, closed), &ctx);
        let (us, points, d1) = (&case.u, &case.point, &case.d1);
        let tol = INTERPOLATION_REL * scale(data);
        for (j, &u) in us.iter().enumerate() {
            let at = format!("{ctx}, u = {u}");
            let q = ok(curve.point_at(u), &at);
            let e = diff(q, point(points, j));
            assert!(
                e <= tol,
                "{at}: {q:?} vs scipy {:?} ({e:e})",
                point(points, j)
            );
            let d = ok(curve.derivative_at(u, 1), &at);
            let e2 = diff(d, point(d1, j));
            assert!(
                e2 <= tol,
                "{at}: Q' {d:?} vs scipy {:?} ({e2:e})",
                point(d1, j)
            );
            worst = worst.max(e.max(e2) / tol);
        }
    }
    println!(
        "{} interpolation cases; worst error / tolerance {worst:.3}",
        cases.len()
    );
}

/// The fixtures' numbers are Python's shortest round-trip `repr`: they must come back as the
/// same `f64` (exact knot comparisons above depend on it).
#[test]
fn fixture_numbers_read_back_exactly() {
    let v: Vec<f64> =
        serde_json::from_str("[0.1, -2.5e-3, 5e-324, 1.7976931348623157e308, -4.122]")
            .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(v, [0.1, -2.5e-3, 5e-324, f64::MAX, -4.122]);
}
