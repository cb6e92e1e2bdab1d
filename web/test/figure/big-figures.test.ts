// Big figures: the roving handle, the layer budgets and far coordinates (no DOM but the fake).
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { HANDLE_BUDGET, PointHandles } from "../../src/figure/handles.js";
import { RecordingContext } from "../../src/figure/recording-context.js";
import { renderFigure } from "../../src/figure/render.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { DEFAULT_LAYERS, type WorldPoint } from "../../src/model/model.js";
import { BSplineCurve, init } from "../../src/node.js";
import { fakeHost } from "./fake-dom.js";

beforeAll(async () => {
  await init();
});

const zigzag = (n: number, scale = 1): WorldPoint[] =>
  Array.from({ length: n }, (_, i) => ({
    x: (20 + (600 * i) / n) * scale,
    y: (180 + 150 * Math.sin(i * 0.7)) * scale,
  }));

const curves: BSplineCurve[] = [];
afterEach(() => {
  for (const c of curves.splice(0)) c.free();
});

function draw(points: WorldPoint[], layers: Partial<typeof DEFAULT_LAYERS> = {}) {
  const curve = new BSplineCurve(points);
  curves.push(curve);
  const ctx = new RecordingContext();
  renderFigure(
    ctx,
    {
      viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
      points,
      closed: false,
      curve,
      layers: { ...DEFAULT_LAYERS, ...layers },
      selection: null,
      parameter: 1,
      samplesPerSegment: 20,
      sampleMethod: "direct",
    },
    LIGHT_THEME,
  );
  return ctx;
}

describe("big figures", () => {
  it("label only the ends, skip the layers over budget, and say so", () => {
    const ctx = draw(zigzag(5000), { bezierCurve: true, samples: true, hulls: true });
    const texts = ctx.texts();
    expect(texts.filter((t) => /^P[₀-₉]/.test(t))).toEqual(["P₀", "P₄₉₉₉"]);
    expect(texts.some((t) => t.startsWith("Labels: only P₀ and the last point"))).toBe(true);
    expect(texts.some((t) => t.startsWith("Bézier curve of the polygon: not drawn"))).toBe(true);
    expect(texts.some((t) => t.startsWith("Convex hulls: not drawn"))).toBe(true);
    expect(texts.some((t) => t.startsWith("Samples: not drawn"))).toBe(true);
  });

  it("never hand the context a coordinate far off the canvas", () => {
    for (const points of [zigzag(50, 1e297), zigzag(8, -1e297)]) {
      const ctx = draw(points, { hulls: true, comb: true, bezierPoints: true, samples: true });
      for (const c of ctx.calls)
        for (const a of c.args)
          if (typeof a === "number") expect(Math.abs(a), c.op).toBeLessThan(1.1e6);
    }
  });

  it(`beyond ${HANDLE_BUDGET} points have one roving handle that Page Down moves on`, () => {
    const doc = (fakeHost(640) as unknown as { ownerDocument: Document }).ownerDocument;
    const layer = doc.createElement("div");
    const help = doc.createElement("span");
    help.id = "help";
    const handles = new PointHandles(layer, help);
    const vp = new Viewport({ worldWidth: 640, worldHeight: 360 });
    const points = zigzag(HANDLE_BUDGET + 1);
    handles.sync(points, null, vp, layer);
    expect((layer as unknown as { children: unknown[] }).children).toHaveLength(1);
    expect(handles.roving).toBe(true);
    expect(help.textContent).toMatch(/Page Down go to/);
    const button = handles.handleFor(0) as HTMLButtonElement;
    expect(button.getAttribute("aria-label")).toMatch(/^Control point P0 at/);
    handles.step(1, layer);
    handles.step(1, layer);
    expect(button.getAttribute("aria-label")).toMatch(/^Control point P2 at/);
    expect(handles.indexOf(button)).toBe(2);
    expect(handles.focusedIndex(layer)).toBe(2);
    handles.press({ kind: "point", index: 1500 });
    expect(button.getAttribute("aria-label")).toMatch(/^Control point P1500 at/);
    expect(button.getAttribute("aria-pressed")).toBe("true");
    handles.sync(points.slice(0, 10), null, vp, layer);
    expect(handles.roving).toBe(false);
    expect((layer as unknown as { children: unknown[] }).children).toHaveLength(10);
  });
});
