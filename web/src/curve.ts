/// <reference lib="esnext.disposable" preserve="true" />
/**
 * {@link BSplineCurve}: a uniform cubic B-spline whose maths runs in WebAssembly.
 *
 * Notation follows the lecture notes: control points P₀…P_m (n = m + 1 of them), segments
 * Q₃…Q_m. Here segments are numbered from 0: segment k is the notes' Q_{k+3} and is determined by
 * P_k, P_{k+1}, P_{k+2}, P_{k+3} (indices mod n when the curve is closed). The global parameter u
 * runs over [0, segmentCount]; in segment k the local parameter is t = u − k ∈ [0, 1].
 * @module
 */
import { checkNumber } from "./arguments.js";
import { type CurveRecord, release } from "./core/residency.js";
import { bezierSegments, deBoorTriangle, insertKnot, interpolation } from "./curve-general.js";
import * as queries from "./curve-queries.js";
import { coreOf, live, loadCurve, setPoint } from "./curve-record.js";
import * as sampling from "./curve-sampling.js";
import type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./curve-types.js";
import type { PointsInput } from "./points.js";

export type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  JoinSide,
  SampleMethod,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./curve-types.js";
export {
  BASIS_MATRIX,
  blendingDerivatives,
  blendingFunctions,
  sampleBezierOfPolygon,
} from "./functions.js";

/**
 * A uniform cubic B-spline curve (open or closed) whose maths runs in WebAssembly.
 *
 * Memory: the curve keeps its points in a JavaScript `Float64Array`; the WebAssembly core works
 * on a cached copy of the few curves in use. Nothing per curve lives in wasm memory, so a curve
 * that is simply dropped costs nothing: {@link BSplineCurve.free} (or `using`, through
 * `Symbol.dispose`) is optional and only releases the cached copy early. Using a curve after
 * `free()` throws an `Error`.
 *
 * @example
 * ```ts
 * await init();
 * const curve = new BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]]);
 * curve.pointAt(0); // (P0 + 4P1 + P2) / 6 = [0.8333…, 1.6666…]
 * ```
 */
export class BSplineCurve {
  #record: CurveRecord | undefined;
  readonly #segmentCount: number;
  readonly #domain: [number, number];

  /**
   * @param points control points P₀…P_m: `number[]`/`Float64Array` interleaved `[x0, y0, …]`,
   *   `Array<[x, y]>` or `Array<{x, y}>`. The curve keeps a copy.
   * @param options `{ closed }`, default open.
   * @throws TypeError for a malformed point, a non-number, non-finite or too large coordinate
   *   (|c| > 1e300), or an odd-length flat list, naming the index.
   * @throws RangeError for fewer than 4 points (open) or 3 points (closed), or more than
   *   1 000 000.
   */
  constructor(points: PointsInput, options: CurveOptions = {}) {
    const { record, segmentCount, domain } = loadCurve(points, options);
    this.#segmentCount = segmentCount;
    this.#domain = domain;
    this.#record = record;
  }

  /**
   * The uniform cubic curve through every data point D₀ … D_{n−1} (the notes' "forcing
   * interpolation" done properly): open, n + 2 control points and Q(j) = D_j for u = j ∈
   * [0, n − 1], with natural ends (Q″ = 0 at both ends), so it is the natural cubic spline at
   * uniform parameters (d3-shape's curveNatural); closed, n control points and Q(j) = D_j for
   * j = 0 … n − 1. Solved in O(n) from (P_j + 4P_{j+1} + P_{j+2})/6 = D_j (cyclic when closed).
   * @throws TypeError for malformed data (as the constructor's points); RangeError for fewer
   *   than 2 data points (3 when closed).
   * @example
   * ```ts
   * const curve = BSplineCurve.interpolate([[0, 0], [1, 2], [3, 2], [4, 0]]);
   * curve.pointAt(1); // [1, 2]
   * ```
   */
  static interpolate(data: PointsInput, options: { closed?: boolean } = {}): BSplineCurve {
    const args = interpolation(data, options);
    return new BSplineCurve(args.coords, args.options);
  }

  get #live(): CurveRecord {
    return live(this.#record);
  }

  /** n, the number of control points. */
  get pointCount(): number {
    return this.#live.coords.length / 2;
  }

  /** Open: n − 3 segments (the notes' Q₃…Q_m); closed: n. */
  get segmentCount(): number {
    this.#live;
    return this.#segmentCount;
  }

  /** Whether the curve wraps around (segment k uses indices mod n). */
  get closed(): boolean {
    return this.#live.closed;
  }

  /** The parameter range: `[0, segmentCount]` by default, `[knots[degree], knots[n]]` when
   * knots are given. */
  get domain(): [number, number] {
    this.#live;
    return [this.#domain[0], this.#domain[1]];
  }

  /** The degree p (3 for the notes' curve). */
  get degree(): number {
    return this.#live.general?.degree ?? 3;
  }

  /** A copy of the knots given to the constructor, or null for the default uniform knots. */
  get knots(): Float64Array | null {
    return this.#live.general?.knots?.slice() ?? null;
  }

  /** A copy of the weights, or null for a non-rational curve. */
  get weights(): Float64Array | null {
    return this.#live.general?.weights?.slice() ?? null;
  }

  /**
   * The de Boor triangle at u: `degree + 1` levels; level 0 holds the `degree + 1` control
   * points that make the curve at u, level r holds `degree + 1 − r` points, each a blend
   * (1 − α) d_{i−1} + α d_i of two points of the level before with α = (u − t_i)/(t_{i+p+1−r} − t_i),
   * and the last level's single point is `pointAt(u)`. For a rational curve the points are the
   * projections of the homogeneous construction.
   * @throws RangeError for u outside the domain.
   * @example
   * ```ts
   * const levels = curve.deBoorPoints(0.5);
   * levels.at(-1)?.[0]; // equals curve.pointAt(0.5)
   * ```
   */
  deBoorPoints(u: number): Vec2[][] {
    checkNumber(u, "u");
    return deBoorTriangle(coreOf(this.#record), u);
  }

  /**
   * A new curve with the knot u inserted once (Boehm's algorithm): n + 1 control points, one
   * more knot, exactly the same shape. For a closed curve the result is the open curve of its
   * wrapped points (n + degree + 1 of them) with periodic knots.
   * @throws RangeError for u outside the domain or a knot that already has multiplicity
   *   `degree`.
   * @example
   * ```ts
   * const finer = curve.withKnotInserted(0.5);
   * finer.pointCount; // curve.pointCount + 1, and finer.pointAt(u) equals curve.pointAt(u)
   * ```
   */
  withKnotInserted(u: number): BSplineCurve {
    checkNumber(u, "u");
    const { coords, options } = insertKnot(coreOf(this.#record), u);
    return new BSplineCurve(coords, options);
  }

  /**
   * Every curve as Bézier segments (by knot insertion): one per non-empty knot span.
   * @example
   * ```ts
   * const { degree, count, points } = curve.toBezierSegments(); // count × (degree + 1) points
   * ```
   */
  toBezierSegments(): BezierSegments {
    return bezierSegments(coreOf(this.#record));
  }

  /** A copy of the control points, interleaved `[x0, y0, x1, y1, …]`. */
  getPoints(): Float64Array {
    return this.#live.coords.slice();
  }

  /**
   * Q(u): segment k = min(⌊u⌋, segmentCount − 1), t = u − k, evaluated by Horner's rule on
   * Q_k(t) = a t³ + b t² + c t + d.
   * @throws TypeError if u is not a number; RangeError if u is not finite or outside
   *   `[0, segmentCount]`.
   * @example
   * ```ts
   * new BSplineCurve([[0, 0], [6, 0], [6, 6], [0, 6]]).pointAt(1); // [5, 5]
   * ```
   */
  pointAt(u: number): Vec2 {
    return queries.pointAt(this.#record, u);
  }

  /**
   * The derivative of the given order (1, 2 or 3) with respect to u (equal to d/dt since knots are
   * unit-spaced): Q′ = 3a t² + 2b t + c, Q″ = 6a t + 2b, Q‴ = 6a. At a knot the segment on the
   * right is used (the left one for u = segmentCount); Q′ and Q″ agree there, Q‴ may jump.
   * @throws RangeError for u outside the domain or an order other than 1, 2, 3.
   * @example
   * ```ts
   * curve.derivativeAt(1, 1); // Q′ at the knot u = 1: (P3 − P1) / 2
   * ```
   */
  derivativeAt(u: number, order = 1): Vec2 {
    return queries.derivativeAt(this.#record, u, order);
  }

  /**
   * Q, Q′, Q″ and Q‴ on both sides of join j, the knot at u = j where segment j − 1 ends and
   * segment j begins (the notes' knot t_{j+3}, between Q_{j+2} and Q_{j+3}); for a closed curve,
   * join 0 is where the last segment meets the first. Q, Q′ and Q″ agree on both sides (C², up to
   * rounding); Q‴ jumps by {@link JoinDerivatives.thirdDerivativeJump}.
   * @throws RangeError unless j is an integer in `[1, segmentCount)` (open) or
   *   `[0, segmentCount)` (closed).
   * @example
   * ```ts
   * const { left, right, thirdDerivativeJump } = curve.joinDerivatives(1);
   * left.d2; // equals right.d2 (C²); Q‴ jumps by thirdDerivativeJump
   * ```
   */
  joinDerivatives(j: number): JoinDerivatives {
    return queries.joinDerivatives(this.#record, j);
  }

  /**
   * Signed curvature κ(u) = (x′y″ − y′x″) / |Q′|³ (0 where Q′ vanishes).
   * @throws TypeError if u is not a number; RangeError for u outside the domain.
   */
  curvatureAt(u: number): number {
    return queries.curvatureAt(this.#record, u);
  }

  /**
   * The coefficients of segment k: `[ax, bx, cx, dx, ay, by, cy, dy]` with
   * Q_k(t) = a t³ + b t² + c t + d and (a, b, c, d) = M_BS · (P_k, P_{k+1}, P_{k+2}, P_{k+3}).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   * @example
   * ```ts
   * const [ax, bx, cx, dx] = curve.segmentCoefficients(0); // dx = (P0 + 4P1 + P2)/6 (x)
   * ```
   */
  segmentCoefficients(k: number): Float64Array {
    return queries.segmentCoefficients(this.#record, k);
  }

  /** The coefficients of every segment, 8 numbers per segment as in {@link segmentCoefficients}. */
  allCoefficients(): Float64Array {
    return sampling.allCoefficients(this.#record, this.#segmentCount);
  }

  /**
   * The indices of the four control points of segment k (mod n when closed).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   */
  segmentPointIndices(k: number): [number, number, number, number] {
    return queries.segmentPointIndices(this.#record, k);
  }

  /**
   * Points at u = j / samplesPerSegment, j = 0 … segmentCount × samplesPerSegment, interleaved.
   * Each segment is sampled from its own coefficients (forward differences restart per segment),
   * so errors do not accumulate along the curve. For a closed curve the last point equals the first.
   * @throws RangeError if samplesPerSegment is not a positive integer (or the output would exceed
   *   4 000 000 points); also for an unknown method. TypeError if `options` is not an object.
   * @example
   * ```ts
   * curve.sample(20, { method: "forward-differences" }); // 2 × (20 × segmentCount + 1) numbers
   * ```
   */
  sample(samplesPerSegment: number, options: SampleOptions = {}): Float64Array {
    return sampling.sample(this.#record, samplesPerSegment, options);
  }

  /**
   * Writes the points of {@link sample} into the first `2 × (segmentCount × samplesPerSegment + 1)`
   * entries of `out` and returns `out`: what an animation loop uses, with no allocation per frame.
   * @throws TypeError if `out` is not a `Float64Array`; RangeError if it is too short (then
   *   nothing is written), and as {@link sample}.
   * @example
   * ```ts
   * const out = new Float64Array(2 * (curve.segmentCount * 32 + 1));
   * function frame() {
   *   curve.sampleInto(out, 32); // same points as curve.sample(32), no new array
   *   requestAnimationFrame(frame);
   * }
   * ```
   */
  sampleInto(
    out: Float64Array,
    samplesPerSegment: number,
    options: SampleOptions = {},
  ): Float64Array {
    return sampling.sampleInto(this.#record, out, samplesPerSegment, options);
  }

  /**
   * Each segment as a cubic Bézier, interleaved, 3 × segmentCount + 1 points (neighbours share the
   * join point). For P₀…P₃: B₀ = (P₀ + 4P₁ + P₂)/6, B₁ = (2P₁ + P₂)/3, B₂ = (P₁ + 2P₂)/3,
   * B₃ = (P₁ + 4P₂ + P₃)/6, the conversion d3-shape's curveBasis uses.
   * @example
   * ```ts
   * const b = curve.toBezier(); // draw with ctx.moveTo(b[0], b[1]); ctx.bezierCurveTo(b[2], …, b[7]) per segment
   * ```
   */
  toBezier(): Float64Array {
    return sampling.toBezier(this.#record, this.#segmentCount);
  }

  /**
   * The segments (0-based, ascending) that control point i influences: at most 4 (local control).
   * @throws RangeError if i is not an integer in `[0, pointCount)`.
   * @example
   * ```ts
   * curve.segmentsAffectedBy(2); // [0, 1] for five points: P2 shapes Q3 and Q4 only
   * ```
   */
  segmentsAffectedBy(i: number): number[] {
    return queries.segmentsAffectedBy(this.#record, i);
  }

  /**
   * Moves control point i to (x, y), recomputing only the segments it affects (O(1)).
   * On error nothing changes.
   * @throws TypeError for a coordinate that is not a finite number within ±1e300; RangeError for
   *   an index that is not a point's.
   * @example
   * ```ts
   * curve.setPoint(2, 3, 5); // recomputes segments 0…2 at most
   * ```
   */
  setPoint(i: number, x: number, y: number): void {
    setPoint(this.#record, i, x, y);
  }

  /**
   * The convex hull of segment k's four control points, interleaved, counter-clockwise (y up).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   */
  segmentHull(k: number): Float64Array {
    return queries.segmentHull(this.#record, k);
  }

  /**
   * The basis function N_i(u) of control point i at u = j / samplesPerSegment over the domain.
   * @throws RangeError for an index that is not a point's or a bad sample count.
   */
  basisFunction(i: number, samplesPerSegment: number): Float64Array {
    return sampling.basisFunction(this.#record, i, samplesPerSegment);
  }

  /**
   * Which four points make Q(u) and with what weights.
   * @throws RangeError for u outside the domain.
   * @example
   * ```ts
   * curve.weightsAt(0.5).weights; // [1/48, 23/48, 23/48, 1/48]
   * ```
   */
  weightsAt(u: number): WeightsAtParameter {
    return queries.weightsAt(this.#record, u);
  }

  /**
   * For each sample `[x, y, tipX, tipY]`: the curve point and the end of its curvature-comb tooth,
   * moved along the unit normal by `scale × κ(u)`.
   * @throws RangeError for a bad sample count or a scale that is not finite.
   */
  curvatureComb(samplesPerSegment: number, scale: number): Float64Array {
    return sampling.curvatureComb(this.#record, samplesPerSegment, scale);
  }

  /**
   * Releases the core's cached copy of this curve at once (optional: a dropped curve holds no
   * wasm memory). Idempotent; the curve is unusable afterwards.
   */
  free(): void {
    if (!this.#record) return;
    release(this.#record);
    this.#record = undefined;
  }

  /** `using curve = new BSplineCurve(…)` frees it at the end of the block. */
  [Symbol.dispose](): void {
    this.free();
  }
}
