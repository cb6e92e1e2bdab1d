/**
 * Every text of the figure, placed last and in priority order, each avoiding what is already
 * there: the weights caption, point labels P₀… (coincident points share one), Q(u) and the
 * derivative labels, the weights, overlay labels, segment labels Q₃…, knot labels t₃…; then the
 * too-few-points hint (in exports).
 * @module
 */
import { translator } from "../../i18n/index.js";
import type { ScreenPoint } from "../../model/model.js";
import { knotLabel, pointLabel, pointsNeededHint, segmentLabel } from "../labels.js";
import {
  type Candidate,
  candidatesAround,
  LabelPlacer,
  type PlacedLabel,
  textHeight,
  textWidth,
} from "../placement.js";
import { knotGroupLabel } from "../spans.js";
import { dataPointLabel } from "../spline-labels.js";
import { drawCaption } from "./caption.js";
import { type Frame, type Layer, segmentColor } from "./frame.js";
import { generalKnotEnds } from "./general-curve.js";
import {
  awayFromPolyline,
  blockPolyline,
  centroidOf,
  screenPolyline,
  sub,
  unit,
  upward,
  type Vector,
} from "./label-geometry.js";
import {
  coincidentGroups,
  endGroups,
  LABEL_REACH,
  labelArea,
  labelsFit,
  OVERLAY_LABEL_AT,
} from "./label-groups.js";
import { NearestIndex } from "./nearest.js";
import { overlayColor } from "./overlay.js";
import { RENDER_SIZES } from "./sizes.js";

/** The figure's strings (numbers in its language); English when the state names none. */
const textOf = (f: Frame) => f.state.t ?? translator("en");

/** The placer of one frame and the labels placed so far. */
class LabelLayout {
  readonly frame: Frame;
  readonly placer: LabelPlacer;
  readonly lineHeight: number;
  readonly labels: { placed: PlacedLabel; colour: string; alpha: number }[] = [];
  /** The curve on screen (what point labels turn away from); empty without the curve layer. */
  curveScreen: ScreenPoint[] = [];
  /** Whether there is room to label every point, segment and knot (else only the ends). */
  readonly full: boolean;
  /** The canvas size (CSS px). */
  readonly bounds: { w: number; h: number };
  #nearCurve: NearestIndex | undefined;
  #nearPoint: NearestIndex | undefined;

  /** The index of the curve sample nearest to p (see `curveScreen`). */
  nearestOnCurve(p: ScreenPoint): number {
    this.#nearCurve ??= new NearestIndex(this.curveScreen);
    return this.#nearCurve.nearest(p);
  }
  /** The index of the control point nearest to p (on screen). */
  nearestPoint(p: ScreenPoint): number {
    this.#nearPoint ??= new NearestIndex(this.frame.screenPoints);
    return this.#nearPoint.nearest(p);
  }
  /** Whether a label at p could be on the canvas (its anchor is near enough). */
  onCanvas(p: ScreenPoint): boolean {
    return this.frame.vp.showsScreenPoint(p, LABEL_REACH);
  }

  constructor(frame: Frame) {
    this.frame = frame;
    const { vp } = frame;
    this.placer = new LabelPlacer(frame.fontSize, { x: 0, y: 0, w: vp.cssWidth, h: vp.cssHeight });
    this.lineHeight = textHeight(frame.fontSize);
    this.full = !frame.layers.labels || labelsFit(frame);
    this.bounds = { w: vp.cssWidth, h: vp.cssHeight };
  }

  width(text: string): number {
    return textWidth(text, this.frame.fontSize);
  }

  /** Places a label (see `LabelPlacer.place`); one whose anchor is off the canvas is left out. */
  put(text: string, candidates: Candidate[], colour: string, alpha = 1, force = false): void {
    const vp = this.frame.vp;
    const near = candidates.filter((c) => vp.showsScreenPoint(c, this.width(text)));
    if (near.length === 0) return;
    const placed = this.placer.place(text, near, force);
    if (placed) this.labels.push({ placed, colour, alpha });
  }

  /** Candidates around an anchor at gap, then further out (for labels that must be drawn). */
  rings(anchor: Vector, d: Vector, text: string, gap: number): Candidate[] {
    const w = this.width(text);
    return [0, 10, 22].flatMap((extra) =>
      candidatesAround(anchor, d.x, d.y, w, this.lineHeight, gap + extra),
    );
  }
}

/** Reserves what labels must not cover: points, knots, the curve, overlays, Q(u), the hint. */
function blockScene(l: LabelLayout): void {
  const f = l.frame;
  const { placer } = l;
  const { curve, overlay } = f.state;
  const near = labelArea(f, l.full);
  for (const p of f.screenPoints) {
    if (near && !near(p)) continue;
    placer.blockDisc(p.x, p.y, RENDER_SIZES.pointRadius + 2);
  }
  const { bezier } = f;
  for (let k = 0; bezier && k < f.knotCount; k++) {
    const p = f.flatToScreen(bezier, 3 * k);
    placer.blockDisc(p.x, p.y, RENDER_SIZES.knotRadius + 1);
  }
  const general = f.generalSamples;
  for (let e = 0; general && e < generalKnotEnds(f); e++) {
    const p = f.flatToScreen(general.samples, e * general.perSpan);
    placer.blockDisc(p.x, p.y, RENDER_SIZES.knotRadius + 4);
  }
  if (curve && f.layers.curve && f.layers.labels && f.segmentCount > 0 && l.full && f.drawsStatic) {
    const samples = curve.sample(RENDER_SIZES.labelCurveSamples);
    l.curveScreen = screenPolyline(samples, (p) => f.toScreen(p));
    blockPolyline(placer, l.curveScreen, RENDER_SIZES.curveWidth + 1, l.bounds);
  }
  for (const path of (f.drawsDynamic && overlay) || []) {
    const line = screenPolyline(path.points, (p) => f.toScreen(p));
    const width = path.width ?? RENDER_SIZES.overlayWidth;
    if (line.length > 1) blockPolyline(placer, line, Math.max(2, width / 2 + 1.5), l.bounds);
  }
  const construction = f.drawsDynamic ? f.deBoor : undefined;
  for (let r = 0; construction && r <= construction.last; r++) {
    const level = construction.levels[r].map(([x, y]) => f.toScreen({ x, y }));
    if (level.length > 1) blockPolyline(placer, level, 3, l.bounds);
    for (const p of level) placer.blockDisc(p.x, p.y, RENDER_SIZES.deBoorPointRadius + 2);
  }
  const current = f.drawsDynamic ? f.current : undefined;
  if (current) {
    for (const line of current.weightLines)
      blockPolyline(placer, [line.p, current.q], line.width, l.bounds);
    for (const a of current.arrows) blockPolyline(placer, [current.q, a.tip], 3, l.bounds);
    placer.blockDisc(current.q.x, current.q.y, 8);
  }
  const { points, closed, hint } = f.state;
  const hintText =
    hint ?? (curve || !f.drawsStatic ? "" : pointsNeededHint(points.length, closed, textOf(f)));
  if (hintText) {
    const room = Math.max(1, f.vp.cssWidth - 30);
    const width = l.width(hintText) + 12;
    const rows = Math.ceil(width / room);
    placer.block({ x: 12, y: 10, w: Math.min(width, room), h: rows * l.lineHeight + 4 });
  }
}

/** The weights caption, in the corner where it covers least, never over a handle or Q(u). */
function placeCaption(l: LabelLayout): void {
  const f = l.frame;
  const weights = f.current?.weights;
  if (!f.current || !weights) return;
  const { u, q } = f.current;
  let sum = 0;
  for (const w of weights.weights) sum += w;
  const { num } = textOf(f);
  const where = `u = ${num(u, 2)} (${segmentLabel(weights.segment)}, t = ${num(weights.t, 2)})`;
  const oneLine = `Q(u) = Σ wᵢ Pᵢ, ${where}`;
  const total = `Σ wᵢ = ${num(sum, 3)}`;
  // Two layouts, wide (two lines) where the figure has room for it, and tall (three short lines).
  const layouts = [
    ...(l.width(oneLine) <= 0.45 * f.vp.cssWidth ? [[oneLine, total]] : []),
    ["Q(u) = Σ wᵢ Pᵢ", where, total],
  ];
  const keepClear = [...f.screenPoints, q];
  drawCaption(f.ctx, l.placer, layouts, l.lineHeight, f.vp, f.theme, keepClear);
}

/** Point labels ("P₂ = P₃ = P₄" for coincident points), away from the curve; always drawn. */
function placePointLabels(l: LabelLayout): void {
  const f = l.frame;
  if (!f.layers.labels) return;
  const screen = f.screenPoints;
  const centroid = centroidOf(screen);
  // Only points near the canvas get labels (and so do the points coinciding with them, which
  // are within 0.5 world units of them).
  const reach = (p: ScreenPoint) => f.vp.showsScreenPoint(p, LABEL_REACH + f.vp.scale);
  const groups = l.full
    ? coincidentGroups(f.state.points, (i) => reach(screen[i]))
    : endGroups(screen.length);
  for (const group of groups) {
    const p = screen[group[0]];
    if (!l.onCanvas(p)) continue;
    const general = typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__;
    const text = group.map(general && f.interpolate ? dataPointLabel : pointLabel).join(" = ");
    const d = l.curveScreen.length
      ? awayFromPolyline(p, l.curveScreen, (q) => l.nearestOnCurve(q as ScreenPoint))
      : sub(p, centroid);
    l.put(text, l.rings(p, d, text, RENDER_SIZES.pointRadius + 3), f.theme.text, 1, true);
  }
}

/** Q(u) beside the curve's normal, and the derivative labels beyond each arrow's tip. */
function placeCurrentLabels(l: LabelLayout): void {
  const f = l.frame;
  const { curve } = f.state;
  const current = f.current;
  if (!current || !curve) return;
  const { q } = current;
  const t = curve.derivativeAt(current.u, 1);
  const n = upward({ x: t[1], y: -t[0] });
  l.put("Q(u)", l.rings(q, n, "Q(u)", 9), f.theme.text, 1, true);
  for (const a of current.arrows)
    l.put(a.label, l.rings(a.tip, sub(a.tip, q), a.label, 4), a.colour, 1, true);
}

/** The weights, by the middle of their lines, on either side (skipped where there is no room). */
function placeWeightLabels(l: LabelLayout): void {
  const f = l.frame;
  const current = f.current;
  if (!current) return;
  const { q } = current;
  for (const line of current.weightLines) {
    const text = textOf(f).num(line.weight, 3);
    const d = sub(line.p, q);
    const len = Math.hypot(d.x, d.y);
    if (len < 1e-9) continue;
    const n = { x: -d.y / len, y: d.x / len };
    const w = l.width(text);
    const off = line.width / 2 + 3 + Math.abs(n.x) * (w / 2) + Math.abs(n.y) * (l.lineHeight / 2);
    const candidates: Candidate[] = [];
    for (const s of [0.5, 0.38, 0.62, 0.27, 0.73]) {
      const m = { x: q.x + s * d.x, y: q.y + s * d.y };
      for (const side of [1, -1])
        candidates.push({ x: m.x + side * n.x * off, y: m.y + side * n.y * off });
    }
    // A short line has no room beside it: try beyond its control point, away from Q(u).
    candidates.push(
      ...candidatesAround(line.p, d.x, d.y, w, l.lineHeight, RENDER_SIZES.pointRadius + 4),
    );
    l.put(text, candidates, f.theme.text);
  }
}

/** Overlay labels next to their path: the host asked for them, so drawn where they collide least. */
function placeOverlayLabels(l: LabelLayout): void {
  const f = l.frame;
  for (const path of f.state.overlay ?? []) {
    const count = path.points.length / 2;
    if (!path.label || count === 0) continue;
    const w = l.width(path.label);
    const candidates: Candidate[] = [];
    for (const s of OVERLAY_LABEL_AT) {
      const j = Math.min(count - 1, Math.round(s * (count - 1)));
      const p = f.flatToScreen(path.points, j);
      const a = f.flatToScreen(path.points, Math.max(0, j - 1));
      const b = f.flatToScreen(path.points, Math.min(count - 1, j + 1));
      const n = upward({ x: b.y - a.y, y: a.x - b.x });
      candidates.push(...candidatesAround(p, n.x, n.y, w, l.lineHeight, 4));
    }
    l.put(path.label, candidates, overlayColor(path.color, f.theme), 1, true);
  }
}

/** Segment labels Q₃… by each segment's middle, on the outside of its bend. */
function placeSegmentLabels(l: LabelLayout): void {
  const f = l.frame;
  const { curve } = f.state;
  if (!curve || !f.layers.curve || !f.layers.labels || f.segmentCount === 0 || !l.full) return;
  const quarters = curve.sample(4); // u = 0, ¼, ½, …
  const gap = RENDER_SIZES.labelGap;
  const { spans } = f;
  for (let k = 0; k < f.segmentCount; k++) {
    if (!l.onCanvas(f.flatToScreen(quarters, 4 * k + 2))) continue;
    // A general curve's span k is Q_i after its last point P_i (the notes' name for degree 3).
    const general = f.general && spans;
    const text = general ? spans.label(k) : segmentLabel(k);
    const w = l.width(text);
    const own = general ? spans.pointsOf(k) : curve.segmentPointIndices(k);
    const inner = centroidOf(own.map((i) => f.curvePoints[i]));
    const candidates: Candidate[] = [];
    for (const j of [2, 1, 3]) {
      const a = f.flatToScreen(quarters, 4 * k + j - 1);
      const m = f.flatToScreen(quarters, 4 * k + j);
      const b = f.flatToScreen(quarters, 4 * k + j + 1);
      let n = unit({ x: -(b.y - a.y), y: b.x - a.x });
      if ((m.x - inner.x) * n.x + (m.y - inner.y) * n.y < 0) n = { x: -n.x, y: -n.y };
      const off = gap + Math.abs(n.x) * (w / 2) + Math.abs(n.y) * (l.lineHeight / 2);
      candidates.push({ x: m.x + n.x * off, y: m.y + n.y * off });
      candidates.push({ x: m.x - n.x * off, y: m.y - n.y * off });
    }
    const dimmed = f.emphasised && !f.emphasised.has(k);
    l.put(text, candidates, segmentColor(f.theme, f.layers, k), dimmed ? 0.5 : 1);
  }
}

/** A general curve's knot labels at the span ends ("t₂ = t₃" for a repeated knot). */
function placeGeneralKnotLabels(l: LabelLayout): void {
  const f = l.frame;
  const g = f.generalSamples;
  // As the uniform curve's knot labels: none beyond the label budget (#20: 10,000 general knots
  // placed one by one were a 4-second task).
  if (!f.layers.labels || !g || !l.full) return;
  for (let e = 0; e < generalKnotEnds(f); e++) {
    const p = f.flatToScreen(g.samples, e * g.perSpan);
    const text = knotGroupLabel(g.spans.knotsAt(e));
    if (!l.onCanvas(p)) continue;
    const near = l.nearestPoint(p);
    const d = near >= 0 ? sub(p, f.screenPoints[near]) : { x: 1, y: 1 };
    const gap = RENDER_SIZES.knotRadius + 4;
    l.put(text, candidatesAround(p, d.x, d.y, l.width(text), l.lineHeight, gap), f.theme.text, 0.8);
  }
}

/** Knot labels t₃…, away from the nearest control point. */
function placeKnotLabels(l: LabelLayout): void {
  const f = l.frame;
  if (f.general) {
    placeGeneralKnotLabels(l);
    return;
  }
  const { bezier } = f;
  if (!f.layers.labels || f.knotCount === 0 || !bezier || !l.full) return;
  for (let k = 0; k < f.knotCount; k++) {
    const p = f.flatToScreen(bezier, 3 * k);
    const text = knotLabel(k);
    if (!l.onCanvas(p)) continue;
    const near = l.nearestPoint(p);
    const d = near >= 0 ? sub(p, f.screenPoints[near]) : { x: 1, y: 1 };
    const gap = RENDER_SIZES.knotRadius + 3;
    l.put(text, candidatesAround(p, d.x, d.y, l.width(text), l.lineHeight, gap), f.theme.text, 0.8);
  }
}

export const labelsLayer: Layer = {
  name: "labels",
  draw(f) {
    // A dynamic pass has labels only for the current point and the overlay.
    if (!f.drawsStatic && !f.current && !f.state.overlay?.some((p) => p.label)) return;
    const l = new LabelLayout(f);
    blockScene(l);
    // In this order: what is placed first gets the best place.
    if (f.drawsDynamic) placeCaption(l);
    if (f.drawsStatic) placePointLabels(l);
    if (f.drawsDynamic) {
      placeCurrentLabels(l);
      placeWeightLabels(l);
      placeOverlayLabels(l);
    }
    if (f.drawsStatic) {
      placeSegmentLabels(l);
      placeKnotLabels(l);
    }
    const { ctx } = f;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (const { placed, colour, alpha } of l.labels) {
      ctx.globalAlpha = alpha;
      ctx.fillStyle = colour;
      ctx.fillText(placed.text, placed.x, placed.y);
    }
    ctx.globalAlpha = 1;
    if (f.state.hint && f.drawsStatic) {
      ctx.fillStyle = f.theme.text;
      ctx.textAlign = "left";
      ctx.textBaseline = "top";
      ctx.fillText(f.state.hint, 12, 12);
    }
  },
};
