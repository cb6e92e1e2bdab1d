import { afterEach, beforeAll, beforeEach, describe, expect, it, vi } from "vitest";
import { Figure } from "../../src/figure/figure.js";
import type { EditDetail } from "../../src/figure/types.js";
import type { WorldPoint } from "../../src/model/model.js";
import { init } from "../../src/node.js";
import { type FakeCanvasContext, fakeHost } from "./fake-dom.js";

beforeAll(async () => {
  await init();
});

const five: WorldPoint[] = [
  { x: 40, y: 300 },
  { x: 120, y: 60 },
  { x: 240, y: 300 },
  { x: 360, y: 60 },
  { x: 480, y: 300 },
];
const six: WorldPoint[] = [...five, { x: 600, y: 60 }];

let figures: Figure[] = [];
function figure(options: ConstructorParameters<typeof Figure>[1] = {}) {
  const fig = new Figure(fakeHost(640), { points: five, ...options });
  figures.push(fig);
  const edits: EditDetail[] = [];
  fig.addEventListener("edit", (e) => edits.push((e as CustomEvent<EditDetail>).detail));
  let history = 0;
  fig.addEventListener("historychange", () => history++);
  return { fig, edits, historyChanges: () => history };
}

function messageElement(fig: Figure) {
  const el = (fig.root as unknown as { find(c: string): { textContent: string } | undefined }).find(
    "bspline-figure__message",
  );
  if (!el) throw new Error("no message element");
  return el;
}

function context(fig: Figure): FakeCanvasContext {
  return fig.canvas.getContext("2d") as unknown as FakeCanvasContext;
}

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  for (const f of figures) f.destroy();
  figures = [];
  vi.useRealTimers();
});

describe("Figure.batch", () => {
  it("setPoints + setClosed inside a batch make one undo step and one edit event", () => {
    const { fig, edits } = figure();
    fig.batch("lesson", () => {
      fig.setPoints(six);
      fig.setClosed(true);
    });
    expect(edits).toHaveLength(1);
    expect(edits[0]).toMatchObject({ kind: "lesson", closed: true });
    expect(edits[0].points).toHaveLength(6);
    expect(fig.canUndo).toBe(true);
    expect(fig.undo()).toBe(true);
    expect(fig.points).toEqual(five);
    expect(fig.closed).toBe(false);
    expect(fig.canUndo).toBe(false);
    expect(fig.redo()).toBe(true);
    expect(fig.points).toHaveLength(6);
    expect(fig.closed).toBe(true);
  });

  it("without a batch the same edits are two steps (what the demo did before)", () => {
    const { fig, edits } = figure();
    fig.setPoints(six);
    fig.setClosed(true);
    expect(edits.map((e) => e.kind)).toEqual(["set", "closed"]);
    fig.undo();
    expect(fig.canUndo).toBe(true);
  });

  it("movePoint, insertPoint, deletePoint… batch too; nested batches join the outer one", () => {
    const { fig, edits, historyChanges } = figure();
    const before = historyChanges();
    fig.batch("outer", () => {
      fig.movePoint(0, { x: 50, y: 310 });
      fig.batch("inner", () => {
        fig.insertPoint(1, { x: 80, y: 200 });
        fig.deletePoint(5);
      });
      expect(fig.inBatch).toBe(true);
    });
    expect(fig.inBatch).toBe(false);
    expect(edits.map((e) => e.kind)).toEqual(["outer"]);
    expect(historyChanges() - before).toBe(1);
    expect(fig.points).toHaveLength(5);
    fig.undo();
    expect(fig.points).toEqual(five);
  });

  it("a batch that changes nothing records nothing and fires no edit", () => {
    const { fig, edits } = figure();
    fig.batch("noop", () => {
      fig.movePoint(0, { x: 99, y: 99 });
      fig.movePoint(0, five[0]);
    });
    expect(edits).toHaveLength(0);
    expect(fig.canUndo).toBe(false);
  });

  it("undo inside a batch does nothing; a throwing batch rolls back and rethrows", () => {
    const { fig, edits } = figure();
    fig.appendPoint({ x: 600, y: 60 });
    edits.length = 0;
    fig.batch("b", () => {
      fig.movePoint(1, { x: 1, y: 1 });
      expect(fig.undo()).toBe(false);
    });
    expect(fig.points[1]).toEqual({ x: 1, y: 1 });
    expect(() =>
      fig.batch("bad", () => {
        fig.setClosed(true);
        fig.movePoint(99, { x: 0, y: 0 }); // RangeError
      }),
    ).toThrow(RangeError);
    expect(fig.closed).toBe(false);
    expect(fig.points[1]).toEqual({ x: 1, y: 1 });
    expect(edits.map((e) => e.kind)).toEqual(["b"]);
    fig.undo();
    expect(fig.points[1]).toEqual(five[1]);
  });

  it("a record: false load inside a batch starts the batch's step from the loaded state", () => {
    const { fig, edits } = figure();
    fig.appendPoint({ x: 600, y: 60 });
    fig.batch("load", () => {
      fig.setPoints(five, { record: false });
      fig.setClosed(true);
    });
    expect(edits.at(-1)?.kind).toBe("load");
    fig.undo();
    expect(fig.points).toEqual(five);
    expect(fig.closed).toBe(false);
    expect(fig.canUndo).toBe(false);
  });
});

describe("Figure.showMessage / clearMessage", () => {
  it("keeps the old signature: transient info fades after 5 s, errors after 10 s", () => {
    const { fig } = figure();
    fig.showMessage("hello");
    expect(messageElement(fig).textContent).toBe("hello");
    expect(fig.message).toEqual({ text: "hello", kind: "info", sticky: false });
    vi.advanceTimersByTime(5001);
    expect(messageElement(fig).textContent).toBe("");
    expect(fig.message).toBeNull();
    fig.showMessage("bad", "error");
    vi.advanceTimersByTime(9000);
    expect(fig.message?.kind).toBe("error");
    vi.advanceTimersByTime(1001);
    expect(fig.message).toBeNull();
  });

  it("a sticky message stays until cleared; transient ones show over it and give way to it", () => {
    const { fig } = figure();
    fig.showMessage("points: expected a JSON array", "error", { sticky: true });
    vi.advanceTimersByTime(60_000);
    expect(fig.message).toEqual({
      text: "points: expected a JSON array",
      kind: "error",
      sticky: true,
    });
    fig.showMessage("P₁ selected.");
    expect(fig.message).toMatchObject({ text: "P₁ selected.", sticky: false });
    vi.advanceTimersByTime(5001);
    expect(fig.message).toMatchObject({ text: "points: expected a JSON array", sticky: true });
    // An empty transient message (e.g. cancelling move mode) goes back to the sticky one.
    fig.showMessage("Click where P₀ should go.");
    fig.showMessage("");
    expect(fig.message?.text).toBe("points: expected a JSON array");
    fig.clearMessage();
    expect(fig.message).toBeNull();
    expect(messageElement(fig).textContent).toBe("");
    vi.advanceTimersByTime(10_000);
    expect(fig.message).toBeNull();
  });

  it("a new sticky message replaces the old one; an empty sticky text clears it", () => {
    const { fig } = figure();
    fig.showMessage("one", "info", { sticky: true });
    fig.showMessage("two", "error", { sticky: true });
    expect(fig.message).toEqual({ text: "two", kind: "error", sticky: true });
    fig.showMessage("", "info", { sticky: true });
    expect(fig.message).toBeNull();
  });

  it("removing the sticky message (empty sticky text) leaves a transient one showing", () => {
    const { fig } = figure();
    fig.showMessage("attribute error", "error", { sticky: true });
    fig.showMessage("P₂ selected.");
    fig.showMessage("", "error", { sticky: true });
    expect(fig.message).toMatchObject({ text: "P₂ selected.", sticky: false });
    vi.advanceTimersByTime(5001);
    expect(fig.message).toBeNull();
  });

  it("clearMessage also ends a transient message", () => {
    const { fig } = figure();
    fig.showMessage("soon gone");
    fig.clearMessage();
    expect(fig.message).toBeNull();
  });
});

describe("Figure.setOverlay", () => {
  const ghost = new Float64Array([100, 100, 200, 150, 300, 100]);

  it("draws the paths above the curve with their dash, colour and label, on canvas and in SVG", () => {
    const { fig } = figure();
    fig.setOverlay([{ points: ghost, dash: [5, 3], color: "#ff00ff", label: "ghost" }]);
    const ctx = context(fig);
    ctx.clear();
    vi.advanceTimersByTime(20); // the scheduled redraw
    const stroke = ctx.ops("stroke").find((c) => c.style.strokeStyle === "#ff00ff");
    expect(stroke?.style.dash).toEqual([5, 3]);
    const strokes = ctx.calls.filter((c) => c.op === "stroke");
    const curveStroke = ctx.calls.findIndex(
      (c, i) => c.op === "stroke" && ctx.calls[i - 1]?.op === "bezierCurveTo",
    );
    expect(ctx.calls.indexOf(stroke as (typeof strokes)[number])).toBeGreaterThan(curveStroke);
    expect(ctx.texts()).toContain("ghost");
    const svg = fig.toSVG();
    expect(svg).toContain('stroke="#ff00ff"');
    expect(svg).toContain('stroke-dasharray="5 3"');
    expect(svg).toContain(">ghost</text>");
    expect(svg).toMatch(/M100 100L200 150L300 100"/);
  });

  it("copies the points, resolves theme names, and null removes the overlay", () => {
    const { fig } = figure();
    const pts = Float64Array.from(ghost);
    fig.setOverlay([{ points: pts, closed: true, color: "--bspline-curve" }]);
    pts[0] = 999;
    expect(fig.overlay?.[0].points[0]).toBe(100);
    const svg = fig.toSVG();
    expect(svg).toMatch(/M100 100L200 150L300 100Z" fill="none" stroke="#0072B2"/);
    fig.setOverlay(null);
    expect(fig.overlay).toBeNull();
    expect(fig.toSVG()).not.toContain("M100 100L200 150");
  });

  it("rejects malformed paths with the index in the message", () => {
    const { fig } = figure();
    expect(() => fig.setOverlay([{ points: new Float64Array([1, 2, 3]) }])).toThrow(
      /overlay\[0\]\.points has an odd length/,
    );
    expect(() =>
      fig.setOverlay([{ points: ghost }, { points: new Float64Array([1, Number.NaN]) }]),
    ).toThrow(/overlay\[1\]\.points\[1\]/);
    expect(() => fig.setOverlay([{ points: ghost, dash: [-1] }])).toThrow(/dash/);
    expect(() => fig.setOverlay([{ points: ghost, width: 0 }])).toThrow(/overlay\[0\]\.width/);
    expect(() => fig.setOverlay([{ points: ghost, width: "3" as never }])).toThrow(/width/);
    expect(() => fig.setOverlay("x" as never)).toThrow(TypeError);
  });
});

describe("FigureOptions.limits", () => {
  it("refuses an edit that would pass the point limit, with a message; the figure is unchanged", () => {
    const { fig, edits } = figure({ points: six, limits: { points: 6 } });
    fig.appendPoint({ x: 10, y: 10 });
    fig.insertPoint(2, { x: 10, y: 10 });
    fig.triplicatePoint(1);
    expect(fig.points).toEqual(six);
    expect(edits).toHaveLength(0);
    expect(fig.canUndo).toBe(false);
    expect(fig.message).toMatchObject({ kind: "error" });
    expect(messageElement(fig).textContent).toBe(
      "A figure here holds at most 6 control points: nothing was added. Delete points first, or start a new figure.",
    );
    // Edits that do not add points still work, and shrinking works from past the limit.
    fig.movePoint(0, { x: 41, y: 301 });
    expect(edits.map((e) => e.kind)).toEqual(["move"]);
    fig.setPoints([...six, { x: 1, y: 1 }], { record: false }); // a load is not an edit
    expect(fig.points).toHaveLength(7);
    fig.deletePoint(6);
    expect(fig.points).toHaveLength(6);
  });

  it("refuses an edit that would take a point past the coordinate limit", () => {
    const { fig, edits } = figure({ limits: { coordinate: 1000 } });
    fig.transformPoints([10, 0, 0, 10, 0, 0]);
    fig.movePoint(2, { x: 1000.5, y: 0 });
    expect(fig.points).toEqual(five);
    expect(edits).toHaveLength(0);
    expect(messageElement(fig).textContent).toBe(
      "Points stay within ±1,000 here: that edit would take one beyond, so it was not made.",
    );
    fig.movePoint(2, { x: 1000, y: -1000 });
    expect(fig.points[2]).toEqual({ x: 1000, y: -1000 });
  });

  it("are checked: positive numbers, the point limit an integer", () => {
    for (const limits of [
      { points: 0 },
      { points: 2.5 },
      { coordinate: -1 },
      { coordinate: Number.NaN },
    ]) {
      expect(() => new Figure(fakeHost(640), { limits }), JSON.stringify(limits)).toThrow(
        RangeError,
      );
    }
    expect(() => new Figure(fakeHost(640), { limits: 5 as never })).toThrow(TypeError);
  });
});

describe("Figure.drawn", () => {
  it("resolves once the scheduled draw has run, and at once when nothing is pending", async () => {
    const { fig } = figure();
    vi.advanceTimersByTime(20); // whatever the construction scheduled
    await expect(fig.drawn()).resolves.toBeUndefined();
    fig.movePoint(0, { x: 50, y: 290 }); // schedules a draw
    let again = false;
    void fig.drawn().then(() => {
      again = true;
    });
    await Promise.resolve();
    expect(again).toBe(false);
    vi.advanceTimersByTime(20);
    await Promise.resolve();
    expect(again).toBe(true);
    await expect(fig.drawn()).resolves.toBeUndefined();
  });

  it("resolves for a destroyed figure (no one waits forever)", async () => {
    const fig = new Figure(fakeHost(640), { points: five });
    const waiting = fig.drawn();
    fig.destroy();
    await expect(waiting).resolves.toBeUndefined();
  });
});
