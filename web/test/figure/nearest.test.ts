// The grid's nearest-point queries give exactly what a scan of every point gives.
import { describe, expect, it } from "vitest";
import { nearestIndex } from "../../src/figure/layers/label-geometry.js";
import { coincidentGroups } from "../../src/figure/layers/label-groups.js";
import { NearestIndex } from "../../src/figure/layers/nearest.js";

/** A small deterministic generator (no Math.random: a failure must repeat). */
function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

describe("NearestIndex", () => {
  it("agrees with a linear scan: clustered, spread, duplicated and far points", () => {
    const rnd = lcg(7);
    const ps = [
      ...Array.from({ length: 300 }, () => ({ x: rnd() * 1200, y: rnd() * 700 })),
      ...Array.from({ length: 50 }, () => ({ x: 600 + rnd() * 3, y: 300 + rnd() * 3 })),
      { x: 10, y: 10 },
      { x: 10, y: 10 },
      { x: 1e300, y: -1e300 },
      { x: -5000, y: 40 },
    ];
    const grid = new NearestIndex(ps);
    for (let q = 0; q < 500; q++) {
      const p = { x: rnd() * 3000 - 1000, y: rnd() * 2000 - 600 };
      expect(grid.nearest(p), `query ${q}`).toBe(nearestIndex(p, ps));
    }
    expect(grid.nearest({ x: 10, y: 10 })).toBe(300 + 50);
    expect(grid.nearest({ x: 1e300, y: -1e300 })).toBe(ps.length - 2);
    expect(new NearestIndex([]).nearest({ x: 0, y: 0 })).toBe(-1);
  });
});

describe("coincidentGroups", () => {
  it("groups as the pairwise comparison does", () => {
    const rnd = lcg(3);
    const pts = Array.from({ length: 400 }, () => ({
      x: Math.round(rnd() * 40) / 2 + rnd() * 0.3,
      y: Math.round(rnd() * 10) / 2,
    }));
    const pairwise: number[][] = [];
    const used = new Array<boolean>(pts.length).fill(false);
    for (let i = 0; i < pts.length; i++) {
      if (used[i]) continue;
      const group = [i];
      for (let j = i + 1; j < pts.length; j++) {
        if (!used[j] && Math.hypot(pts[i].x - pts[j].x, pts[i].y - pts[j].y) < 0.5) {
          group.push(j);
          used[j] = true;
        }
      }
      pairwise.push(group);
    }
    expect(coincidentGroups(pts as never)).toEqual(pairwise);
  });
});
