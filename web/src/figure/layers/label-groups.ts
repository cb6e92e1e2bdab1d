/**
 * Which labels a frame gets: every point's (points that coincide share one, "P₂ = P₃"), or, where
 * the canvas has no room for them all, only P₀'s and the last point's; and which points they
 * must keep clear of.
 * @module
 */
import type { ScreenPoint, WorldPoint } from "../../model/model.js";
import type { Frame } from "./frame.js";
import { midpoint, nearAny } from "./label-geometry.js";
import { count, RENDER_BUDGET } from "./sizes.js";

/** Groups indices of points that coincide (within 0.5 world units), in index order; `among`:
 * only the points it accepts. */
export function coincidentGroups(
  points: readonly WorldPoint[],
  among: (i: number) => boolean = () => true,
): number[][] {
  // Cells of 0.5 units: a point within 0.5 of point i lies in one of the 3 × 3 cells around it.
  const cell = (v: number) => Math.floor(v / 0.5);
  const cells = new Map<string, number[]>();
  points.forEach((p, j) => {
    if (!among(j)) return;
    const k = `${cell(p.x)},${cell(p.y)}`;
    const list = cells.get(k);
    if (list) list.push(j);
    else cells.set(k, [j]);
  });
  const groups: number[][] = [];
  const used = new Array<boolean>(points.length).fill(false);
  for (let i = 0; i < points.length; i++) {
    if (used[i] || !among(i)) continue;
    const p = points[i];
    const near = new Set<number>();
    for (const dx of [-1, 0, 1])
      for (const dy of [-1, 0, 1])
        for (const j of cells.get(`${cell(p.x) + dx},${cell(p.y) + dy}`) ?? []) near.add(j);
    const group = [i];
    for (const j of [...near].sort((a, b) => a - b)) {
      if (j > i && !used[j] && Math.hypot(p.x - points[j].x, p.y - points[j].y) < 0.5) {
        group.push(j);
        used[j] = true;
      }
    }
    groups.push(group);
  }
  return groups;
}

/** Whether every point, segment and knot can be labelled (the points on screen fit the budget). */
export function labelsFit(f: Frame): boolean {
  const budget = Math.floor((f.vp.cssWidth * f.vp.cssHeight) / RENDER_BUDGET.labelAreaPerPoint);
  if (f.screenPoints.length <= budget) return true;
  let visible = 0;
  for (const p of f.screenPoints) if (f.vp.showsScreenPoint(p)) visible++;
  if (visible <= budget) return true;
  f.note(
    `Labels: only P₀ and the last point (${count(visible)} points, room for ${count(budget)})`,
  );
  return false;
}

/** The first and the last point, each alone (the labels of a figure too big to label whole). */
export function endGroups(n: number): number[][] {
  return n > 1 ? [[0], [n - 1]] : n === 1 ? [[0]] : [];
}

/** Farthest a label lies from what it labels (CSS px), for the labels placed near anchors. */
export const LABEL_REACH = 160;

/**
 * Which points labels could collide with, when only a few labels are placed: a dynamic pass's
 * (Q(u), the arrows, the weights) and a summary's (P₀ and the last point) go near their
 * anchors, and so do the overlay's labels (a dynamic pass's too: the overlay is drawn there),
 * so only the points there are blocked (of ten thousand points, a few). Undefined: every point
 * (each may get a label).
 */
export function labelArea(f: Frame, full: boolean): ((p: ScreenPoint) => boolean) | undefined {
  const statics = f.drawsStatic;
  if (statics && f.layers.labels && full) return undefined;
  const anchors: ScreenPoint[] = [];
  const c = f.drawsDynamic ? f.current : undefined;
  if (c) {
    anchors.push(c.q, ...c.arrows.map((a) => a.tip));
    for (const w of c.weightLines) anchors.push(w.p, midpoint(w.p, c.q) as ScreenPoint);
  }
  if (f.drawsDynamic) anchors.push(...overlayLabelAnchors(f));
  const screen = f.screenPoints;
  if (statics && f.layers.labels && screen.length > 0)
    anchors.push(screen[0], screen[screen.length - 1]);
  return nearAny(anchors, LABEL_REACH);
}

/** Where along an overlay path its label goes (fractions of its points, best first). */
export const OVERLAY_LABEL_AT = [0.5, 0.3, 0.7, 0.1, 0.9];

/** The points of the overlay's labelled paths that their labels are placed around. */
function overlayLabelAnchors(f: Frame): ScreenPoint[] {
  const out: ScreenPoint[] = [];
  for (const path of f.state.overlay ?? []) {
    const count = path.points.length / 2;
    if (!path.label || count === 0) continue;
    for (const s of OVERLAY_LABEL_AT)
      out.push(f.flatToScreen(path.points, Math.min(count - 1, Math.round(s * (count - 1)))));
  }
  return out;
}
