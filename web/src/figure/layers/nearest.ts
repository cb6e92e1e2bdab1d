/**
 * Nearest-point queries over a fixed set of screen points, through a grid of square cells: a
 * query looks at the rings of cells around its own until no nearer point can be further out, so
 * labelling every point or knot of a big figure costs O(n), not O(n²). The answer is exactly a
 * linear scan's (the first of equally near points).
 * @module
 */
import type { Vector } from "./label-geometry.js";

/** Cell size, CSS px. */
const CELL = 24;
/** Rings of cells searched before falling back to a scan of every point. */
const MAX_RINGS = 24;

const cellOf = (v: number) => Math.floor(v / CELL);
const key = (cx: number, cy: number) => `${cx},${cy}`;

export class NearestIndex {
  readonly #ps: readonly Vector[];
  readonly #cells = new Map<string, number[]>();

  constructor(ps: readonly Vector[]) {
    this.#ps = ps;
    ps.forEach((p, j) => {
      const k = key(cellOf(p.x), cellOf(p.y));
      const cell = this.#cells.get(k);
      if (cell) cell.push(j);
      else this.#cells.set(k, [j]);
    });
  }

  /** Index of the point nearest to p (the first of equals), or −1 for none. */
  nearest(p: Vector): number {
    const ps = this.#ps;
    if (ps.length === 0) return -1;
    const cx = cellOf(p.x);
    const cy = cellOf(p.y);
    let best = -1;
    let bestD = Number.POSITIVE_INFINITY;
    const consider = (j: number) => {
      const d = Math.hypot(ps[j].x - p.x, ps[j].y - p.y);
      if (d < bestD || (d === bestD && j < best)) {
        bestD = d;
        best = j;
      }
    };
    // Far from every cell of a finite grid coordinate (or at ±1e300): no rings, just a scan.
    if (Number.isSafeInteger(cx) && Number.isSafeInteger(cy)) {
      for (let r = 0; r <= MAX_RINGS; r++) {
        // Every point in ring r is at least (r − 1) · CELL away: stop once that exceeds the best.
        if (best >= 0 && (r - 1) * CELL > bestD) return best;
        for (let x = cx - r; x <= cx + r; x++) {
          const edge = x === cx - r || x === cx + r;
          for (let y = cy - r; y <= cy + r; y += edge ? 1 : 2 * r) {
            for (const j of this.#cells.get(key(x, y)) ?? []) consider(j);
            if (r === 0) break;
          }
        }
      }
    }
    best = -1;
    bestD = Number.POSITIVE_INFINITY;
    for (let j = 0; j < ps.length; j++) consider(j);
    return best;
  }
}
