/** Dots at the sample step δ, computed by the selected method (`curve.sample`). @module */
import type { Layer } from "./frame.js";
import { circle } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

export const samplesLayer: Layer = {
  name: "samples",
  draw(f) {
    const { curve, samplesPerSegment, sampleMethod } = f.state;
    if (!curve || !f.layers.samples || f.segmentCount === 0) return;
    const samples = curve.sample(samplesPerSegment, { method: sampleMethod });
    f.ctx.fillStyle = f.theme.text;
    for (let j = 0; j < samples.length / 2; j++) {
      const p = f.flatToScreen(samples, j);
      circle(f.ctx, p.x, p.y, RENDER_SIZES.sampleRadius);
      f.ctx.fill();
    }
  },
};
