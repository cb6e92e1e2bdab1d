/**
 * Convex hulls, underneath everything: the selected segment's hull strongly; with the hulls layer
 * on, the hulls of the emphasised segments, or every segment's hull faintly.
 * @module
 */
import type { Frame, Layer } from "./frame.js";
import { strokePath, tracePolyline } from "./path.js";

/** Which hulls to draw, and whether strongly. */
function hullsToDraw(f: Frame): { k: number; strong: boolean }[] {
  const { selection } = f.state;
  const { emphasised } = f;
  if (selection?.kind === "segment" && emphasised) return [{ k: selection.index, strong: true }];
  if (!f.layers.hulls) return [];
  if (emphasised) return [...emphasised].map((k) => ({ k, strong: true }));
  return Array.from({ length: f.segmentCount }, (_, k) => ({ k, strong: false }));
}

export const hullsLayer: Layer = {
  name: "hulls",
  draw(f) {
    const { curve } = f.state;
    // segmentHull is the uniform cubic curve's (a general curve's span lies in the hull of its
    // p + 1 points too; the demo says that hulls are not drawn for it).
    if (!curve || f.general) return;
    const { ctx, theme } = f;
    for (const { k, strong } of hullsToDraw(f)) {
      const hull = curve.segmentHull(k);
      if (hull.length === 0) continue;
      ctx.beginPath();
      tracePolyline(ctx, f.vp, hull, true);
      ctx.globalAlpha = strong ? 0.18 : 0.06;
      ctx.fillStyle = theme.hull;
      ctx.fill();
      strokePath(ctx, { color: theme.hull, width: 1, alpha: strong ? 0.8 : 0.25 });
    }
  },
};
