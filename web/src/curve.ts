/**
 * The public TypeScript API over the WebAssembly core: {@link BSplineCurve},
 * {@link blendingFunctions} and {@link BASIS_MATRIX}.
 *
 * Notation follows the lecture notes: control points P₀…P_m (n = m + 1 of them), segments
 * Q₃…Q_m. Here segments are numbered from 0: segment k is the notes' Q_{k+3} and is determined by
 * P_k, P_{k+1}, P_{k+2}, P_{k+3} (indices mod n when the curve is closed). The global parameter u
 * runs over [0, segmentCount]; in segment k the local parameter is t = u − k ∈ [0, 1].
 * @module
 */
import { assertReady } from "./loader.js";
import { type PointsInput, toFlatCoordinates } from "./points.js";
import {
  WasmCurve,
  blendingDerivatives as wasmBlendingDerivatives,
  blendingFunctions as wasmBlendingFunctions,
  sampleBezierOfPolygon as wasmSampleBezierOfPolygon,
} from "./wasm/bspline_wasm.js";

/** A point in the plane as returned by the API. */
export type Vec2 = [x: number, y: number];

/** Options of the {@link BSplineCurve} constructor. */
export interface CurveOptions {
  /** Closed curves wrap around: n points give n segments (default `false`: n − 3 segments). */
  closed?: boolean;
}

/** How {@link BSplineCurve.sample} evaluates. */
export type SampleMethod = "direct" | "forward-differences";

/** Options of {@link BSplineCurve.sample}. */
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

/** Both sides of a join of two segments, from {@link BSplineCurve.joinDerivatives}. */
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
 */
export const BASIS_MATRIX: readonly (readonly [number, number, number, number])[] = Object.freeze([
  Object.freeze([-1 / 6, 3 / 6, -3 / 6, 1 / 6] as const),
  Object.freeze([3 / 6, -6 / 6, 3 / 6, 0] as const),
  Object.freeze([-3 / 6, 0, 3 / 6, 0] as const),
  Object.freeze([1 / 6, 4 / 6, 1 / 6, 0] as const),
]);

function checkNumber(value: unknown, name: string): number {
  if (typeof value !== "number") {
    throw new TypeError(`${name} must be a number, got ${value === null ? "null" : typeof value}`);
  }
  return value;
}

function checkUnitParameter(t: unknown): number {
  checkNumber(t, "t");
  if (!((t as number) >= 0 && (t as number) <= 1)) {
    throw new RangeError(`t = ${t} is outside [0, 1]`);
  }
  return t as number;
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
 */
export function blendingFunctions(t: number): [number, number, number, number] {
  checkUnitParameter(t);
  assertReady();
  const w = wasmBlendingFunctions(t);
  return [w[0], w[1], w[2], w[3]];
}

/**
 * Derivatives d^order/dt^order of the four blending functions at t ∈ [0, 1], order 0 to 3.
 * @throws RangeError for t outside [0, 1] or an order other than 0, 1, 2, 3.
 */
export function blendingDerivatives(t: number, order: number): [number, number, number, number] {
  checkUnitParameter(t);
  checkNumber(order, "order");
  assertReady();
  const w = wasmBlendingDerivatives(t, order);
  return [w[0], w[1], w[2], w[3]];
}

/**
 * Samples the single Bézier curve of degree n − 1 whose control polygon is `points`
 * (the notes' closing comparison "Bézier vs B-spline"), at t = j / samples, j = 0…samples.
 * @returns interleaved `[x0, y0, …]`, samples + 1 points.
 */
export function sampleBezierOfPolygon(points: PointsInput, samples: number): Float64Array {
  const coords = toFlatCoordinates(points);
  checkNumber(samples, "samples");
  assertReady();
  return wasmSampleBezierOfPolygon(coords, samples);
}

const registry =
  typeof FinalizationRegistry === "undefined"
    ? undefined
    : new FinalizationRegistry<WasmCurve>((handle) => {
        // An exception thrown here would surface as an uncaught error (and end a Node process)
        // at an arbitrary moment: the safety net must never throw.
        try {
          handle.free();
        } catch {
          // Nothing useful to do: the handle is unusable either way.
        }
      });

/**
 * A uniform cubic B-spline curve (open or closed) whose maths runs in WebAssembly.
 *
 * Memory: the curve owns a handle to wasm memory. Call {@link BSplineCurve.free} when done; if you
 * forget, a `FinalizationRegistry` frees it after the object is garbage-collected. Using a curve
 * after `free()` throws an `Error`.
 *
 * @example
 * ```ts
 * await init();
 * const curve = new BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]]);
 * curve.pointAt(0); // [(P0 + 4P1 + P2) / 6] = [0.8333…, 1.6666…]
 * curve.free();
 * ```
 */
export class BSplineCurve {
  #handle: WasmCurve | undefined;
  readonly #closed: boolean;

  /**
   * @param points control points P₀…P_m: `number[]`/`Float64Array` interleaved `[x0, y0, …]`,
   *   `Array<[x, y]>` or `Array<{x, y}>`.
   * @param options `{ closed }`, default open.
   * @throws TypeError for a malformed point, a non-number, non-finite or too large coordinate
   *   (|c| > 1e300), or an odd-length flat list, naming the index.
   * @throws RangeError for fewer than 4 points (open) or 3 points (closed).
   */
  constructor(points: PointsInput, options: CurveOptions = {}) {
    if (typeof options !== "object" || options === null) {
      throw new TypeError("options must be an object such as { closed: true }");
    }
    const closed = options.closed ?? false;
    if (typeof closed !== "boolean") {
      throw new TypeError(`options.closed must be a boolean, got ${typeof closed}`);
    }
    const coords = toFlatCoordinates(points);
    assertReady();
    this.#closed = closed;
    this.#handle = new WasmCurve(coords, closed);
    registry?.register(this, this.#handle, this);
  }

  get #live(): WasmCurve {
    if (!this.#handle) throw new Error("this BSplineCurve was freed; create a new one");
    return this.#handle;
  }

  /** n, the number of control points. */
  get pointCount(): number {
    return this.#live.pointCount();
  }

  /** Open: n − 3 segments (the notes' Q₃…Q_m); closed: n. */
  get segmentCount(): number {
    return this.#live.segmentCount();
  }

  /** Whether the curve wraps around (segment k uses indices mod n). */
  get closed(): boolean {
    this.#live; // like every other member, refuse use after free()
    return this.#closed;
  }

  /** The parameter range `[0, segmentCount]`. */
  get domain(): [number, number] {
    return [0, this.segmentCount];
  }

  /** A copy of the control points, interleaved `[x0, y0, x1, y1, …]`. */
  getPoints(): Float64Array {
    return this.#live.points();
  }

  /**
   * Q(u): segment k = min(⌊u⌋, segmentCount − 1), t = u − k, evaluated by Horner's rule on
   * Q_k(t) = a t³ + b t² + c t + d.
   * @throws RangeError if u is not finite or outside `[0, segmentCount]`.
   */
  pointAt(u: number): Vec2 {
    checkNumber(u, "u");
    const p = this.#live.pointAt(u);
    return [p[0], p[1]];
  }

  /**
   * The derivative of the given order (1, 2 or 3) with respect to u (equal to d/dt since knots are
   * unit-spaced): Q′ = 3a t² + 2b t + c, Q″ = 6a t + 2b, Q‴ = 6a. At a knot the segment on the
   * right is used (the left one for u = segmentCount); Q′ and Q″ agree there, Q‴ may jump.
   * @throws RangeError for u outside the domain or an order other than 1, 2, 3.
   */
  derivativeAt(u: number, order = 1): Vec2 {
    checkNumber(u, "u");
    checkNumber(order, "order");
    const p = this.#live.derivativeAt(u, order);
    return [p[0], p[1]];
  }

  /**
   * Q, Q′, Q″ and Q‴ on both sides of join j, the knot at u = j where segment j − 1 ends and
   * segment j begins (the notes' knot t_{j+3}, between Q_{j+2} and Q_{j+3}); for a closed curve,
   * join 0 is where the last segment meets the first. Q, Q′ and Q″ agree on both sides (C², up to
   * rounding); Q‴ jumps by {@link JoinDerivatives.thirdDerivativeJump}.
   * @throws RangeError unless j is an integer in `[1, segmentCount)` (open) or
   *   `[0, segmentCount)` (closed).
   */
  joinDerivatives(j: number): JoinDerivatives {
    checkNumber(j, "j");
    const v = this.#live.joinDerivatives(j);
    const n = this.segmentCount;
    // Layout (see crates/bspline-wasm): for order r = 0…3, [left x, left y, right x, right y] at 4r.
    const at = (r: number, side: 0 | 1): Vec2 => [v[4 * r + 2 * side], v[4 * r + 2 * side + 1]];
    const side = (s: 0 | 1, segment: number): JoinSide => ({
      segment,
      point: at(0, s),
      d1: at(1, s),
      d2: at(2, s),
      d3: at(3, s),
    });
    const left = side(0, (j + n - 1) % n);
    const right = side(1, j);
    return {
      join: j,
      left,
      right,
      thirdDerivativeJump: [right.d3[0] - left.d3[0], right.d3[1] - left.d3[1]],
    };
  }

  /** Signed curvature κ(u) = (x′y″ − y′x″) / |Q′|³ (0 where Q′ vanishes). */
  curvatureAt(u: number): number {
    checkNumber(u, "u");
    return this.#live.curvatureAt(u);
  }

  /**
   * The coefficients of segment k: `[ax, bx, cx, dx, ay, by, cy, dy]` with
   * Q_k(t) = a t³ + b t² + c t + d and (a, b, c, d) = M_BS · (P_k, P_{k+1}, P_{k+2}, P_{k+3}).
   * @throws RangeError if k is not an integer in `[0, segmentCount)`.
   */
  segmentCoefficients(k: number): Float64Array {
    checkNumber(k, "k");
    return this.#live.segmentCoefficients(k);
  }

  /** The coefficients of every segment, 8 numbers per segment as in {@link segmentCoefficients}. */
  allCoefficients(): Float64Array {
    return this.#live.allCoefficients();
  }

  /** The indices of the four control points of segment k (mod n when closed). */
  segmentPointIndices(k: number): [number, number, number, number] {
    checkNumber(k, "k");
    const i = this.#live.segmentPointIndices(k);
    return [i[0], i[1], i[2], i[3]];
  }

  /**
   * Points at u = j / samplesPerSegment, j = 0 … segmentCount × samplesPerSegment, interleaved.
   * Each segment is sampled from its own coefficients (forward differences restart per segment),
   * so errors do not accumulate along the curve. For a closed curve the last point equals the first.
   * @throws RangeError if samplesPerSegment is not a positive integer (or the output would exceed
   *   4 000 000 points); also for an unknown method. TypeError if `options` is not an object.
   */
  sample(samplesPerSegment: number, options: SampleOptions = { method: "direct" }): Float64Array {
    checkNumber(samplesPerSegment, "samplesPerSegment");
    if (typeof options !== "object" || options === null) {
      // e.g. `sample(8, "forward-differences")`, which would otherwise silently sample directly.
      throw new TypeError(
        `options must be an object such as { method: "forward-differences" }, got ${options === null ? "null" : typeof options}`,
      );
    }
    const method = options.method ?? "direct";
    if (method !== "direct" && method !== "forward-differences") {
      throw new RangeError(
        `options.method must be "direct" or "forward-differences", got ${JSON.stringify(method)}`,
      );
    }
    return this.#live.sample(samplesPerSegment, method === "forward-differences");
  }

  /**
   * Each segment as a cubic Bézier, interleaved, 3 × segmentCount + 1 points (neighbours share the
   * join point). For P₀…P₃: B₀ = (P₀ + 4P₁ + P₂)/6, B₁ = (2P₁ + P₂)/3, B₂ = (P₁ + 2P₂)/3,
   * B₃ = (P₁ + 4P₂ + P₃)/6, the conversion d3-shape's curveBasis uses.
   */
  toBezier(): Float64Array {
    return this.#live.toBezier();
  }

  /** The segments (0-based, ascending) that control point i influences: at most 4 (local control). */
  segmentsAffectedBy(i: number): number[] {
    checkNumber(i, "i");
    return Array.from(this.#live.segmentsAffectedBy(i));
  }

  /**
   * Moves control point i to (x, y), recomputing only the segments it affects.
   * On error nothing changes.
   */
  setPoint(i: number, x: number, y: number): void {
    checkNumber(i, "i");
    checkNumber(x, "x");
    checkNumber(y, "y");
    this.#live.setPoint(i, x, y);
  }

  /** The convex hull of segment k's four control points, interleaved, counter-clockwise (y up). */
  segmentHull(k: number): Float64Array {
    checkNumber(k, "k");
    return this.#live.segmentHull(k);
  }

  /** The basis function N_i(u) of control point i at u = j / samplesPerSegment over the domain. */
  basisFunction(i: number, samplesPerSegment: number): Float64Array {
    checkNumber(i, "i");
    checkNumber(samplesPerSegment, "samplesPerSegment");
    return this.#live.basisFunction(i, samplesPerSegment);
  }

  /** Which four points make Q(u) and with what weights. */
  weightsAt(u: number): WeightsAtParameter {
    checkNumber(u, "u");
    const w = this.#live.weightsAt(u);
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
   */
  curvatureComb(samplesPerSegment: number, scale: number): Float64Array {
    checkNumber(samplesPerSegment, "samplesPerSegment");
    checkNumber(scale, "scale");
    return this.#live.curvatureComb(samplesPerSegment, scale);
  }

  /** Releases the wasm memory. Idempotent; the curve is unusable afterwards. */
  free(): void {
    if (!this.#handle) return;
    registry?.unregister(this);
    this.#handle.free();
    this.#handle = undefined;
  }
}
