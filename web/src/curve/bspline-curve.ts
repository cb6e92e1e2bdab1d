/// <reference lib="esnext.disposable" preserve="true" />
/**
 * {@link BSplineCurve}: a uniform cubic B-spline whose maths runs in WebAssembly.
 *
 * Notation follows the lecture notes: control points P₀…P_m (n = m + 1 of them), segments
 * Q₃…Q_m. Here segments are numbered from 0: segment k is the notes' Q_{k+3} and is determined by
 * P_k, P_{k+1}, P_{k+2}, P_{k+3} (indices mod n when the curve is closed). The global parameter u
 * runs over [0, segmentCount]; in segment k the local parameter is t = u − k ∈ [0, 1].
 *
 * Each member checks its arguments, binds the curve's record in the core (`core/residency.ts`:
 * freed? the uniform cubic curve that the member needs?), makes one call into the core and reads
 * its result record into the shape it returns; bulk outputs are streamed out of the core window by
 * window (`core/stream.ts`).
 * @module
 */

import { type Core, core } from "../core/raw.js";
import {
  bind,
  type CurveRecord,
  changedInCore,
  type GeneralData,
  newCurveId,
  release,
} from "../core/residency.js";
import {
  copyRange,
  isFloat64Array,
  newFloat64Array,
  streamCounted,
  streamInto,
  typedLength,
  view,
} from "../core/stream.js";
import { checkNumber, checkOptions, describeType, toNumberList } from "./arguments.js";
import { type PointsInput, toFlatCoordinates } from "./point-input.js";
import type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  JoinSide,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./types.js";

export {
  BASIS_MATRIX,
  blendingDerivatives,
  blendingFunctions,
  sampleBezierOfPolygon,
} from "./functions.js";
export type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  JoinSide,
  SampleMethod,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./types.js";

/** The curve options, read once: `general` is set unless the curve is the notes' uniform cubic
 * curve (degree 3, default knots, no weights), which has a faster path and more members. */
function readCurveOptions(options: unknown): { closed: boolean; general?: GeneralData } {
  const {
    closed = false,
    degree,
    knots,
    weights,
  } = checkOptions<CurveOptions>(options, "{ closed: true } or { degree: 2, knots: [...] }");
  const isClosed = (closed as unknown) ?? false;
  if (typeof isClosed !== "boolean") {
    throw new TypeError(`options.closed must be a boolean, got ${describeType(isClosed)}`);
  }
  if (degree !== undefined) checkNumber(degree, "options.degree");
  const knotList = knots === undefined ? undefined : toNumberList(knots, "options.knots");
  const weightList = weights === undefined ? undefined : toNumberList(weights, "options.weights");
  if (knotList && isClosed) {
    throw new RangeError(
      "options.knots cannot be combined with closed: true (a closed curve uses periodic knots over its wrapped points; see periodicKnots)",
    );
  }
  if ((degree === undefined || degree === 3) && !knotList && !weightList) {
    return { closed: isClosed };
  }
  return {
    closed: isClosed,
    general: { degree: degree ?? 3, knots: knotList, weights: weightList },
  };
}

const METHOD_CODES: Readonly<Record<"direct" | "forward-differences", number>> = {
  direct: 0,
  "forward-differences": 1,
};

/** The sample method's code in the core, read from `options.method` (default "direct"). */
function methodCode(options: unknown): number {
  const method =
    checkOptions<{ method?: unknown }>(options, '{ method: "forward-differences" }').method ??
    "direct";
  if (method !== "direct" && method !== "forward-differences") {
    throw new RangeError(
      `options.method must be "direct" or "forward-differences", got ${typeof method === "string" ? JSON.stringify(method.slice(0, 40)) : describeType(method)}`,
    );
  }
  return METHOD_CODES[method];
}

function vec2At(r: Float64Array, at: number): Vec2 {
  return [r[at], r[at + 1]];
}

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
    const { closed, general } = readCurveOptions(options);
    const record: CurveRecord = {
      id: newCurveId(),
      version: 0,
      coords: toFlatCoordinates(points),
      closed,
      general,
    };
    const c = bind(record); // the core validates the points, degree, knots and weights here
    c.check(c.raw.bs_info());
    const r = c.result;
    this.#segmentCount = r[1];
    this.#domain = [r[2], r[3]];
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
    const closed = checkOptions<{ closed?: unknown }>(options, "{ closed: true }").closed ?? false;
    if (typeof closed !== "boolean") {
      throw new TypeError(`options.closed must be a boolean, got ${describeType(closed)}`);
    }
    const c = core();
    const flat = toFlatCoordinates(data, "data");
    const raw = c.requireGeneral("interpolate");
    c.writeInput(flat);
    c.check(raw.bs_interpolate(flat.length, closed ? 1 : 0));
    return new BSplineCurve(c.copyOut(c.result[0], c.result[1]), { closed });
  }

  /** The record of a curve that has not been freed. */
  get #live(): CurveRecord {
    if (!this.#record) throw new Error("this BSplineCurve was freed; create a new one");
    return this.#record;
  }

  /** Binds the curve in the core and returns the core. */
  #core(): Core {
    return bind(this.#live);
  }

  /** Binds the curve, which must be the notes' uniform cubic curve, for `member`. */
  #uniformCore(member: string): Core {
    const r = this.#live;
    if (r.general) {
      throw new RangeError(
        `${member} is defined for the uniform cubic curve (degree 3, default knots, no weights); this curve has degree ${r.general.degree}${r.general.knots ? " and knots" : ""}${r.general.weights ? " and weights" : ""}`,
      );
    }
    return bind(r);
  }

  /**
   * Checks the arguments of a sampling and starts it in the core; returns the core, whose
   * `result[0]` is then the number of points the sampling writes.
   */
  #beginSampling(samplesPerSegment: number, options: SampleOptions): Core {
    checkNumber(samplesPerSegment, "samplesPerSegment");
    const method = methodCode(options);
    const c = this.#core();
    c.check(c.raw.bs_sample_begin(samplesPerSegment, method));
    return c;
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
    const c = this.#core();
    const raw = c.requireGeneral("deBoorPoints");
    c.check(raw.bs_de_boor(u));
    const degree = c.result[1];
    const points = c.staging;
    const levels: Vec2[][] = [];
    let k = 0;
    for (let r = 0; r <= degree; r++) {
      const level: Vec2[] = [];
      for (let i = 0; i < degree + 1 - r; i++, k++) level.push([points[2 * k], points[2 * k + 1]]);
      levels.push(level);
    }
    return levels;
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
    const c = this.#core();
    const raw = c.requireGeneral("withKnotInserted");
    c.check(raw.bs_insert_knot(u));
    const r = c.result;
    const [address, coords, knots, weights, degree] = [r[0], r[1], r[2], r[3], r[4]];
    const all = c.copyOut(address, coords + knots + weights);
    return new BSplineCurve(view(all, 0, coords), {
      degree,
      knots: view(all, coords, coords + knots),
      weights: weights > 0 ? view(all, coords + knots, coords + knots + weights) : undefined,
    });
  }

  /**
   * Every curve as Bézier segments (by knot insertion): one per non-empty knot span.
   * @example
   * ```ts
   * const { degree, count, points } = curve.toBezierSegments(); // count × (degree + 1) points
   * ```
   */
  toBezierSegments(): BezierSegments {
    const c = this.#core();
    const raw = c.requireGeneral("toBezierSegments");
    c.check(raw.bs_bezier_segments());
    const r = c.result;
    const [address, count, degree, rational] = [r[0], r[1], r[2], r[3]];
    const pointNumbers = 2 * count * (degree + 1);
    const all = c.copyOut(address, pointNumbers + (rational ? count * (degree + 1) : 0));
    return {
      degree,
      count,
      points: copyRange(all, 0, pointNumbers),
      weights: rational ? copyRange(all, pointNumbers, typedLength(all)) : null,
    };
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
    checkNumber(u, "u");
    const c = this.#core();
    c.check(c.raw.bs_point_at(u));
    return vec2At(c.result, 0);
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
    checkNumber(u, "u");
    checkNumber(order, "order");
    const c = this.#core();
    c.check(c.raw.bs_derivative_at(u, order));
    return vec2At(c.result, 0);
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
    checkNumber(j, "j");
    const c = this.#uniformCore("joinDerivatives");
    c.check(c.raw.bs_join(j));
    // The record's fields: [left segment, right segment, left Q Q′ Q″ Q‴, right Q Q′ Q″ Q‴].
    const r = c.result;
    const side = (segment: number, at: number): JoinSide => ({
      segment,
      point: vec2At(r, at),
      d1: vec2At(r, at + 2),
      d2: vec2At(r, at + 4),
      d3: vec2At(r, at + 6),
    });
    const left = side(r[0], 2);
    const right = side(r[1], 10);
    return {
      join: j,
      left,
      right,
      thirdDerivativeJump: [right.d3[0] - left.d3[0], right.d3[1] - left.d3[1]],
    };
  }

  /**
   * Signed curvature κ(u) = (x′y″ − y′x″) / |Q′|³ (0 where Q′ vanishes).
   * @throws TypeError if u is not a number; RangeError for u outside the domain.
   */
  curvatureAt(u: number): number {
    checkNumber(u, "u");
    const c = this.#core();
    c.check(c.raw.bs_curvature_at(u));
    return c.result[0];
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
    checkNumber(k, "k");
    const c = this.#uniformCore("segmentCoefficients");
    c.check(c.raw.bs_segment_coefficients(k));
    return copyRange(c.result, 0, 8);
  }

  /** The coefficients of every segment, 8 numbers per segment as in {@link segmentCoefficients}. */
  allCoefficients(): Float64Array {
    const c = this.#uniformCore("allCoefficients");
    const out = new Float64Array(8 * this.#segmentCount);
    streamInto(c, out, 8, (first) => c.raw.bs_coefficients(first));
    return out;
  }

  /**
   * The indices of the four control points of segment k (mod n when closed).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   */
  segmentPointIndices(k: number): [number, number, number, number] {
    checkNumber(k, "k");
    const c = this.#uniformCore("segmentPointIndices");
    c.check(c.raw.bs_segment_indices(k));
    const r = c.result;
    return [r[0], r[1], r[2], r[3]];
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
    const c = this.#beginSampling(samplesPerSegment, options);
    const out = newFloat64Array(2 * c.result[0]);
    streamInto(c, out, 2, () => c.raw.bs_sample_next());
    return out;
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
    if (!isFloat64Array(out)) {
      throw new TypeError(`out must be a Float64Array, got ${describeType(out)}`);
    }
    const c = this.#beginSampling(samplesPerSegment, options);
    const needed = 2 * c.result[0];
    const length = typedLength(out);
    if (length < needed) {
      throw new RangeError(
        `out has ${length} entries; ${needed} are needed (2 × (segmentCount × samplesPerSegment + 1))`,
      );
    }
    streamInto(c, out, 2, () => c.raw.bs_sample_next());
    return out;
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
    const c = this.#uniformCore("toBezier");
    const out = new Float64Array(2 * (3 * this.#segmentCount + 1));
    streamInto(c, out, 2, (first) => c.raw.bs_bezier(first));
    return out;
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
    checkNumber(i, "i");
    const c = this.#uniformCore("segmentsAffectedBy");
    c.check(c.raw.bs_segments_affected_by(i));
    const r = c.result;
    const out: number[] = [];
    for (let i = 1; i <= r[0]; i++) out.push(r[i]);
    return out;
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
    checkNumber(i, "i");
    checkNumber(x, "x");
    checkNumber(y, "y");
    const r = this.#live;
    const c = bind(r);
    if (r.general) {
      // The core reloads a general curve on its next use; here it only checks the move.
      const raw = c.requireGeneral("setPoint");
      c.check(raw.bs_check_point(i, x, y, r.coords.length / 2));
      r.coords[2 * i] = x;
      r.coords[2 * i + 1] = y;
      r.version++;
      return;
    }
    c.check(c.raw.bs_set_point(i, x, y));
    r.coords[2 * i] = x;
    r.coords[2 * i + 1] = y;
    changedInCore(r);
  }

  /**
   * The convex hull of segment k's four control points, interleaved, counter-clockwise (y up).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   */
  segmentHull(k: number): Float64Array {
    checkNumber(k, "k");
    const c = this.#uniformCore("segmentHull");
    c.check(c.raw.bs_segment_hull(k));
    const r = c.result;
    return copyRange(r, 1, 1 + 2 * r[0]);
  }

  /**
   * The basis function N_i(u) of control point i at u = j / samplesPerSegment over the domain.
   * @throws RangeError for an index that is not a point's or a bad sample count.
   */
  basisFunction(i: number, samplesPerSegment: number): Float64Array {
    checkNumber(i, "i");
    checkNumber(samplesPerSegment, "samplesPerSegment");
    const c = this.#uniformCore("basisFunction");
    return streamCounted(c, 1, (first) => c.raw.bs_basis(i, samplesPerSegment, first));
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
    checkNumber(u, "u");
    const c = this.#uniformCore("weightsAt");
    c.check(c.raw.bs_weights_at(u));
    const w = c.result;
    return {
      segment: w[0],
      t: w[1],
      indices: [w[2], w[3], w[4], w[5]],
      weights: [w[6], w[7], w[8], w[9]],
    };
  }

  /**
   * For each sample `[x, y, tipX, tipY]`: the curve point and the end of its curvature-comb tooth,
   * moved along the unit normal by `scale × κ(u)`.
   * @throws RangeError for a bad sample count or a scale that is not finite.
   */
  curvatureComb(samplesPerSegment: number, scale: number): Float64Array {
    checkNumber(samplesPerSegment, "samplesPerSegment");
    checkNumber(scale, "scale");
    const c = this.#uniformCore("curvatureComb");
    return streamCounted(c, 4, (first) => c.raw.bs_comb(samplesPerSegment, scale, first));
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
