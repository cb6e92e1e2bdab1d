/**
 * The edits of a control-point list as pure functions: each returns the new list and how the
 * indices moved (to keep a selection on the same point), or why nothing was done. Knot
 * insertion asks the curve for its finer control points (and frees the curve it made).
 * @module
 */
import type { BSplineCurve } from "../curve/bspline-curve.js";
import type { Affine, WorldPoint } from "../model/model.js";
import type { SplineSettings } from "./spline.js";

/** How indices of points moved in an edit: old index → new index, or undefined (deleted). */
export type Remap = (index: number) => number | undefined;

/** An edit's outcome: the points after it and how old indices map to new ones. */
export interface EditResult {
  next: WorldPoint[];
  remap?: Remap;
}

/** Inserts p before `index` (0 … n; n appends). */
export function insertPoint(
  points: readonly WorldPoint[],
  index: number,
  p: WorldPoint,
): EditResult {
  const next = [...points];
  next.splice(index, 0, p);
  return { next, remap: (i) => (i >= index ? i + 1 : i) };
}

/**
 * Where a point clicked at p in empty space goes, so that the polygon grows where the reader
 * clicked instead of drawing an edge across the figure: on an open curve, before P₀ when p is
 * nearer P₀ than P_m (else after P_m); on a closed curve, into the edge whose detour
 * |P_i p| + |p P_{i+1}| − |P_i P_{i+1}| is smallest. Returns the insertion index (n appends).
 */
export function newPointIndex(
  points: readonly WorldPoint[],
  closed: boolean,
  p: WorldPoint,
): number {
  const n = points.length;
  const d = (a: WorldPoint, b: WorldPoint) => Math.hypot(a.x - b.x, a.y - b.y);
  if (n < 2) return n;
  if (!closed) return d(p, points[0]) < d(p, points[n - 1]) ? 0 : n;
  let best = n;
  let bestDetour = Number.POSITIVE_INFINITY;
  for (let i = 0; i < n; i++) {
    const a = points[i];
    const b = points[(i + 1) % n];
    const detour = d(a, p) + d(p, b) - d(a, b);
    // Ties go to the closing edge (an append), then to the earlier edge.
    if (detour < bestDetour - 1e-9 || (i === n - 1 && detour <= bestDetour + 1e-9)) {
      best = i + 1;
      bestDetour = detour;
    }
  }
  return best;
}

/** P_i at p. */
export function movePoint(points: readonly WorldPoint[], i: number, p: WorldPoint): EditResult {
  const next = [...points];
  next[i] = p;
  return { next };
}

/** Without P_i. */
export function deletePoint(points: readonly WorldPoint[], i: number): EditResult {
  const next = [...points];
  next.splice(i, 1);
  return { next, remap: (j) => (j === i ? undefined : j > i ? j - 1 : j) };
}

/** P_i three times (two copies inserted after it), so that the curve passes through it. */
export function triplicatePoint(points: readonly WorldPoint[], i: number): EditResult {
  const next = [...points];
  const p = points[i];
  next.splice(i + 1, 0, { ...p }, { ...p });
  return { next, remap: (j) => (j > i ? j + 2 : j) };
}

const same = (a: WorldPoint, b: WorldPoint) => a.x === b.x && a.y === b.y;

/** Why the ends cannot be clamped: the key of its message (see i18n/en/strings.ts). */
export type ClampRefusal = "figure.clamp.closed" | "figure.clamp.few" | "figure.clamp.done";

/**
 * The first and last points triplicated (an open curve then starts at P₀ and ends at P_m), counting
 * copies already there; or the reason there is nothing to do (the key of its message).
 */
export function clampEnds(
  points: readonly WorldPoint[],
  closed: boolean,
): EditResult | ClampRefusal {
  if (closed) return "figure.clamp.closed";
  if (points.length < 2) return "figure.clamp.few";
  const n = points.length;
  let lead = 1;
  while (lead < 3 && lead < n && same(points[lead], points[0])) lead++;
  let trail = 1;
  while (trail < 3 && trail < n && same(points[n - 1 - trail], points[n - 1])) trail++;
  const first = points[0];
  const last = points[n - 1];
  const addFront = 3 - lead;
  const next = [
    ...Array.from({ length: addFront }, () => ({ ...first })),
    ...points,
    ...Array.from({ length: 3 - trail }, () => ({ ...last })),
  ];
  if (next.length === n) return "figure.clamp.done";
  return { next, remap: (j) => j + addFront };
}

/** Every point mapped by `m` (about the world origin). */
export function transformPoints(points: readonly WorldPoint[], m: Affine): EditResult {
  const [a, b, c, d, e, f] = m;
  return { next: points.map((p) => ({ x: a * p.x + c * p.y + e, y: b * p.x + d * p.y + f })) };
}

/**
 * The knot u inserted into `curve` (Boehm's algorithm, `BSplineCurve.withKnotInserted`): one
 * more control point around the same curve, with the settings that make it.
 * @throws RangeError from the core (u outside the domain, a knot already of multiplicity p).
 */
export function insertKnot(
  curve: BSplineCurve,
  u: number,
  points: readonly WorldPoint[],
): EditResult & { spline: SplineSettings } {
  const finer = curve.withKnotInserted(u);
  const flat = finer.getPoints();
  const next: WorldPoint[] = [];
  for (let j = 0; j < flat.length; j += 2) next.push({ x: flat[j], y: flat[j + 1] });
  const knots = finer.knots;
  const weights = finer.weights;
  const spline: SplineSettings = Object.freeze({
    degree: finer.degree,
    knots: knots ? Object.freeze(Array.from(knots)) : null,
    weights: weights ? Object.freeze(Array.from(weights)) : null,
    interpolate: false,
  });
  finer.free();
  // Boehm keeps P_0 … P_{k−p} and shifts P_k … by one; the p − 1 between are new.
  const same = (a: WorldPoint | undefined, b: WorldPoint) => !!a && a.x === b.x && a.y === b.y;
  const remap: Remap = (i) => {
    if (same(next[i], points[i])) return i;
    if (same(next[i + 1], points[i])) return i + 1;
    return undefined;
  };
  return { next, remap, spline };
}

/** The handle that gets the focus after P_`deleted` is deleted, from the one that had it (`count` points left). */
export function focusAfterDelete(focused: number, deleted: number, count: number): number {
  if (focused > deleted) return focused - 1;
  if (focused === deleted) return Math.min(deleted, count - 1);
  return focused;
}
