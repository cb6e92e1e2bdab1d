/**
 * The weights caption "Q(u) = Σ wᵢ Pᵢ, u = … (Q₄, t = …), Σ wᵢ = 1.000" on a translucent box.
 * @module
 */
import type { DrawingContext } from "../context.js";
import { type LabelPlacer, type Rect, textWidth } from "../placement.js";
import type { Theme } from "../theme.js";
import type { Viewport } from "../viewport.js";
import type { Vector } from "./label-geometry.js";
import { RENDER_SIZES } from "./sizes.js";

/** The places a caption box of size w × h may take, in order of preference. */
function captionPlaces(
  W: number,
  H: number,
  w: number,
  h: number,
): { x: number; y: number; right: boolean }[] {
  const margin = 6;
  const top = margin;
  const bottom = H - margin - h;
  const places = [
    { x: W - margin - w, y: top, right: true },
    { x: margin, y: top, right: false },
    { x: W - margin - w, y: bottom, right: true },
    { x: margin, y: bottom, right: false },
  ];
  // Then along the top and bottom edges, and at the middle of the sides.
  for (let j = 1; j < 6; j++) {
    const x = margin + ((W - 2 * margin - w) * j) / 6;
    places.push({ x, y: top, right: false }, { x, y: bottom, right: false });
  }
  places.push(
    { x: W - margin - w, y: (H - h) / 2, right: true },
    { x: margin, y: (H - h) / 2, right: false },
  );
  return places;
}

/**
 * Draws the weights caption on a translucent background and blocks it: in a corner (else along the
 * top or bottom edge, else at the middle of a side) whose box keeps {@link RENDER_SIZES.captionClearance} px clear of every
 * point in `keepClear` (the control points' handles, Q(u)), preferring what covers the least curve
 * and labels, then top right, top left, bottom right, bottom left. With no such place (a crowded or
 * narrow figure) the caption is left out: it is never drawn over a handle. Returns whether it was drawn.
 */
export function drawCaption(
  ctx: DrawingContext,
  placer: LabelPlacer,
  layouts: readonly string[][],
  lineHeight: number,
  vp: Viewport,
  theme: Theme,
  keepClear: readonly Vector[],
): boolean {
  const pad = 4;
  const margin = 6;
  const r = RENDER_SIZES.captionClearance;
  const W = vp.cssWidth;
  const H = vp.cssHeight;
  // The caption goes along the edges only: the points further in can never be under it.
  const sizes = layouts.map((lines) => ({
    w: Math.max(...lines.map((l) => textWidth(l, placer.fontSize))) + 2 * pad,
    h: lines.length * lineHeight + 2 * pad,
  }));
  const reachX = margin + Math.max(...sizes.map((s) => s.w)) + r;
  const reachY = margin + Math.max(...sizes.map((s) => s.h)) + r;
  const near = keepClear.filter(
    (p) =>
      p.y <= reachY ||
      p.y >= H - reachY ||
      ((p.x <= reachX || p.x >= W - reachX) && Math.abs(p.y - H / 2) <= reachY),
  );
  let best: { box: Rect; right: boolean; lines: readonly string[] } | undefined;
  let bestCost = Number.POSITIVE_INFINITY;
  layouts.forEach((lines, layout) => {
    const { w, h } = sizes[layout];
    if (w > W - 2 * margin || h > H - 2 * margin) return;
    const places = captionPlaces(W, H, w, h);
    places.forEach((c, order) => {
      const box = { x: c.x, y: c.y, w, h };
      const clear = near.every(
        (p) => p.x < box.x - r || p.x > box.x + w + r || p.y < box.y - r || p.y > box.y + h + r,
      );
      if (!clear) return;
      // Covering the curve or a label costs far more than the preference order.
      const cost = placer.cost(box) * 100 + order + layout * 0.5;
      if (cost < bestCost) {
        bestCost = cost;
        best = { box, right: c.right, lines };
      }
    });
  });
  if (!best) return false;
  const { box, right, lines } = best;
  placer.block(box);
  ctx.globalAlpha = 0.85;
  ctx.fillStyle = theme.background;
  ctx.fillRect(box.x, box.y, box.w, box.h);
  ctx.globalAlpha = 1;
  ctx.fillStyle = theme.text;
  ctx.textAlign = right ? "right" : "left";
  ctx.textBaseline = "top";
  const x = right ? box.x + box.w - pad : box.x + pad;
  lines.forEach((line, i) => {
    ctx.fillText(line, x, box.y + pad + i * lineHeight);
  });
  return true;
}
