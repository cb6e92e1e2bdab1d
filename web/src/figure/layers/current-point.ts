/**
 * The current point Q(u) and what hangs on it: the weight lines to its four control points
 * (width ∝ weight), the scaled derivative arrows Q′(u) and Q″(u), and the draggable marker.
 * @module
 */
import type { ScreenPoint } from "../../model/model.js";
import type { DrawingContext } from "../context.js";
import type { Layer } from "./frame.js";
import { outlinedDisc, Pen } from "./path.js";

function drawArrow(
  pen: Pen,
  ctx: DrawingContext,
  from: ScreenPoint,
  to: ScreenPoint,
  colour: string,
): void {
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  const len = Math.hypot(dx, dy);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  pen.down = false;
  pen.segment(from.x, from.y, to.x, to.y);
  ctx.stroke();
  if (len > 1e-9 && pen.safe([to.x, to.y])) {
    const ux = dx / len;
    const uy = dy / len;
    const h = Math.min(10, len / 2);
    ctx.beginPath();
    ctx.moveTo(to.x, to.y);
    ctx.lineTo(to.x - h * ux + 0.5 * h * uy, to.y - h * uy - 0.5 * h * ux);
    ctx.lineTo(to.x - h * ux - 0.5 * h * uy, to.y - h * uy + 0.5 * h * ux);
    ctx.closePath();
    ctx.fill();
  }
}

export const currentPointLayer: Layer = {
  name: "current-point",
  draw(f) {
    const current = f.current;
    if (!current || !f.drawsDynamic) return;
    const { ctx, theme } = f;
    const { q } = current;
    const pen = new Pen(ctx, f.vp);
    for (const line of current.weightLines) {
      ctx.beginPath();
      pen.down = false;
      pen.segment(line.p.x, line.p.y, q.x, q.y);
      ctx.strokeStyle = theme.point;
      ctx.globalAlpha = 0.35 + 0.65 * line.weight;
      ctx.lineWidth = line.width;
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    for (const a of current.arrows) drawArrow(pen, ctx, q, a.tip, a.colour);
    if (!f.vp.showsScreenPoint(q, 8)) return;
    outlinedDisc(ctx, q.x, q.y, 6, { fill: theme.accent, stroke: theme.background, width: 2 });
  },
};
