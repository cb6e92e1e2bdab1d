/**
 * The Bézier layers: the single Bézier curve of the whole control polygon (dashed, under the
 * B-spline), and each segment's own Bézier control points with their handle lines.
 * @module
 */

import { isReady } from "../../core/loader.js";
import { sampleBezierOfPolygon } from "../../curve/bspline-curve.js";
import type { WorldPoint } from "../../model/model.js";
import type { Layer } from "./frame.js";
import { Pen, strokePolyline } from "./path.js";
import { count, RENDER_BUDGET, RENDER_SIZES } from "./sizes.js";

export const bezierCurveLayer: Layer = {
  name: "bezier-curve",
  draw(f) {
    const { points } = f.state;
    // Needs the WebAssembly core, which a lazy figure may not have loaded yet.
    if (!f.layers.bezierCurve || points.length < 2 || !isReady() || !f.drawsStatic) return;
    if (points.length > RENDER_BUDGET.bezierPolygonPoints) {
      f.note(
        `Bézier curve of the polygon: not drawn (degree ${count(points.length - 1)}; drawn up to ${RENDER_BUDGET.bezierPolygonPoints} points)`,
      );
      return;
    }
    const samples = sampleBezierOfPolygon(points as WorldPoint[], RENDER_SIZES.bezierCurveSamples);
    strokePolyline(f.ctx, f.vp, samples, {
      color: f.theme.bezier,
      width: 2,
      dash: RENDER_SIZES.bezierDash,
    });
  },
};

export const bezierPointsLayer: Layer = {
  name: "bezier-points",
  draw(f) {
    const { bezier } = f;
    if (!f.state.curve || !bezier || !f.layers.bezierPoints) return;
    if (f.segmentCount > RENDER_BUDGET.bezierPointSegments) {
      f.note(
        `Bézier points: not drawn (${count(f.segmentCount)} segments; drawn up to ${count(RENDER_BUDGET.bezierPointSegments)})`,
      );
      return;
    }
    const { ctx, theme } = f;
    ctx.strokeStyle = theme.bezier;
    ctx.lineWidth = 1;
    const pen = new Pen(ctx, f.vp);
    for (let k = 0; k < f.segmentCount; k++) {
      if (!f.showsSegment(k)) continue;
      const [b0, b1, b2, b3] = [0, 1, 2, 3].map((j) => f.flatToScreen(bezier, 3 * k + j));
      ctx.beginPath();
      pen.down = false;
      pen.segment(b0.x, b0.y, b1.x, b1.y);
      pen.down = false;
      pen.segment(b2.x, b2.y, b3.x, b3.y);
      ctx.stroke();
    }
    const h = RENDER_SIZES.bezierPointSize / 2;
    for (let j = 0; j < bezier.length / 2; j++) {
      const p = f.flatToScreen(bezier, j);
      if (!f.vp.showsScreenPoint(p, h)) continue;
      if (!f.showsSegment(Math.min(Math.floor(j / 3), f.segmentCount - 1))) continue;
      ctx.beginPath();
      ctx.rect(p.x - h, p.y - h, 2 * h, 2 * h);
      ctx.fillStyle = j % 3 === 0 ? theme.bezier : theme.background;
      ctx.fill();
      ctx.stroke();
    }
  },
};
