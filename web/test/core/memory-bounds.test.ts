// The npm contract of issue #2, this part: wasm memory across many curves, and the extras
// outside the contract being bounded. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are the contract of
// #2 as an outside check would exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { core } from "../../src/core/raw.js";
import { BSplineCurve, init, sampleBezierOfPolygon } from "../../src/node.js";
import { caught, type P } from "../curve/curve-checks.js";

beforeAll(async () => {
  await init();
});

describe("memory", () => {
  it("creating, using, failing and freeing many curves does not grow wasm memory", async () => {
    const bytes = () => core().memoryBytes();
    const pts = Array.from({ length: 500 }, (_, i): P => [i, (i * 7919) % 13]);
    const round = () => {
      for (let i = 0; i < 300; i++) {
        const curve = new BSplineCurve(pts, { closed: i % 2 === 0 });
        curve.sample(4, { method: i % 3 ? "direct" : "forward-differences" });
        curve.toBezier();
        curve.setPoint(i % 500, i, -i);
        for (const bad of [
          () => curve.pointAt(1e9),
          () => curve.setPoint(0, Number.NaN, 0),
          () => curve.sample(0),
          () => curve.derivativeAt(0.5, 7),
          () => new BSplineCurve([0, 0, 1, 1, 2, 2]),
          () => new BSplineCurve([0, 0, 1, 1, 2, 2, 3, Number.NaN]),
        ]) {
          caught(bad);
        }
        curve.free();
      }
    };
    round();
    round();
    const settled = bytes();
    for (let r = 0; r < 4; r++) round();
    expect(bytes()).toBe(settled);
  }, 30_000);
});

describe("extras outside the contract are bounded too", () => {
  it("curvatureComb never returns an infinite tooth, even for an enormous scale", () => {
    const curve = new BSplineCurve([
      [0, 0],
      [100, 0],
      [100, 100],
      [0, 100],
    ]);
    const comb = curve.curvatureComb(16, 1e308);
    expect(comb.length).toBe(4 * (16 + 1));
    expect(Array.from(comb).every(Number.isFinite)).toBe(true);
    curve.free();
  });

  it("sampleBezierOfPolygon refuses work that would freeze the page, quickly", () => {
    const huge = Array.from({ length: 40_000 }, (_, i) => [i, i % 7] as [number, number]);
    // Doing the work would take hours (and time the test out): it must be refused up front.
    expect(() => sampleBezierOfPolygon(huge, 1000)).toThrow(RangeError);
    expect(() => sampleBezierOfPolygon(huge, 1000)).toThrow(/O\(n²\)/);
    expect(sampleBezierOfPolygon(huge.slice(0, 50), 100).length).toBe(2 * 101);
  });
});
