/**
 * The curvature comb: a tooth from each curve sample along the normal, length ∝ κ, and the
 * envelope through the tips. One `curvatureComb` call per frame: with scale 1 each tooth's length
 * is |κ|, and each drawn tooth is that unit tooth scaled so that the 90th percentile of |κ| is
 * `combTooth` long, capped at `combMaxTooth` (computed on the unit length, so nothing overflows).
 * @module
 */
import type { Frame, Layer } from "./frame.js";
import { Pen, strokePath, tracePolyline } from "./path.js";
import { count, RENDER_BUDGET, RENDER_SIZES } from "./sizes.js";

/** |κ| at the 90th percentile of the unit teeth `[x, y, tipX, tipY, …]`. */
function typicalCurvature(unit: Float64Array): number {
  const kappas: number[] = [];
  for (let j = 0; j < unit.length; j += 4)
    kappas.push(Math.hypot(unit[j + 2] - unit[j], unit[j + 3] - unit[j + 1]));
  kappas.sort((a, b) => a - b);
  return kappas[Math.floor(0.9 * (kappas.length - 1))] ?? 0;
}

/**
 * A general curve's unit teeth (its `curvatureComb` is the uniform cubic curve's): at the same
 * parameters as its samples, κ(u) from `curvatureAt` along the left normal of `derivativeAt`.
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
      out.set([x, y, x - (kappa * dy) / (speed || 1), y + (kappa * dx) / (speed || 1)], 4 * j++);
    }
  }
  return out;
}

export const combLayer: Layer = {
  name: "comb",
  draw(f) {
    const { curve } = f.state;
    if (!curve || !f.layers.comb || f.segmentCount === 0) return;
    const { ctx, vp, theme } = f;
    const teeth = f.segmentCount * RENDER_SIZES.combSamplesPerSegment + 1;
    if (teeth > RENDER_BUDGET.combTeeth) {
      f.note(
        `Curvature comb: not drawn (${count(teeth)} teeth; drawn up to ${count(RENDER_BUDGET.combTeeth)})`,
      );
      return;
    }
    const unit = f.general
      ? generalUnitTeeth(f)
      : curve.curvatureComb(RENDER_SIZES.combSamplesPerSegment, 1);
    const typical = typicalCurvature(unit);
    if (!(typical > 1e-12)) return; // straight: no teeth
    const scale = RENDER_SIZES.combTooth / typical;
    const tips = new Float64Array(unit.length / 2);
    const pen = new Pen(ctx, vp);
    const px = vp.scale;
    ctx.beginPath();
    const spp = RENDER_SIZES.combSamplesPerSegment;
    const segmentOf = (tooth: number) => Math.min(Math.floor(tooth / spp), f.segmentCount - 1);
    for (let j = 0; j < unit.length; j += 4) {
      const dx = unit[j + 2] - unit[j];
      const dy = unit[j + 3] - unit[j + 1];
      const length = Math.hypot(dx, dy);
      const stretch = length > 0 ? Math.min(scale * length, RENDER_SIZES.combMaxTooth) / length : 0;
      tips[j / 2] = unit[j] + stretch * dx;
      tips[j / 2 + 1] = unit[j + 1] + stretch * dy;
      if (!f.showsSegment(segmentOf(j / 4))) continue;
      pen.down = false;
      pen.segment(unit[j] * px, unit[j + 1] * px, tips[j / 2] * px, tips[j / 2 + 1] * px);
    }
    strokePath(ctx, { color: theme.comb, width: 1, alpha: 0.7 });
    ctx.beginPath();
    const skip = f.state.part ? (edge: number) => !f.showsSegment(segmentOf(edge)) : undefined;
    tracePolyline(ctx, vp, tips, false, skip);
    strokePath(ctx, { color: theme.comb, width: 1.5 });
  },
};
