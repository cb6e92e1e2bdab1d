/**
 * Which labels a frame gets: every point's (points that coincide share one, "P₂ = P₃"), or, where
 * the canvas has no room for them all, only P₀'s and the last point's.
 * @module
 */
import type { WorldPoint } from "../../model.js";
import type { Frame } from "./frame.js";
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
