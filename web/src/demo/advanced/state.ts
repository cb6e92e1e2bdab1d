/**
 * Advanced mode in the demo's link and saved session (#9): `a=1` advanced mode on, `deg=2` the
 * degree, `k=0,0,0,1,…` the knots, `w=1,0.7071…,…` the weights (full precision: the exact circle
 * needs its √½), `ip=1` interpolation. Pure functions: a field that is malformed is ignored and
 * named in `problems` (the page shows them); whether the values make a curve is the core's to
 * say, checked once at start-up by {@link checkSpline}.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { WorldPoint } from "../../model/model.js";
import { DEGREE_RANGE, knotOk, MAX_KNOTS, MAX_POINTS, weightOk } from "../page/state-limits.js";

/** The curve settings as the demo keeps them (`Figure.spline`'s shape). */
export interface SplineState {
  degree: number;
  knots: number[] | null;
  weights: number[] | null;
  interpolate: boolean;
}

/** What advanced mode adds to the demo's state. */
export interface AdvancedState {
  /** Advanced mode on. */
  advanced?: boolean;
  /** Absent: the notes' uniform cubic curve. */
  spline?: SplineState;
}

export const UNIFORM_SPLINE: Readonly<SplineState> = Object.freeze({
  degree: 3,
  knots: null,
  weights: null,
  interpolate: false,
});
export { DEGREE_RANGE, MAX_ABS_KNOT, MAX_KNOTS, WEIGHT_RANGE } from "../page/state-limits.js";

/**
 * What of the settings a link cannot hold (the limits {@link readAdvancedKey} reads with): the
 * page does not write a state that has any.
 */
export function splineLimitProblems(sp: SplineState | undefined): string[] {
  if (!sp) return [];
  const problems: string[] = [];
  if (!Number.isInteger(sp.degree) || sp.degree < DEGREE_RANGE.min || sp.degree > DEGREE_RANGE.max)
    problems.push(t("advanced.state.degree", { value: JSON.stringify(String(sp.degree)) }));
  if (sp.knots && (sp.knots.length > MAX_KNOTS || !sp.knots.every(knotOk)))
    problems.push(t("advanced.state.knots"));
  if (sp.weights && (sp.weights.length > MAX_POINTS || !sp.weights.every(weightOk)))
    problems.push(t("advanced.state.weights"));
  return problems;
}

/** The hash parts for advanced mode (none while it is off and the curve is the notes'). */
export function encodeAdvanced(s: AdvancedState): string[] {
  const parts: string[] = [];
  if (s.advanced) parts.push("a=1");
  const sp = s.spline;
  if (!sp) return parts;
  if (sp.degree !== 3) parts.push(`deg=${sp.degree}`);
  if (sp.knots) parts.push(`k=${sp.knots.map(String).join(",")}`);
  if (sp.weights) parts.push(`w=${sp.weights.map(String).join(",")}`);
  if (sp.interpolate) parts.push("ip=1");
  return parts;
}

function numberList(text: string, max: number): number[] | undefined {
  const items = text.split(",");
  if (text.trim() === "" || items.length > max) return undefined;
  const out = items.map((v) => (v.trim() === "" ? Number.NaN : Number(v)));
  return out.every(Number.isFinite) ? out : undefined;
}

/**
 * Reads one hash key of advanced mode into `s` (true if the key is one of them); a malformed
 * value leaves `s` as it was and adds a line to `problems`.
 */
export function readAdvancedKey(
  key: string,
  value: string,
  s: AdvancedState,
  problems: string[],
): boolean {
  const spline = () => {
    s.spline ??= { ...UNIFORM_SPLINE };
    return s.spline;
  };
  switch (key) {
    case "a":
      s.advanced = value === "1" || value === "true";
      return true;
    case "deg": {
      const d = Number(value);
      if (Number.isInteger(d) && d >= DEGREE_RANGE.min && d <= DEGREE_RANGE.max)
        spline().degree = d;
      else problems.push(t("advanced.state.degree", { value: JSON.stringify(value.slice(0, 20)) }));
      return true;
    }
    case "k": {
      const knots = numberList(value, MAX_KNOTS);
      if (knots?.every(knotOk)) spline().knots = knots;
      else problems.push(t("advanced.state.knots"));
      return true;
    }
    case "w": {
      const weights = numberList(value, MAX_POINTS);
      if (weights?.every(weightOk)) spline().weights = weights;
      else problems.push(t("advanced.state.weights"));
      return true;
    }
    case "ip":
      if (value === "1") spline().interpolate = true;
      return true;
    default:
      return false;
  }
}

/**
 * Whether the saved settings make a curve of the saved points: `build` (the core) throws its
 * own error for what it rejects. Returns the settings to use (the uniform cubic curve when they
 * do not) and adds the reason to `problems`.
 */
export function checkSpline(
  points: readonly WorldPoint[],
  closed: boolean,
  spline: SplineState | undefined,
  build: (points: readonly WorldPoint[], closed: boolean, s: SplineState) => { free(): void },
  problems: string[],
): SplineState | undefined {
  if (!spline) return undefined;
  try {
    build(points, closed, spline).free();
    return spline;
  } catch (e) {
    problems.push(t("advanced.state.curve", { reason: (e as Error).message }));
    return undefined;
  }
}
