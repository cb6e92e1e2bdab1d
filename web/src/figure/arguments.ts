/**
 * The figure's arguments, checked where the API takes them: points in either accepted shape
 * (read with the library's parser, so they are refused as a curve would refuse them), one point,
 * an index of a control point and an affine map; and copies of points.
 * @module
 */

import { toFlatCoordinates } from "../curve/point-input.js";
import type { Affine, WorldPoint } from "../model/model.js";

/** Points in either accepted shape, as the figure's constructor and `setPoints` take them. */
export type PointsArg =
  | WorldPoint[]
  | [number, number][]
  | readonly (WorldPoint | readonly [number, number])[];

/** Reads points in either accepted shape, validating them with the library's parser. */
export function readPoints(points: PointsArg, name = "points"): WorldPoint[] {
  if (!Array.isArray(points)) throw new TypeError(`${name} must be an array of {x, y} or [x, y]`);
  const flat = toFlatCoordinates(points, name);
  const out: WorldPoint[] = [];
  for (let i = 0; i < flat.length; i += 2) out.push({ x: flat[i], y: flat[i + 1] });
  return out;
}

/** One point, validated like a list of one. */
export function readPoint(p: WorldPoint, name: string): WorldPoint {
  return readPoints([p], name)[0];
}

/** A copy of the points (new objects). */
export function copyPoints(points: readonly WorldPoint[]): WorldPoint[] {
  return points.map((p) => ({ x: p.x, y: p.y }));
}

/** An integer index in [0, n), else a TypeError / RangeError naming it. */
export function checkIndex(i: unknown, n: number, name: string): number {
  if (typeof i !== "number" || !Number.isInteger(i))
    throw new TypeError(`${name} must be an integer, got ${String(i)}`);
  if (i < 0 || i >= n)
    throw new RangeError(`${name} = ${i} is out of range: there are ${n} control points`);
  return i;
}

/** `m` if it is an affine map `[a, b, c, d, e, f]` of finite numbers, else a TypeError. */
export function readAffine(m: Affine): Affine {
  if (
    !Array.isArray(m) ||
    m.length !== 6 ||
    !m.every((v) => typeof v === "number" && Number.isFinite(v))
  ) {
    throw new TypeError("m must be 6 finite numbers [a, b, c, d, e, f]");
  }
  return m;
}
