/**
 * The curve of the print copy while the core is still loading. Printing may start at any moment,
 * also before the WebAssembly core of a figure has loaded (right after the page's load event, or
 * a figure below the fold whose core waits for the viewport), and the browser lays out the
 * printout synchronously: the copy cannot wait for the core. For the notes' uniform cubic curve
 * the segments are cubic Bézier curves with control points the notes' weights give directly,
 * so the copy draws them here, in plain arithmetic; the copy made once the core is there replaces
 * it. No DOM, no WebAssembly.
 * @module
 */
import type { WorldPoint } from "../model/model.js";

/**
 * The Bézier control points of the segments Q₃…Q_m of the uniform cubic B-spline of `points`
 * (closed: the indices wrap, n segments): per segment [b0, b1, b2, b3], with b0 = (P_{i−3} +
 * 4P_{i−2} + P_{i−1})/6, b1 = (2P_{i−2} + P_{i−1})/3, b2 = (P_{i−2} + 2P_{i−1})/3, b3 =
 * (P_{i−2} + 4P_{i−1} + P_i)/6. None with too few points (4 open, 3 closed).
 */
export function uniformCubicBezier(
  points: readonly WorldPoint[],
  closed: boolean,
): [WorldPoint, WorldPoint, WorldPoint, WorldPoint][] {
  const n = points.length;
  if (n < (closed ? 3 : 4)) return [];
  const count = closed ? n : n - 3;
  const at = (i: number) => points[((i % n) + n) % n];
  const mix = (
    a: WorldPoint,
    b: WorldPoint,
    c: WorldPoint,
    wa: number,
    wb: number,
    wc: number,
  ) => ({
    x: wa * a.x + wb * b.x + wc * c.x,
    y: wa * a.y + wb * b.y + wc * c.y,
  });
  const out: [WorldPoint, WorldPoint, WorldPoint, WorldPoint][] = [];
  for (let k = 0; k < count; k++) {
    const [p0, p1, p2, p3] = [at(k), at(k + 1), at(k + 2), at(k + 3)];
    out.push([
      mix(p0, p1, p2, 1 / 6, 4 / 6, 1 / 6),
      mix(p1, p2, p2, 2 / 3, 1 / 3, 0),
      mix(p1, p2, p2, 1 / 3, 2 / 3, 0),
      mix(p1, p2, p3, 1 / 6, 4 / 6, 1 / 6),
    ]);
  }
  return out;
}

/** SVG path data of those segments, each point mapped by `toSvg` (world → the copy's units). */
export function sketchPathData(
  points: readonly WorldPoint[],
  closed: boolean,
  toSvg: (p: WorldPoint) => { x: number; y: number },
): string {
  const r = (v: number) => String(Math.round(v * 100) / 100);
  const xy = (p: WorldPoint) => {
    const s = toSvg(p);
    return `${r(s.x)} ${r(s.y)}`;
  };
  return uniformCubicBezier(points, closed)
    .map(([b0, b1, b2, b3]) => `M${xy(b0)}C${xy(b1)} ${xy(b2)} ${xy(b3)}`)
    .join("");
}
