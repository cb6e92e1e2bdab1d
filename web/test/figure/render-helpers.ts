// Helpers shared by the render-*.test.ts files: a RenderState over a fresh curve (freed after each
// test by freeCurves), and drawing it into a RecordingContext in the light theme.
import { RecordingContext } from "../../src/figure/recording-context.js";
import { type RenderState, renderFigure } from "../../src/figure/render.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { DEFAULT_LAYERS, type Layers, type WorldPoint } from "../../src/model/model.js";
import { BSplineCurve } from "../../src/node.js";
import { SIX } from "./fixtures.js";

export const six: WorldPoint[] = [...SIX];

const curves: BSplineCurve[] = [];
/** Frees the curves `state` built (each part calls it after each test). */
export function freeCurves(): void {
  for (const c of curves.splice(0)) c.free();
}

export function state(
  points: WorldPoint[],
  extra: Omit<Partial<RenderState>, "layers"> & { layers?: Partial<Layers> } = {},
): RenderState {
  const closed = extra.closed ?? false;
  let curve: BSplineCurve | undefined;
  if (points.length >= (closed ? 3 : 4)) {
    curve = new BSplineCurve(points, { closed });
    curves.push(curve);
  }
  return {
    viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
    points,
    closed,
    curve,
    selection: null,
    parameter: 0,
    samplesPerSegment: 20,
    sampleMethod: "direct",
    ...extra,
    layers: { ...DEFAULT_LAYERS, ...extra.layers },
  };
}

export function curveOf(s: RenderState): BSplineCurve {
  if (!s.curve) throw new Error("no curve");
  return s.curve;
}

export function draw(s: RenderState): RecordingContext {
  const ctx = new RecordingContext();
  renderFigure(ctx, s, LIGHT_THEME);
  return ctx;
}
