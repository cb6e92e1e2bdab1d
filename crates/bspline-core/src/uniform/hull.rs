//! Convex hulls of small point sets (the convex-hull property of B-spline segments).

use crate::Point;

/// `(a − o) × (b − o)`: positive when `o → a → b` turns counter-clockwise (y up).
fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// [`cross`]`(o, a, b)` evaluated in one order for every ordering of the three points (sorted
/// lexicographically, times the sign of the permutation), so that the tests of the hull never
/// contradict each other: for nearly collinear points rounding may get the sign of the exact
/// value wrong, but `orientation(c, b, a)` is always exactly `−orientation(a, b, c)`. The vertex
/// opposite the longest edge is the origin (the determinant is the same from each vertex), which
/// keeps the rounding error, `≈ ε · |a − o| · |b − o|`, smallest.
fn orientation(o: Point, a: Point, b: Point) -> f64 {
    let after = |u: Point, v: Point| u.x.total_cmp(&v.x).then(u.y.total_cmp(&v.y)).is_gt();
    let mut p = [o, a, b];
    let mut sign = 1.0;
    for (i, j) in [(0, 1), (1, 2), (0, 1)] {
        if after(p[i], p[j]) {
            p.swap(i, j);
            sign = -sign;
        }
    }
    let [p0, p1, p2] = p;
    let (l01, l12, l20) = (
        (p1 - p0).max_abs(),
        (p2 - p1).max_abs(),
        (p0 - p2).max_abs(),
    );
    let det = if l20 >= l01 && l20 >= l12 {
        cross(p1, p2, p0)
    } else if l01 >= l12 {
        cross(p2, p0, p1)
    } else {
        cross(p0, p1, p2)
    };
    sign * det
}

/// The largest coordinate magnitude of a point set (0 for an empty set).
fn max_magnitude(points: impl IntoIterator<Item = Point>) -> f64 {
    points.into_iter().fold(0.0, |m: f64, p| m.max(p.max_abs()))
}

/// `2^k` for `−1022 ≤ k ≤ 1023`, exactly.
fn pow2(k: i32) -> f64 {
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// An exact scaling by a power of two `2^k` that brings the largest coordinate magnitude of a
/// point set into `[2^509, 2^510)`. Scaled, every difference of two points is below `2^511` and
/// every cross product below `2^1023` (no overflow for any finite input, up to `f64::MAX`), a
/// cross product underflows only for triangles below `2^−2094` of the largest magnitude squared
/// (1e-300 next to 1e9 still counts), and, the scaling being exact, the differences keep the
/// precision of the input (a division by the largest magnitude would round every coordinate,
/// which for nearby points far from the origin is the whole difference).
#[derive(Clone, Copy)]
struct Scale(i32);

impl Scale {
    /// The scale for coordinates of magnitude up to `max_magnitude` (`2^0` for 0).
    fn of(max_magnitude: f64) -> Self {
        if max_magnitude > 0.0 {
            let exponent = ((max_magnitude.to_bits() >> 52) & 0x7ff) as i32 - 1023;
            Scale(510 - (exponent.max(-1022) + 1))
        } else {
            Scale(0)
        }
    }

    /// `v · 2^k`, in two steps so that each factor is a normal number.
    fn apply(self, v: f64) -> f64 {
        let first = self.0.min(1000);
        v * pow2(first) * pow2(self.0 - first)
    }

    /// The scaled point; also turns `−0.0` into `+0.0` so that sorting is numeric.
    fn point(self, p: Point) -> Point {
        Point::new(self.apply(p.x) + 0.0, self.apply(p.y) + 0.0)
    }
}

/// The convex hull of `points` by Andrew's monotone chain, counter-clockwise in a y-up frame
/// (clockwise on a y-down screen), starting at the lexicographically smallest `(x, y)` point.
///
/// The output contains each hull vertex once and no points that are collinear with their
/// neighbours; the returned points are copies of input points. Degenerate input gives 1 point
/// (all points equal) or 2 points (all collinear: the two extremes); empty input gives an empty
/// vector. Non-finite points are ignored, and points that differ by less than about `2^−1584`
/// times the largest magnitude (e.g. `5e-324` next to `0` among coordinates of size `1e300`)
/// count as one.
///
/// Only the signs of the orientation tests matter, so they are computed on coordinates scaled
/// exactly by a power of two (see `Scale`): no overflow for any finite input (`|coordinates|` up
/// to `f64::MAX`), full precision for nearby points far from the origin, and tests that agree
/// with each other for every order of the same three points (so no vertex appears twice, even
/// where the points are collinear to within rounding).
///
/// ```
/// use bspline_core::{convex_hull, Point};
/// let square = [
///     Point::new(0.0, 0.0), Point::new(1.0, 1.0), Point::new(1.0, 0.0),
///     Point::new(0.5, 0.5), Point::new(0.0, 1.0), Point::new(0.5, 0.0),
/// ];
/// let hull = convex_hull(&square);
/// assert_eq!(hull, [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0)]);
/// ```
pub fn convex_hull(points: &[Point]) -> Vec<Point> {
    hull_with_sort(points, |pts, compare| pts.sort_by(compare))
}

/// [`convex_hull`] of a segment's four control points, sorted by insertion (a generic sort
/// would add kilobytes to the wasm module for four elements).
pub(crate) fn convex_hull_of_four(points: &[Point; 4]) -> Vec<Point> {
    hull_with_sort(points, |pts, compare| {
        super::small_sort::sort_small_by(pts, compare);
    })
}

type Pair = (Point, Point);

/// Lexicographic order of the scaled points (the order the chain needs: the one its orientation
/// tests see), ties broken by the original points.
fn by_scaled(a: &Pair, b: &Pair) -> core::cmp::Ordering {
    (a.0.x.total_cmp(&b.0.x))
        .then(a.0.y.total_cmp(&b.0.y))
        .then(a.1.x.total_cmp(&b.1.x))
        .then(a.1.y.total_cmp(&b.1.y))
}

fn hull_with_sort(
    points: &[Point],
    sort: impl FnOnce(&mut [Pair], fn(&Pair, &Pair) -> core::cmp::Ordering),
) -> Vec<Point> {
    let finite: Vec<Point> = points.iter().copied().filter(|p| p.is_finite()).collect();
    let scale = Scale::of(max_magnitude(finite.iter().copied()));
    // (scaled, original)
    let mut pts: Vec<(Point, Point)> = finite
        .iter()
        .map(|&p| (scale.point(p), Point::new(p.x + 0.0, p.y + 0.0)))
        .collect();
    sort(&mut pts, by_scaled);
    pts.dedup_by(|a, b| a.0 == b.0);
    if pts.len() <= 2 {
        return pts.into_iter().map(|(_, p)| p).collect();
    }
    let mut lower: Vec<(Point, Point)> = Vec::with_capacity(pts.len());
    for &p in &pts {
        while lower.len() >= 2
            && orientation(lower[lower.len() - 2].0, lower[lower.len() - 1].0, p.0) <= 0.0
        {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<(Point, Point)> = Vec::with_capacity(pts.len());
    for &p in pts.iter().rev() {
        while upper.len() >= 2
            && orientation(upper[upper.len() - 2].0, upper[upper.len() - 1].0, p.0) <= 0.0
        {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    if lower.len() == 2 && lower[0].0 == lower[1].0 {
        lower.pop();
    }
    lower.into_iter().map(|(_, p)| p).collect()
}

/// Distance from `p` to the segment `[a, b]`.
fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len2 = d.x * d.x + d.y * d.y;
    if len2 == 0.0 {
        return p.distance(a);
    }
    let t = crate::point::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / len2, 0.0, 1.0);
    p.distance(a + d * t)
}

/// `true` if `p` lies inside or on the convex polygon `hull`, or within the absolute distance
/// `tol` of it.
///
/// `hull` must be convex and counter-clockwise (y up), as returned by [`convex_hull`]; 1 and 2
/// points (a point, a segment) are accepted. An empty hull, a non-finite `p` or a non-finite
/// hull vertex gives `false`; a negative or NaN `tol` is treated as 0 (inside or on the hull).
/// Computed on coordinates scaled exactly by a power of two, as in [`convex_hull`], so it does
/// not overflow.
pub fn hull_contains(hull: &[Point], p: Point, tol: f64) -> bool {
    if hull.is_empty() || !p.is_finite() || hull.iter().any(|q| !q.is_finite()) {
        return false;
    }
    let magnitude = max_magnitude(hull.iter().copied().chain([p]));
    if magnitude == 0.0 {
        return true;
    }
    let scale = Scale::of(magnitude);
    let tol = scale.apply(tol.max(0.0));
    let q = scale.point(p);
    let h: Vec<Point> = hull.iter().map(|&v| scale.point(v)).collect();
    if h.len() >= 3 {
        let inside = (0..h.len()).all(|k| orientation(h[k], h[(k + 1) % h.len()], q) >= 0.0);
        if inside {
            return true;
        }
    }
    if h.len() == 1 {
        return q.distance(h[0]) <= tol;
    }
    (0..h.len()).any(|k| distance_to_segment(q, h[k], h[(k + 1) % h.len()]) <= tol)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signed_area2(h: &[Point]) -> f64 {
        (0..h.len())
            .map(|k| {
                let (a, b) = (h[k], h[(k + 1) % h.len()]);
                a.x * b.y - a.y * b.x
            })
            .sum()
    }

    #[test]
    fn degenerate_inputs() {
        assert!(convex_hull(&[]).is_empty());
        let p = Point::new(1.0, 2.0);
        assert_eq!(convex_hull(&[p, p, p]), vec![p]);
        let line = [
            Point::new(0.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 2.0),
        ];
        assert_eq!(
            convex_hull(&line),
            vec![Point::new(0.0, 0.0), Point::new(2.0, 2.0)]
        );
        assert_eq!(
            convex_hull(&[Point::new(f64::NAN, 0.0), p]),
            vec![p],
            "non-finite points are ignored"
        );
        assert!(hull_contains(&[p], p, 0.0));
        assert!(hull_contains(&[p], Point::new(1.0, 2.5), 0.5));
        assert!(!hull_contains(&[p], Point::new(1.0, 2.5), 0.4));
        assert!(!hull_contains(&[], p, 1.0));
        let seg = [Point::new(0.0, 0.0), Point::new(2.0, 0.0)];
        assert!(hull_contains(&seg, Point::new(1.0, 0.1), 0.1));
        assert!(!hull_contains(&seg, Point::new(1.0, 0.2), 0.1));
        assert!(!hull_contains(&seg, Point::new(f64::NAN, 0.0), 0.1));
    }

    #[test]
    fn square_with_inner_and_collinear_points() {
        let pts = [
            Point::new(1.0, 1.0),
            Point::new(0.0, 0.0),
            Point::new(0.0, 1.0),
            Point::new(1.0, 0.0),
            Point::new(0.5, 0.0),
            Point::new(0.0, 0.5),
            Point::new(0.3, 0.7),
            Point::new(-0.0, 0.25),
        ];
        let h = convex_hull(&pts);
        assert_eq!(
            h,
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(1.0, 1.0),
                Point::new(0.0, 1.0)
            ]
        );
        assert!(hull_contains(&h, Point::new(0.5, 0.5), 0.0));
        assert!(hull_contains(&h, Point::new(1.0, 0.5), 0.0));
        assert!(hull_contains(&h, Point::new(1.05, 0.5), 0.1));
        assert!(!hull_contains(&h, Point::new(1.2, 0.5), 0.1));
        assert!(
            !hull_contains(&h, Point::new(1.1, 1.1), 0.1),
            "corner: distance is 0.14"
        );
    }

    /// Cross products of raw coordinates near 1e300 overflow to ±inf or NaN; the hull must
    /// still be right.
    #[test]
    fn huge_coordinates_do_not_overflow() {
        let m = 1e300;
        let pts = [
            Point::new(-m, -m),
            Point::new(m, -m),
            Point::new(m, m),
            Point::new(-m, m),
            Point::new(0.0, 0.0),
            Point::new(0.0, -m),
        ];
        let h = convex_hull(&pts);
        assert_eq!(h.len(), 4, "{h:?}");
        assert!(signed_area2(&convert(&h, 1.0 / m)) > 0.0);
        assert!(hull_contains(&h, Point::new(0.5 * m, 0.5 * m), 0.0));
        assert!(!hull_contains(&h, Point::new(1.5 * m, 0.5 * m), 0.0));
        let tiny: Vec<Point> = pts.iter().map(|&p| p * 1e-310).collect();
        assert_eq!(convex_hull(&tiny).len(), 4);
        let max = [
            Point::new(f64::MAX, f64::MAX),
            Point::new(-f64::MAX, f64::MAX),
            Point::new(0.0, -f64::MAX),
        ];
        assert_eq!(convex_hull(&max).len(), 3);
    }

    fn convert(h: &[Point], s: f64) -> Vec<Point> {
        h.iter().map(|&p| p * s).collect()
    }
}
