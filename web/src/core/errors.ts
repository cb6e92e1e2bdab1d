/**
 * JavaScript errors from the core's error records: `[code, …numbers, kind]` in the result area
 * (see `error_record` in `crates/bspline-wasm`). The core decides what is wrong and whether it is
 * a type or a range problem; this module only words it, with JavaScript's own number formatting
 * (so the `.wasm` carries no float-to-string code).
 * @module
 */

import { CORE_LIMITS } from "../generated/core-abi.js";
import { copyRange } from "./intrinsics.js";

/** The argument names of the core's name codes, in the order of `NAMES` in the crate. */
const NAMES = [
  "u",
  "t",
  "k",
  "i",
  "j",
  "order",
  "samplesPerSegment",
  "samples",
  "scale",
  "x",
  "knots",
  "out",
  "degree",
  "input",
  "n",
];

const { maxAbsCoordinate, maxDegree, minWeight, maxWeight } = CORE_LIMITS;

const AXES = ["x", "y"];

type Words = (n: Float64Array) => string;

function tooFew(count: number, minimum: number): string {
  const what =
    minimum === 4
      ? "an open curve needs"
      : minimum === 3
        ? "a closed curve needs"
        : minimum === 2
          ? "a Bézier control polygon needs"
          : "this operation needs";
  return `${what} at least ${minimum} control points, got ${count}`;
}

function outOfDomain(name: string, value: number, min: number, max: number): string {
  // Every finite number is in the domain (a scale): the domain says nothing.
  if (min === -Number.MAX_VALUE && max === Number.MAX_VALUE)
    return `${name} must be a finite number, got ${value}`;
  return Number.isFinite(value)
    ? `${name} = ${value} is outside the domain [${min}, ${max}]`
    : `${name} = ${value} is not a finite number (the domain is [${min}, ${max}])`;
}

function joinOutOfRange(index: number, segments: number, closed: boolean): string {
  const where = closed
    ? `(a closed curve with ${segments} segments has the joins 0…${Math.max(0, segments - 1)})`
    : segments <= 1
      ? `(an open curve with ${segments} segment has no interior join)`
      : `(the interior joins of this open curve are 1…${segments - 1})`;
  return `join index j = ${index} is out of range ${where}`;
}

/** The message of each error code; `n` holds the record's numbers (`n[0]` is the first). */
const MESSAGES: Readonly<Record<number, Words>> = {
  1: (n) => tooFew(n[0], n[1]),
  2: (n) => `points must be a flat array [x0, y0, x1, y1, ...] of even length, got length ${n[0]}`,
  3: (n) => `points[${n[0]}].${AXES[n[1]]} is not a finite number`,
  4: (n) =>
    `points[${n[0]}].${AXES[n[1]]} = ${n[2]} exceeds the largest accepted magnitude ${maxAbsCoordinate}`,
  5: (n) => outOfDomain(NAMES[n[0]] ?? "?", n[1], n[2], n[3]),
  6: (n) =>
    NAMES[n[0]] === "k"
      ? `segment index k = ${n[1]} is out of range (the curve has ${n[2]} segments)`
      : `point index ${NAMES[n[0]]} = ${n[1]} is out of range (the curve has ${n[2]} control points)`,
  7: (n) =>
    `samplesPerSegment must be a positive integer such that segmentCount * samplesPerSegment + 1 <= ${n[1]}, got ${n[0]}`,
  8: (n) => `order must be 1, 2 or 3, got ${n[0]}`,
  9: (n) => joinOutOfRange(n[0], n[1], n[2] === 1),
  10: (n) => `a curve accepts at most ${n[1]} control points, got ${n[0]}`,
  11: (n) => `${NAMES[n[0]] ?? "?"} must be a non-negative integer, got ${n[1]}`,
  12: (n) => `order must be 0, 1, 2 or 3, got ${n[0]}`,
  13: (n) => `samples must be a positive integer of at most ${n[1]}, got ${n[0]}`,
  14: (n) =>
    `sampleBezierOfPolygon: points² × (samples + 1) = ${n[0]} exceeds ${n[1]} (de Casteljau is O(n²) per sample)`,
  15: (n) => `not enough memory for ${n[0]} bytes`,
  16: () => "bspline-lab: internal error 16 (the core was asked about a curve it does not hold)",
  17: (n) =>
    n[0] === 0
      ? "degree must be at least 1, got 0"
      : n[0] > maxDegree
        ? `degree = ${n[0]} exceeds the largest supported degree ${maxDegree}`
        : `a curve of degree ${n[0]} needs at least ${n[0] + 1} control points, got ${n[1]}`,
  18: (n) =>
    `knots must have n + degree + 1 = ${n[1] + n[2] + 1} entries (n = ${n[1]} control points, degree ${n[2]}), got ${n[0]}`,
  19: (n) =>
    `a knot vector of degree ${n[1]} needs at least 2 * degree + 2 = ${2 * n[1] + 2} knots, got ${n[0]}`,
  20: (n) =>
    Number.isFinite(n[1])
      ? `knots[${n[0]}] = ${n[1]} exceeds the largest accepted magnitude ${maxAbsCoordinate}`
      : `knots[${n[0]}] = ${n[1]} is not a finite number`,
  21: (n) =>
    `knots[${n[0]}] = ${n[1]} is less than knots[${n[0] - 1}] = ${n[2]}: knots must be non-decreasing`,
  22: (n) => `knots[${n[0]}] = ${n[1]} repeats the value more than degree + 1 = ${n[2] + 1} times`,
  23: (n) =>
    `knots[${n[0]}] = knots[${n[1]}] = ${n[2]}: the domain [knots[degree], knots[n]] is empty (it needs knots[${n[0]}] < knots[${n[1]}])`,
  24: (n) => `weights must have one entry per control point (${n[1]}), got ${n[0]}`,
  25: (n) =>
    !Number.isFinite(n[1])
      ? `weights[${n[0]}] = ${n[1]} is not a finite number`
      : n[1] <= 0
        ? `weights[${n[0]}] = ${n[1]} must be positive`
        : `weights[${n[0]}] = ${n[1]} is outside the accepted range [${minWeight}, ${maxWeight}]`,
  26: (n) => `order must be between 0 and the degree ${n[1]}, got ${n[0]}`,
  27: (n) => `the derivative of order ${n[0]} at u = ${n[1]} is too large to represent`,
  28: (n) =>
    `cannot insert u = ${n[0]}: the knot already has multiplicity ${n[1]} and may have at most the degree ${n[2]}`,
  29: (n) => `${NAMES[n[0]] ?? "?"} has length ${n[1]}, expected ${n[2]}`,
  30: (n) =>
    `${n[1] === 3 ? "a closed interpolating curve needs" : "an interpolating curve needs"} at least ${n[1]} data points, got ${n[0]}`,
  31: (n) =>
    `the interpolating curve's control point ${n[0]} would have ${AXES[n[1]]} = ${n[2]}, beyond the largest accepted magnitude ${maxAbsCoordinate} (data coordinates up to ${maxAbsCoordinate / 8} always fit)`,
  254: () =>
    "bspline-lab: internal error 254 (an operation of the uniform cubic curve was called on a general one)",
  255: () => "bspline-lab: internal error 255 (the core was called while it was busy)",
};

/** Whether the status `code` has its wording here (a unit test checks every code of the core). */
export function hasWording(code: number): boolean {
  return Object.hasOwn(MESSAGES, code);
}

/** Kind codes of the record (`ErrorKind` in the core). */
const TYPE_KIND = 0;

/** The error for a non-zero status; `record` is the result area after the failed call. */
export function coreError(code: number, record: Float64Array): Error {
  const words = MESSAGES[code];
  if (!words) return new Error(`bspline-lab: internal error ${code} (unknown status)`);
  const message = words(copyRange(record, 1, 5));
  if (code === 16 || code >= 254) return new Error(message);
  return record[5] === TYPE_KIND ? new TypeError(message) : new RangeError(message);
}
