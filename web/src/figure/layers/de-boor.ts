/**
 * de Boor's construction at the current point Q(u) (`BSplineCurve.deBoorPoints`), for any
 * degree, knots and weights: level 0 is the p + 1 control points that make the span of u, each
 * next level cuts every leg of the one before at the ratio α = (u − t_i)/(t_{i+p+1−r} − t_i),
 * and the last level's single point is Q(u). Drawn up to `deBoorLevels` (step by step), the
 * newest level strongest.
 * @module
 */
import type { Theme } from "../theme.js";
import type { Layer } from "./frame.js";
import { circle, outlinedDisc, strokePath, tracePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** The colour of level r (colour-blind-safe theme colours, cycled). */
export function deBoorColor(theme: Theme, r: number): string {
  const colours = [theme.hull, theme.derivative2, theme.bezier, theme.derivative1];
  return colours[r % colours.length];
}

export const deBoorLayer: Layer = {
  name: "de-boor",
  draw(f) {
    // It moves with u: the dynamic pass of a big figure (never the kept static bitmap).
    const construction = f.drawsDynamic ? f.deBoor : undefined;
    if (!construction) return;
    const { levels, last } = construction;
    const { ctx, theme, vp } = f;
    for (let r = 0; r <= last; r++) {
      const level = levels[r];
      const colour = deBoorColor(theme, r);
      if (level.length > 1) {
        ctx.beginPath();
        tracePolyline(ctx, vp, level.flat());
        strokePath(ctx, {
          color: colour,
          width: r === last ? 2.5 : 1.5,
          alpha: r === last ? 1 : 0.75,
        });
      }
      if (r === levels.length - 1) continue; // Q(u): drawn last, on top
      for (const [x, y] of level) {
        const p = f.toScreen({ x, y });
        circle(ctx, p.x, p.y, RENDER_SIZES.deBoorPointRadius);
        ctx.fillStyle = theme.background;
        ctx.fill();
        strokePath(ctx, { color: colour, width: 2 });
      }
    }
    const [[qx, qy]] = levels[levels.length - 1];
    const q = f.toScreen({ x: qx, y: qy });
    const done = last === levels.length - 1;
    outlinedDisc(ctx, q.x, q.y, done ? 6 : 4, {
      fill: done ? theme.accent : theme.background,
      stroke: done ? theme.background : theme.accent,
      width: 2,
    });
  },
};
