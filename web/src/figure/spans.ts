/**
 * The spans of any curve, as the figure names and walks them: the notes' segments of the
 * uniform cubic curve, or the non-empty knot spans [t_i, t_{i+1}) of a general curve (each
 * drawn in its own colour and named Q_i after its last control point P_i, as in the notes), the
 * control points that make each span and the spans each point shapes, and the figure's
 * parameter.
 *
 * **The figure's parameter** s runs over [0, segmentCount] for every curve (the player, the
 * slider and the hit test use it): in span k, s = k + f stands for u = a_k + f·(b_k − a_k), so
 * for the uniform cubic curve (and any uniform knots) s = u. {@link SpanGeometry.uAt} and
 * {@link SpanGeometry.sAt} convert.
 *
 * Read from the curve's degree, knots and point count only (cached per curve object, whose
 * knots never change). The knot vector's layout is the library's documented one.
 * @module
 */
import type { BSplineCurve } from "../curve/bspline-curve.js";
import { subscript } from "../model/model.js";

export interface SpanGeometry {
  /** False for the notes' uniform cubic curve. */
  readonly general: boolean;
  readonly degree: number;
  readonly closed: boolean;
  /** The number of spans (the curve's segmentCount). */
  readonly count: number;
  /** The full knot vector (the default or periodic one when the curve has none of its own). */
  readonly knots: readonly number[];
  /** u at the start of span k, and at the end of the last (count + 1 entries). */
  readonly ends: readonly number[];
  /** Span k is [t_i, t_{i+1}) with i = knotIndex[k]. */
  readonly knotIndex: readonly number[];
  /** The figure's parameter s ∈ [0, count] → u in the domain. */
  uAt(s: number): number;
  /** u → s (clamped to the domain). */
  sAt(u: number): number;
  /** The span containing u (the right one at a knot, the last one at the end). */
  spanAt(u: number): number;
  /** The control points of span k: P_{i−p} … P_i (indices mod n when closed). */
  pointsOf(k: number): number[];
  /** The spans that control point i shapes (ascending). */
  affectedBy(i: number): number[];
  /** "Q₅" for the span ending at P₅. */
  label(k: number): string;
  /** The indices j with t_j = the value at span end `e` (0 … count). */
  knotsAt(e: number): number[];
}

const cache = new WeakMap<BSplineCurve, SpanGeometry>();

/** "t₅", "t₂ = t₃", "t₀ = … = t₃": the knots at one value. */
export function knotGroupLabel(indices: readonly number[]): string {
  if (indices.length === 0) return "";
  const first = `t${subscript(indices[0])}`;
  const last = `t${subscript(indices[indices.length - 1])}`;
  if (indices.length === 1) return first;
  return indices.length === 2 ? `${first} = ${last}` : `${first} = … = ${last}`;
}

/** The geometry of `curve`'s spans (cached). */
export function spanGeometry(curve: BSplineCurve): SpanGeometry {
  let g = cache.get(curve);
  if (!g) {
    g = compute(curve);
    cache.set(curve, g);
  }
  return g;
}

function compute(curve: BSplineCurve): SpanGeometry {
  const p = curve.degree;
  const n = curve.pointCount;
  const closed = curve.closed;
  const own = curve.knots;
  const general = p !== 3 || own !== null || curve.weights !== null;
  // Without knots of its own the curve has t_j = j − p: domain [0, n − p] (open) or, over the
  // n + p wrapped points, [0, n] (closed).
  const total = closed ? n + 2 * p + 1 : n + p + 1;
  const knots = own ? Array.from(own) : Array.from({ length: total }, (_, j) => j - p);
  const last = closed ? n + p : n; // the domain is [t_p, t_last]
  const ends: number[] = [];
  const knotIndex: number[] = [];
  for (let i = p; i < last; i++) {
    if (knots[i] < knots[i + 1]) {
      ends.push(knots[i]);
      knotIndex.push(i);
    }
  }
  ends.push(knots[last]);
  const count = knotIndex.length;
  const wrap = (j: number) => (closed ? j % n : j);
  const pointsOf = (k: number) =>
    Array.from({ length: p + 1 }, (_, r) => wrap(knotIndex[k] - p + r));
  // Binary searches (ten thousand spans are walked every frame otherwise).
  const spanAt = (u: number) => {
    // The last k < count with k = 0 or ends[k] <= u.
    let lo = 0;
    let hi = count - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (u >= ends[mid]) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  /** The first k with knotIndex[k] >= v. */
  const firstIndexAtLeast = (v: number) => {
    let lo = 0;
    let hi = count;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (knotIndex[mid] < v) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  return {
    general,
    degree: p,
    closed,
    count,
    knots,
    ends,
    knotIndex,
    uAt(s) {
      if (count === 0) return ends[0] ?? 0;
      const c = Math.min(Math.max(Number.isFinite(s) ? s : 0, 0), count);
      const k = Math.min(Math.floor(c), count - 1);
      const f = c - k;
      return f === 0 ? ends[k] : ends[k] + f * (ends[k + 1] - ends[k]);
    },
    sAt(u) {
      if (count === 0) return 0;
      const v = Math.min(Math.max(u, ends[0]), ends[count]);
      const k = spanAt(v);
      return k + (v - ends[k]) / (ends[k + 1] - ends[k]);
    },
    spanAt,
    pointsOf,
    affectedBy(i) {
      // Span k holds P_j for j = knotIndex[k] − p … knotIndex[k], taken mod n when closed: the
      // spans with knotIndex[k] ∈ [v, v + p] for v = i (and i + n, wrapped).
      const out = new Set<number>();
      for (const v of closed ? [i, i + n] : [i]) {
        for (let k = firstIndexAtLeast(v); k < count && knotIndex[k] <= v + p; k++) out.add(k);
      }
      return [...out].sort((a, b) => a - b);
    },
    label(k) {
      return `Q${subscript(knotIndex[k])}`;
    },
    knotsAt(e) {
      const v = ends[e];
      const out: number[] = [];
      knots.forEach((t, j) => {
        if (t === v) out.push(j);
      });
      return out;
    },
  };
}
