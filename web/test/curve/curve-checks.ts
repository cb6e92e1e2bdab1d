// Helpers shared by the contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) (the npm contract of issue #2): the error and
// no-leak assertions, snapshots and bit-for-bit comparison, and the independent references
// (the hodograph) and awkward random polygons the parts check against.
import { expect } from "vitest";
import type { BSplineCurve } from "../../src/node.js";

export type P = [number, number];
export const SQUARE: P[] = [
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
  [6, 1],
];
/** What must never reach a user: wasm traps, Rust panics, glue internals, Rust number syntax. */
export const LEAK =
  /unreachable|RuntimeError|panick|\brust\b|null pointer|borrowed|wasm-bindgen|internal error|-?\binf\b/i;
export const ULP = 2 ** -52;

export function caught(fn: () => unknown): Error {
  try {
    fn();
  } catch (error) {
    return error as Error;
  }
  throw new Error("expected an error, none was thrown");
}

/** Asserts the error class (exactly, not a subclass of another), the message, and no leaks. */
export function expectError(fn: () => unknown, type: ErrorConstructor, pattern?: RegExp): Error {
  const error = caught(fn);
  expect(error, String(error)).toBeInstanceOf(type);
  expect(error.constructor).toBe(type);
  expect(error.message).not.toMatch(LEAK);
  if (pattern) expect(error.message).toMatch(pattern);
  return error;
}

/** Everything observable about a curve, to check that a failed call changed nothing. */
export function snapshot(curve: BSplineCurve): number[] {
  return [
    curve.pointCount,
    curve.segmentCount,
    Number(curve.closed),
    ...curve.getPoints(),
    ...curve.allCoefficients(),
    ...curve.toBezier(),
    ...curve.sample(3),
  ];
}

export function expectSameBits(a: ArrayLike<number>, b: ArrayLike<number>, what: string): void {
  expect(a.length, what).toBe(b.length);
  for (let i = 0; i < a.length; i++) {
    if (!Object.is(a[i], b[i])) throw new Error(`${what}[${i}]: ${a[i]} !== ${b[i]}`);
  }
}

/**
 * An independent reference for derivatives: the hodograph. The derivative of a uniform cubic
 * B-spline is the quadratic B-spline of the differences P_{j+1} − P_j, the second derivative the
 * linear B-spline of the second differences, the third the third difference. Differences of
 * nearby points far from the origin are exact, so this stays accurate at huge offsets.
 */
export function hodograph(points: readonly P[], closed: boolean, u: number, order: 1 | 2 | 3): P {
  const n = points.length;
  const segments = closed ? n : n - 3;
  const k = Math.min(Math.floor(u), segments - 1);
  const t = u - k;
  let d: P[] = [0, 1, 2, 3].map((j) => points[(k + j) % n]);
  for (let r = 0; r < order; r++) {
    d = d.slice(1).map((q, j): P => [q[0] - d[j][0], q[1] - d[j][1]]);
  }
  const w =
    order === 1
      ? [(1 - t) ** 2 / 2, (-2 * t * t + 2 * t + 1) / 2, (t * t) / 2]
      : order === 2
        ? [1 - t, t]
        : [1];
  return [0, 1].map((axis) => d.reduce((s, q, j) => s + w[j] * q[axis], 0)) as P;
}

/** The largest |difference of order `order`| among consecutive (cyclic when closed) points. */
export function differenceScale(points: readonly P[], closed: boolean, order: number): number {
  let d: P[] = closed ? [...points, ...points.slice(0, 3)] : [...points];
  for (let r = 0; r < order; r++) d = d.slice(1).map((q, j): P => [q[0] - d[j][0], q[1] - d[j][1]]);
  return Math.max(...d.flat().map(Math.abs));
}

export function magnitude(points: readonly P[]): number {
  return Math.max(...points.flat().map(Math.abs));
}

/** Random polygons around `offset` with spread `spread` (snapped to what doubles can hold). */
export function awkwardCurve(random: () => number, offset: number, spread: number, n: number): P[] {
  return Array.from(
    { length: n },
    (): P => [offset + (random() - 0.5) * spread, offset + (random() - 0.5) * spread],
  );
}
