/** The control polygon P₀P₁…P_m, dashed. @module */
import type { Layer } from "./frame.js";
import { strokePath, strokeThin, tracePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

export const polygonLayer: Layer = {
  name: "polygon",
  draw(f) {
    const { points, closed } = f.state;
    // An interpolation's data points have no polygon (the interpolation layer draws the curve's).
    if (!f.layers.polygon || points.length < 2 || f.interpolate) return;
    const skip = f.state.part ? (j: number) => !f.showsEdge(j) : undefined;
    f.ctx.beginPath();
    tracePolyline(f.ctx, f.vp, f.flatPoints, closed && points.length >= 3, skip);
    if (f.thin) strokeThin(f.ctx, { color: f.theme.polygon, width: 1, alpha: 0.6 });
    else strokePath(f.ctx, { color: f.theme.polygon, width: 1.25, dash: RENDER_SIZES.polygonDash });
  },
};
