/**
 * The renderer: draws the figure state onto a {@link DrawingContext} in screen (CSS px)
 * coordinates, as an ordered list of layers (one module each in `layers/`), bottom to top. All
 * curve maths comes from the library (`BSplineCurve`, `sampleBezierOfPolygon`); the layers only
 * map world → screen, stroke and place labels.
 * @module
 */
import type { DrawingContext } from "./context.js";
import { bezierCurveLayer, bezierPointsLayer } from "./layers/bezier.js";
import { combLayer } from "./layers/comb.js";
import { currentPointLayer } from "./layers/current-point.js";
import { curveLayer, knotsLayer } from "./layers/curve.js";
import { deBoorLayer } from "./layers/de-boor.js";
import { Frame, type Layer } from "./layers/frame.js";
import {
  generalBezierPointsLayer,
  generalCurveLayer,
  generalKnotsLayer,
} from "./layers/general-curve.js";
import { hullsLayer } from "./layers/hulls.js";
import { interpolationLayer } from "./layers/interpolation.js";
import { labelsLayer } from "./layers/labels.js";
import { notesLayer } from "./layers/notes.js";
import { overlayLayer } from "./layers/overlay.js";
import { insertGhostLayer, pointsLayer } from "./layers/points.js";
import { polygonLayer } from "./layers/polygon.js";
import { polylineLayer } from "./layers/polyline.js";
import { samplesLayer } from "./layers/samples.js";
import type { RenderState } from "./layers/types.js";
import type { Theme } from "./theme.js";

export type { Hot, Hover, RenderPart, RenderState } from "./layers/types.js";

/**
 * The layers, bottom to top. Labels come last: they are placed around everything drawn. Those
 * of general curves (#9) only where the build draws them: not in standalone.js (the condition
 * stays written out at each place, see build-flags.d.ts).
 */
export const RENDER_LAYERS: readonly Layer[] = Object.freeze([
  hullsLayer,
  bezierCurveLayer,
  polygonLayer,
  ...(typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__
    ? [interpolationLayer]
    : []),
  curveLayer,
  ...(typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__ ? [generalCurveLayer] : []),
  combLayer,
  polylineLayer,
  samplesLayer,
  overlayLayer,
  knotsLayer,
  ...(typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__ ? [generalKnotsLayer] : []),
  bezierPointsLayer,
  ...(typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__
    ? [generalBezierPointsLayer, deBoorLayer]
    : []),
  currentPointLayer,
  insertGhostLayer,
  pointsLayer,
  labelsLayer,
  notesLayer,
]);

/** Draws the whole figure. Does not touch the context's transform; callers set dpr scaling. */
export function renderFigure(ctx: DrawingContext, state: RenderState, theme: Theme): void {
  const frame = beginFigure(ctx, state, theme);
  for (const layer of RENDER_LAYERS) layer.draw(frame);
  ctx.restore();
}

/**
 * Starts a draw: saves the context, fills the background (static part) and sets the font; the
 * caller then draws `RENDER_LAYERS` in order with the returned frame (all at once, or a few per
 * slice of time: `view.ts` builds a big figure's static pass that way) and restores the context.
 */
export function beginFigure(ctx: DrawingContext, state: RenderState, theme: Theme): Frame {
  const frame = new Frame(ctx, state, theme);
  const vp = state.viewport;
  ctx.save();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  if (frame.drawsStatic && !state.transparent) {
    ctx.fillStyle = theme.background;
    ctx.fillRect(0, 0, vp.cssWidth, vp.cssHeight);
  }
  ctx.font = theme.font.replace(/(\d+(?:\.\d+)?)px/, `${frame.fontSize}px`);
  return frame;
}
