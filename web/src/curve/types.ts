/**
 * The types of `BSplineCurve`'s arguments and results.
 * @module
 */
import type { clampedKnots, periodicKnots, uniformKnots } from "./knots.js";

/** A point in the plane as returned by the API. */
export type Vec2 = [x: number, y: number];

/** Options of the `BSplineCurve` constructor. */
export interface CurveOptions {
  /** Closed curves wrap around: n points give n segments (default `false`: n − degree
   * segments). */
  closed?: boolean;
  /** The degree p ≥ 1, fewer than the number of points (default 3, the notes' cubic curve). */
  degree?: number;
  /** The knot vector t_0 … t_{n+p}: non-decreasing, exactly n + degree + 1 numbers, with a
   * non-empty domain [t_p, t_n]. Default: uniform, t_i = i − p, so that the domain is
   * [0, n − p] like the uniform cubic curve's. Not with `closed` (a closed curve uses periodic
   * knots over its wrapped points). See {@link uniformKnots}, {@link clampedKnots} and
   * {@link periodicKnots}. */
  knots?: ArrayLike<number>;
  /** One positive weight per control point: a rational curve (NURBS). All weights equal give the
   * non-rational curve. */
  weights?: ArrayLike<number>;
}

/** The Bézier form of any curve (`BSplineCurve.toBezierSegments`): one segment per
 * non-empty knot span, each of `degree + 1` control points. */
export interface BezierSegments {
  degree: number;
  /** The number of segments. */
  count: number;
  /** `count × (degree + 1)` points, interleaved, segment after segment. */
  points: Float64Array;
  /** For a rational curve, the weight of each point (`count × (degree + 1)`); otherwise null. */
  weights: Float64Array | null;
}

/** How `BSplineCurve.sample` evaluates. */
export type SampleMethod = "direct" | "forward-differences";

/** Options of `BSplineCurve.sample` and `BSplineCurve.sampleInto`. */
export interface SampleOptions {
  /** `"direct"` (Horner's rule at each t, the notes' brute force) or `"forward-differences"`
   * (3 additions per coordinate per step after a setup per segment, summed relative to the
   * segment's start point so that small steps survive large offsets). Both are exact to rounding. */
  method?: SampleMethod;
}

/** Which four control points make Q(u), and their weights (the blending functions at t). */
export interface WeightsAtParameter {
  /** 0-based segment index k (the notes' Q_{k+3}). */
  segment: number;
  /** Local parameter t ∈ [0, 1] within the segment. */
  t: number;
  /** Indices of P_{i−3}, P_{i−2}, P_{i−1}, P_i. */
  indices: [number, number, number, number];
  /** B_{i−3}(t), B_{i−2}(t), B_{i−1}(t), B_i(t); they sum to 1. */
  weights: [number, number, number, number];
}

/** One side of a join: the point and its first three derivatives with respect to u. */
export interface JoinSide {
  /** The segment (0-based; the notes' Q_{segment+3}). */
  segment: number;
  point: Vec2;
  /** Q′, Q″, Q‴. */
  d1: Vec2;
  d2: Vec2;
  d3: Vec2;
}

/** Both sides of a join of two segments, from `BSplineCurve.joinDerivatives`. */
export interface JoinDerivatives {
  /** The join index j = the parameter u of the knot (the notes' knot t_{j+3}). */
  join: number;
  /** The segment that ends at the join, at its t = 1 (segment j − 1; n − 1 for a closed curve's join 0). */
  left: JoinSide;
  /** The segment that starts at the join, at its t = 0 (segment j). */
  right: JoinSide;
  /** Q‴ right − Q‴ left: P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3} (indices mod n when closed). */
  thirdDerivativeJump: Vec2;
}
