import { describe, expect, it } from "vitest";
import {
  boxAt,
  candidatesAround,
  fontSizeOf,
  LabelPlacer,
  overlapArea,
  textHeight,
  textWidth,
} from "../../src/figure/placement.js";

describe("label placement", () => {
  it("estimates text boxes from the font size", () => {
    expect(fontSizeOf("13px system-ui, sans-serif")).toBe(13);
    expect(fontSizeOf("600 11.5px Inter")).toBe(11.5);
    expect(fontSizeOf("bold serif")).toBe(13);
    expect(textWidth("P₁", 10)).toBeCloseTo(12);
    expect(textWidth("a b", 10)).toBeLessThan(textWidth("abc", 10));
    expect(textHeight(13)).toBe(16);
    const b = boxAt("P₁", 100, 50, 10);
    expect(b.x + b.w / 2).toBeCloseTo(100);
    expect(b.y + b.h / 2).toBeCloseTo(50);
  });

  it("overlapArea is the intersection area, 0 for touching or separate boxes", () => {
    expect(overlapArea({ x: 0, y: 0, w: 10, h: 10 }, { x: 5, y: 5, w: 10, h: 10 })).toBe(25);
    expect(overlapArea({ x: 0, y: 0, w: 10, h: 10 }, { x: 10, y: 0, w: 10, h: 10 })).toBe(0);
    expect(overlapArea({ x: 0, y: 0, w: 10, h: 10 }, { x: 30, y: 30, w: 1, h: 1 })).toBe(0);
  });

  it("candidatesAround starts in the given direction and never covers the anchor", () => {
    const c = candidatesAround({ x: 100, y: 100 }, 1, 0, 20, 10, 5);
    expect(c).toHaveLength(8);
    expect(c[0]).toEqual({ x: 100 + 5 + 10, y: 100 }); // right: gap + half width
    for (const p of c) {
      const box = { x: p.x - 10, y: p.y - 5, w: 20, h: 10 };
      expect(overlapArea(box, { x: 98, y: 98, w: 4, h: 4 })).toBe(0);
    }
    // The last candidate is the opposite direction.
    expect(c[7].x).toBeLessThan(100);
  });

  it("places at the first free candidate, skips when none is free, forces the least overlap", () => {
    const placer = new LabelPlacer(10, { x: 0, y: 0, w: 200, h: 100 });
    placer.block({ x: 40, y: 40, w: 20, h: 20 });
    const a = placer.place("AB", [
      { x: 50, y: 50 }, // on the block
      { x: 100, y: 50 },
    ]);
    expect(a).toMatchObject({ text: "AB", x: 100, y: 50 });
    // A placed label blocks later ones.
    expect(placer.place("CD", [{ x: 100, y: 50 }])).toBeUndefined();
    // Outside the bounds does not fit either.
    expect(placer.place("EF", [{ x: 199, y: 50 }])).toBeUndefined();
    // Forced: the candidate that overlaps least wins, and is reserved.
    const forced = placer.place(
      "GH",
      [
        { x: 100, y: 50 },
        { x: 52, y: 30 },
      ],
      true,
    );
    expect(forced).toMatchObject({ x: 52, y: 30 });
    expect(placer.fits(forced?.box ?? { x: 0, y: 0, w: 0, h: 0 })).toBe(false);
  });
});
