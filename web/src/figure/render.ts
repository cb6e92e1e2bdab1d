/**
 * The renderer: draws the figure state onto a {@link DrawingContext} in screen (CSS px)
 * coordinates. All curve maths comes from the library (`BSplineCurve`, `sampleBezierOfPolygon`);
 * this module only maps world → screen and strokes.
 * @module
 */
import { type BSplineCurve, sampleBezierOfPolygon } from "../curve.js";
import { isReady } from "../loader.js";
import type { Layers, SampleMethod, WorldPoint } from "../model.js";
import type { DrawingContext } from "./context.js";
import { knotLabel, pointLabel, pointsNeededHint, segmentLabel, subscript } from "./labels.js";
import {
  type Candidate,
  candidatesAround,
  fontSizeOf,
  LabelPlacer,
  type PlacedLabel,
  type Rect,
  textHeight,
  textWidth,
} from "./placement.js";
import type { Theme } from "./theme.js";
import type { OverlayPath, Selection } from "./types.js";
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
  sampleMethod: SampleMethod;
  hover?: Hover;
  /** Text drawn at the top left (the too-few-points hint in exports). */
  hint?: string;
  /** The host's extra paths (world coordinates), drawn above the curve; colours as given or theme names. */
  overlay?: readonly OverlayPath[] | null;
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
  /** Gap between a label's box and what it labels (segment labels). */
  labelGap: 5,
  /** Curve samples per segment that labels keep clear of. */
  labelCurveSamples: 12,
  /** Figures narrower than this (CSS px) use a smaller label font (×0.85, at least 10 px). */
  compactWidth: 480,
  overlayWidth: 2,
  /** The weights caption keeps this far (CSS px) from every point: half a point's 24 px handle. */
  captionClearance: 12,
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
  const fontSize = labelFontSize(theme.font, vp.cssWidth);
  ctx.font = theme.font.replace(/(\d+(?:\.\d+)?)px/, `${fontSize}px`);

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
  // (Needs the WebAssembly core, which a lazy figure may not have loaded yet.)
  if (layers.bezierCurve && points.length >= 2 && isReady()) {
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

  // The host's overlay paths (e.g. a dashed ghost of a transformed curve), above the curve.
  if (state.overlay) drawOverlay(ctx, state.overlay, vp, theme);

  // Knots (segment joins); their labels t₃… are placed with the others below.
  const knotCount =
    curve && bezier && layers.knots ? (state.closed ? segmentCount : segmentCount + 1) : 0;
  for (let k = 0; k < knotCount; k++) {
    const p = S(flatPoint(bezier as Float64Array, 3 * k));
    ctx.beginPath();
    ctx.arc(p.x, p.y, RENDER_SIZES.knotRadius, 0, 2 * Math.PI);
    ctx.fillStyle = theme.text;
    ctx.fill();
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

  // The current point Q(u) and what hangs on it (weights, derivatives).
  const u = curve ? Math.min(Math.max(state.parameter, 0), segmentCount) : 0;
  const showCurrent = Boolean(curve && (layers.weights || layers.derivatives) && segmentCount > 0);
  const q = curve && showCurrent ? S(pointFromPair(curve.pointAt(u))) : undefined;
  const weights = curve && q && layers.weights ? curve.weightsAt(u) : undefined;
  const weightLines: { p: XY; weight: number; width: number }[] = [];
  if (weights && q) {
    weights.indices.forEach((index, j) => {
      const weight = weights.weights[j];
      const p = S(points[index]);
      const width = 0.5 + 10 * weight;
      ctx.beginPath();
      ctx.moveTo(p.x, p.y);
      ctx.lineTo(q.x, q.y);
      ctx.strokeStyle = theme.point;
      ctx.globalAlpha = 0.35 + 0.65 * weight;
      ctx.lineWidth = width;
      ctx.stroke();
      ctx.globalAlpha = 1;
      weightLines.push({ p, weight, width });
    });
  }

  // Tangent Q′(u) and second derivative Q″(u), scaled.
  const arrows: { tip: XY; label: string; colour: string }[] = [];
  if (curve && q && layers.derivatives) {
    const wq = pointFromPair(curve.pointAt(u));
    const f = RENDER_SIZES.derivativeScale;
    const d1 = curve.derivativeAt(u, 1);
    const d2 = curve.derivativeAt(u, 2);
    arrows.push(
      {
        tip: S({ x: wq.x + f * d1[0], y: wq.y + f * d1[1] }),
        label: "Q′(u) × ⅓",
        colour: theme.derivative1,
      },
      {
        tip: S({ x: wq.x + f * d2[0], y: wq.y + f * d2[1] }),
        label: "Q″(u) × ⅓",
        colour: theme.derivative2,
      },
    );
    for (const a of arrows) drawArrow(ctx, S(wq), a.tip, a.colour);
  }

  if (q) {
    ctx.beginPath();
    ctx.arc(q.x, q.y, 6, 0, 2 * Math.PI);
    ctx.fillStyle = theme.accent;
    ctx.fill();
    ctx.strokeStyle = theme.background;
    ctx.lineWidth = 2;
    ctx.stroke();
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

  // Control points.
  const selectedPoint = selection?.kind === "point" ? selection.index : -1;
  const hoveredPoint = state.hover?.kind === "point" ? state.hover.index : -1;
  const screenPoints = points.map(S);
  screenPoints.forEach((p, i) => {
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

  // ---- Text: every label is placed here, in priority order, avoiding what is already there.
  const placer = new LabelPlacer(fontSize, { x: 0, y: 0, w: vp.cssWidth, h: vp.cssHeight });
  const gap = RENDER_SIZES.labelGap;
  screenPoints.forEach((p) => {
    placer.blockDisc(p.x, p.y, RENDER_SIZES.pointRadius + 2);
  });
  for (let k = 0; k < knotCount; k++) {
    const p = S(flatPoint(bezier as Float64Array, 3 * k));
    placer.blockDisc(p.x, p.y, RENDER_SIZES.knotRadius + 1);
  }
  // The curve itself, as a chain of small squares, so labels sit beside it, not on it.
  const curveScreen: XY[] = [];
  if (curve && layers.curve && segmentCount > 0) {
    const spp = RENDER_SIZES.labelCurveSamples;
    const samples = curve.sample(spp);
    for (let j = 0; j < samples.length / 2; j++) curveScreen.push(S(flatPoint(samples, j)));
    blockPolyline(placer, curveScreen, RENDER_SIZES.curveWidth + 1);
  }
  // The host's overlay paths too (labels sit beside them, not on them).
  for (const path of state.overlay ?? []) {
    const line: XY[] = [];
    for (let j = 0; j < path.points.length / 2; j++) line.push(S(flatPoint(path.points, j)));
    if (line.length > 1) {
      blockPolyline(placer, line, Math.max(2, (path.width ?? RENDER_SIZES.overlayWidth) / 2 + 1.5));
    }
  }
  for (const line of weightLines) if (q) blockPolyline(placer, [line.p, q], line.width);
  for (const a of arrows) if (q) blockPolyline(placer, [q, a.tip], 3);
  if (q) placer.blockDisc(q.x, q.y, 8);
  // The too-few-points hint at the top left (the figure's own element on screen, text in exports).
  const hintText = state.hint ?? (curve ? "" : pointsNeededHint(points.length, state.closed));
  if (hintText) {
    const room = Math.max(1, vp.cssWidth - 30);
    const width = textWidth(hintText, fontSize) + 12;
    const rows = Math.ceil(width / room);
    placer.block({ x: 12, y: 10, w: Math.min(width, room), h: rows * textHeight(fontSize) + 4 });
  }

  const labels: { placed: PlacedLabel; colour: string; alpha: number }[] = [];
  const put = (
    text: string,
    candidates: Candidate[],
    colour: string,
    alpha = 1,
    force = false,
  ): void => {
    const placed = placer.place(text, candidates, force);
    if (placed) labels.push({ placed, colour, alpha });
  };
  const lineHeight = textHeight(fontSize);
  /** Candidates around an anchor at gap, then further out (for labels that must be drawn). */
  const rings = (anchor: XY, d: XY, text: string, gap0: number): Candidate[] => {
    const w = textWidth(text, fontSize);
    return [0, 10, 22].flatMap((extra) =>
      candidatesAround(anchor, d.x, d.y, w, lineHeight, gap0 + extra),
    );
  };

  // 1. The weights caption, in the corner where it covers least.
  if (weights) {
    let sum = 0;
    for (const w of weights.weights) sum += w;
    const where = `u = ${u.toFixed(2)} (${segmentLabel(weights.segment)}, t = ${weights.t.toFixed(2)})`;
    const oneLine = `Q(u) = Σ wᵢ Pᵢ, ${where}`;
    const total = `Σ wᵢ = ${sum.toFixed(3)}`;
    // Two layouts, wide (two lines) where the figure has room for it, and tall (three short lines).
    const layouts = [
      ...(textWidth(oneLine, fontSize) <= 0.45 * vp.cssWidth ? [[oneLine, total]] : []),
      ["Q(u) = Σ wᵢ Pᵢ", where, total],
    ];
    // Never over a control point's handle or the draggable Q(u) marker.
    const keepClear = q ? [...screenPoints, q] : screenPoints;
    drawCaption(ctx, placer, layouts, lineHeight, vp, theme, keepClear);
  }

  // 2. Point labels (coincident points share one label: "P₂ = P₃ = P₄"), away from the curve.
  if (layers.labels) {
    const centroid = { x: 0, y: 0 };
    for (const p of screenPoints) {
      centroid.x += p.x / screenPoints.length;
      centroid.y += p.y / screenPoints.length;
    }
    for (const group of coincidentGroups(points)) {
      const p = screenPoints[group[0]];
      const text = group.map(pointLabel).join(" = ");
      const d = curveScreen.length ? awayFromPolyline(p, curveScreen) : sub(p, centroid);
      put(text, rings(p, d, text, RENDER_SIZES.pointRadius + 3), theme.text, 1, true);
    }
  }

  // 3. Q(u) and the derivative labels, beyond each arrow's tip.
  if (q && curve) {
    const t = curve.derivativeAt(u, 1);
    const n = upward({ x: t[1], y: -t[0] });
    put("Q(u)", rings(q, n, "Q(u)", 9), theme.text, 1, true);
    for (const a of arrows)
      put(a.label, rings(a.tip, sub(a.tip, q), a.label, 4), a.colour, 1, true);
  }

  // 4. The weights, by the middle of their lines, on either side.
  if (q) {
    for (const line of weightLines) {
      const text = line.weight.toFixed(3);
      const d = sub(line.p, q);
      const len = Math.hypot(d.x, d.y);
      if (len < 1e-9) continue;
      const n = { x: -d.y / len, y: d.x / len };
      const w = textWidth(text, fontSize);
      const off = line.width / 2 + 3 + Math.abs(n.x) * (w / 2) + Math.abs(n.y) * (lineHeight / 2);
      const candidates: Candidate[] = [];
      for (const f of [0.5, 0.38, 0.62, 0.27, 0.73]) {
        const m = { x: q.x + f * d.x, y: q.y + f * d.y };
        for (const s of [1, -1])
          candidates.push({ x: m.x + s * n.x * off, y: m.y + s * n.y * off });
      }
      // A short line has no room beside it: try beyond its control point, away from Q(u).
      candidates.push(
        ...candidatesAround(line.p, d.x, d.y, w, lineHeight, RENDER_SIZES.pointRadius + 4),
      );
      put(text, candidates, theme.text);
    }
  }

  // 5. Overlay labels, next to their path.
  if (state.overlay) {
    for (const path of state.overlay) {
      if (!path.label) continue;
      const count = path.points.length / 2;
      if (count === 0) continue;
      const w = textWidth(path.label, fontSize);
      const candidates: Candidate[] = [];
      for (const f of [0.5, 0.3, 0.7, 0.1, 0.9]) {
        const j = Math.min(count - 1, Math.round(f * (count - 1)));
        const p = S(flatPoint(path.points, j));
        const a = S(flatPoint(path.points, Math.max(0, j - 1)));
        const b = S(flatPoint(path.points, Math.min(count - 1, j + 1)));
        const n = upward({ x: b.y - a.y, y: a.x - b.x });
        candidates.push(...candidatesAround(p, n.x, n.y, w, lineHeight, 4));
      }
      // The host asked for it: drawn even where it collides (where it collides least).
      put(path.label, candidates, overlayColor(path.color, theme), 1, true);
    }
  }

  // 6. Segment labels Q₃… by each segment's middle, on the outside of its bend.
  if (curve && layers.curve && layers.labels && segmentCount > 0) {
    const quarters = curve.sample(4); // u = 0, ¼, ½, …
    for (let k = 0; k < segmentCount; k++) {
      const text = segmentLabel(k);
      const w = textWidth(text, fontSize);
      const inner = centroidOf(curve.segmentPointIndices(k).map((i) => screenPoints[i]));
      const candidates: Candidate[] = [];
      for (const j of [2, 1, 3]) {
        const a = S(flatPoint(quarters, 4 * k + j - 1));
        const m = S(flatPoint(quarters, 4 * k + j));
        const b = S(flatPoint(quarters, 4 * k + j + 1));
        let n = unit({ x: -(b.y - a.y), y: b.x - a.x });
        if ((m.x - inner.x) * n.x + (m.y - inner.y) * n.y < 0) n = { x: -n.x, y: -n.y };
        const off = gap + Math.abs(n.x) * (w / 2) + Math.abs(n.y) * (lineHeight / 2);
        candidates.push({ x: m.x + n.x * off, y: m.y + n.y * off });
        candidates.push({ x: m.x - n.x * off, y: m.y - n.y * off });
      }
      put(
        text,
        candidates,
        segmentColor(theme, layers, k),
        emphasised && !emphasised.has(k) ? 0.5 : 1,
      );
    }
  }

  // 7. Knot labels t₃…, away from the nearest control point.
  if (layers.labels && knotCount > 0 && bezier) {
    for (let k = 0; k < knotCount; k++) {
      const p = S(flatPoint(bezier, 3 * k));
      const text = knotLabel(k);
      const near = nearestOf(p, screenPoints);
      const d = near ? sub(p, near) : { x: 1, y: 1 };
      put(
        text,
        candidatesAround(
          p,
          d.x,
          d.y,
          textWidth(text, fontSize),
          lineHeight,
          RENDER_SIZES.knotRadius + 3,
        ),
        theme.text,
        0.8,
      );
    }
  }

  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  for (const { placed, colour, alpha } of labels) {
    ctx.globalAlpha = alpha;
    ctx.fillStyle = colour;
    ctx.fillText(placed.text, placed.x, placed.y);
  }
  ctx.globalAlpha = 1;

  if (state.hint) {
    ctx.fillStyle = theme.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText(state.hint, 12, 12);
  }
  ctx.restore();
}

function sub(a: XY, b: XY): XY {
  return { x: a.x - b.x, y: a.y - b.y };
}

function unit(v: XY): XY {
  const len = Math.hypot(v.x, v.y);
  return len > 1e-9 ? { x: v.x / len, y: v.y / len } : { x: 0, y: -1 };
}

/** v or −v, whichever points up (screen y < 0); a zero vector becomes "up". */
function upward(v: XY): XY {
  const u = unit(v);
  return u.y > 0 || (u.y === 0 && u.x < 0) ? { x: -u.x, y: -u.y } : u;
}

function centroidOf(ps: readonly XY[]): XY {
  const c = { x: 0, y: 0 };
  for (const p of ps) {
    c.x += p.x / ps.length;
    c.y += p.y / ps.length;
  }
  return c;
}

function nearestOf(p: XY, ps: readonly XY[]): XY | undefined {
  let best: XY | undefined;
  let bestD = Number.POSITIVE_INFINITY;
  for (const q of ps) {
    const d = Math.hypot(q.x - p.x, q.y - p.y);
    if (d < bestD) {
      bestD = d;
      best = q;
    }
  }
  return best;
}

/**
 * The direction from the polyline to p: from its nearest vertex, or, when p lies on the polyline,
 * its local normal (pointing up).
 */
function awayFromPolyline(p: XY, line: readonly XY[]): XY {
  let best = 0;
  let bestD = Number.POSITIVE_INFINITY;
  line.forEach((q, j) => {
    const d = Math.hypot(q.x - p.x, q.y - p.y);
    if (d < bestD) {
      bestD = d;
      best = j;
    }
  });
  if (bestD > 2) return sub(p, line[best]);
  const a = line[Math.max(0, best - 1)];
  const b = line[Math.min(line.length - 1, best + 1)];
  return upward({ x: b.y - a.y, y: a.x - b.x });
}

/** Blocks a polyline for labels: small squares every few px along it. */
function blockPolyline(placer: LabelPlacer, line: readonly XY[], width: number): void {
  const r = Math.max(2, width / 2);
  for (let j = 0; j < line.length; j++) {
    const a = line[j];
    placer.blockDisc(a.x, a.y, r);
    const b = line[j + 1];
    if (!b) break;
    const steps = Math.floor(Math.hypot(b.x - a.x, b.y - a.y) / (1.5 * r));
    for (let s = 1; s <= steps; s++) {
      const f = s / (steps + 1);
      placer.blockDisc(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), r);
    }
  }
}

/**
 * Draws the weights caption on a translucent background and blocks it: in a corner (else along the
 * top or bottom edge, else at the middle of a side) whose box keeps {@link RENDER_SIZES.captionClearance} px clear of every
 * point in `keepClear` (the control points' handles, Q(u)), preferring what covers the least curve
 * and labels, then top right, top left, bottom right, bottom left. With no such place (a crowded or
 * narrow figure) the caption is left out: it is never drawn over a handle. Returns whether it was drawn.
 */
function drawCaption(
  ctx: DrawingContext,
  placer: LabelPlacer,
  layouts: readonly string[][],
  lineHeight: number,
  vp: Viewport,
  theme: Theme,
  keepClear: readonly XY[],
): boolean {
  const pad = 4;
  const margin = 6;
  const r = RENDER_SIZES.captionClearance;
  const W = vp.cssWidth;
  const H = vp.cssHeight;
  let best: { box: Rect; right: boolean; lines: readonly string[] } | undefined;
  let bestCost = Number.POSITIVE_INFINITY;
  layouts.forEach((lines, layout) => {
    const w = Math.max(...lines.map((l) => textWidth(l, placer.fontSize))) + 2 * pad;
    const h = lines.length * lineHeight + 2 * pad;
    if (w > W - 2 * margin || h > H - 2 * margin) return;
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
    places.forEach((c, order) => {
      const box = { x: c.x, y: c.y, w, h };
      const clear = keepClear.every(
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

/** Resolves an overlay colour: a colour as is; `--bspline-<key>` / `--bspline-fig-<key>` from the theme; else the accent. */
export function overlayColor(color: string | undefined, theme: Theme): string {
  const c = color?.trim();
  if (!c) return theme.accent;
  if (!c.startsWith("--")) return c;
  const m = /^--bspline-(?:fig-)?([a-z0-9]+)$/i.exec(c);
  const key = m?.[1] as keyof Theme | undefined;
  const value = key && key !== "font" && key !== "palette" ? theme[key] : undefined;
  return typeof value === "string" ? value : theme.accent;
}

function drawOverlay(
  ctx: DrawingContext,
  overlay: readonly OverlayPath[],
  vp: Viewport,
  theme: Theme,
): void {
  for (const path of overlay) {
    const count = path.points.length / 2;
    if (count < 2) continue;
    ctx.beginPath();
    for (let j = 0; j < count; j++) {
      const p = vp.toScreen(flatPoint(path.points, j));
      if (j === 0) ctx.moveTo(p.x, p.y);
      else ctx.lineTo(p.x, p.y);
    }
    if (path.closed) ctx.closePath();
    ctx.setLineDash(path.dash ? [...path.dash] : []);
    ctx.strokeStyle = overlayColor(path.color, theme);
    ctx.lineWidth = path.width ?? RENDER_SIZES.overlayWidth;
    ctx.globalAlpha = 0.9;
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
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

/** The label font size: the theme's, or ×0.85 (at least 10 px) on figures narrower than compactWidth. */
export function labelFontSize(font: string, cssWidth: number): number {
  const size = fontSizeOf(font);
  return cssWidth < RENDER_SIZES.compactWidth ? Math.max(10, Math.round(size * 0.85)) : size;
}

function drawArrow(ctx: DrawingContext, from: XY, to: XY, colour: string): void {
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
  // One comb call per frame: each drawn tooth is the unit tooth (length |κ|) scaled to the typical
  // length, capped at combMaxTooth (computed on the unit length, so nothing overflows).
  const scale = RENDER_SIZES.combTooth / typical;
  const tips: XY[] = [];
  ctx.strokeStyle = theme.comb;
  ctx.lineWidth = 1;
  ctx.globalAlpha = 0.7;
  ctx.beginPath();
  for (let j = 0; j < unit.length; j += 4) {
    const base = { x: unit[j], y: unit[j + 1] };
    const dx = unit[j + 2] - base.x;
    const dy = unit[j + 3] - base.y;
    const unitLength = Math.hypot(dx, dy);
    const f =
      unitLength > 0 ? Math.min(scale * unitLength, RENDER_SIZES.combMaxTooth) / unitLength : 0;
    const tip = { x: base.x + f * dx, y: base.y + f * dy };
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
