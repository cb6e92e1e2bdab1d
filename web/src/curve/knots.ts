/**
 * The usual knot vectors for `new BSplineCurve(points, { degree, knots })`.
 *
 * Terminology differs between texts: what this library calls *clamped* (the curve starts at the
 * first control point and ends at the last) many texts call *open uniform*, while others use
 * "open" for any curve that is not closed. Here *uniform* means equally spaced knots (the
 * curve starts and ends inside the control polygon), *clamped* means degree + 1 equal knots at
 * each end, and *periodic* is the knot vector of a closed curve.
 * @module
 */

import { core } from "../core/raw.js";
import { checkNumber } from "./arguments.js";

function knotVector(kind: number, n: number, degree: number): Float64Array {
  checkNumber(n, "n");
  checkNumber(degree, "degree");
  const c = core();
  const raw = c.requireGeneral("a knot vector");
  c.check(raw.bs_knot_vector(kind, n, degree));
  return c.copyOut(c.result[0], c.result[1]);
}

/**
 * Uniform knots t_i = i − degree, i = 0 … n + degree, for n control points: the domain is
 * [0, n − degree], the default of {@link BSplineCurve} (for degree 3 the notes' curve).
 * @throws RangeError unless 1 ≤ degree < n (and n ≤ 1 000 000).
 * @example
 * ```ts
 * uniformKnots(4, 2); // [-2, -1, 0, 1, 2, 3, 4]: domain [0, 2]
 * ```
 */
export function uniformKnots(n: number, degree: number): Float64Array {
  return knotVector(0, n, degree);
}

/**
 * Clamped knots ("open uniform" in some texts): degree + 1 zeros, then 1, 2, …, then
 * degree + 1 times n − degree. The curve starts at P₀ and ends at P_{n−1}, tangent to the
 * first and last legs of the polygon; with n = degree + 1 it is the Bézier curve of the points.
 * @throws RangeError unless 1 ≤ degree < n.
 * @example
 * ```ts
 * clampedKnots(5, 2); // [0, 0, 0, 1, 2, 3, 3, 3]
 * ```
 */
export function clampedKnots(n: number, degree: number): Float64Array {
  return knotVector(1, n, degree);
}

/**
 * The knots of a closed (periodic) curve of n control points: uniform knots 0 … n + 2·degree for
 * the n + degree wrapped points P₀ … P_{n−1}, P₀ … P_{degree−1} (domain [degree, n + degree]).
 * `new BSplineCurve(points, { degree, closed: true })` does this wrapping itself.
 * @throws RangeError for n < 3 or a degree outside 1 … 32.
 * @example
 * ```ts
 * periodicKnots(3, 2); // [0, 1, 2, 3, 4, 5, 6, 7]: domain [2, 5]
 * ```
 */
export function periodicKnots(n: number, degree: number): Float64Array {
  return knotVector(2, n, degree);
}
