//! Convex hulls of small point sets (the convex-hull property of B-spline segments).

use crate::Point;

/// `(a − o) × (b − o)`: positive when `o → a → b` turns counter-clockwise (y up).
fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// The largest coordinate magnitude of a point set (0 for an empty set).
fn max_magnitude(points: impl IntoIterator<Item = Point>) -> f64 {
    points.into_iter().fold(0.0, |m: f64, p| m.max(p.max_abs()))
}

/// Divides by `scale` unless it is zero; the result has coordinates in `[−1, 1]` when `scale`
/// is the largest magnitude. Also turns `−0.0` into `+0.0` so that sorting is numeric.
fn normalised(p: Point, scale: f64) -> Point {
    if scale > 0.0 {
        Point::new(p.x / scale + 0.0, p.y / scale + 0.0)
    } else {
        Point::new(p.x + 0.0, p.y + 0.0)
    }
}

/// The convex hull of `points` by Andrew's monotone chain, counter-clockwise in a y-up frame
/// (clockwise on a y-down screen), starting at the lexicographically smallest `(x, y)` point.
///
/// The output contains each hull vertex once and no points that are collinear with their
/// neighbours; the returned points are copies of input points. Degenerate input gives 1 point
/// (all points equal) or 2 points (all collinear: the two extremes); empty input gives an empty
/// vector. Non-finite points are ignored.
///
/// Only the signs of the orientation tests matter, so they are computed on coordinates divided
/// by the largest magnitude: no overflow for any finite input (e.g. `|coordinates|` up to
/// `f64::MAX`).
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
        crate::small_sort::sort_small_by(pts, compare);
    })
}

type Pair = (Point, Point);

fn by_original(a: &Pair, b: &Pair) -> core::cmp::Ordering {
    a.1.x.total_cmp(&b.1.x).then(a.1.y.total_cmp(&b.1.y))
}

fn hull_with_sort(
    points: &[Point],
    sort: impl FnOnce(&mut [Pair], fn(&Pair, &Pair) -> core::cmp::Ordering),
) -> Vec<Point> {
    let finite: Vec<Point> = points.iter().copied().filter(|p| p.is_finite()).collect();
    let scale = max_magnitude(finite.iter().copied());
    // (normalised, original)
    let mut pts: Vec<(Point, Point)> = finite
        .iter()
        .map(|&p| (normalised(p, scale), Point::new(p.x + 0.0, p.y + 0.0)))
        .collect();
    sort(&mut pts, by_original);
    pts.dedup_by(|a, b| a.1 == b.1);
    if pts.len() <= 2 {
        return pts.into_iter().map(|(_, p)| p).collect();
    }
    let mut lower: Vec<(Point, Point)> = Vec::with_capacity(pts.len());
    for &p in &pts {
        while lower.len() >= 2
            && cross(lower[lower.len() - 2].0, lower[lower.len() - 1].0, p.0) <= 0.0
        {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<(Point, Point)> = Vec::with_capacity(pts.len());
    for &p in pts.iter().rev() {
        while upper.len() >= 2
            && cross(upper[upper.len() - 2].0, upper[upper.len() - 1].0, p.0) <= 0.0
        {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    if lower.len() == 2 && lower[0].1 == lower[1].1 {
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
/// Computed on coordinates divided by the largest magnitude, so it does not overflow.
pub fn hull_contains(hull: &[Point], p: Point, tol: f64) -> bool {
    if hull.is_empty() || !p.is_finite() || hull.iter().any(|q| !q.is_finite()) {
        return false;
    }
    let scale = max_magnitude(hull.iter().copied().chain([p]));
    if scale == 0.0 {
        return true;
    }
    let tol = tol.max(0.0) / scale;
    let q = normalised(p, scale);
    let h: Vec<Point> = hull.iter().map(|&v| normalised(v, scale)).collect();
    if h.len() >= 3 {
        let inside = (0..h.len()).all(|k| cross(h[k], h[(k + 1) % h.len()], q) >= 0.0);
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
