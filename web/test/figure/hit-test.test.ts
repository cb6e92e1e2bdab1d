import { beforeAll, describe, expect, it } from "vitest";
import {
  distanceToLineSegment,
  HIT_RADIUS,
  hitRadiusFor,
  hitTest,
  nearestEdge,
  nearestPoint,
} from "../../src/figure/hit-test.js";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

const square = [
  { x: 100, y: 100 },
  { x: 300, y: 100 },
  { x: 300, y: 300 },
  { x: 100, y: 300 },
];

describe("hit testing", () => {
  it("uses a bigger radius for touch than for a mouse", () => {
    expect(hitRadiusFor("touch")).toBe(HIT_RADIUS.touch);
    expect(hitRadiusFor("mouse")).toBe(HIT_RADIUS.mouse);
    expect(hitRadiusFor("")).toBe(HIT_RADIUS.mouse);
    expect(hitRadiusFor("touch")).toBeGreaterThan(hitRadiusFor("pen"));
    expect(hitRadiusFor("pen")).toBeGreaterThan(hitRadiusFor("mouse"));
    // A tap 15 px from a point hits it with a finger, not with a mouse.
    expect(nearestPoint(square, { x: 115, y: 100 }, hitRadiusFor("touch"))).toBe(0);
    expect(nearestPoint(square, { x: 115, y: 100 }, hitRadiusFor("mouse"))).toBe(-1);
  });

  it("projects onto a line segment", () => {
    const r = distanceToLineSegment({ x: 5, y: 3 }, { x: 0, y: 0 }, { x: 10, y: 0 });
    expect(r).toEqual({ distance: 3, s: 0.5, at: { x: 5, y: 0 } });
    expect(distanceToLineSegment({ x: -4, y: 3 }, { x: 0, y: 0 }, { x: 10, y: 0 }).distance).toBe(
      5,
    );
    expect(distanceToLineSegment({ x: 3, y: 4 }, { x: 0, y: 0 }, { x: 0, y: 0 }).distance).toBe(5);
  });

  it("finds polygon edges as insertion indices, including the closing edge", () => {
    expect(nearestEdge(square, false, { x: 200, y: 104 }, 10)).toMatchObject({
      index: 1,
      at: { x: 200, y: 100 },
    });
    expect(nearestEdge(square, false, { x: 97, y: 200 }, 10)).toBeUndefined();
    expect(nearestEdge(square, true, { x: 97, y: 200 }, 10)).toMatchObject({
      index: 4,
      at: { x: 100, y: 200 },
    });
  });

  it("priority: point > the nearer of curve and polygon edge (edge on a tie) > empty", () => {
    const curve = new BSplineCurve(square, { closed: true });
    const spp = 24;
    const samples = curve.sample(spp);
    const scene = { points: square, closed: true, samples, samplesPerSegment: spp };
    // On a point (which is also near an edge).
    expect(hitTest(scene, { x: 102, y: 101 }, 10)).toMatchObject({ kind: "point", index: 0 });
    // On the curve: Q(0.5) of segment 0 is a curve sample.
    const u = 0.5;
    const q = curve.pointAt(u);
    const onCurve = hitTest(scene, { x: q[0], y: q[1] + 1 }, 10);
    expect(onCurve).toMatchObject({ kind: "segment", index: 0 });
    if (onCurve.kind === "segment") expect(onCurve.u).toBeCloseTo(u, 1);
    // On an edge, far from the curve (the curve lies well inside the square).
    // (Q passes 8.3 below the middle of the edge P0P1, at (200, 108.3).)
    expect(hitTest(scene, { x: 200, y: 98 }, 5)).toMatchObject({ kind: "edge", index: 1 });
    // Both within reach: the nearer one wins, so a click on the polygon inserts even where the
    // curve passes close by (the edge is 4 away, the curve 4.3), and one on the curve selects.
    expect(hitTest(scene, { x: 200, y: 104 }, 5)).toMatchObject({ kind: "edge", index: 1 });
    expect(hitTest(scene, { x: 200, y: 105 }, 6)).toMatchObject({ kind: "segment" });
    expect(hitTest(scene, { x: 200, y: 107 }, 10)).toMatchObject({ kind: "segment" });
    // Nowhere.
    expect(hitTest(scene, { x: 500, y: 50 }, 10)).toEqual({ kind: "empty" });
    curve.free();
  });

  it("numbers curve segments per segment of samples", () => {
    const pts = [0, 1, 2, 3, 4, 5].map((i) => ({ x: 100 * i, y: i % 2 ? 0 : 100 }));
    const curve = new BSplineCurve(pts);
    const spp = 10;
    const samples = curve.sample(spp);
    for (let k = 0; k < curve.segmentCount; k++) {
      const q = curve.pointAt(k + 0.5);
      const hit = hitTest(
        { points: [], closed: false, samples, samplesPerSegment: spp },
        { x: q[0], y: q[1] },
        3,
      );
      expect(hit).toMatchObject({ kind: "segment", index: k });
    }
    curve.free();
  });
});
