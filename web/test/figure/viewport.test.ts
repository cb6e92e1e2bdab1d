import { describe, expect, it } from "vitest";
import {
  designWindow,
  fitWindow,
  MAX_BACKING_AREA,
  MAX_BACKING_SIDE,
  Viewport,
} from "../../src/figure/viewport.js";
import { screenPoint } from "../../src/model/model.js";

describe("Viewport", () => {
  it("defaults to scale 1 at the design size", () => {
    const vp = new Viewport({ worldWidth: 640, worldHeight: 360 });
    expect(vp.scale).toBe(1);
    expect(vp.cssWidth).toBe(640);
    expect(vp.cssHeight).toBe(360);
    expect(vp.toScreen({ x: 120, y: 45 })).toEqual({ x: 120, y: 45 });
  });

  it("fits the container width uniformly, keeping the aspect ratio", () => {
    const vp = Viewport.fit(640, 360, 320, 2);
    expect(vp.scale).toBe(0.5);
    expect(vp.cssHeight).toBe(180);
    expect(vp.backingWidth).toBe(640);
    expect(vp.backingHeight).toBe(360);
    expect(vp.backingTransform()).toEqual([2, 0, 0, 2, 0, 0]);
  });

  it("round-trips world → screen → world", () => {
    const vp = Viewport.fit(640, 360, 415.3, 1.5);
    const p = { x: 123.25, y: 301.5 };
    const back = vp.toWorld(vp.toScreen(p));
    expect(back.x).toBeCloseTo(p.x, 10);
    expect(back.y).toBeCloseTo(p.y, 10);
    expect(vp.toWorld(screenPoint(415.3, 0)).x).toBeCloseTo(640, 10);
  });

  it("converts lengths and clamps into the design area", () => {
    const vp = Viewport.fit(640, 360, 1280);
    expect(vp.lengthToWorld(22)).toBe(11);
    expect(vp.lengthToScreen(10)).toBe(20);
    expect(vp.clamp({ x: -5, y: 400 })).toEqual({ x: 0, y: 360 });
    expect(vp.contains({ x: 640, y: 0 })).toBe(true);
    expect(vp.contains({ x: 641, y: 0 })).toBe(false);
  });

  it("falls back to sane values for zero or non-finite sizes", () => {
    const vp = new Viewport({ worldWidth: 640, worldHeight: 360, cssWidth: 0, dpr: Number.NaN });
    expect(vp.scale).toBe(1);
    expect(vp.dpr).toBe(1);
    expect(vp.with({ cssWidth: 320 }).scale).toBe(0.5);
  });

  it("keeps world and screen points apart at the type level", () => {
    const vp = new Viewport({ worldWidth: 640, worldHeight: 360 });
    const s = vp.toScreen({ x: 1, y: 2 });
    // @ts-expect-error a ScreenPoint is not a WorldPoint
    vp.toScreen(s);
    // @ts-expect-error a plain object is not a ScreenPoint
    vp.toWorld({ x: 1, y: 2 });
    expect(s).toEqual({ x: 1, y: 2 });
  });

  it("shows a window of the world: origin, scale, clamp and contains follow it", () => {
    const vp = Viewport.fit(640, 360, 320, 1, { x: -640, y: -360, width: 1280 });
    expect(vp.scale).toBe(0.25);
    expect(vp.cssHeight).toBe(180);
    expect(vp.toScreen({ x: -640, y: -360 })).toEqual({ x: 0, y: 0 });
    expect(vp.toScreen({ x: 0, y: 0 })).toEqual({ x: 160, y: 90 });
    const back = vp.toWorld(screenPoint(160, 90));
    expect(back).toEqual({ x: 0, y: 0 });
    expect(vp.contains({ x: -600, y: 300 })).toBe(true);
    expect(vp.clamp({ x: 1000, y: -1000 })).toEqual({ x: 640, y: -360 });
    expect(vp.isDesignWindow).toBe(false);
    expect(Viewport.fit(640, 360, 320).isDesignWindow).toBe(true);
    expect(vp.with({ cssWidth: 640 }).window).toEqual(vp.window);
  });

  it("fitWindow: the design area while every point is in it, else all points with a margin", () => {
    expect(fitWindow([{ x: 10, y: 10 }], 640, 360)).toEqual(designWindow(640));
    expect(fitWindow([], 640, 360)).toEqual(designWindow(640));
    const far = [
      { x: 100, y: 100 },
      { x: 5000, y: -200 },
    ];
    const w = fitWindow(far, 640, 360);
    const vp = Viewport.fit(640, 360, 640, 1, w);
    for (const p of [...far, { x: 0, y: 0 }, { x: 640, y: 360 }]) expect(vp.contains(p)).toBe(true);
    // The aspect ratio stays the design's, and the margin keeps points off the edge.
    expect(w.width).toBeGreaterThan(5000);
    expect(vp.toScreen(far[1]).x).toBeLessThan(640 - 10);
  });
});

describe("the canvas backing store stays within what browsers draw (#20, item 8)", () => {
  it("a width=40 height=4000 figure in a 700 px column is reduced to fit, drawn at that scale", () => {
    const vp = Viewport.fit(40, 4000, 700, 2);
    expect(vp.cssHeight).toBe(70_000);
    expect(vp.backingReduction).toBeLessThan(1);
    expect(vp.backingHeight).toBeLessThanOrEqual(MAX_BACKING_SIDE);
    expect(vp.backingWidth * vp.backingHeight).toBeLessThanOrEqual(MAX_BACKING_AREA);
    // The transform maps the whole CSS box onto the reduced store.
    const [sx, , , sy] = vp.backingTransform();
    expect(sx * vp.cssWidth).toBeCloseTo(vp.backingWidth, 6);
    expect(sy * vp.cssHeight).toBeCloseTo(vp.backingHeight, 6);
  });

  it("an ordinary figure keeps its full resolution", () => {
    const vp = Viewport.fit(640, 360, 700, 2);
    expect(vp.backingReduction).toBe(1);
    expect([vp.backingWidth, vp.backingHeight]).toEqual([1400, Math.round((700 * 360 * 2) / 640)]);
  });

  it("a very wide figure is reduced by its side, not only its area", () => {
    const vp = Viewport.fit(4000, 10, 20_000, 1);
    expect(vp.backingWidth).toBeLessThanOrEqual(MAX_BACKING_SIDE);
  });
});
