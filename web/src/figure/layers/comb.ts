/**
 * The curvature comb, in the CAD convention: from each curve sample a tooth of length ∝ |κ|
 * along the normal, on the side AWAY from the centre of curvature (the core's teeth point
 * towards it; a negative scale turns them round), and the envelope through the tips.
 *
 * Outward teeth fan out, so they do not cross where the curve bends one way; at an inflection
 * they change sides with length 0. One scale for the whole comb keeps it proportional (no tooth
 * is cut off, so a C² join shows as a smooth envelope, never as a jump): the 90th percentile of
 * |κ| gets `combTooth`, no tooth is longer than `combMaxTooth`, and the scale shrinks further if
 * two neighbouring teeth would still cross (a sharp bend between two samples).
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { Frame, Layer } from "./frame.js";
import { Pen, strokePath, strokeThin, tracePolyline } from "./path.js";
import { count, RENDER_BUDGET, RENDER_SIZES } from "./sizes.js";

/** Tooth j of unit teeth `[x, y, tipX, tipY, …]`: its base and direction (length |κ|). */
function tooth(unit: ArrayLike<number>, j: number): [number, number, number, number] {
  const i = 4 * j;
  return [unit[i], unit[i + 1], unit[i + 2] - unit[i], unit[i + 3] - unit[i + 1]];
}

/** Whether the closed line segments p0p1 and q0q1 share a point (touching counts). */
export function segmentsCross(
  p0: readonly number[],
  p1: readonly number[],
  q0: readonly number[],
  q1: readonly number[],
): boolean {
  return crosses(p0[0], p0[1], p1[0], p1[1], q0[0], q0[1], q1[0], q1[1]);
}

/** `segmentsCross` on plain numbers (no arrays: it runs for every pair of teeth, many times). */
function crosses(
  p0x: number,
  p0y: number,
  p1x: number,
  p1y: number,
  q0x: number,
  q0y: number,
  q1x: number,
  q1y: number,
): boolean {
  // Boxes apart: no common point (most neighbouring teeth, at once).
  if (
    Math.max(p0x, p1x) < Math.min(q0x, q1x) ||
    Math.max(q0x, q1x) < Math.min(p0x, p1x) ||
    Math.max(p0y, p1y) < Math.min(q0y, q1y) ||
    Math.max(q0y, q1y) < Math.min(p0y, p1y)
  )
    return false;
  const orient = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number) =>
    Math.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  const o1 = orient(p0x, p0y, p1x, p1y, q0x, q0y);
  const o2 = orient(p0x, p0y, p1x, p1y, q1x, q1y);
  const o3 = orient(q0x, q0y, q1x, q1y, p0x, p0y);
  const o4 = orient(q0x, q0y, q1x, q1y, p1x, p1y);
  if (o1 !== o2 && o3 !== o4 && o1 !== 0 && o2 !== 0 && o3 !== 0 && o4 !== 0) return true;
  const on = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number) =>
    Math.min(ax, bx) <= cx &&
    cx <= Math.max(ax, bx) &&
    Math.min(ay, by) <= cy &&
    cy <= Math.max(ay, by);
  return (
    (o1 === 0 && on(p0x, p0y, p1x, p1y, q0x, q0y)) ||
    (o2 === 0 && on(p0x, p0y, p1x, p1y, q1x, q1y)) ||
    (o3 === 0 && on(q0x, q0y, q1x, q1y, p0x, p0y)) ||
    (o4 === 0 && on(q0x, q0y, q1x, q1y, p1x, p1y))
  );
}

/** Whether any two neighbouring teeth cross at `scale` (teeth of length 0 never do). */
export function neighbouringTeethCross(unit: ArrayLike<number>, scale: number): boolean {
  const count = unit.length / 4;
  for (let j = 0; j + 1 < count; j++) {
    const i = 4 * j;
    const ax = unit[i];
    const ay = unit[i + 1];
    const adx = unit[i + 2] - ax;
    const ady = unit[i + 3] - ay;
    const bx = unit[i + 4];
    const by = unit[i + 5];
    const bdx = unit[i + 6] - bx;
    const bdy = unit[i + 7] - by;
    if (Math.hypot(bx - ax, by - ay) < 1e-9) continue; // a closed curve's last sample is its first
    if (Math.hypot(adx, ady) * scale < 1e-9 || Math.hypot(bdx, bdy) * scale < 1e-9) continue;
    const ex = ax + scale * adx;
    const ey = ay + scale * ady;
    if (crosses(ax, ay, ex, ey, bx, by, bx + scale * bdx, by + scale * bdy)) return true;
  }
  return false;
}

/**
 * The one scale for a comb of unit teeth (length |κ| each): the 90th percentile of |κ| becomes
 * `typical` long, the longest tooth at most `longest`, and it halves (up to 30 times) while two
 * neighbouring teeth cross. 0 for a straight curve.
 */
export function combScale(unit: ArrayLike<number>, typical: number, longest: number): number {
  const sorted = new Float64Array(unit.length / 4);
  for (let j = 0; j < sorted.length; j++) {
    const i = 4 * j;
    sorted[j] = Math.hypot(unit[i + 2] - unit[i], unit[i + 3] - unit[i + 1]);
  }
  if (sorted.length === 0) return 0;
  sorted.sort();
  const p90 = sorted[Math.floor(0.9 * (sorted.length - 1))];
  const max = sorted[sorted.length - 1];
  if (!(max > 1e-12)) return 0;
  let scale = Math.min(p90 > 1e-12 ? typical / p90 : Number.POSITIVE_INFINITY, longest / max);
  for (let k = 0; k < 30 && neighbouringTeethCross(unit, scale); k++) scale /= 2;
  return scale;
}

/**
 * A general curve's unit teeth (its `curvatureComb` is the uniform cubic curve's): at the same
 * parameters as its samples, κ(u) from `curvatureAt` along the right normal of `derivativeAt`,
 * that is away from the centre of curvature (the CAD convention, as the uniform comb's scale −1).
 */
function generalUnitTeeth(f: Frame): Float64Array {
  const { curve } = f.state;
  const spans = f.spans;
  if (!curve || !spans) return new Float64Array(0);
  const per = RENDER_SIZES.combSamplesPerSegment;
  const out = new Float64Array(4 * (spans.count * per + 1));
  let j = 0;
  for (let k = 0; k < spans.count; k++) {
    const a = spans.ends[k];
    const b = spans.ends[k + 1];
    for (let i = 0; i < per || (k === spans.count - 1 && i === per); i++) {
      const u = i === per ? b : a + (i / per) * (b - a);
      const [x, y] = curve.pointAt(u);
      const [dx, dy] = curve.derivativeAt(u, 1);
      const speed = Math.hypot(dx, dy);
      const kappa = speed > 0 ? curve.curvatureAt(u) : 0;
      out.set([x, y, x + (kappa * dy) / (speed || 1), y - (kappa * dx) / (speed || 1)], 4 * j++);
    }
  }
  return out;
}

/** The comb scale the last static (or whole) draw of each curve used. */
const staticScales = new WeakMap<BSplineCurve, number>();

export const combLayer: Layer = {
  name: "comb",
  draw(f) {
    const { curve, closed } = f.state;
    if (!curve || !f.layers.comb || f.segmentCount === 0) return;
    const { ctx, vp, theme } = f;
    const teeth = f.segmentCount * RENDER_SIZES.combSamplesPerSegment + 1;
    if (teeth > RENDER_BUDGET.combTeeth) {
      f.note(
        `Curvature comb: not drawn (${count(teeth)} teeth; drawn up to ${count(RENDER_BUDGET.combTeeth)})`,
      );
      return;
    }
    // Scale −1: unit teeth of length |κ| pointing away from the centre of curvature.
    const unit = f.general
      ? generalUnitTeeth(f)
      : curve.curvatureComb(RENDER_SIZES.combSamplesPerSegment, -1);
    // One scale for the whole comb: a dynamic pass (a drag) keeps the static pass's, so the
    // teeth it redraws match the kept ones, and it costs nothing per frame.
    const dynamic = f.state.part?.kind === "dynamic";
    const kept = dynamic ? staticScales.get(curve) : undefined;
    const scale = kept ?? combScale(unit, RENDER_SIZES.combTooth, RENDER_SIZES.combMaxTooth);
    if (!dynamic) staticScales.set(curve, scale);
    if (!(scale > 0)) return; // straight: no teeth
    // Every `stride`-th tooth is drawn (and the last), so that at most about
    // `combDrawnTeeth` are; the scale above came from all of them, so none of these cross.
    const all = unit.length / 4;
    const stride = Math.max(1, Math.ceil(all / RENDER_BUDGET.combDrawnTeeth));
    const drawn: number[] = [];
    for (let j = 0; j < all; j += stride) drawn.push(j);
    if (drawn[drawn.length - 1] !== all - 1) drawn.push(all - 1);
    const tips = new Float64Array(2 * drawn.length);
    const pen = new Pen(ctx, vp);
    ctx.beginPath();
    const spp = RENDER_SIZES.combSamplesPerSegment;
    const segmentOf = (tooth: number) => Math.min(Math.floor(tooth / spp), f.segmentCount - 1);
    drawn.forEach((j, d) => {
      const [x, y, dx, dy] = tooth(unit, j);
      tips[2 * d] = x + scale * dx;
      tips[2 * d + 1] = y + scale * dy;
      if (!f.showsSegment(segmentOf(j))) return;
      pen.down = false;
      pen.segment(
        vp.screenX(x),
        vp.screenY(y),
        vp.screenX(tips[2 * d]),
        vp.screenY(tips[2 * d + 1]),
      );
    });
    // A long figure draws 1-px lines (as its polygon and curve): wide ones cost seconds there.
    const stroke = f.thin ? strokeThin : strokePath;
    stroke(ctx, { color: theme.comb, width: 1, alpha: 0.7 });
    ctx.beginPath();
    const skip = f.state.part
      ? (edge: number) => !f.showsSegment(segmentOf(drawn[edge]))
      : undefined;
    tracePolyline(ctx, vp, tips, closed && !skip, skip);
    stroke(ctx, { color: theme.comb, width: f.thin ? 1 : 1.5 });
  },
};
