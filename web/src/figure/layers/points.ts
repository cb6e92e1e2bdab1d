/**
 * The control points (the selected one in the accent colour), rings around the selected,
 * hovered and selected segment's points, and the "+" ghost where a click would insert a point.
 * @module
 */
import type { Layer } from "./frame.js";
import { circle, fillDots, outlinedDisc } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

export const insertGhostLayer: Layer = {
  name: "insert-ghost",
  draw(f) {
    const { hover } = f.state;
    if (hover?.kind !== "insert" || !f.drawsDynamic) return;
    const { ctx, theme } = f;
    const p = f.toScreen(hover.at);
    if (!f.vp.showsScreenPoint(p, 8)) return;
    outlinedDisc(ctx, p.x, p.y, 7, { fill: theme.background, stroke: theme.accent, width: 1.5 });
    ctx.beginPath();
    ctx.moveTo(p.x - 4, p.y);
    ctx.lineTo(p.x + 4, p.y);
    ctx.moveTo(p.x, p.y - 4);
    ctx.lineTo(p.x, p.y + 4);
    ctx.stroke();
  },
};

export const pointsLayer: Layer = {
  name: "points",
  draw(f) {
    const { ctx, theme, state, vp } = f;
    const selected = state.selection?.kind === "point" ? state.selection.index : -1;
    const hovered = state.hover?.kind === "point" ? state.hover.index : -1;
    const points = f.screenPoints;
    const r = RENDER_SIZES.pointRadius;
    // Every point but the selected one in one path; then the rings and the selected point.
    const plain = (j: number) => (j === selected || !f.showsPoint(j) ? undefined : points[j]);
    fillDots(ctx, vp, points.length, plain, r, theme.point);
    const ringed = new Set([...f.selectedSegmentPoints, selected, hovered]);
    for (const i of ringed) {
      const p = points[i];
      if (!p || !vp.showsScreenPoint(p, RENDER_SIZES.selectedRing)) continue;
      if (!f.showsPoint(i) && !(i === hovered && f.drawsDynamic)) continue;
      circle(ctx, p.x, p.y, RENDER_SIZES.selectedRing);
      ctx.strokeStyle = i === selected ? theme.accent : theme.hull;
      ctx.lineWidth = i === hovered && i !== selected ? 1.5 : 2.5;
      ctx.stroke();
    }
    const p = points[selected];
    if (p && vp.showsScreenPoint(p, r) && f.showsPoint(selected)) {
      circle(ctx, p.x, p.y, r);
      ctx.fillStyle = theme.accent;
      ctx.fill();
    }
  },
};
