/**
 * The basis functions N_{i,p} of a knot vector over its whole range [t₀, t_{n+p}], for the knot
 * editor's plot, computed with the package's public API only (the core's basis functions of a
 * general curve are not exported yet; see the report of #9).
 *
 * How: a basis function depends only on its own knots t_i … t_{i+p+1}, so the knot vector is
 * extended by p unit-spaced knots at each end (multiplicities unchanged); the extended curve's
 * domain is then the whole range [t₀, t_{n+p}], and its basis function i + p is N_{i,p}. The
 * curve with control points (ξ_j, δ_{j,i+p}), where ξ_j are the Greville abscissae
 * (t'_{j+1} + … + t'_{j+p})/p, traces (u, N_{i,p}(u)) exactly: a B-spline reproduces the linear
 * function u from its Greville abscissae (linear precision).
 * @module
 */
import { BSplineCurve } from "../../index.js";

/** One basis function sampled: interleaved (u, N(u)) pairs. */
export type BasisSamples = Float64Array;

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
  return Array.from({ length: n }, (_, j) => {
    let sum = 0;
    for (let r = 1; r <= degree; r++) sum += knots[j + r];
    return sum / degree;
  });
}

/**
 * N_{0,p} … N_{n−1,p} of `knots` (n + p + 1 non-decreasing values with t₀ < t_{n+p}), each
 * sampled `perSpan` times in every non-empty span of the whole range.
 * @throws RangeError from the core for a knot vector it rejects.
 */
export function basisFunctions(
  knots: readonly number[],
  degree: number,
  perSpan = 24,
): BasisSamples[] {
  const n = knots.length - degree - 1;
  const extended = extendedKnots(knots, degree);
  const xi = greville(extended, degree);
  const out: BasisSamples[] = [];
  for (let i = 0; i < n; i++) {
    const points = xi.map((x, j): [number, number] => [x, j === i + degree ? 1 : 0]);
    const curve = new BSplineCurve(points, { degree, knots: extended });
    try {
      out.push(curve.sample(perSpan));
    } finally {
      curve.free();
    }
  }
  return out;
}
