/**
 * The brute-force picture of the notes: the sample points at step δ (computed by the selected
 * method, `curve.sample`) joined by straight lines, MoveTo at the first and LineTo at every
 * other. At δ = 0.25 or 0.5 the facets are plain to see over the exact curve.
 * @module
 */
import type { Layer } from "./frame.js";
import { strokePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

export const polylineLayer: Layer = {
  name: "polyline",
  draw(f) {
    const { curve, samplesPerSegment, sampleMethod } = f.state;
    if (!curve || !f.layers.polyline || f.segmentCount === 0) return;
    const samples = curve.sample(samplesPerSegment, { method: sampleMethod });
    // A closed curve's last sample is its first: the polyline closes itself.
    strokePolyline(f.ctx, f.vp, samples, {
      color: f.theme.text,
      width: RENDER_SIZES.polylineWidth,
      alpha: 0.85,
    });
  },
};
