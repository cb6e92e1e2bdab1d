/**
 * The curve, one cubic Bézier per segment (from `curve.toBezier()`): one path in one colour, or
 * one path per segment (segment colours, the selection's emphasis, the hovered segment); and the
 * knots, where the segments join.
 * @module
 */
import { type Frame, type Layer, segmentColor } from "./frame.js";
import { circle } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** Adds segment k of the Bézier form to the path (with its start point if `move`). */
function traceSegment(f: Frame, bezier: Float64Array, k: number, move: boolean): void {
  const [b0, b1, b2, b3] = [0, 1, 2, 3].map((j) => f.flatToScreen(bezier, 3 * k + j));
  if (move) f.ctx.moveTo(b0.x, b0.y);
  f.ctx.bezierCurveTo(b1.x, b1.y, b2.x, b2.y, b3.x, b3.y);
}

export const curveLayer: Layer = {
  name: "curve",
  draw(f) {
    const { bezier, ctx, theme, layers, emphasised } = f;
    if (!f.state.curve || !bezier || !layers.curve) return;
    const hovered = f.state.hover?.kind === "segment" ? f.state.hover.index : -1;
    if (!layers.segmentColors && !emphasised && hovered < 0) {
      ctx.beginPath();
      for (let k = 0; k < f.segmentCount; k++) traceSegment(f, bezier, k, k === 0);
      ctx.strokeStyle = theme.curve;
      ctx.lineWidth = RENDER_SIZES.curveWidth;
      ctx.stroke();
      return;
    }
    for (let k = 0; k < f.segmentCount; k++) {
      ctx.beginPath();
      traceSegment(f, bezier, k, true);
      const strong = emphasised?.has(k) || k === hovered;
      ctx.globalAlpha = emphasised && !emphasised.has(k) ? RENDER_SIZES.dimAlpha : 1;
      ctx.strokeStyle = segmentColor(theme, layers, k);
      ctx.lineWidth = strong ? RENDER_SIZES.highlightWidth : RENDER_SIZES.curveWidth;
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  },
};

export const knotsLayer: Layer = {
  name: "knots",
  draw(f) {
    const { bezier, ctx } = f;
    if (!bezier) return;
    for (let k = 0; k < f.knotCount; k++) {
      const p = f.flatToScreen(bezier, 3 * k);
      circle(ctx, p.x, p.y, RENDER_SIZES.knotRadius);
      ctx.fillStyle = f.theme.text;
      ctx.fill();
    }
  },
};
