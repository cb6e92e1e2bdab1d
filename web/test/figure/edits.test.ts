// The point-list edits of web/src/figure/edits.ts: pure functions, no DOM, no wasm.
import { describe, expect, it } from "vitest";
import {
  clampEnds,
  deletePoint,
  focusAfterDelete,
  insertPoint,
  newPointIndex,
  triplicatePoint,
} from "../../src/figure/edits.js";

const p = (x: number) => ({ x, y: 0 });
const four = [p(0), p(1), p(2), p(3)];

describe("edits", () => {
  it("insert, delete and triplicate say how indices move", () => {
    const ins = insertPoint(four, 1, p(9));
    expect(ins.next.map((q) => q.x)).toEqual([0, 9, 1, 2, 3]);
    expect([0, 1, 3].map((i) => ins.remap?.(i))).toEqual([0, 2, 4]);
    const del = deletePoint(four, 1);
    expect(del.next.map((q) => q.x)).toEqual([0, 2, 3]);
    expect([0, 1, 2].map((i) => del.remap?.(i))).toEqual([0, undefined, 1]);
    const tri = triplicatePoint(four, 1);
    expect(tri.next.map((q) => q.x)).toEqual([0, 1, 1, 1, 2, 3]);
    expect(tri.remap?.(2)).toBe(4);
  });

  it("clamping counts copies already there and explains a no-op", () => {
    const once = clampEnds(four, false);
    if (typeof once === "string") throw new Error(once);
    expect(once.next.map((q) => q.x)).toEqual([0, 0, 0, 1, 2, 3, 3, 3]);
    expect(once.remap?.(0)).toBe(2);
    expect(clampEnds(once.next, false)).toBe("figure.clamp.done");
    expect(clampEnds(four, true)).toBe("figure.clamp.closed");
    expect(clampEnds([p(0)], false)).toBe("figure.clamp.few");
  });

  it("moves the focus to the handle that takes the deleted one's place", () => {
    expect(focusAfterDelete(3, 1, 4)).toBe(2);
    expect(focusAfterDelete(1, 1, 4)).toBe(1);
    expect(focusAfterDelete(4, 4, 4)).toBe(3);
    expect(focusAfterDelete(0, 1, 4)).toBe(0);
  });

  it("a new point goes to the nearer end of an open curve, or into the nearest edge of a closed one", () => {
    const open = [
      { x: 100, y: 300 },
      { x: 200, y: 100 },
      { x: 400, y: 100 },
      { x: 500, y: 300 },
    ];
    // Near the start: prepended (no edge from P₃ across the figure); near the end: appended.
    expect(newPointIndex(open, false, { x: 60, y: 330 })).toBe(0);
    expect(newPointIndex(open, false, { x: 560, y: 330 })).toBe(4);
    expect(newPointIndex(open.slice(0, 1), false, { x: 0, y: 0 })).toBe(1);
    expect(newPointIndex([], false, { x: 0, y: 0 })).toBe(0);
    // Closed: into the edge it detours least from (P₃P₀ is the closing edge: an append).
    expect(newPointIndex(open, true, { x: 300, y: 60 })).toBe(2);
    expect(newPointIndex(open, true, { x: 300, y: 330 })).toBe(4);
    expect(newPointIndex(open, true, { x: 120, y: 180 })).toBe(1);
  });
});
