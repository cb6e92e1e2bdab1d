/**
 * The limits of the demo's state, one set for every direction: what the link and the saved
 * session hold (state.ts writes nothing beyond them and reads nothing beyond them), what a JSON
 * import accepts (io.ts, advanced/io.ts) and advanced mode's settings (advanced/state.ts). A module
 * of its own, imported by all of them, so that no import cycle leaves one undefined.
 * @module
 */

import { MAX_FIGURE_POINTS } from "../../curve/limits.js";
import { CORE_LIMITS } from "../../generated/core-abi.js";

export const SAMPLE_STEP_RANGE = { min: 0.01, max: 0.5 } as const;
export const SPEED_RANGE = { min: 0.05, max: 4 } as const;
/** Coordinates beyond this are not read (a link or import is not trusted) nor written. */
export const MAX_COORDINATE = 100_000;
/** The most points a link, a saved session or an import may hold: what a figure holds. */
export const MAX_POINTS = MAX_FIGURE_POINTS;
/** The degrees of advanced mode's Degree menu. */
export const DEGREE_RANGE = { min: 1, max: 7 } as const;
/** More knots than this are not read (n + degree + 1 for the most points). */
export const MAX_KNOTS = MAX_POINTS + DEGREE_RANGE.max + 1;
export const MAX_ABS_KNOT = 1e6;
/** The weights the core accepts (generated from the core's MIN_WEIGHT and MAX_WEIGHT). */
export const WEIGHT_RANGE = { min: CORE_LIMITS.minWeight, max: CORE_LIMITS.maxWeight } as const;

/** A knot a link holds (and an import accepts). */
export const knotOk = (t: number): boolean => Number.isFinite(t) && Math.abs(t) <= MAX_ABS_KNOT;
/** A weight a link holds (and an import accepts). */
export const weightOk = (w: number): boolean => w >= WEIGHT_RANGE.min && w <= WEIGHT_RANGE.max;
/**
 * The shortest knot span a link holds (and the page writes): every span is 0 (a repeated knot)
 * or at least this. Knots lie within ±{@link MAX_ABS_KNOT}, whose spacing of doubles is about
 * 1e-10, so every span that is not empty holds parameters of its own, and the core's derivatives
 * (up to the 7th, of degree 7) stay finite: a subnormal span such as 5e-324 never draws.
 */
export const MIN_KNOT_SPAN = 1e-9;
/** Whether every span of `knots` is empty or at least {@link MIN_KNOT_SPAN} (order is the core's). */
export function knotSpansOk(knots: readonly number[]): boolean {
  for (let i = 1; i < knots.length; i++) {
    const span = knots[i] - knots[i - 1];
    if (span !== 0 && Math.abs(span) < MIN_KNOT_SPAN) return false;
  }
  return true;
}
