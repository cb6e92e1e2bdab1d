/**
 * The control points (the selected one in the accent colour), rings around the selected,
 * hovered and selected segment's points, and the "+" ghost where a click would insert a point.
 * @module
 */
import type { Layer } from "./frame.js";
import { circle, outlinedDisc } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

export const insertGhostLayer: Layer = {
  name: "insert-ghost",
  draw(f) {
    const { hover } = f.state;
    if (hover?.kind !== "insert") return;
    const { ctx, theme } = f;
    const p = f.toScreen(hover.at);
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
    const { ctx, theme, state } = f;
    const selected = state.selection?.kind === "point" ? state.selection.index : -1;
    const hovered = state.hover?.kind === "point" ? state.hover.index : -1;
    const ringed = new Set(f.selectedSegmentPoints);
    f.screenPoints.forEach((p, i) => {
      if (i === selected || ringed.has(i) || i === hovered) {
        circle(ctx, p.x, p.y, RENDER_SIZES.selectedRing);
        ctx.strokeStyle = i === selected ? theme.accent : theme.hull;
        ctx.lineWidth = i === hovered && i !== selected ? 1.5 : 2.5;
        ctx.stroke();
      }
      circle(ctx, p.x, p.y, RENDER_SIZES.pointRadius);
      ctx.fillStyle = i === selected ? theme.accent : theme.point;
      ctx.fill();
    });
  },
};
