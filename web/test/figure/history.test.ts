import { describe, expect, it } from "vitest";
import { History, type Snapshot } from "../../src/figure/history.js";

const snap = (...xs: number[]): Snapshot => ({
  points: xs.map((x) => ({ x, y: 0 })),
  closed: false,
});

describe("History", () => {
  it("undoes and redoes commits in order", () => {
    const h = new History(snap(1));
    expect(h.canUndo).toBe(false);
    h.commit(snap(1, 2));
    h.commit(snap(1, 2, 3));
    expect(h.undoDepth).toBe(2);
    expect(h.undo()).toEqual(snap(1, 2));
    expect(h.undo()).toEqual(snap(1));
    expect(h.undo()).toBeUndefined();
    expect(h.redo()).toEqual(snap(1, 2));
    expect(h.canRedo).toBe(true);
    expect(h.redo()).toEqual(snap(1, 2, 3));
    expect(h.redo()).toBeUndefined();
  });

  it("a new commit after undo drops the redo branch", () => {
    const h = new History(snap(1));
    h.commit(snap(2));
    h.undo();
    h.commit(snap(3));
    expect(h.canRedo).toBe(false);
    expect(h.undo()).toEqual(snap(1));
  });

  it("ignores a commit equal to the present", () => {
    const h = new History(snap(1));
    expect(h.commit(snap(1))).toBe(false);
    expect(h.canUndo).toBe(false);
    expect(h.commit({ points: snap(1).points, closed: true })).toBe(true);
  });

  it("coalesces consecutive commits with the same key (keyboard moves of one point)", () => {
    const h = new History(snap(0));
    h.commit(snap(1), "key-move:0");
    h.commit(snap(2), "key-move:0");
    h.commit(snap(3), "key-move:0");
    expect(h.undoDepth).toBe(1);
    h.commit(snap(4), "key-move:1");
    expect(h.undoDepth).toBe(2);
    h.breakCoalescing();
    h.commit(snap(5), "key-move:1");
    expect(h.undoDepth).toBe(3);
    expect(h.undo()).toEqual(snap(4));
    expect(h.undo()).toEqual(snap(3));
    expect(h.undo()).toEqual(snap(0));
  });

  it("does not coalesce into the state before an undo", () => {
    const h = new History(snap(0));
    h.commit(snap(1), "k");
    h.undo();
    h.commit(snap(2), "k");
    expect(h.undo()).toEqual(snap(0));
  });

  it("stores copies, so later mutation of the caller's arrays changes nothing", () => {
    const s = snap(1, 2);
    const h = new History(snap(0));
    h.commit(s);
    (s.points[0] as { x: number }).x = 99;
    h.commit(snap(7));
    expect(h.undo()?.points[0].x).toBe(1);
  });

  it("keeps at most `limit` undo steps", () => {
    const h = new History(snap(0), 3);
    for (let i = 1; i <= 10; i++) h.commit(snap(i));
    expect(h.undoDepth).toBe(3);
    h.undo();
    h.undo();
    expect(h.undo()).toEqual(snap(7));
    expect(h.undo()).toBeUndefined();
  });

  it("reset forgets everything", () => {
    const h = new History(snap(0));
    h.commit(snap(1));
    h.reset(snap(5));
    expect(h.canUndo || h.canRedo).toBe(false);
    expect(h.present).toEqual(snap(5));
  });
});
