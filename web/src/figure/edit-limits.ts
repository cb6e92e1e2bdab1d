/**
 * What editing may build (`FigureOptions.limits`): the most points and the largest coordinate an
 * edit may leave. Every recorded edit of the document is checked here first; only growth past a
 * limit is refused, so a figure loaded past one can still be repaired.
 * @module
 */
import type { WorldPoint } from "../model/model.js";
import type { FigureOptions } from "./types.js";

/** What an edit may leave (see `FigureOptions.limits`); checked by every recorded edit. */
export interface EditLimits {
  points: number;
  coordinate: number;
}

/** Which limit `next` is past, if any; only growth is refused (a figure loaded past a limit can shrink). */
export function pastLimit(
  next: readonly WorldPoint[],
  before: readonly WorldPoint[],
  limits: EditLimits,
): keyof EditLimits | undefined {
  if (next.length > limits.points && next.length > before.length) return "points";
  const far = (p: WorldPoint) =>
    Math.abs(p.x) > limits.coordinate || Math.abs(p.y) > limits.coordinate;
  if (next.some(far) && next.filter(far).length > before.filter(far).length) return "coordinate";
  return undefined;
}

/** `options.limits`, checked: positive numbers (points: an integer); absent ones unlimited. */
export function readLimits(limits: FigureOptions["limits"]): EditLimits {
  if (limits === undefined) return { points: Infinity, coordinate: Infinity };
  if (limits === null || typeof limits !== "object")
    throw new TypeError("options.limits must be an object { points?, coordinate? }");
  const { points = Infinity, coordinate = Infinity } = limits;
  if (
    typeof points !== "number" ||
    !(points >= 1) ||
    (points !== Infinity && !Number.isInteger(points))
  )
    throw new RangeError(`options.limits.points must be a positive integer, got ${String(points)}`);
  if (typeof coordinate !== "number" || !(coordinate > 0))
    throw new RangeError(
      `options.limits.coordinate must be a positive number, got ${String(coordinate)}`,
    );
  return { points, coordinate };
}
