/**
 * The basis functions N_{i,p} of a knot vector over its whole range [t₀, t_{n+p}], for the knot
 * editor's plot, computed with the package's public API only (the core's basis functions of a
 * general curve are not exported yet; see the report of #9).
 *
 * How: a basis function depends only on its own knots t_i … t_{i+p+1}, so the knot vector is
 * extended by p unit-spaced knots at each end (multiplicities unchanged); the extended curve's
 * domain is then the whole range [t₀, t_{n+p}], and its basis function i + p is N_{i,p}. The
 * curve with control points (ξ_j, y_j), where ξ_j are the Greville abscissae
 * (t'_{j+1} + … + t'_{j+p})/p, traces (u, Σ y_{i+p} N_{i,p}(u)) exactly: a B-spline reproduces
 * the linear function u from its Greville abscissae (linear precision).
 *
 * No O(n²) (#20: one curve of the whole vector per function made advanced mode O(n²)): N_{i,p}
 * is non-zero on its p + 1 spans only, so functions p + 1 or more apart never overlap, and the
 * curve with y = 1 at several such functions traces, on each span, the one of them that lives
 * there. So the functions asked for are grouped by i mod (p + 1), one curve a group, each sampled
 * once: {@link basisPieces} costs at most p + 1 curves for all n functions (one for every
 * (p + 1)-th), and O(n · p · perSpan) numbers.
 * @module
 */
import { BSplineCurve } from "../../index.js";

/** One basis function sampled: interleaved (u, N(u)) pairs. */
export type BasisSamples = Float64Array;

/** N_{index,p} on one non-empty span [a, b] = [t_span, t_{span+1}] of its support. */
export interface BasisPiece {
  /** i of N_{i,p}. */
  index: number;
  /** j of the span [t_j, t_{j+1}]. */
  span: number;
  a: number;
  b: number;
  /** Values at u = a + k (b − a) / perSpan, k = 0 … perSpan. */
  values: Float64Array;
}

/** The knot vector with p unit-spaced knots added below t₀ and above t_{n+p}. */
export function extendedKnots(knots: readonly number[], degree: number): number[] {
  const first = knots[0];
  const last = knots[knots.length - 1];
  const below = Array.from({ length: degree }, (_, j) => first - (degree - j));
  const above = Array.from({ length: degree }, (_, j) => last + j + 1);
  return [...below, ...knots, ...above];
}

/** Greville abscissae ξ_j = (t_{j+1} + … + t_{j+p}) / p of a knot vector, j = 0 … n − 1. */
export function greville(knots: readonly number[], degree: number): number[] {
  const n = knots.length - degree - 1;
  const out = new Array<number>(Math.max(0, n));
  for (let j = 0; j < n; j++) {
    let sum = 0;
    for (let r = 1; r <= degree; r++) sum += knots[j + r];
    out[j] = sum / degree;
  }
  return out;
}

/** The non-empty spans [t_j, t_{j+1}] of `knots`, as j. */
export function nonEmptySpans(knots: readonly number[]): number[] {
  const spans: number[] = [];
  for (let j = 0; j + 1 < knots.length; j++) if (knots[j] < knots[j + 1]) spans.push(j);
  return spans;
}

/**
 * The basis functions `indices` (all of N_{0,p} … N_{n−1,p} by default) of `knots` (n + p + 1
 * non-decreasing values with t₀ < t_{n+p}), each on every non-empty span of its support, sampled
 * `perSpan` times per span, by function: one curve of the core per class i mod (p + 1) asked for.
 * @throws RangeError from the core for a knot vector it rejects.
 */
export function basisPieces(
  knots: readonly number[],
  degree: number,
  perSpan = 24,
  indices?: Iterable<number>,
): BasisPiece[] {
  const p = degree;
  const n = knots.length - p - 1;
  const wanted = [...new Set(indices ?? Array.from({ length: Math.max(0, n) }, (_, k) => k))]
    .filter((i) => Number.isInteger(i) && i >= 0 && i < n)
    .sort((a, b) => a - b);
  if (wanted.length === 0) return [];
  const extended = extendedKnots(knots, p);
  const xi = greville(extended, p);
  // Segment k of the curves is the k-th non-empty span of the whole range.
  const segmentOf = new Int32Array(knots.length).fill(-1);
  nonEmptySpans(knots).forEach((j, k) => {
    segmentOf[j] = k;
  });
  const classes = new Map<number, Float64Array>();
  for (const i of wanted) {
    const r = i % (p + 1);
    let y = classes.get(r);
    if (!y) {
      y = new Float64Array(xi.length);
      classes.set(r, y);
    }
    y[i + p] = 1;
  }
  const sampled = new Map<number, Float64Array>();
  for (const [r, y] of classes) {
    const flat = new Float64Array(2 * xi.length);
    for (let j = 0; j < xi.length; j++) {
      flat[2 * j] = xi[j];
      flat[2 * j + 1] = y[j];
    }
    const curve = new BSplineCurve(flat, { degree: p, knots: extended });
    try {
      sampled.set(r, curve.sample(perSpan));
    } finally {
      curve.free();
    }
  }
  const pieces: BasisPiece[] = [];
  for (const i of wanted) {
    const samples = sampled.get(i % (p + 1)) as Float64Array;
    for (let j = i; j <= i + p; j++) {
      const k = segmentOf[j];
      if (k < 0) continue;
      const values = new Float64Array(perSpan + 1);
      for (let s = 0; s <= perSpan; s++) values[s] = samples[2 * (k * perSpan + s) + 1];
      pieces.push({ index: i, span: j, a: knots[j], b: knots[j + 1], values });
    }
  }
  return pieces;
}

/**
 * N_{0,p} … N_{n−1,p} of `knots` (n + p + 1 non-decreasing values with t₀ < t_{n+p}), each
 * sampled `perSpan` times in every non-empty span of the whole range (zero outside its
 * support). O(n²) numbers: for checks on small vectors; the plot uses {@link basisPieces}.
 * @throws RangeError from the core for a knot vector it rejects.
 */
export function basisFunctions(
  knots: readonly number[],
  degree: number,
  perSpan = 24,
): BasisSamples[] {
  const n = knots.length - degree - 1;
  const spans = nonEmptySpans(knots);
  const count = spans.length * perSpan + 1;
  const us = new Float64Array(count);
  spans.forEach((j, k) => {
    const a = knots[j];
    const b = knots[j + 1];
    for (let s = 0; s <= perSpan; s++) us[k * perSpan + s] = a + ((b - a) * s) / perSpan;
  });
  const out = Array.from({ length: n }, () => {
    const f = new Float64Array(2 * count);
    for (let g = 0; g < count; g++) f[2 * g] = us[g];
    return f;
  });
  const order = new Map(spans.map((j, k) => [j, k]));
  for (const piece of basisPieces(knots, degree, perSpan)) {
    const first = (order.get(piece.span) ?? 0) * perSpan;
    const f = out[piece.index];
    for (let s = 0; s <= perSpan; s++) {
      const v = piece.values[s];
      // Where two spans meet, both pieces give the value; keep the non-zero one.
      if (v !== 0 || s > 0) f[2 * (first + s) + 1] = v;
    }
  }
  return out;
}
