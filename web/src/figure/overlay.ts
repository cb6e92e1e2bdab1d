/**
 * Validation of the host's overlay paths (`Figure.setOverlay`): every path is checked and
 * copied, so that later changes to the caller's arrays do not reach the figure.
 * @module
 */
import { toFlatCoordinates } from "../curve/point-input.js";
import type { OverlayPath } from "./types.js";

function readDash(dash: unknown, name: string): number[] {
  if (
    !Array.isArray(dash) ||
    !dash.every((v) => typeof v === "number" && Number.isFinite(v) && v >= 0)
  )
    throw new TypeError(`${name}.dash must be an array of non-negative numbers`);
  return [...dash];
}

function readPath(path: unknown, name: string): OverlayPath {
  if (!path || typeof path !== "object") throw new TypeError(`${name} must be an object`);
  const p = path as Record<string, unknown>;
  const pts = p.points;
  if (!(pts instanceof Float64Array) && !Array.isArray(pts))
    throw new TypeError(`${name}.points must be a Float64Array of interleaved x, y`);
  if (pts.length % 2 !== 0)
    throw new TypeError(`${name}.points has an odd length (${pts.length}): expected x, y pairs`);
  const out: OverlayPath = { points: toFlatCoordinates(pts, `${name}.points`) };
  if (p.closed !== undefined) out.closed = Boolean(p.closed);
  if (p.dash !== undefined) out.dash = readDash(p.dash, name);
  if (p.width !== undefined) {
    if (typeof p.width !== "number" || !Number.isFinite(p.width) || p.width <= 0)
      throw new TypeError(`${name}.width must be a positive number of CSS px`);
    out.width = p.width;
  }
  if (p.color !== undefined) {
    if (typeof p.color !== "string") throw new TypeError(`${name}.color must be a string`);
    out.color = p.color;
  }
  if (p.label !== undefined) out.label = String(p.label);
  return out;
}

/** Validated copies of the overlay paths, or null for none. */
export function readOverlay(paths: unknown): OverlayPath[] | null {
  if (paths === null || paths === undefined) return null;
  if (!Array.isArray(paths)) throw new TypeError("overlay must be an array of paths or null");
  return paths.map((path: unknown, i) => readPath(path, `overlay[${i}]`));
}
