/**
 * The renderer: draws the figure state onto a {@link DrawingContext} in screen (CSS px)
 * coordinates. All curve maths comes from the library (`BSplineCurve`, `sampleBezierOfPolygon`);
 * this module only maps world → screen and strokes.
 * @module
 */
import { type BSplineCurve, sampleBezierOfPolygon } from "../curve.js";
import type { DrawingContext } from "./context.js";
import { knotLabel, pointLabel, segmentLabel, subscript } from "./labels.js";
import type { Theme } from "./theme.js";
import type { FigureSampleMethod, Layers, Selection, WorldPoint } from "./types.js";
import type { Viewport } from "./viewport.js";

/** Transient pointer feedback. */
export type Hover =
  | { kind: "insert"; at: WorldPoint; index: number }
  | { kind: "segment"; index: number }
  | { kind: "point"; index: number }
  /** Over the current point Q(u), which can be dragged along the curve. */
  | { kind: "parameter" }
  | null;

/** Everything {@link renderFigure} draws. */
export interface RenderState {
  viewport: Viewport;
  points: readonly WorldPoint[];
  closed: boolean;
  /** The live curve, or undefined while there are too few points. */
  curve?: BSplineCurve;
  layers: Layers;
  selection: Selection;
  /** Current parameter u ∈ [0, segmentCount] (derivatives and weights layers). */
  parameter: number;
  samplesPerSegment: number;
  sampleMethod: FigureSampleMethod;
  hover?: Hover;
  /** Text drawn at the top left (the too-few-points hint in exports). */
  hint?: string;
}

/** Sizes in CSS px. */
export const RENDER_SIZES = Object.freeze({
  pointRadius: 5,
  selectedRing: 9,
  knotRadius: 3,
  sampleRadius: 2,
  curveWidth: 2.5,
  highlightWidth: 4.5,
  polygonDash: [6, 4] as readonly number[],
  bezierDash: [8, 5] as readonly number[],
  bezierPointSize: 6,
  labelOffset: 14,
  /** Derivative arrows are drawn at this fraction of Q′, Q″ (world units per unit u). */
  derivativeScale: 1 / 3,
  /** Curvature-comb teeth: the 90th percentile of |κ| gets this length (world units). */
  combTooth: 40,
  /** No tooth longer than this (world units). */
  combMaxTooth: 150,
  combSamplesPerSegment: 16,
  bezierCurveSamples: 200,
  dimAlpha: 0.25,
});

type XY = { x: number; y: number };

function flatPoint(a: ArrayLike<number>, i: number): WorldPoint {
  return { x: a[2 * i], y: a[2 * i + 1] };
}

/** Segment colour k: cycles the palette, or the curve colour when segment colours are off. */
export function segmentColor(theme: Theme, layers: Layers, k: number): string {
  if (!layers.segmentColors || theme.palette.length === 0) return theme.curve;
  return theme.palette[k % theme.palette.length];
}

/** Draws the whole figure. Does not touch the context's transform; callers set dpr scaling. */
export function renderFigure(ctx: DrawingContext, state: RenderState, theme: Theme): void {
  const vp = state.viewport;
  const S = (p: WorldPoint): XY => vp.toScreen(p);
  const { layers, curve, points, selection } = state;
  const segmentCount = curve ? curve.segmentCount : 0;

  ctx.save();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  ctx.fillStyle = theme.background;
  ctx.fillRect(0, 0, vp.cssWidth, vp.cssHeight);
  ctx.font = theme.font;

  // Which segments are emphasised / dimmed by the selection.
  let emphasised: Set<number> | undefined;
  let selectedSegmentPoints: number[] = [];
  if (curve && selection?.kind === "point" && selection.index < points.length) {
    emphasised = new Set(curve.segmentsAffectedBy(selection.index));
  } else if (curve && selection?.kind === "segment" && selection.index < segmentCount) {
    emphasised = new Set([selection.index]);
    selectedSegmentPoints = curve.segmentPointIndices(selection.index);
  }

  // Hulls (underneath everything).
  if (curve) {
    const hulls: { k: number; strong: boolean }[] = [];
    if (selection?.kind === "segment" && emphasised)
      hulls.push({ k: selection.index, strong: true });
    else if (layers.hulls && emphasised)
      for (const k of emphasised) hulls.push({ k, strong: true });
    else if (layers.hulls) for (let k = 0; k < segmentCount; k++) hulls.push({ k, strong: false });
    for (const { k, strong } of hulls) {
      const hull = curve.segmentHull(k);
      const count = hull.length / 2;
      if (count === 0) continue;
      ctx.beginPath();
      for (let j = 0; j < count; j++) {
        const p = S(flatPoint(hull, j));
        if (j === 0) ctx.moveTo(p.x, p.y);
        else ctx.lineTo(p.x, p.y);
      }
      ctx.closePath();
      ctx.globalAlpha = strong ? 0.18 : 0.06;
      ctx.fillStyle = theme.hull;
      ctx.fill();
      ctx.globalAlpha = strong ? 0.8 : 0.25;
      ctx.strokeStyle = theme.hull;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  // The single Bézier curve of the whole polygon.
  if (layers.bezierCurve && points.length >= 2) {
    const samples = sampleBezierOfPolygon(points as WorldPoint[], RENDER_SIZES.bezierCurveSamples);
    ctx.beginPath();
    for (let j = 0; j < samples.length / 2; j++) {
      const p = S(flatPoint(samples, j));
      if (j === 0) ctx.moveTo(p.x, p.y);
      else ctx.lineTo(p.x, p.y);
    }
    ctx.setLineDash([...RENDER_SIZES.bezierDash]);
    ctx.strokeStyle = theme.bezier;
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // Control polygon.
  if (layers.polygon && points.length >= 2) {
    ctx.beginPath();
    points.forEach((q, i) => {
      const p = S(q);
      if (i === 0) ctx.moveTo(p.x, p.y);
      else ctx.lineTo(p.x, p.y);
    });
    if (state.closed && points.length >= 3) ctx.closePath();
    ctx.setLineDash([...RENDER_SIZES.polygonDash]);
    ctx.strokeStyle = theme.polygon;
    ctx.lineWidth = 1.25;
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // The curve, one cubic Bézier per segment (from curve.toBezier()).
  const bezier =
    curve && (layers.curve || layers.bezierPoints || layers.knots) ? curve.toBezier() : undefined;
  if (curve && bezier && layers.curve) {
    const hovered = state.hover?.kind === "segment" ? state.hover.index : -1;
    const oneColour = !layers.segmentColors && !emphasised && hovered < 0;
    if (oneColour) {
      ctx.beginPath();
      const p0 = S(flatPoint(bezier, 0));
      ctx.moveTo(p0.x, p0.y);
      for (let k = 0; k < segmentCount; k++) {
        const [b1, b2, b3] = [1, 2, 3].map((j) => S(flatPoint(bezier, 3 * k + j)));
        ctx.bezierCurveTo(b1.x, b1.y, b2.x, b2.y, b3.x, b3.y);
      }
      ctx.strokeStyle = theme.curve;
      ctx.lineWidth = RENDER_SIZES.curveWidth;
      ctx.stroke();
    } else {
      for (let k = 0; k < segmentCount; k++) {
        const [b0, b1, b2, b3] = [0, 1, 2, 3].map((j) => S(flatPoint(bezier, 3 * k + j)));
        ctx.beginPath();
        ctx.moveTo(b0.x, b0.y);
        ctx.bezierCurveTo(b1.x, b1.y, b2.x, b2.y, b3.x, b3.y);
        const strong = emphasised?.has(k) || k === hovered;
        ctx.globalAlpha = emphasised && !emphasised.has(k) ? RENDER_SIZES.dimAlpha : 1;
        ctx.strokeStyle = segmentColor(theme, layers, k);
        ctx.lineWidth = strong ? RENDER_SIZES.highlightWidth : RENDER_SIZES.curveWidth;
        ctx.stroke();
      }
      ctx.globalAlpha = 1;
    }
  }

  // Curvature comb.
  if (curve && layers.comb && segmentCount > 0) drawComb(ctx, curve, vp, theme);

  // Samples at step δ.
  if (curve && layers.samples && segmentCount > 0) {
    const samples = curve.sample(state.samplesPerSegment, { method: state.sampleMethod });
    ctx.fillStyle = theme.text;
    for (let j = 0; j < samples.length / 2; j++) {
      const p = S(flatPoint(samples, j));
      ctx.beginPath();
      ctx.arc(p.x, p.y, RENDER_SIZES.sampleRadius, 0, 2 * Math.PI);
      ctx.fill();
    }
  }

  // Knots (segment joins) and their labels t₃…
  if (curve && bezier && layers.knots) {
    const knots = state.closed ? segmentCount : segmentCount + 1;
    for (let k = 0; k < knots; k++) {
      const p = S(flatPoint(bezier, 3 * k));
      ctx.beginPath();
      ctx.arc(p.x, p.y, RENDER_SIZES.knotRadius, 0, 2 * Math.PI);
      ctx.fillStyle = theme.text;
      ctx.fill();
      if (layers.labels) {
        ctx.fillStyle = theme.text;
        ctx.globalAlpha = 0.8;
        ctx.textAlign = "left";
        ctx.textBaseline = "top";
        ctx.fillText(knotLabel(k), p.x + 4, p.y + 4);
        ctx.globalAlpha = 1;
      }
    }
  }

  // Bézier control points of each segment, with handle lines.
  if (curve && bezier && layers.bezierPoints) {
    ctx.strokeStyle = theme.bezier;
    ctx.lineWidth = 1;
    for (let k = 0; k < segmentCount; k++) {
      const [b0, b1, b2, b3] = [0, 1, 2, 3].map((j) => S(flatPoint(bezier, 3 * k + j)));
      ctx.beginPath();
      ctx.moveTo(b0.x, b0.y);
      ctx.lineTo(b1.x, b1.y);
      ctx.moveTo(b2.x, b2.y);
      ctx.lineTo(b3.x, b3.y);
      ctx.stroke();
    }
    const h = RENDER_SIZES.bezierPointSize / 2;
    for (let j = 0; j < bezier.length / 2; j++) {
      const p = S(flatPoint(bezier, j));
      ctx.beginPath();
      ctx.rect(p.x - h, p.y - h, 2 * h, 2 * h);
      ctx.fillStyle = j % 3 === 0 ? theme.bezier : theme.background;
      ctx.fill();
      ctx.stroke();
    }
  }

  // Segment labels Q₃… near each segment's midpoint, offset along the normal.
  if (curve && layers.curve && layers.labels && segmentCount > 0) {
    const mids = curve.sample(2); // u = 0, ½, 1, 1½, …
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (let k = 0; k < segmentCount; k++) {
      const a = S(flatPoint(mids, 2 * k));
      const m = S(flatPoint(mids, 2 * k + 1));
      const b = S(flatPoint(mids, 2 * k + 2));
      let nx = -(b.y - a.y);
      let ny = b.x - a.x;
      const len = Math.hypot(nx, ny) || 1;
      nx /= len;
      ny /= len;
      ctx.globalAlpha = emphasised && !emphasised.has(k) ? 0.5 : 1;
      ctx.fillStyle = segmentColor(theme, layers, k);
      const o = RENDER_SIZES.labelOffset;
      ctx.fillText(segmentLabel(k), m.x + nx * o, m.y + ny * o);
    }
    ctx.globalAlpha = 1;
  }

  // The current point as a weighted sum of its four control points.
  const u = curve ? Math.min(Math.max(state.parameter, 0), segmentCount) : 0;
  if (curve && layers.weights && segmentCount > 0) {
    const w = curve.weightsAt(u);
    const q = S(pointFromPair(curve.pointAt(u)));
    let sum = 0;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    w.indices.forEach((index, j) => {
      const weight = w.weights[j];
      sum += weight;
      const p = S(points[index]);
      ctx.beginPath();
      ctx.moveTo(p.x, p.y);
      ctx.lineTo(q.x, q.y);
      ctx.strokeStyle = theme.point;
      ctx.globalAlpha = 0.35 + 0.65 * weight;
      ctx.lineWidth = 0.5 + 10 * weight;
      ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.fillStyle = theme.text;
      ctx.fillText(weight.toFixed(3), q.x + 0.6 * (p.x - q.x), q.y + 0.6 * (p.y - q.y) - 8);
    });
    // Top right: the top left holds the too-few-points hint, the bottom the message area.
    ctx.textAlign = "right";
    ctx.textBaseline = "top";
    ctx.fillStyle = theme.text;
    const x = vp.cssWidth - 10;
    ctx.fillText(
      `Q(u) = Σ wᵢ Pᵢ, u = ${u.toFixed(2)} (${segmentLabel(w.segment)}, t = ${w.t.toFixed(2)})`,
      x,
      10,
    );
    ctx.fillText(`Σ wᵢ = ${sum.toFixed(3)}`, x, 28);
  }

  // Tangent Q′(u) and second derivative Q″(u), scaled.
  if (curve && layers.derivatives && segmentCount > 0) {
    const q = pointFromPair(curve.pointAt(u));
    const f = RENDER_SIZES.derivativeScale;
    const d1 = curve.derivativeAt(u, 1);
    const d2 = curve.derivativeAt(u, 2);
    drawArrow(
      ctx,
      S(q),
      S({ x: q.x + f * d1[0], y: q.y + f * d1[1] }),
      theme.derivative1,
      "Q′(u) × ⅓",
    );
    drawArrow(
      ctx,
      S(q),
      S({ x: q.x + f * d2[0], y: q.y + f * d2[1] }),
      theme.derivative2,
      "Q″(u) × ⅓",
    );
  }

  if (curve && (layers.weights || layers.derivatives) && segmentCount > 0) {
    const q = S(pointFromPair(curve.pointAt(u)));
    ctx.beginPath();
    ctx.arc(q.x, q.y, 6, 0, 2 * Math.PI);
    ctx.fillStyle = theme.accent;
    ctx.fill();
    ctx.strokeStyle = theme.background;
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.fillStyle = theme.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.fillText("Q(u)", q.x + 8, q.y - 6);
  }

  // Insertion ghost "+".
  if (state.hover?.kind === "insert") {
    const p = S(state.hover.at);
    ctx.beginPath();
    ctx.arc(p.x, p.y, 7, 0, 2 * Math.PI);
    ctx.fillStyle = theme.background;
    ctx.fill();
    ctx.strokeStyle = theme.accent;
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(p.x - 4, p.y);
    ctx.lineTo(p.x + 4, p.y);
    ctx.moveTo(p.x, p.y - 4);
    ctx.lineTo(p.x, p.y + 4);
    ctx.stroke();
  }

  // Control points and their labels (coincident points share one label: "P₂ = P₃ = P₄").
  const selectedPoint = selection?.kind === "point" ? selection.index : -1;
  const hoveredPoint = state.hover?.kind === "point" ? state.hover.index : -1;
  points.forEach((q, i) => {
    const p = S(q);
    if (i === selectedPoint || selectedSegmentPoints.includes(i) || i === hoveredPoint) {
      ctx.beginPath();
      ctx.arc(p.x, p.y, RENDER_SIZES.selectedRing, 0, 2 * Math.PI);
      ctx.strokeStyle = i === selectedPoint ? theme.accent : theme.hull;
      ctx.lineWidth = i === hoveredPoint && i !== selectedPoint ? 1.5 : 2.5;
      ctx.stroke();
    }
    ctx.beginPath();
    ctx.arc(p.x, p.y, RENDER_SIZES.pointRadius, 0, 2 * Math.PI);
    ctx.fillStyle = i === selectedPoint ? theme.accent : theme.point;
    ctx.fill();
  });
  if (layers.labels) {
    ctx.fillStyle = theme.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    for (const group of coincidentGroups(points)) {
      const p = S(points[group[0]]);
      ctx.fillText(group.map(pointLabel).join(" = "), p.x + 8, p.y - 6);
    }
  }

  if (state.hint) {
    ctx.fillStyle = theme.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText(state.hint, 12, 12);
  }
  ctx.restore();
}

function pointFromPair(p: readonly [number, number]): WorldPoint {
  return { x: p[0], y: p[1] };
}

/** Groups indices of points that coincide (within 0.5 world units), in index order. */
export function coincidentGroups(points: readonly WorldPoint[]): number[][] {
  const groups: number[][] = [];
  const used = new Array<boolean>(points.length).fill(false);
  for (let i = 0; i < points.length; i++) {
    if (used[i]) continue;
    const group = [i];
    for (let j = i + 1; j < points.length; j++) {
      if (!used[j] && Math.hypot(points[i].x - points[j].x, points[i].y - points[j].y) < 0.5) {
        group.push(j);
        used[j] = true;
      }
    }
    groups.push(group);
  }
  return groups;
}

function drawArrow(ctx: DrawingContext, from: XY, to: XY, colour: string, label: string): void {
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  const len = Math.hypot(dx, dy);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(from.x, from.y);
  ctx.lineTo(to.x, to.y);
  ctx.stroke();
  if (len > 1e-9) {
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
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText(label, to.x + 6, to.y);
}

/** Teeth from each curve sample along the normal (length ∝ κ) and the envelope through their tips. */
function drawComb(ctx: DrawingContext, curve: BSplineCurve, vp: Viewport, theme: Theme): void {
  const spp = RENDER_SIZES.combSamplesPerSegment;
  // With scale 1 each tooth's length is |κ|: pick a scale that makes typical teeth combTooth long.
  const unit = curve.curvatureComb(spp, 1);
  const kappas: number[] = [];
  for (let j = 0; j < unit.length; j += 4)
    kappas.push(Math.hypot(unit[j + 2] - unit[j], unit[j + 3] - unit[j + 1]));
  kappas.sort((a, b) => a - b);
  const typical = kappas[Math.floor(0.9 * (kappas.length - 1))] ?? 0;
  if (!(typical > 1e-12)) return; // straight: no teeth
  const comb = curve.curvatureComb(spp, RENDER_SIZES.combTooth / typical);
  const tips: XY[] = [];
  ctx.strokeStyle = theme.comb;
  ctx.lineWidth = 1;
  ctx.globalAlpha = 0.7;
  ctx.beginPath();
  for (let j = 0; j < comb.length; j += 4) {
    const base = { x: comb[j], y: comb[j + 1] };
    let tip = { x: comb[j + 2], y: comb[j + 3] };
    const len = Math.hypot(tip.x - base.x, tip.y - base.y);
    if (len > RENDER_SIZES.combMaxTooth) {
      const f = RENDER_SIZES.combMaxTooth / len;
      tip = { x: base.x + f * (tip.x - base.x), y: base.y + f * (tip.y - base.y) };
    }
    const a = vp.toScreen(base);
    const b = vp.toScreen(tip);
    ctx.moveTo(a.x, a.y);
    ctx.lineTo(b.x, b.y);
    tips.push(b);
  }
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  tips.forEach((t, i) => {
    if (i === 0) ctx.moveTo(t.x, t.y);
    else ctx.lineTo(t.x, t.y);
  });
  ctx.stroke();
}

/** `subscript` re-exported for hosts that label things the same way. */
export { subscript };
