/**
 * Reading control points in every accepted shape into one flat `Float64Array`.
 *
 * Accepted: `number[]` or a typed array interleaved `[x0, y0, x1, y1, …]`, `Array<[x, y]>`,
 * `Array<{ x, y }>`. Errors are `TypeError`s that name the offending index, so a caller can find
 * the bad entry in their own data.
 * @module
 */

import { copyTypedArray, typedArrayName, typedLength } from "../core/stream.js";
import { CORE_LIMITS } from "../generated/core-abi.js";
import { MAX_POINT_COUNT } from "./limits.js";

/** Largest accepted coordinate magnitude. Every output of the core (points, derivatives up to
 * order 3, Bézier points, coefficients) is a combination of the inputs with weights of total size
 * below 100, so inputs up to 1e300 can never overflow to Infinity. */
export const MAX_ABS_COORDINATE = CORE_LIMITS.maxAbsCoordinate;

/** A point as a pair. */
export type PointTuple = readonly [number, number];
/** A point as an object. */
export interface PointObject {
  readonly x: number;
  readonly y: number;
}
/** Every shape of control point list that the library accepts. */
export type PointsInput =
  | readonly number[]
  | Float64Array
  | Float32Array
  | readonly PointTuple[]
  | readonly PointObject[];

function checkCoordinate(value: unknown, where: string): number {
  if (typeof value !== "number") {
    throw new TypeError(`${where} must be a number, got ${describe(value)}`);
  }
  if (!Number.isFinite(value)) {
    throw new TypeError(`${where} must be a finite number, got ${value}`);
  }
  if (Math.abs(value) > MAX_ABS_COORDINATE) {
    throw new TypeError(
      `${where} = ${value} is too large: coordinates must lie within ±${MAX_ABS_COORDINATE} so that results stay finite`,
    );
  }
  return value;
}

function describe(value: unknown): string {
  if (value === null) return "null";
  if (Array.isArray(value)) return "an array";
  if (typeof value === "string") return `the string ${JSON.stringify(value.slice(0, 20))}`;
  const kind = typedArrayName(value);
  if (kind) return `a typed array (${kind})`;
  return typeof value;
}

/**
 * The length of an array, read once: a Proxy may report anything, and a getter may change it
 * while the entries are read.
 */
function arrayLength(points: readonly unknown[], name: string): number {
  const length: unknown = points.length;
  if (typeof length !== "number" || !Number.isSafeInteger(length) || length < 0) {
    throw new TypeError(`${name}.length must be a non-negative integer, got ${describe(length)}`);
  }
  return length;
}

/** RangeError for more points than {@link MAX_POINT_COUNT}, before anything is copied. */
function checkPointCount(points: number, name: string): void {
  if (points > MAX_POINT_COUNT) {
    throw new RangeError(
      `${name} has ${Math.ceil(points)} points; a curve accepts at most ${MAX_POINT_COUNT} control points`,
    );
  }
}

/**
 * Converts `points` to interleaved coordinates, checking every entry.
 * @param name the argument name used in error messages (default `points`).
 * @throws TypeError naming the index of a non-number, non-finite or too large coordinate, a
 *   malformed point, or an odd-length flat list.
 */
export function toFlatCoordinates(points: unknown, name = "points"): Float64Array {
  const kind = typedArrayName(points);
  if (kind === "Float64Array" || kind === "Float32Array") {
    const typed = points as Float64Array | Float32Array;
    const length = typedLength(typed);
    checkPointCount(length / 2, name);
    checkEven(length, name);
    const out = copyTypedArray(typed, name);
    for (let i = 0; i < out.length; i++) checkCoordinate(out[i], `${name}[${i}]`);
    return out;
  }
  if (!Array.isArray(points)) {
    throw new TypeError(
      `${name} must be an array of numbers, of [x, y] pairs or of {x, y} objects, or a Float64Array; got ${describe(points)}`,
    );
  }
  const length = arrayLength(points, name);
  if (length === 0) return new Float64Array(0);
  const first = points[0];
  if (typeof first === "number" || typeof first !== "object" || first === null) {
    // Flat list (or garbage, which the per-entry check reports by index).
    checkPointCount(length / 2, name);
    checkEven(length, name);
    const out = new Float64Array(length);
    for (let i = 0; i < length; i++) out[i] = checkCoordinate(points[i], `${name}[${i}]`);
    return out;
  }
  checkPointCount(length, name);
  const out = new Float64Array(length * 2);
  for (let i = 0; i < length; i++) {
    const p: unknown = points[i];
    if (Array.isArray(p)) {
      const pair = p.length;
      if (pair !== 2) {
        throw new TypeError(
          `${name}[${i}] must be an [x, y] pair, got an array of length ${typeof pair === "number" ? pair : describe(pair)}`,
        );
      }
      out[2 * i] = checkCoordinate(p[0], `${name}[${i}][0]`);
      out[2 * i + 1] = checkCoordinate(p[1], `${name}[${i}][1]`);
    } else if (typeof p === "object" && p !== null && "x" in p && "y" in p) {
      out[2 * i] = checkCoordinate((p as PointObject).x, `${name}[${i}].x`);
      out[2 * i + 1] = checkCoordinate((p as PointObject).y, `${name}[${i}].y`);
    } else {
      throw new TypeError(
        `${name}[${i}] must be an [x, y] pair or an {x, y} object, got ${describe(p)}`,
      );
    }
  }
  return out;
}

function checkEven(length: number, name: string): void {
  if (length % 2 !== 0) {
    throw new TypeError(
      `${name} has an odd number of coordinates (${length}); a flat list interleaves x and y`,
    );
  }
}
