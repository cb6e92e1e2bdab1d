// The print copy's curve before the core has loaded (issue 19): the same Bézier segments as the
// core's toBezier(), open and closed.
import { beforeAll, describe, expect, it } from "vitest";
import { sketchPathData, uniformCubicBezier } from "../../src/figure/print-sketch.js";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(() => init());

const POINTS = [
  { x: 60, y: 280 },
  { x: 120, y: 90 },
  { x: 230, y: 70 },
  { x: 300, y: 250 },
  { x: 420, y: 290 },
  { x: 500, y: 100 },
];

describe("print sketch", () => {
  for (const closed of [false, true]) {
    it(`gives the core's Bézier segments (${closed ? "closed" : "open"})`, () => {
      const core = new BSplineCurve(POINTS, { closed }).toBezier();
      // The core's form shares each join: b0 of the first segment, then b1, b2, b3 of each.
      const flat = uniformCubicBezier(POINTS, closed).flatMap((seg, k) =>
        (k === 0 ? seg : seg.slice(1)).flatMap((p) => [p.x, p.y]),
      );
      expect(flat).toHaveLength(core.length);
      for (const [i, v] of flat.entries()) expect(v).toBeCloseTo(core[i], 9);
    });
  }

  it("draws nothing with too few points, and one M…C per segment", () => {
    expect(uniformCubicBezier(POINTS.slice(0, 3), false)).toEqual([]);
    expect(sketchPathData(POINTS.slice(0, 2), true, (p) => p)).toBe("");
    expect(sketchPathData(POINTS, false, (p) => p).match(/C/g)).toHaveLength(3);
  });
});
