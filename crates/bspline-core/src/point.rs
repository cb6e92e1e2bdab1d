//! A point (or vector) in the plane.

use core::ops::{Add, AddAssign, Mul, Neg, Sub};

/// A 2D point or vector with `f64` coordinates (y-up when orientation matters, e.g. for
/// [`convex_hull`](crate::convex_hull) and signed curvature).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Point {
    /// The x coordinate.
    pub x: f64,
    /// The y coordinate.
    pub y: f64,
}

impl Point {
    /// The point `(0, 0)`.
    pub const ZERO: Point = Point::new(0.0, 0.0);

    /// Creates the point `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Self {
        Point { x, y }
    }

    /// Linear interpolation `(1 − t)·self + t·other`.
    ///
    /// Meaningful for `t ∈ [0, 1]` (exactly `self` at `t = 0` and exactly `other` at `t = 1`);
    /// other `t` extrapolate along the same line. Written as a convex combination, so for
    /// `t ∈ [0, 1]` it never overflows when both points are finite.
    pub fn lerp(self, other: Point, t: f64) -> Point {
        let s = 1.0 - t;
        Point::new(s * self.x + t * other.x, s * self.y + t * other.y)
    }

    /// Euclidean distance `√((x₁ − x₀)² + (y₁ − y₀)²)`, computed with `hypot` so it does not
    /// overflow for large coordinates (the difference itself must be finite).
    pub fn distance(self, other: Point) -> f64 {
        (other.x - self.x).hypot(other.y - self.y)
    }

    /// `true` if both coordinates are finite (neither NaN nor infinite).
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// The largest coordinate magnitude, `max(|x|, |y|)` (NaN coordinates are ignored).
    pub fn max_abs(self) -> f64 {
        self.x.abs().max(self.y.abs())
    }
}

impl Add for Point {
    type Output = Point;
    /// Component-wise sum.
    fn add(self, rhs: Point) -> Point {
        Point::new(self.x + rhs.x, self.y + rhs.y)
    }
}

impl AddAssign for Point {
    /// Component-wise `self = self + rhs`.
    fn add_assign(&mut self, rhs: Point) {
        self.x += rhs.x;
        self.y += rhs.y;
    }
}

impl Sub for Point {
    type Output = Point;
    /// Component-wise difference.
    fn sub(self, rhs: Point) -> Point {
        Point::new(self.x - rhs.x, self.y - rhs.y)
    }
}

impl Mul<f64> for Point {
    type Output = Point;
    /// Scales both coordinates.
    fn mul(self, rhs: f64) -> Point {
        Point::new(self.x * rhs, self.y * rhs)
    }
}

impl Neg for Point {
    type Output = Point;
    /// `(−x, −y)`.
    fn neg(self) -> Point {
        Point::new(-self.x, -self.y)
    }
}

/// Relative tolerance for a stationary point in curvature (of [`UniformCubicBSpline::curvature_at`](crate::UniformCubicBSpline::curvature_at)
/// and [`BSpline::curvature_at`](crate::BSpline::curvature_at)): the
/// speed `|C'|` counts as zero when `|C'| ≤ CURVATURE_SPEED_TOLERANCE_REL · max(|C'|∞, |C''|∞)`.
pub const CURVATURE_SPEED_TOLERANCE_REL: f64 = 1e-12;

/// The signed curvature `κ = (x′y″ − y′x″) / |C′|³` from the first and second derivatives,
/// computed on both divided by their largest coordinate so that no product overflows; 0 where
/// the speed is (near) zero, `|C′| ≤ CURVATURE_SPEED_TOLERANCE_REL · max(|C′|∞, |C″|∞)` (the
/// curvature is undefined there), and where the exact value is not a finite `f64`.
pub(crate) fn curvature_of(d1: Point, d2: Point) -> f64 {
    let scale = d1.max_abs().max(d2.max_abs());
    if scale == 0.0 || !scale.is_finite() {
        return 0.0;
    }
    let e1 = Point::new(d1.x / scale, d1.y / scale);
    let e2 = Point::new(d2.x / scale, d2.y / scale);
    let speed = e1.x.hypot(e1.y);
    if speed <= CURVATURE_SPEED_TOLERANCE_REL {
        return 0.0;
    }
    let kappa = (e1.x * e2.y - e1.y * e2.x) / (speed * speed * speed) / scale;
    if kappa.is_finite() {
        kappa
    } else {
        0.0
    }
}

/// `v` limited to `[lo, hi]` (NaN stays NaN), like `f64::clamp` but without its panic for
/// `lo > hi`, whose message would pull float formatting into the wasm module.
pub(crate) fn clamp(v: f64, lo: f64, hi: f64) -> f64 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic() {
        let a = Point::new(1.0, 2.0);
        let b = Point::new(-3.0, 0.5);
        assert_eq!(a + b, Point::new(-2.0, 2.5));
        assert_eq!(a - b, Point::new(4.0, 1.5));
        assert_eq!(a * 2.0, Point::new(2.0, 4.0));
        assert_eq!(-a, Point::new(-1.0, -2.0));
        let mut c = a;
        c += b;
        assert_eq!(c, a + b);
        assert_eq!(Point::default(), Point::ZERO);
    }

    #[test]
    fn lerp_hits_the_endpoints_exactly() {
        let a = Point::new(0.1, -7.3);
        let b = Point::new(1e9 + 0.3, 2.2);
        assert_eq!(a.lerp(b, 0.0), a);
        assert_eq!(a.lerp(b, 1.0), b);
        assert_eq!(
            a.lerp(b, 0.5),
            Point::new((0.1 + 1e9 + 0.3) / 2.0, (-7.3 + 2.2) / 2.0)
        );
        let big = Point::new(1e300, -1e300);
        assert!(big.lerp(-big, 0.3).is_finite());
    }

    #[test]
    fn distance_does_not_overflow() {
        assert_eq!(Point::new(0.0, 0.0).distance(Point::new(3.0, 4.0)), 5.0);
        let d = Point::new(-1e300, -1e300).distance(Point::new(1e300, 1e300));
        assert!((d - 2.0 * 2f64.sqrt() * 1e300).abs() <= 1e285, "{d}");
    }

    #[test]
    fn max_diff_helper_is_symmetric() {
        let (a, b) = (Point::new(1.0, -2.0), Point::new(0.5, 3.0));
        assert_eq!(
            crate::test_util::max_diff(a, b),
            crate::test_util::max_diff(b, a)
        );
    }
}
