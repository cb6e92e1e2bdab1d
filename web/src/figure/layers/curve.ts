/**
 * The curve, one cubic Bézier per segment (from `curve.toBezier()`): one path in one colour, or
 * one path per style (segment colour, the selection's emphasis, the hovered segment) holding every
 * segment of that style; and the knots, where the segments join. Segments off the canvas are
 * skipped; a segment whose Bézier points lie far off it is drawn as its clipped samples.
 * @module
 */
import { type Frame, type Layer, segmentColor } from "./frame.js";
import { fillDots, Pen, strokePath, strokeThin } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** Samples per segment for segments drawn as polylines (those reaching far off the canvas). */
const FAR_SAMPLES = 32;

/** Traces the segments `ks` (ascending) of the Bézier form, continuing the path between neighbours. */
function traceSegments(f: Frame, bezier: Float64Array, ks: Iterable<number>): void {
  const { ctx } = f;
  const s = f.vp.scale;
  const pen = new Pen(ctx, f.vp);
  let far: Float64Array | undefined;
  let last = -2;
  for (const k of ks) {
    if (k !== last + 1) pen.down = false;
    last = k;
    const o = 6 * k;
    const xs = [0, 1, 2, 3, 4, 5, 6, 7].map((j) => bezier[o + j] * s);
    if (!pen.touches(xs)) {
      pen.down = false;
      continue;
    }
    if (pen.safe(xs)) {
      if (!pen.down) ctx.moveTo(xs[0], xs[1]);
      ctx.bezierCurveTo(xs[2], xs[3], xs[4], xs[5], xs[6], xs[7]);
      pen.down = true;
      continue;
    }
    far ??= f.state.curve?.sample(FAR_SAMPLES);
    if (!far) continue;
    for (let j = k * FAR_SAMPLES; j < (k + 1) * FAR_SAMPLES; j++) {
      pen.segment(far[2 * j] * s, far[2 * j + 1] * s, far[2 * j + 2] * s, far[2 * j + 3] * s);
    }
  }
}

/** The stroke of segment k: its colour, dimmed or emphasised by the selection, wide when hovered. */
function segmentStyle(f: Frame, k: number, hovered: number) {
  const { emphasised } = f;
  const strong = emphasised?.has(k) || k === hovered;
  return {
    color: segmentColor(f.theme, f.layers, k),
    alpha: emphasised && !emphasised.has(k) ? RENDER_SIZES.dimAlpha : 1,
    width: strong ? RENDER_SIZES.highlightWidth : f.thin ? 1 : RENDER_SIZES.curveWidth,
  };
}

/** Strokes the current path; a 1-px line of a thin figure solid with butt caps and bevel joins. */
function strokeCurve(f: Frame, style: { color: string; alpha: number; width: number }): void {
  if (f.thin && style.width === 1) strokeThin(f.ctx, style);
  else strokePath(f.ctx, style);
}

export const curveLayer: Layer = {
  name: "curve",
  draw(f) {
    const { bezier, ctx, theme, layers, emphasised } = f;
    if (!f.state.curve || !bezier || !layers.curve) return;
    const hovered = f.state.hover?.kind === "segment" ? f.state.hover.index : -1;
    const all: number[] = [];
    for (let k = 0; k < f.segmentCount; k++) if (f.showsSegment(k)) all.push(k);
    if (!layers.segmentColors && !emphasised && hovered < 0) {
      ctx.beginPath();
      traceSegments(f, bezier, all);
      const width = f.thin ? 1 : RENDER_SIZES.curveWidth;
      strokeCurve(f, { color: theme.curve, alpha: 1, width });
      return;
    }
    // One path per style, in the order of each style's first segment.
    const groups = new Map<string, { style: ReturnType<typeof segmentStyle>; ks: number[] }>();
    for (const k of all) {
      const style = segmentStyle(f, k, hovered);
      const key = `${style.color} ${style.alpha} ${style.width}`;
      const group = groups.get(key);
      if (group) group.ks.push(k);
      else groups.set(key, { style, ks: [k] });
    }
    for (const { style, ks } of groups.values()) {
      ctx.beginPath();
      traceSegments(f, bezier, ks);
      strokeCurve(f, style);
    }
  },
};

export const knotsLayer: Layer = {
  name: "knots",
  draw(f) {
    const { bezier } = f;
    if (!bezier || f.knotCount === 0) return;
    const at = (k: number) => (f.showsKnot(k) ? f.flatToScreen(bezier, 3 * k) : undefined);
    fillDots(f.ctx, f.vp, f.knotCount, at, RENDER_SIZES.knotRadius, f.theme.text);
  },
};
