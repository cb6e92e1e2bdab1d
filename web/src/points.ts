/**
 * Reading control points in every accepted shape into one flat `Float64Array`.
 *
 * Accepted: `number[]` or a typed array interleaved `[x0, y0, x1, y1, …]`, `Array<[x, y]>`,
 * `Array<{ x, y }>`. Errors are `TypeError`s that name the offending index, so a caller can find
 * the bad entry in their own data.
 * @module
 */

/** Largest accepted coordinate magnitude. Every output of the core (points, derivatives up to
 * order 3, Bézier points, coefficients) is a combination of the inputs with weights of total size
 * below 100, so inputs up to 1e300 can never overflow to Infinity. */
export const MAX_ABS_COORDINATE = 1e300;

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
  if (ArrayBuffer.isView(value)) return `a typed array (${value.constructor.name})`;
  return typeof value;
}

/**
 * Converts `points` to interleaved coordinates, checking every entry.
 * @param name the argument name used in error messages (default `points`).
 * @throws TypeError naming the index of a non-number, non-finite or too large coordinate, a
 *   malformed point, or an odd-length flat list.
 */
export function toFlatCoordinates(points: unknown, name = "points"): Float64Array {
  if (points instanceof Float64Array || points instanceof Float32Array) {
    if (points.length % 2 !== 0) {
      throw new TypeError(
        `${name} has an odd number of coordinates (${points.length}); a flat list interleaves x and y`,
      );
    }
    const out = new Float64Array(points);
    for (let i = 0; i < out.length; i++) checkCoordinate(out[i], `${name}[${i}]`);
    return out;
  }
  if (!Array.isArray(points)) {
    throw new TypeError(
      `${name} must be an array of numbers, of [x, y] pairs or of {x, y} objects, or a Float64Array; got ${describe(points)}`,
    );
  }
  if (points.length === 0) return new Float64Array(0);
  const first = points[0];
  if (typeof first === "number" || typeof first !== "object" || first === null) {
    // Flat list (or garbage, which the per-entry check reports by index).
    if (points.length % 2 !== 0) {
      throw new TypeError(
        `${name} has an odd number of coordinates (${points.length}); a flat list interleaves x and y`,
      );
    }
    const out = new Float64Array(points.length);
    for (let i = 0; i < points.length; i++) out[i] = checkCoordinate(points[i], `${name}[${i}]`);
    return out;
  }
  const out = new Float64Array(points.length * 2);
  for (let i = 0; i < points.length; i++) {
    const p: unknown = points[i];
    if (Array.isArray(p)) {
      if (p.length !== 2) {
        throw new TypeError(
          `${name}[${i}] must be an [x, y] pair, got an array of length ${p.length}`,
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
