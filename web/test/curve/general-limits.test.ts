// The documented limit of 1,000,000 control points holds for general curves too, whatever options
// come with the points (#20, item 10): the core's input area carries points, knots and weights
// together, and only the core judges the count, naming the user's own.
import { beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(() => init());

/** `n` points on a gentle wave, flat. */
function wave(n: number): Float64Array {
  const coords = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    coords[2 * i] = i;
    coords[2 * i + 1] = Math.sin(i / 50);
  }
  return coords;
}

describe("general curves at the documented point limit", () => {
  it("accepts 1,000,000 points with weights, with knots, and with both", () => {
    const n = 1_000_000;
    const coords = wave(n);
    const weights = new Float64Array(n).fill(1);
    const knots = Float64Array.from({ length: n + 4 }, (_, i) => i);
    for (const options of [{ weights }, { knots }, { knots, weights }]) {
      const curve = new BSplineCurve(coords, { degree: 3, ...options });
      expect(curve.pointCount).toBe(n);
      const [x] = curve.pointAt(curve.domain[0] + 10);
      expect(Number.isFinite(x)).toBe(true);
      curve.free();
    }
  }, 120_000);

  it("refuses 1,000,001 points with weights, naming the user's own count", () => {
    const n = 1_000_001;
    expect(
      () => new BSplineCurve(wave(n), { degree: 3, weights: new Float64Array(n).fill(1) }),
    ).toThrow(/1000001/);
  });
});
