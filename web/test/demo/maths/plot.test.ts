import { beforeAll, describe, expect, it } from "vitest";
import { blendingTable } from "../../../src/curve/blending-table.js";
import { drawPlot, PLOT_MARGIN, plotScales } from "../../../src/demo/maths/plot.js";
import { basisMatrixTimesSix, segmentEquations } from "../../../src/demo/panels/matrix-panel.js";
import { RecordingContext } from "../../../src/figure/recording-context.js";
import { init } from "../../../src/node.js";

beforeAll(() => init());

const theme = { background: "#fff", axis: "#333", grid: "#eee", text: "#111", cursor: "#000" };

describe("blending plot", () => {
  it("draws each series as one polyline through its values, plus a cursor with dots", () => {
    const ctx = new RecordingContext();
    const values = blendingTable(4);
    const opts = {
      width: 300,
      height: 150,
      xMin: 0,
      xMax: 1,
      yMax: 1,
      xTicks: [{ value: 0, label: "0" }],
      series: values.map((vals, r) => ({
        values: vals,
        x0: 0,
        x1: 1,
        color: `#00000${r}`,
        cursorValue: vals[2],
      })),
      cursor: 0.5,
      theme,
    };
    drawPlot(ctx, opts);
    const { x, y } = plotScales(opts);
    const strokes = ctx.calls.filter(
      (c) => c.op === "stroke" && c.style?.strokeStyle.startsWith("#00000"),
    );
    expect(strokes).toHaveLength(4);
    // Series 1 (B_{i−2}) starts at 4/6 and passes through the point at t = 0.5.
    const moves = ctx.calls.filter((c) => c.op === "moveTo");
    const start = moves.find(
      (c) =>
        Math.abs((c.args[0] as number) - x(0)) < 1e-9 &&
        Math.abs((c.args[1] as number) - y(4 / 6)) < 1e-9,
    );
    expect(start).toBeDefined();
    const dots = ctx.calls.filter((c) => c.op === "arc");
    expect(dots).toHaveLength(4);
    for (const d of dots) expect(d.args[0]).toBeCloseTo(x(0.5), 9);
    expect(x(0)).toBe(PLOT_MARGIN.left);
    expect(y(0)).toBe(150 - PLOT_MARGIN.bottom);
  });

  it("draws no cursor when there is none, and survives empty series", () => {
    const ctx = new RecordingContext();
    drawPlot(ctx, {
      width: 200,
      height: 100,
      xMin: 0,
      xMax: 0,
      yMax: 1,
      xTicks: [],
      series: [{ values: [], x0: 0, x1: 1, color: "red" }],
      theme,
    });
    expect(ctx.calls.some((c) => c.op === "arc")).toBe(false);
  });
});

describe("matrix equation data", () => {
  it("shows M_BS × 6 with the corrected last row", () => {
    expect(basisMatrixTimesSix()).toEqual([
      [-1, 3, -3, 1],
      [3, -6, 3, 0],
      [-3, 0, 3, 0],
      [1, 4, 1, 0],
    ]);
  });
  it("splits the coefficients into x and y and picks the segment's points", () => {
    const pts = [
      { x: 0, y: 10 },
      { x: 1, y: 11 },
      { x: 2, y: 12 },
      { x: 3, y: 13 },
    ];
    const [ex, ey] = segmentEquations([1, 2, 3, 4, 5, 6, 7, 8], pts, [0, 1, 2, 3]);
    expect(ex).toEqual({ axis: "x", coefficients: [1, 2, 3, 4], inputs: [0, 1, 2, 3] });
    expect(ey).toEqual({ axis: "y", coefficients: [5, 6, 7, 8], inputs: [10, 11, 12, 13] });
  });
});

describe("peak labels", () => {
  it("labels a series at its highest sample", () => {
    const ctx = new RecordingContext();
    const opts = {
      width: 200,
      height: 100,
      xMin: 0,
      xMax: 4,
      yMax: 1,
      xTicks: [],
      series: [
        { values: [0, 1 / 6, 2 / 3, 1 / 6, 0], x0: 0, x1: 4, color: "red", peakLabel: "P₂" },
      ],
      theme,
    };
    drawPlot(ctx, opts);
    const label = ctx.calls.find((c) => c.op === "fillText" && c.args[0] === "P₂");
    expect(label?.args[1]).toBeCloseTo(plotScales(opts).x(2), 9);
  });
});
