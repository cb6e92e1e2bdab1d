// A big figure's static pass in slices: the same drawing as at once, the old bitmap meanwhile,
// at most a slice's worth of layers per frame, and drawn at once when the figure keeps changing.
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import { RENDER_LAYERS, type RenderState, renderFigure } from "../../src/figure/render.js";
import { SLICE_MS, StaticPass } from "../../src/figure/static-pass.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { DEFAULT_LAYERS } from "../../src/model/model.js";
import { BSplineCurve, init } from "../../src/node.js";
import { FakeCanvasContext, fakeHost } from "./fake-dom.js";

beforeAll(async () => {
  await init();
});
afterEach(() => {
  vi.restoreAllMocks();
});

/** Each layer seems to take `ms` (every clock reading advances the clock by half of it). */
function slowClock(ms: number): void {
  let t = 0;
  vi.spyOn(performance, "now").mockImplementation(() => {
    t += ms / 2;
    return t;
  });
}

function setUp() {
  const doc = (fakeHost(640) as unknown as { ownerDocument: Document }).ownerDocument;
  // The fake canvas records; flushing a slice draws it into a 1 × 1 canvas.
  (FakeCanvasContext.prototype as unknown as { drawImage(): void }).drawImage = () => {};
  const points = Array.from({ length: 1000 }, (_, i) => ({
    x: 20 + 0.6 * i,
    y: 180 + 150 * Math.sin(i * 0.7),
  }));
  const curve = new BSplineCurve(points);
  const vp = new Viewport({ worldWidth: 640, worldHeight: 360 });
  const state: RenderState = {
    viewport: vp,
    points,
    closed: false,
    curve,
    layers: { ...DEFAULT_LAYERS, hulls: true, comb: true },
    selection: { kind: "point", index: 500 },
    parameter: 1,
    samplesPerSegment: 20,
    sampleMethod: "direct",
  };
  return { pass: new StaticPass(doc), vp, state, curve };
}

const hot = { segments: new Set<number>() };
const recorded = (canvas: HTMLCanvasElement) =>
  (canvas.getContext("2d") as unknown as FakeCanvasContext).calls.map((c) => c.op);

describe("StaticPass", () => {
  it("draws a change in slices, the old bitmap meanwhile, and ends with what one draw gives", () => {
    const { pass, vp, state, curve } = setUp();
    const first = pass.bitmap(vp, 1, hot, () => state, LIGHT_THEME, false);
    expect(first?.version).toBe(1); // asked at once (the first picture's slices: next test)
    slowClock(10);
    const shown: number[] = [];
    for (let frame = 0; frame < 50 && shown.at(-1) !== 2; frame++) {
      const bitmap = pass.bitmap(vp, 2, hot, () => state, LIGHT_THEME, true);
      shown.push(bitmap?.version ?? -1);
    }
    // At 10 ms a layer, a 24 ms slice holds 2–3 layers: several frames, the old bitmap first.
    const frames = shown.length;
    expect(frames).toBeGreaterThanOrEqual(Math.ceil(RENDER_LAYERS.length / (SLICE_MS / 10 + 1)));
    expect(shown.slice(0, -1).every((v) => v === 1)).toBe(true);
    expect(shown.at(-1)).toBe(2);
    expect(pass.pending).toBe(false);
    // The same calls as the static pass drawn in one go.
    const reference = new FakeCanvasContext();
    renderFigure(reference, { ...state, hover: null, part: { kind: "static", hot } }, LIGHT_THEME);
    const built = pass.bitmap(vp, 2, hot, () => state, LIGHT_THEME, true);
    const ops = recorded(built?.canvas as HTMLCanvasElement);
    expect(ops.slice(-reference.calls.length)).toEqual(reference.calls.map((c) => c.op));
    curve.free();
  });

  it("builds the first picture in slices too, showing nothing meanwhile, unless asked at once", () => {
    const { pass, vp, state, curve } = setUp();
    slowClock(10);
    const shown: (number | undefined)[] = [];
    for (let frame = 0; frame < 50 && shown.at(-1) !== 1; frame++) {
      shown.push(pass.bitmap(vp, 1, hot, () => state, LIGHT_THEME, true)?.version);
    }
    expect(shown.length).toBeGreaterThan(1);
    expect(shown.slice(0, -1).every((v) => v === undefined)).toBe(true);
    expect(shown.at(-1)).toBe(1);
    const other = setUp();
    expect(
      other.pass.bitmap(other.vp, 1, hot, () => other.state, LIGHT_THEME, false)?.version,
    ).toBe(1);
    curve.free();
    other.curve.free();
  });

  it("draws at once when asked (drawNow, print) and after three builds given up in a row", () => {
    const { pass, vp, state, curve } = setUp();
    pass.bitmap(vp, 1, hot, () => state, LIGHT_THEME, false);
    slowClock(10);
    expect(pass.bitmap(vp, 2, hot, () => state, LIGHT_THEME, false)?.version).toBe(2);
    // The figure changes at every frame: three builds start and are given up, the fourth is whole.
    const versions = [3, 4, 5, 6].map(
      (v) => pass.bitmap(vp, v, hot, () => state, LIGHT_THEME, true)?.version,
    );
    expect(versions).toEqual([2, 2, 2, 6]);
    curve.free();
  });
});
