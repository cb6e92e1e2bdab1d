/**
 * Names used by the UI, in the lecture notes' notation: points P₀…P_m, segments Q₃…Q_m (segment k,
 * 0-based, is Q_{k+3}), knots t₃… (knot k, at u = k, is t_{k+3}).
 * @module
 */

import type { BSplineCurve } from "../curve.js";
import { minimumPoints, subscript } from "../model.js";

export { subscript };

/** "P₀" for index 0. */
export function pointLabel(i: number): string {
  return `P${subscript(i)}`;
}
/** "Q₃" for segment 0. */
export function segmentLabel(k: number): string {
  return `Q${subscript(k + 3)}`;
}
/** "t₃" for the knot at u = 0. */
export function knotLabel(k: number): string {
  return `t${subscript(k + 3)}`;
}

/** The accessible name of a point handle, e.g. "Control point P0 at (120, 45)" (ASCII digits). */
export function handleName(i: number, p: { x: number; y: number }): string {
  const r = (v: number) => {
    const x = Math.round(v);
    return Object.is(x, -0) ? 0 : x;
  };
  return `Control point P${i} at (${r(p.x)}, ${r(p.y)})`;
}

/**
 * The hint shown while there are too few points, or "" when there are enough:
 * "Add 2 more points to see the first segment Q₃".
 */
export function pointsNeededHint(count: number, closed: boolean): string {
  const missing = minimumPoints(closed) - count;
  if (missing <= 0) return "";
  const what = missing === 1 ? "1 more point" : `${missing} more points`;
  return closed ? `Add ${what} to see the closed curve` : `Add ${what} to see the first segment Q₃`;
}

/** The canvas' accessible name: "Open uniform cubic B-spline: 7 control points, 4 segments (Q₃…Q₆)". */
export function figureDescription(points: number, segments: number, closed: boolean): string {
  const range = segments > 0 ? ` (${segmentLabel(0)}…${segmentLabel(segments - 1)})` : "";
  return `${closed ? "Closed" : "Open"} uniform cubic B-spline: ${points} control point${points === 1 ? "" : "s"}, ${segments} segment${segments === 1 ? "" : "s"}${range}`;
}

/** What a selection shows, for the live region: "P₄ selected: it shapes Q₄, Q₅, Q₆, Q₇." */
export function selectionMessage(
  selection: { kind: "point" | "segment"; index: number },
  curve: Pick<BSplineCurve, "segmentsAffectedBy" | "segmentPointIndices"> | undefined,
): string {
  const { kind, index } = selection;
  if (kind === "point") {
    const segs = curve ? curve.segmentsAffectedBy(index) : [];
    return segs.length
      ? `${pointLabel(index)} selected: it shapes ${segs.map(segmentLabel).join(", ")}.`
      : `${pointLabel(index)} selected.`;
  }
  if (!curve) return "";
  const pts = curve.segmentPointIndices(index).map(pointLabel).join(", ");
  return `${segmentLabel(index)} selected: made by ${pts}, inside their convex hull.`;
}
