// The join readout of the selection panel (web/src/demo/join-panel.ts): which knot, and its text.
import { beforeAll, describe, expect, it } from "vitest";
import { describeJoin, joinToShow } from "../../../src/demo/panels/join-panel.js";
import { BSplineCurve, init } from "../../../src/node.js";

beforeAll(() => init());

describe("joinToShow", () => {
  it("prefers the knot under the cursor, else the selected segment's start", () => {
    const seg = (index: number) => ({ kind: "segment" as const, index });
    expect(joinToShow(4, false, 2, null)).toBe(2);
    expect(joinToShow(4, false, 2 + 1e-12, seg(1))).toBe(2);
    expect(joinToShow(4, false, 2.5, seg(1))).toBe(1);
    expect(joinToShow(4, false, 2.5, null)).toBeUndefined();
    expect(joinToShow(4, false, 2.5, { kind: "point", index: 2 })).toBeUndefined();
  });

  it("knows that an open curve's ends are not joins, and a closed curve wraps", () => {
    const seg = (index: number) => ({ kind: "segment" as const, index });
    expect(joinToShow(4, false, 0, null)).toBeUndefined();
    expect(joinToShow(4, false, 4, null)).toBeUndefined();
    expect(joinToShow(4, false, 0, seg(0))).toBeUndefined();
    expect(joinToShow(4, false, 0, seg(3))).toBe(3);
    expect(joinToShow(4, true, 0, null)).toBe(0);
    expect(joinToShow(4, true, 4, null)).toBe(0);
    expect(joinToShow(4, true, 0.5, seg(0))).toBe(0);
    expect(joinToShow(0, false, 0, null)).toBeUndefined();
  });
});

describe("describeJoin", () => {
  it("names the knot t_{j+3} between Q_{j+2} and Q_{j+3}, with the numbers", () => {
    const curve = new BSplineCurve([0, 0, 1, 2, 3, 2, 4, 0, 6, 1]); // P0…P4, interleaved
    const { summary, detail } = describeJoin(curve.joinDerivatives(1), 5, false);
    expect(summary).toBe(
      "At knot t₄ (u = 1, where Q₃ meets Q₄): Q′ left = (1.50, −1.00), right = (1.50, −1.00); " +
        "Q″ left = (−1.00, −2.00), right = (−1.00, −2.00); " +
        "Q‴ jumps by (4.00, 5.00) (left (−2.00, 0.00), right (2.00, 5.00)).",
    );
    expect(detail).toContain("Q = (2.8, 1.7) on both sides");
    expect(detail).toContain("C² continuity");
    expect(detail).toContain("The jump of Q‴ is P₀ − 4P₁ + 6P₂ − 4P₃ + P₄.");
    curve.free();
  });

  it("wraps the indices of a closed curve's join 0", () => {
    const curve = new BSplineCurve([0, 0, 4, 0, 4, 4, 0, 4], { closed: true });
    const { summary, detail } = describeJoin(curve.joinDerivatives(0), 4, true);
    expect(summary).toMatch(/^At knot t₃ \(u = 0, where Q₆ meets Q₃\)/);
    expect(detail).toContain("P₃ − 4P₀ + 6P₁ − 4P₂ + P₃ (indices mod n)");
    curve.free();
  });
});
