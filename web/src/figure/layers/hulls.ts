/**
 * Convex hulls, underneath everything: the selected segment's hull strongly; with the hulls layer
 * on, the hulls of the emphasised segments, or every segment's hull faintly.
 * @module
 */
import type { Frame, Layer } from "./frame.js";
import { strokePath, tracePolygon } from "./path.js";
import { count, RENDER_BUDGET } from "./sizes.js";

/** Which hulls to draw, and whether strongly. */
function hullsToDraw(f: Frame): { k: number; strong: boolean }[] {
  const { selection } = f.state;
  const { emphasised } = f;
  const all = (): { k: number; strong: boolean }[] => {
    if (selection?.kind === "segment" && emphasised) return [{ k: selection.index, strong: true }];
    if (!f.layers.hulls) return [];
    if (emphasised) return [...emphasised].map((k) => ({ k, strong: true }));
    return Array.from({ length: f.segmentCount }, (_, k) => ({ k, strong: false }));
  };
  return f.state.part ? all().filter(({ k }) => f.showsSegment(k)) : all();
}

export const hullsLayer: Layer = {
  name: "hulls",
  draw(f) {
    const { curve } = f.state;
    // segmentHull is the uniform cubic curve's (a general curve's span lies in the hull of its
    // p + 1 points too; the demo says that hulls are not drawn for it).
    if (!curve || f.general) return;
    const { ctx, theme } = f;
    const hulls = hullsToDraw(f);
    if (hulls.length > RENDER_BUDGET.hulls) {
      f.note(
        `Convex hulls: not drawn (${count(hulls.length)}; drawn up to ${count(RENDER_BUDGET.hulls)})`,
      );
      return;
    }
    for (const { k, strong } of hulls) {
      const hull = curve.segmentHull(k);
      if (hull.length === 0) continue;
      ctx.beginPath();
      tracePolygon(ctx, f.vp, hull);
      ctx.globalAlpha = strong ? 0.18 : 0.06;
      ctx.fillStyle = theme.hull;
      ctx.fill();
      strokePath(ctx, { color: theme.hull, width: 1, alpha: strong ? 0.8 : 0.25 });
    }
  },
};
