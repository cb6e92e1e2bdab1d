/**
 * Interpolation (#9): the figure's points are data D₀ … that the curve passes through, and the
 * curve (`BSplineCurve.interpolate`) has control points of its own. Drawn under the curve: their
 * control polygon (dashed) and points (hollow squares), a thin line from each data point D_j to
 * the control point P_{j+1} that sits behind it (how far the control points are from the data),
 * and, for comparison, the notes' trick: the curve of every data point triplicated, which also
 * passes through the data but is straight between them (dash-dotted).
 * @module
 */
import { BSplineCurve } from "../../curve/bspline-curve.js";
import type { Layer } from "./frame.js";
import { strokePath, tracePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** The notes' trick: each data point three times (interleaved world coordinates). */
export function triplicated(points: readonly { x: number; y: number }[]): number[] {
  return points.flatMap((p) => [p.x, p.y, p.x, p.y, p.x, p.y]);
}

export const interpolationLayer: Layer = {
  name: "interpolation",
  draw(f) {
    const { curve, points, closed } = f.state;
    // Every control point moves with any data point: drawn whole, in the static pass of a big
    // figure (which is drawn again after each edit).
    if (!curve || !f.interpolate || !f.drawsStatic) return;
    const { ctx, theme, vp } = f;
    const own = curve.getPoints();
    const n = own.length / 2;
    const trick = new BSplineCurve(triplicated(points), { closed });
    ctx.beginPath();
    tracePolyline(ctx, vp, trick.sample(2));
    strokePath(ctx, { color: theme.bezier, width: 1.5, dash: [10, 4, 2, 4] });
    trick.free();
    if (f.layers.polygon) {
      ctx.beginPath();
      tracePolyline(ctx, vp, own, closed);
      strokePath(ctx, { color: theme.polygon, width: 1.25, dash: RENDER_SIZES.polygonDash });
    }
    // D_j sits in front of P_{j+1}: Q(j) = (P_j + 4 P_{j+1} + P_{j+2}) / 6 = D_j.
    ctx.beginPath();
    points.forEach((d, j) => {
      const a = f.toScreen(d);
      const b = f.flatToScreen(own, (j + 1) % n);
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
    });
    strokePath(ctx, { color: theme.accent, width: 1, dash: [2, 3], alpha: 0.8 });
    const h = RENDER_SIZES.bezierPointSize / 2 + 1;
    for (let j = 0; j < n; j++) {
      const p = f.flatToScreen(own, j);
      ctx.beginPath();
      ctx.rect(p.x - h, p.y - h, 2 * h, 2 * h);
      ctx.fillStyle = theme.background;
      ctx.fill();
      strokePath(ctx, { color: theme.point, width: 1.5 });
    }
  },
};
