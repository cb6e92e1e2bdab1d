/**
 * Hit testing in world coordinates. Priority: point handle, then the nearer of curve and polygon
 * edge (the edge on a tie), then empty.
 * The curve is tested against the library's samples (`BSplineCurve.sample`), segment by segment.
 * @module
 */
import type { WorldPoint } from "../model/model.js";

/** Hit radius in CSS pixels by pointer type: bigger for touch than for a mouse. */
export const HIT_RADIUS = Object.freeze({ mouse: 10, pen: 14, touch: 22 });

/** The hit radius (CSS px) for a `PointerEvent.pointerType` ("" or unknown: mouse). */
export function hitRadiusFor(pointerType: string): number {
  if (pointerType === "touch") return HIT_RADIUS.touch;
  if (pointerType === "pen") return HIT_RADIUS.pen;
  return HIT_RADIUS.mouse;
}

/** What is under a point. */
export type Hit =
  | { kind: "point"; index: number; distance: number }
  | { kind: "segment"; index: number; u: number; distance: number }
  /** `index` is where a point inserted on this edge goes (between index − 1 and index). */
  | { kind: "edge"; index: number; at: WorldPoint; distance: number }
  | { kind: "empty" };

/** What can be hit. */
export interface HitScene {
  points: readonly WorldPoint[];
  closed: boolean;
  /** Curve samples `[x0, y0, …]` at u = j / samplesPerSegment (from `BSplineCurve.sample`). */
  samples?: ArrayLike<number>;
  samplesPerSegment?: number;
}

/** Distance from p to the line segment ab, the parameter s ∈ [0, 1] of the nearest point and that point. */
export function distanceToLineSegment(
  p: WorldPoint,
  a: WorldPoint,
  b: WorldPoint,
): { distance: number; s: number; at: WorldPoint } {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const len2 = dx * dx + dy * dy;
  const s = len2 === 0 ? 0 : Math.min(1, Math.max(0, ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2));
  const at = { x: a.x + s * dx, y: a.y + s * dy };
  return { distance: Math.hypot(p.x - at.x, p.y - at.y), s, at };
}

/** Index of the nearest point within `radius`, or −1. Ties go to the later point (drawn on top). */
export function nearestPoint(points: readonly WorldPoint[], p: WorldPoint, radius: number): number {
  let best = -1;
  let bestDistance = radius;
  points.forEach((q, i) => {
    const d = Math.hypot(q.x - p.x, q.y - p.y);
    if (d <= bestDistance) {
      best = i;
      bestDistance = d;
    }
  });
  return best;
}

/** The nearest curve segment within `radius` (and the parameter u of the nearest sample chord point). */
export function nearestCurveSegment(
  samples: ArrayLike<number>,
  samplesPerSegment: number,
  p: WorldPoint,
  radius: number,
): { index: number; u: number; distance: number } | undefined {
  const count = samples.length / 2;
  let best: { index: number; u: number; distance: number } | undefined;
  for (let j = 0; j + 1 < count; j++) {
    const a = { x: samples[2 * j], y: samples[2 * j + 1] };
    const b = { x: samples[2 * j + 2], y: samples[2 * j + 3] };
    const hit = distanceToLineSegment(p, a, b);
    if (hit.distance <= radius && (!best || hit.distance < best.distance)) {
      const u = (j + hit.s) / samplesPerSegment;
      best = { index: Math.floor(j / samplesPerSegment), u, distance: hit.distance };
    }
  }
  return best;
}

/** The nearest polygon edge within `radius`, as an insertion index and the nearest point on it. */
export function nearestEdge(
  points: readonly WorldPoint[],
  closed: boolean,
  p: WorldPoint,
  radius: number,
): { index: number; at: WorldPoint; distance: number } | undefined {
  const n = points.length;
  const edges = closed && n >= 3 ? n : n - 1;
  let best: { index: number; at: WorldPoint; distance: number } | undefined;
  for (let i = 0; i < edges; i++) {
    const hit = distanceToLineSegment(p, points[i], points[(i + 1) % n]);
    if (hit.distance <= radius && (!best || hit.distance < best.distance)) {
      best = { index: i + 1, at: hit.at, distance: hit.distance };
    }
  }
  return best;
}

/**
 * What is at world point p, with `radius` in world units for points and (the same) for the curve
 * and edges. A point wins; then whichever of the curve and the polygon is nearer (the polygon on a
 * tie), so that a click on the polygon inserts a point even where the curve passes close by.
 */
export function hitTest(scene: HitScene, p: WorldPoint, radius: number): Hit {
  const point = nearestPoint(scene.points, p, radius);
  if (point >= 0) {
    const q = scene.points[point];
    return { kind: "point", index: point, distance: Math.hypot(q.x - p.x, q.y - p.y) };
  }
  const seg =
    scene.samples && scene.samplesPerSegment && scene.samples.length >= 4
      ? nearestCurveSegment(scene.samples, scene.samplesPerSegment, p, radius)
      : undefined;
  const edge = nearestEdge(scene.points, scene.closed, p, radius);
  if (edge && (!seg || edge.distance <= seg.distance)) return { kind: "edge", ...edge };
  if (seg) return { kind: "segment", ...seg };
  return { kind: "empty" };
}
