// The figure with curves of any degree, knots and weights, and with interpolation (#9): the span
// geometry against the uniform cubic curve's own answers, every layer drawn without a throw,
// the settings in the document's history, knot insertion as one undo step.
import { afterEach, beforeAll, beforeEach, describe, expect, it, vi } from "vitest";
import { Figure } from "../../src/figure/figure.js";
import { segmentLabel } from "../../src/figure/labels.js";
import { RecordingContext } from "../../src/figure/recording-context.js";
import { type RenderState, renderFigure } from "../../src/figure/render.js";
import { knotGroupLabel, spanGeometry } from "../../src/figure/spans.js";
import {
  adaptSpline,
  freezeSpline,
  type SplineSettings,
  UNIFORM_CUBIC,
} from "../../src/figure/spline.js";
import { DARK_THEME, LIGHT_THEME } from "../../src/figure/theme.js";
import type { EditDetail } from "../../src/figure/types.js";
import { Viewport } from "../../src/figure/viewport.js";
import { LAYER_KEYS, type Layers, type WorldPoint } from "../../src/model/model.js";
import { BSplineCurve, clampedKnots, init } from "../../src/node.js";
import { fakeHost } from "./fake-dom.js";
import { SIX } from "./fixtures.js";

beforeAll(async () => {
  await init();
});

const eight: WorldPoint[] = [...SIX, { x: 620, y: 200 }, { x: 560, y: 330 }];
const ALL_LAYERS = Object.fromEntries(LAYER_KEYS.map((k) => [k, true])) as unknown as Layers;
const close = (a: readonly number[], b: readonly number[], tol = 1e-9) => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++)
    expect(Math.abs(a[i] - b[i]), `[${i}] ${a[i]} vs ${b[i]}`).toBeLessThan(tol);
};

describe("span geometry", () => {
  it("is the uniform cubic curve's own segments, points and parameter", () => {
    for (const closed of [false, true]) {
      const curve = new BSplineCurve(eight, { closed });
      const g = spanGeometry(curve);
      expect(g.general).toBe(false);
      expect(g.count).toBe(curve.segmentCount);
      for (let k = 0; k < g.count; k++) {
        expect(g.pointsOf(k)).toEqual(curve.segmentPointIndices(k));
        expect(g.label(k)).toBe(segmentLabel(k));
      }
      for (let i = 0; i < eight.length; i++)
        expect(g.affectedBy(i)).toEqual(curve.segmentsAffectedBy(i));
      for (const s of [0, 0.3, 1, 2.75, g.count]) expect(g.uAt(s)).toBeCloseTo(s, 12);
      curve.free();
    }
  });

  it("walks the non-empty spans of a general curve: names Q_i, points P_{i−p}…P_i, s ↔ u", () => {
    const knots = [0, 0, 0, 1, 1, 2.5, 4, 4, 5, 5, 5];
    const curve = new BSplineCurve(eight, { degree: 2, knots });
    const g = spanGeometry(curve);
    expect(g.general).toBe(true);
    expect(g.count).toBe(curve.segmentCount);
    expect(g.ends).toEqual([0, 1, 2.5, 4, 5]);
    expect(g.knotIndex).toEqual([2, 4, 5, 7]);
    expect(g.label(1)).toBe("Q₄");
    expect(g.pointsOf(1)).toEqual([2, 3, 4]);
    expect(g.affectedBy(3)).toEqual([1, 2]);
    expect(knotGroupLabel(g.knotsAt(1))).toBe("t₃ = t₄");
    expect(knotGroupLabel(g.knotsAt(0))).toBe("t₀ = … = t₂");
    for (const s of [0, 0.5, 1, 1.25, 3.9, 4]) expect(g.sAt(g.uAt(s))).toBeCloseTo(s, 12);
    expect(g.uAt(1.5)).toBeCloseTo(1.75, 12);
    // The samples of span k are those at u = ends[k] + j/per (ends[k+1] − ends[k]).
    const samples = curve.sample(4);
    close(Array.from(samples.subarray(2 * 6, 2 * 6 + 2)), curve.pointAt(g.uAt(1.5)));
  });
});

describe("drawing general curves", () => {
  const s = Math.SQRT1_2;
  const circle = {
    points: [
      [450, 180],
      [450, 50],
      [320, 50],
      [190, 50],
      [190, 180],
      [190, 310],
      [320, 310],
      [450, 310],
      [450, 180],
    ].map(([x, y]) => ({ x, y })),
    spline: freezeSpline({
      degree: 2,
      knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
      weights: [1, s, 1, s, 1, s, 1, s, 1],
      interpolate: false,
    }),
  };
  const cases: {
    name: string;
    points: WorldPoint[];
    closed: boolean;
    spline: SplineSettings | (() => SplineSettings);
  }[] = [
    { name: "the exact circle", ...circle, closed: false },
    {
      name: "interpolation",
      points: eight,
      closed: false,
      spline: { ...UNIFORM_CUBIC, interpolate: true },
    },
    {
      name: "closed interpolation",
      points: eight,
      closed: true,
      spline: { ...UNIFORM_CUBIC, interpolate: true },
    },
  ];
  for (let degree = 1; degree <= 7; degree++) {
    cases.push(
      {
        name: `degree ${degree}, uniform`,
        points: eight,
        closed: false,
        spline: { ...UNIFORM_CUBIC, degree },
      },
      {
        name: `degree ${degree}, clamped, weighted`,
        points: eight,
        closed: false,
        spline: () => ({
          degree,
          knots: Array.from(clampedKnots(8, degree)),
          weights: [1, 2, 0.5, 1, 3, 1, 1, 0.25],
          interpolate: false,
        }),
      },
      {
        name: `degree ${degree}, closed`,
        points: eight,
        closed: true,
        spline: { ...UNIFORM_CUBIC, degree },
      },
    );
  }

  for (const c of cases) {
    it(`${c.name}: every layer, every selection, every parameter, no throw`, async () => {
      const { buildCurve } = await import("../../src/figure/spline.js");
      const spline = typeof c.spline === "function" ? c.spline() : c.spline;
      const curve = buildCurve(c.points, c.closed, spline);
      const selections: RenderState["selection"][] = [
        null,
        { kind: "point", index: 3 },
        { kind: "segment", index: 1 },
      ];
      for (const selection of selections) {
        for (const parameter of [0, 0.5, curve.segmentCount / 2, curve.segmentCount]) {
          for (const [theme, deBoorLevels] of [
            [LIGHT_THEME, Number.POSITIVE_INFINITY],
            [DARK_THEME, 1],
          ] as const) {
            const ctx = new RecordingContext();
            renderFigure(
              ctx,
              {
                viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
                points: c.points,
                closed: c.closed,
                curve,
                spline,
                deBoorLevels,
                layers: ALL_LAYERS,
                selection,
                parameter,
                samplesPerSegment: 8,
                sampleMethod: "direct",
                hover: { kind: "segment", index: 0 },
              },
              theme,
            );
            expect(ctx.calls.some((call) => call.op === "lineTo")).toBe(true);
          }
        }
      }
      curve.free();
    });
  }
});

describe("general curves in the two passes of a big figure", () => {
  it("the static pass draws the curve, the dynamic pass the de Boor construction, never both", async () => {
    const { buildCurve } = await import("../../src/figure/spline.js");
    const spline = freezeSpline({
      degree: 2,
      knots: Array.from(clampedKnots(8, 2)),
      weights: null,
      interpolate: false,
    });
    const curve = buildCurve(eight, false, spline);
    const lines = (part: RenderState["part"], deBoor: boolean) => {
      const ctx = new RecordingContext();
      renderFigure(
        ctx,
        {
          viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
          points: eight,
          closed: false,
          curve,
          spline,
          layers: { ...ALL_LAYERS, labels: false, deBoor },
          selection: null,
          parameter: 2.5,
          samplesPerSegment: 8,
          sampleMethod: "direct",
          part,
        },
        LIGHT_THEME,
      );
      return ctx.calls.filter((c) => c.op === "lineTo").length;
    };
    const hot = { segments: new Set<number>() };
    const dynamicOff = lines({ kind: "dynamic", hot }, false);
    expect(lines({ kind: "static", hot }, true)).toBe(lines({ kind: "static", hot }, false));
    expect(lines({ kind: "dynamic", hot }, true)).toBeGreaterThan(dynamicOff);
    // Nothing of the curve is drawn again over the kept bitmap.
    expect(dynamicOff).toBeLessThan(lines(undefined, false) / 4);
    curve.free();
  });
});

describe("the settings in the figure", () => {
  let figures: Figure[] = [];
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    for (const f of figures) f.destroy();
    figures = [];
    vi.useRealTimers();
  });
  function figure(points: WorldPoint[] = eight) {
    const fig = new Figure(fakeHost(640), { points });
    figures.push(fig);
    const edits: EditDetail[] = [];
    fig.addEventListener("edit", (e) => edits.push((e as CustomEvent<EditDetail>).detail));
    return { fig, edits };
  }

  it("setSpline is one undo step with the settings in the edit event", () => {
    const { fig, edits } = figure();
    expect(fig.spline).toEqual({ degree: 3, knots: null, weights: null, interpolate: false });
    expect(fig.setSpline({ degree: 2 })).toBe(true);
    expect(fig.curve?.degree).toBe(2);
    expect(edits.at(-1)).toMatchObject({ kind: "spline", spline: { degree: 2 } });
    expect(fig.segmentCount).toBe(6);
    fig.undo();
    expect(fig.spline.degree).toBe(3);
    expect(fig.curve?.knots).toBeNull();
    fig.redo();
    expect(fig.spline.degree).toBe(2);
  });

  it("settings the core rejects change nothing and say why", () => {
    const { fig } = figure();
    expect(fig.setSpline({ degree: 2, knots: [0, 1, 2] })).toBe(false);
    expect(fig.spline.degree).toBe(3);
    expect(fig.message?.text).toMatch(/knots must have n \+ degree \+ 1 = 11/);
    expect(fig.canUndo).toBe(false);
    expect(() => fig.setSpline({ degree: "2" } as never)).toThrow(TypeError);
  });

  it("coalesced setSpline calls (a knot drag) are one undo step", () => {
    const { fig } = figure();
    const knots = Array.from(clampedKnots(8, 3));
    fig.setSpline({ knots });
    for (const v of [1.1, 1.3, 1.5]) {
      const k = [...knots];
      k[4] = v;
      fig.setSpline({ knots: k }, { coalesce: "knot:4" });
    }
    expect(fig.spline.knots?.[4]).toBe(1.5);
    fig.undo();
    expect(fig.spline.knots).toEqual(knots);
  });

  it("Insert knot: one more point, the same curve, one undo step, u at the same point", () => {
    const { fig, edits } = figure();
    fig.setSpline({
      degree: 3,
      knots: Array.from(clampedKnots(8, 3)),
      weights: [1, 2, 1, 1, 1, 3, 1, 1],
    });
    const before = fig.curve as BSplineCurve;
    const [a, b] = before.domain;
    const at = Array.from({ length: 21 }, (_, j) => a + (j / 20) * (b - a));
    const shape = at.map((t) => before.pointAt(t));
    fig.setParameter(2.5);
    const u = fig.curveParameter;
    const q = before.pointAt(u);
    expect(fig.insertKnot()).toBe(true);
    expect(edits.at(-1)?.kind).toBe("insert-knot");
    expect(fig.points).toHaveLength(9);
    const after = fig.curve as BSplineCurve;
    expect(after.knots).toHaveLength(13);
    expect(after.domain).toEqual([a, b]);
    close(after.pointAt(fig.curveParameter), q, 1e-9);
    for (const [j, t] of at.entries()) close(after.pointAt(t), shape[j], 1e-9);
    fig.undo();
    expect(fig.points).toHaveLength(8);
    expect(fig.spline.knots).toHaveLength(12);
  });

  it("a closed curve or an interpolation does not insert knots", () => {
    const { fig } = figure();
    fig.setClosed(true);
    expect(fig.insertKnot()).toBe(false);
    fig.setClosed(false);
    fig.setSpline({ interpolate: true });
    expect(fig.insertKnot()).toBe(false);
  });

  it("interpolation: the curve passes through the points; undo leaves it", () => {
    const { fig } = figure();
    fig.setSpline({ interpolate: true });
    const curve = fig.curve as BSplineCurve;
    expect(curve.pointCount).toBe(10);
    for (const [j, p] of eight.entries()) close(curve.pointAt(j), [p.x, p.y], 1e-9);
    fig.movePoint(2, { x: 250, y: 200 });
    close((fig.curve as BSplineCurve).pointAt(2), [250, 200], 1e-9);
    fig.undo();
    fig.undo();
    expect(fig.spline.interpolate).toBe(false);
  });

  it("edits that change the point count keep weights with their points and clamped knots clamped", () => {
    const { fig } = figure();
    fig.setSpline({
      degree: 2,
      knots: Array.from(clampedKnots(8, 2)),
      weights: [1, 1, 4, 1, 1, 1, 1, 1],
    });
    fig.insertPoint(1, { x: 80, y: 200 });
    expect(fig.spline.weights).toEqual([1, 1, 1, 4, 1, 1, 1, 1, 1]);
    expect(fig.spline.knots).toEqual(Array.from(clampedKnots(9, 2)));
    fig.triplicatePoint(3);
    expect(fig.spline.weights?.slice(3, 6)).toEqual([4, 4, 4]);
    fig.deletePoint(3);
    expect(fig.points).toHaveLength(10);
    fig.setClosed(true);
    expect(fig.spline.knots).toBeNull();
    expect(fig.curve?.closed).toBe(true);
  });

  it("adaptSpline resets a custom knot vector that no longer fits to the uniform one", () => {
    const custom = freezeSpline({
      degree: 2,
      knots: [0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11],
      weights: null,
      interpolate: false,
    });
    expect(adaptSpline(custom, 8, 9, false).knots).toBeNull();
    expect(adaptSpline(custom, 8, 8, false)).toBe(custom);
  });
});
