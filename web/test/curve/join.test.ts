// BSplineCurve.joinDerivatives: both sides of a knot, C² continuity in numbers, and the jump of Q‴
// against the closed form P_{j−1} − 4P_j + 6P_{j+1} − 4P_{j+2} + P_{j+3}.
import { beforeAll, describe, expect, it } from "vitest";
import { close, magnitude, mulberry32, randomCurve } from "../../../tests/reference.js";
import { BSplineCurve, init } from "../../src/node.js";

/** The README's example polygon P0…P4, interleaved: two segments, one interior join (knot t₄). */
const FIVE = [0, 0, 1, 2, 3, 2, 4, 0, 6, 1];

beforeAll(() => init());

function expectClose(a: readonly number[], b: readonly number[], scale: number, what: string) {
  for (let c = 0; c < 2; c++) {
    expect(close(a[c], b[c], scale, 1e-11), `${what}: ${a} vs ${b}`).toBe(true);
  }
}

describe("joinDerivatives", () => {
  it("gives both sides of the knot t₄ of a two-segment curve", () => {
    const curve = new BSplineCurve(FIVE);
    const d = curve.joinDerivatives(1);
    expect(d.join).toBe(1);
    expect(d.left.segment).toBe(0);
    expect(d.right.segment).toBe(1);
    // Q = (P1 + 4P2 + P3)/6, Q′ = (P3 − P1)/2, Q″ = P1 − 2P2 + P3 on both sides.
    for (const side of [d.left, d.right]) {
      expectClose(side.point, [17 / 6, 10 / 6], 6, "Q");
      expectClose(side.d1, [1.5, -1], 6, "Q′");
      expectClose(side.d2, [-1, -2], 6, "Q″");
    }
    // Q‴ = −P_k + 3P_{k+1} − 3P_{k+2} + P_{k+3} of each segment.
    expectClose(d.left.d3, [-0 + 3 - 9 + 4, -0 + 6 - 6 + 0], 6, "Q‴ left");
    expectClose(d.right.d3, [-1 + 9 - 12 + 6, -2 + 6 - 0 + 1], 6, "Q‴ right");
    expectClose(d.thirdDerivativeJump, [4, 5], 6, "jump");
    // The right side is what derivativeAt reports at the knot.
    expect(d.right.d1).toEqual(curve.derivativeAt(1, 1));
    expect(d.right.d3).toEqual(curve.derivativeAt(1, 3));
    curve.free();
  });

  it("is C² at every join of random curves, open and closed, and Q‴ jumps by Δ⁴P", () => {
    const random = mulberry32(2026);
    for (let trial = 0; trial < 60; trial++) {
      const kind = (["plain", "huge", "tiny", "repeated"] as const)[trial % 4];
      const points = randomCurve(random, kind);
      const closed = trial % 3 === 0;
      const curve = new BSplineCurve(points, { closed });
      const n = points.length;
      const m = magnitude(points);
      const p = (i: number) => points[(((i % n) + n) % n) as number];
      for (let j = closed ? 0 : 1; j < curve.segmentCount; j++) {
        const d = curve.joinDerivatives(j);
        const what = `${kind} ${closed ? "closed" : "open"} n = ${n}, j = ${j}`;
        expect(d.left.segment).toBe((j + curve.segmentCount - 1) % curve.segmentCount);
        expectClose(d.left.point, d.right.point, 4 * m, `${what} C0`);
        expectClose(d.left.d1, d.right.d1, 4 * m, `${what} C1`);
        expectClose(d.left.d2, d.right.d2, 8 * m, `${what} C2`);
        const jump = [0, 1].map(
          (c) => p(j - 1)[c] - 4 * p(j)[c] + 6 * p(j + 1)[c] - 4 * p(j + 2)[c] + p(j + 3)[c],
        );
        expectClose(d.thirdDerivativeJump, jump, 32 * m, `${what} Q‴ jump`);
      }
      curve.free();
    }
  });

  it("wraps at join 0 of a closed curve", () => {
    const curve = new BSplineCurve(FIVE, { closed: true });
    const d = curve.joinDerivatives(0);
    expect([d.left.segment, d.right.segment]).toEqual([4, 0]);
    expectClose(d.left.d1, d.right.d1, 6, "Q′");
    expectClose(d.left.point, curve.pointAt(5), 6, "the end of the loop");
    curve.free();
  });

  it("rejects what is not a join with a RangeError naming j", () => {
    const open = new BSplineCurve(FIVE);
    expect(() => open.joinDerivatives(0)).toThrow(RangeError);
    expect(() => open.joinDerivatives(0)).toThrow(/join index j = 0 .*interior joins .*1…1/);
    expect(() => open.joinDerivatives(2)).toThrow(RangeError);
    expect(() => open.joinDerivatives(1.5)).toThrow(/j must be a non-negative integer, got 1.5/);
    expect(() => open.joinDerivatives(-1)).toThrow(RangeError);
    expect(() => open.joinDerivatives(Number.NaN)).toThrow(RangeError);
    expect(() => open.joinDerivatives("1" as unknown as number)).toThrow(TypeError);
    const single = new BSplineCurve(FIVE.slice(0, 8));
    expect(() => single.joinDerivatives(1)).toThrow(/no interior join/);
    // The curve stays usable after an error.
    expect(open.joinDerivatives(1).join).toBe(1);
    single.free();
    open.free();
  });
});
