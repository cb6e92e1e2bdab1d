/** Dots at the sample step δ, computed by the selected method (`curve.sample`). @module */
import type { Layer } from "./frame.js";
import { fillDots } from "./path.js";
import { count, RENDER_BUDGET, RENDER_SIZES } from "./sizes.js";

export const samplesLayer: Layer = {
  name: "samples",
  draw(f) {
    const { curve, samplesPerSegment, sampleMethod } = f.state;
    if (!curve || !f.layers.samples || f.segmentCount === 0) return;
    const total = f.segmentCount * samplesPerSegment + 1;
    if (total > RENDER_BUDGET.samples) {
      f.note(
        `Samples: not drawn (${count(total)} points; drawn up to ${count(RENDER_BUDGET.samples)})`,
      );
      return;
    }
    const samples = curve.sample(samplesPerSegment, { method: sampleMethod });
    const segmentOf = (j: number) =>
      Math.min(Math.floor(j / samplesPerSegment), f.segmentCount - 1);
    const at = (j: number) =>
      f.showsSegment(segmentOf(j)) ? f.flatToScreen(samples, j) : undefined;
    fillDots(f.ctx, f.vp, samples.length / 2, at, RENDER_SIZES.sampleRadius, f.theme.text);
  },
};
