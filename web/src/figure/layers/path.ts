/**
 * The renderer's path helpers: every polyline and every dot goes through these, so that mapping
 * world → screen happens in one place.
 * @module
 */
import type { DrawingContext } from "../context.js";
import type { Viewport } from "../viewport.js";

/**
 * Adds the polyline through interleaved world coordinates `[x₀, y₀, x₁, y₁, …]` to the current
 * path (one `moveTo`, then `lineTo`s), mapped to screen by `vp`; `closed` joins the last point to
 * the first. Does not begin, stroke or fill the path.
 */
export function tracePolyline(
  ctx: DrawingContext,
  vp: Viewport,
  flat: ArrayLike<number>,
  closed = false,
): void {
  const s = vp.scale;
  const ox = vp.originX;
  const oy = vp.originY;
  for (let j = 0; j + 1 < flat.length; j += 2) {
    const x = (flat[j] - ox) * s;
    const y = (flat[j + 1] - oy) * s;
    if (j === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  if (closed) ctx.closePath();
}

/** How a path is stroked. */
export interface StrokeStyle {
  color: string;
  width: number;
  /** Dash pattern in CSS px; solid if absent. */
  dash?: readonly number[];
  alpha?: number;
}

/** Strokes the current path; a dash or alpha is reset afterwards. */
export function strokePath(ctx: DrawingContext, style: StrokeStyle): void {
  if (style.dash) ctx.setLineDash([...style.dash]);
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width;
  if (style.alpha !== undefined) ctx.globalAlpha = style.alpha;
  ctx.stroke();
  if (style.dash) ctx.setLineDash([]);
  if (style.alpha !== undefined) ctx.globalAlpha = 1;
}

/** A new path holding the polyline through interleaved world coordinates, stroked. */
export function strokePolyline(
  ctx: DrawingContext,
  vp: Viewport,
  flat: ArrayLike<number>,
  style: StrokeStyle,
  closed = false,
): void {
  ctx.beginPath();
  tracePolyline(ctx, vp, flat, closed);
  strokePath(ctx, style);
}

/** A disc of radius r around (x, y), filled with `fill` and outlined in `stroke`. */
export function outlinedDisc(
  ctx: DrawingContext,
  x: number,
  y: number,
  r: number,
  style: { fill: string; stroke: string; width: number },
): void {
  circle(ctx, x, y, r);
  ctx.fillStyle = style.fill;
  ctx.fill();
  ctx.strokeStyle = style.stroke;
  ctx.lineWidth = style.width;
  ctx.stroke();
}

/** A new path holding the circle of radius r around the screen point (x, y) (fill or stroke it). */
export function circle(ctx: DrawingContext, x: number, y: number, r: number): void {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
}
