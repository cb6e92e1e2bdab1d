/**
 * Small vector helpers of the label layout, in screen coordinates.
 * @module
 */
import type { ScreenPoint } from "../../model/model.js";
import type { LabelPlacer } from "../placement.js";
import { clipSegment } from "./path.js";

/** A screen position or direction (the helpers take any `{x, y}` in CSS px). */
export type Vector = { readonly x: number; readonly y: number };

export function sub(a: Vector, b: Vector): Vector {
  return { x: a.x - b.x, y: a.y - b.y };
}

export function unit(v: Vector): Vector {
  const len = Math.hypot(v.x, v.y);
  return len > 1e-9 ? { x: v.x / len, y: v.y / len } : { x: 0, y: -1 };
}

/** v or −v, whichever points up (screen y < 0); a zero vector becomes "up". */
export function upward(v: Vector): Vector {
  const u = unit(v);
  return u.y > 0 || (u.y === 0 && u.x < 0) ? { x: -u.x, y: -u.y } : u;
}

export function centroidOf(ps: readonly Vector[]): Vector {
  const c = { x: 0, y: 0 };
  for (const p of ps) {
    c.x += p.x / ps.length;
    c.y += p.y / ps.length;
  }
  return c;
}

/** Index of the point of `ps` nearest to p (the first of equals), or −1 for none. */
export function nearestIndex(p: Vector, ps: readonly Vector[]): number {
  let best = -1;
  let bestD = Number.POSITIVE_INFINITY;
  ps.forEach((q, j) => {
    const d = Math.hypot(q.x - p.x, q.y - p.y);
    if (d < bestD) {
      bestD = d;
      best = j;
    }
  });
  return best;
}

/**
 * The direction from the polyline to p: from its nearest vertex, or, when p lies on the polyline,
 * its local normal (pointing up).
 */
export function awayFromPolyline(
  p: Vector,
  line: readonly Vector[],
  nearest: (p: Vector) => number = (q) => nearestIndex(q, line),
): Vector {
  const best = nearest(p);
  const q = line[best];
  if (Math.hypot(q.x - p.x, q.y - p.y) > 2) return sub(p, q);
  const a = line[Math.max(0, best - 1)];
  const b = line[Math.min(line.length - 1, best + 1)];
  return upward({ x: b.y - a.y, y: a.x - b.x });
}

/**
 * Blocks a polyline for labels: small squares every few px along it, on the canvas of size
 * `bounds` only (labels are never placed off it, and a line reaching far off it costs nothing).
 */
export function blockPolyline(
  placer: LabelPlacer,
  line: readonly Vector[],
  width: number,
  bounds: { w: number; h: number },
): void {
  const r = Math.max(2, width / 2);
  const box = { x0: -r, y0: -r, x1: bounds.w + r, y1: bounds.h + r };
  for (let j = 0; j < line.length; j++) {
    const a = line[j];
    if (a.x >= box.x0 && a.x <= box.x1 && a.y >= box.y0 && a.y <= box.y1)
      placer.blockDisc(a.x, a.y, r);
    const b = line[j + 1];
    if (!b) break;
    const t = clipSegment(box, a.x, a.y, b.x, b.y);
    if (!t) continue;
    // Squares every 1.5 r between the two ends, of the part of ab on the canvas.
    const [t0, t1] = t;
    const from = { x: a.x + t0 * (b.x - a.x), y: a.y + t0 * (b.y - a.y) };
    const to = { x: a.x + t1 * (b.x - a.x), y: a.y + t1 * (b.y - a.y) };
    const steps = Math.floor(Math.hypot(to.x - from.x, to.y - from.y) / (1.5 * r));
    for (let s = 1; s <= steps; s++) {
      const f = s / (steps + 1);
      placer.blockDisc(from.x + f * (to.x - from.x), from.y + f * (to.y - from.y), r);
    }
  }
}

/** Interleaved world coordinates as screen points. */
export function screenPolyline(
  flat: ArrayLike<number>,
  toScreen: (p: { x: number; y: number }) => ScreenPoint,
): ScreenPoint[] {
  const out: ScreenPoint[] = [];
  for (let j = 0; j + 1 < flat.length; j += 2) out.push(toScreen({ x: flat[j], y: flat[j + 1] }));
  return out;
}

/** The point halfway between a and b. */
export function midpoint(a: Vector, b: Vector): Vector {
  return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
}

/** A test of whether a point lies within `r` (per coordinate) of any of `anchors`. */
export function nearAny(anchors: readonly Vector[], r: number): (p: Vector) => boolean {
  const x0 = Math.min(...anchors.map((a) => a.x)) - r;
  const x1 = Math.max(...anchors.map((a) => a.x)) + r;
  const y0 = Math.min(...anchors.map((a) => a.y)) - r;
  const y1 = Math.max(...anchors.map((a) => a.y)) + r;
  return (p) =>
    p.x >= x0 &&
    p.x <= x1 &&
    p.y >= y0 &&
    p.y <= y1 &&
    anchors.some((a) => Math.abs(p.x - a.x) <= r && Math.abs(p.y - a.y) <= r);
}
