/**
 * A general curve (any degree, knots, weights: #9), drawn from its samples span by span: the
 * curve in one colour or one colour per non-empty knot span (with the selection's emphasis and
 * the hovered span), the knots at the span ends (a ring where an inner knot is repeated), and
 * the Bézier control points of each span (`toBezierSegments`). The notes' uniform cubic curve is
 * drawn by `curve.ts` and `bezier.ts`; each of these layers draws only the other kind.
 * @module
 */
import type { Frame, GeneralSamples, Layer } from "./frame.js";
import { segmentColor } from "./frame.js";
import { circle, strokePath, tracePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** Adds span k's polyline to the path. */
function traceSpan(f: Frame, g: GeneralSamples, k: number): void {
  const from = 2 * k * g.perSpan;
  tracePolyline(f.ctx, f.vp, g.samples.subarray(from, from + 2 * (g.perSpan + 1)));
}

export const generalCurveLayer: Layer = {
  name: "general-curve",
  draw(f) {
    const g = f.generalSamples;
    const { ctx, theme, layers, emphasised } = f;
    if (!g || !layers.curve) return;
    const hovered = f.state.hover?.kind === "segment" ? f.state.hover.index : -1;
    // One path when nothing differs between spans (and the whole figure is drawn in one pass).
    if (!layers.segmentColors && !emphasised && hovered < 0 && !f.state.part) {
      ctx.beginPath();
      tracePolyline(ctx, f.vp, g.samples);
      strokePath(ctx, { color: theme.curve, width: RENDER_SIZES.curveWidth });
      return;
    }
    for (let k = 0; k < g.spans.count; k++) {
      if (!f.showsSegment(k)) continue; // the other pass of a big figure draws it
      ctx.beginPath();
      traceSpan(f, g, k);
      const strong = emphasised?.has(k) || k === hovered;
      strokePath(ctx, {
        color: segmentColor(theme, layers, k),
        width: strong ? RENDER_SIZES.highlightWidth : RENDER_SIZES.curveWidth,
        alpha: emphasised && !emphasised.has(k) ? RENDER_SIZES.dimAlpha : 1,
      });
    }
  },
};

/** The span ends drawn as knots: count + 1 open, count closed (the last is the first). */
export function generalKnotEnds(f: Frame): number {
  const g = f.generalSamples;
  if (!g || !f.layers.knots) return 0;
  return f.state.closed ? g.spans.count : g.spans.count + 1;
}

export const generalKnotsLayer: Layer = {
  name: "general-knots",
  draw(f) {
    const g = f.generalSamples;
    if (!g) return;
    const { ctx, theme } = f;
    const ends = generalKnotEnds(f);
    for (let e = 0; e < ends; e++) {
      if (!f.showsKnot(e)) continue;
      const p = f.flatToScreen(g.samples, e * g.perSpan);
      circle(ctx, p.x, p.y, RENDER_SIZES.knotRadius);
      ctx.fillStyle = theme.text;
      ctx.fill();
      // A repeated inner knot lowers the continuity there: ring it.
      const inner = f.state.closed || (e > 0 && e < g.spans.count);
      if (inner && g.spans.knotsAt(e).length > 1) {
        circle(ctx, p.x, p.y, RENDER_SIZES.knotRadius + 3);
        strokePath(ctx, { color: theme.text, width: 1.5 });
      }
    }
  },
};

export const generalBezierPointsLayer: Layer = {
  name: "general-bezier-points",
  draw(f) {
    const { curve } = f.state;
    if (!curve || !f.general || !f.layers.bezierPoints || f.segmentCount === 0) return;
    const { degree, count, points } = curve.toBezierSegments();
    const { ctx, theme } = f;
    const per = degree + 1;
    for (let s = 0; s < count; s++) {
      if (!f.showsSegment(s)) continue;
      ctx.beginPath();
      tracePolyline(ctx, f.vp, points.subarray(2 * s * per, 2 * (s + 1) * per));
      strokePath(ctx, { color: theme.bezier, width: 1 });
    }
    const h = RENDER_SIZES.bezierPointSize / 2;
    ctx.strokeStyle = theme.bezier;
    ctx.lineWidth = 1;
    for (let j = 0; j < count * per; j++) {
      if (!f.showsSegment(Math.floor(j / per))) continue;
      const p = f.flatToScreen(points, j);
      ctx.beginPath();
      ctx.rect(p.x - h, p.y - h, 2 * h, 2 * h);
      const end = j % per === 0 || j % per === degree;
      ctx.fillStyle = end ? theme.bezier : theme.background;
      ctx.fill();
      ctx.stroke();
    }
  },
};
