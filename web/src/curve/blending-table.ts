/**
 * The four uniform cubic blending functions sampled on a grid of t ∈ [0, 1], computed by the core
 * once per grid size (they never change) and shared by every blending-function panel.
 * @module
 */
import { blendingFunctions } from "./bspline-curve.js";

const tables = new Map<number, readonly Float64Array[]>();

/** Row j holds B_j(s / samples) for s = 0 … samples (B₀ = B_{i−3} … B₃ = B_i). Needs the core. */
export function blendingTable(samples: number): readonly Float64Array[] {
  const cached = tables.get(samples);
  if (cached) return cached;
  const rows = [0, 1, 2, 3].map(() => new Float64Array(samples + 1));
  for (let s = 0; s <= samples; s++) {
    const w = blendingFunctions(s / samples);
    for (let j = 0; j < 4; j++) rows[j][s] = w[j];
  }
  tables.set(samples, rows);
  return rows;
}
