// The point-list edits of web/src/figure/edits.ts: pure functions, no DOM, no wasm.
import { describe, expect, it } from "vitest";
import {
  clampEnds,
  deletePoint,
  focusAfterDelete,
  insertPoint,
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
});
