/**
 * The library's free functions and constants: {@link BASIS_MATRIX}, {@link blendingFunctions},
 * {@link blendingDerivatives} and {@link sampleBezierOfPolygon}.
 * @module
 */

import { core } from "../core/raw.js";
import { streamCounted } from "../core/stream.js";
import { checkNumber } from "./arguments.js";
import { type PointsInput, toFlatCoordinates } from "./point-input.js";

/**
 * M_BS, the uniform cubic B-spline basis matrix, rows of `[a, b, c, d]ᵀ = M_BS · [P_{i−3}, P_{i−2},
 * P_{i−1}, P_i]ᵀ` with the 1/6 factor included:
 * ```
 *        ⎡ −1   3  −3   1 ⎤
 *  1/6 · ⎢  3  −6   3   0 ⎥
 *        ⎢ −3   0   3   0 ⎥
 *        ⎣  1   4   1   0 ⎦
 * ```
 * (The notes print the last row as −1 4 1 0; the sign is a typo: d = (P_{i−3} + 4P_{i−2} + P_{i−1})/6.)
 * A frozen array of frozen rows; a unit test checks it against the Rust core's matrix.
 *
 * @example
 * ```ts
 * BASIS_MATRIX[3]; // [1/6, 4/6, 1/6, 0]: d = (P_{i−3} + 4 P_{i−2} + P_{i−1}) / 6
 * ```
 */
export const BASIS_MATRIX: readonly (readonly [number, number, number, number])[] = Object.freeze([
  Object.freeze([-1 / 6, 3 / 6, -3 / 6, 1 / 6] as const),
  Object.freeze([3 / 6, -6 / 6, 3 / 6, 0] as const),
  Object.freeze([-3 / 6, 0, 3 / 6, 0] as const),
  Object.freeze([1 / 6, 4 / 6, 1 / 6, 0] as const),
]);

function blending(t: number, order: number): [number, number, number, number] {
  const c = core();
  c.check(c.raw.bs_blending(t, order));
  const r = c.result;
  return [r[0], r[1], r[2], r[3]];
}

/**
 * The four uniform cubic blending functions at t ∈ [0, 1]:
 * - B_{i−3}(t) = (1 − t)³ / 6
 * - B_{i−2}(t) = (3t³ − 6t² + 4) / 6
 * - B_{i−1}(t) = (−3t³ + 3t² + 3t + 1) / 6   (the notes print −3t in place of +3t: a typo)
 * - B_i(t) = t³ / 6
 *
 * They are non-negative on [0, 1] and sum to 1 (partition of unity).
 * @throws TypeError if t is not a number; RangeError if t is outside [0, 1] or not finite.
 * @example
 * ```ts
 * blendingFunctions(0.5); // [1/48, 23/48, 23/48, 1/48]
 * ```
 */
export function blendingFunctions(t: number): [number, number, number, number] {
  checkNumber(t, "t");
  return blending(t, 0);
}

/**
 * Derivatives d^order/dt^order of the four blending functions at t ∈ [0, 1], order 0 to 3:
 * order 1 `[−(1 − t)²/2, (3t² − 4t)/2, (−3t² + 2t + 1)/2, t²/2]`, order 2 `[1 − t, 3t − 2,
 * 1 − 3t, t]`, order 3 `[−1, 3, −3, 1]`. For order ≥ 1 they sum to 0.
 * @throws TypeError if an argument is not a number; RangeError for t outside [0, 1] or an order
 *   other than 0, 1, 2, 3.
 * @example
 * ```ts
 * blendingDerivatives(0, 1); // [−1/2, 0, 1/2, 0]: Q′(0) = (P_{i−1} − P_{i−3}) / 2
 * ```
 */
export function blendingDerivatives(t: number, order: number): [number, number, number, number] {
  checkNumber(t, "t");
  checkNumber(order, "order");
  return blending(t, order);
}

/**
 * Samples the single Bézier curve of degree n − 1 whose control polygon is `points`
 * (the notes' closing comparison "Bézier vs B-spline"), at t = j / samples, j = 0…samples,
 * by de Casteljau's algorithm.
 * @returns interleaved `[x0, y0, …]`, samples + 1 points.
 * @throws TypeError for malformed points (as {@link BSplineCurve}); RangeError for fewer than 2
 *   points, a `samples` that is not a positive integer, or points² × (samples + 1) above 1e9
 *   (de Casteljau costs O(n²) per sample).
 * @example
 * ```ts
 * sampleBezierOfPolygon([[0, 0], [1, 2], [2, 0]], 2); // [0, 0, 1, 1, 2, 0]
 * ```
 */
export function sampleBezierOfPolygon(points: PointsInput, samples: number): Float64Array {
  const coords = toFlatCoordinates(points);
  checkNumber(samples, "samples");
  const c = core();
  c.writeInput(coords);
  return streamCounted(c, 2, (first) => c.raw.bs_polygon_bezier(coords.length, samples, first));
}
