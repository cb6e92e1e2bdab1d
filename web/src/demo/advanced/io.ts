/**
 * Advanced mode in the JSON export and import (#9): the fields `degree`, `knots`, `weights`
 * and `interpolate` next to `points` and `closed`, written only for a curve other than the
 * notes' uniform cubic one. On import a malformed field is ignored and named; a file without
 * them is the notes' curve of its points.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { DEGREE_RANGE, knotOk, MAX_KNOTS, MAX_POINTS, weightOk } from "../page/state-limits.js";
import { type SplineState, UNIFORM_SPLINE } from "./state.js";

/** The fields to add to an exported file. */
export function splineFields(s: SplineState): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  if (s.degree !== 3) out.degree = s.degree;
  if (s.knots) out.knots = [...s.knots];
  if (s.weights) out.weights = [...s.weights];
  if (s.interpolate) out.interpolate = true;
  return out;
}

const isNumbers = (v: unknown): v is number[] =>
  Array.isArray(v) && v.every((x) => typeof x === "number" && Number.isFinite(x));

/** The settings of an imported object (`data` as parsed), and what was ignored. */
export function readSplineFields(data: unknown): { spline: SplineState; problems: string[] } {
  const spline: SplineState = { ...UNIFORM_SPLINE };
  const problems: string[] = [];
  if (typeof data !== "object" || data === null || Array.isArray(data)) return { spline, problems };
  const o = data as Record<string, unknown>;
  if (o.degree !== undefined) {
    const d = o.degree;
    if (
      typeof d === "number" &&
      Number.isInteger(d) &&
      d >= DEGREE_RANGE.min &&
      d <= DEGREE_RANGE.max
    )
      spline.degree = d;
    else
      problems.push(t("advanced.state.degree", { value: JSON.stringify(d)?.slice(0, 20) ?? "?" }));
  }
  if (o.knots !== undefined && o.knots !== null) {
    // The limits of the link and the saved session, so that what is imported can be saved.
    if (isNumbers(o.knots) && o.knots.length <= MAX_KNOTS && o.knots.every(knotOk))
      spline.knots = [...o.knots];
    else problems.push(t("advanced.state.knots"));
  }
  if (o.weights !== undefined && o.weights !== null) {
    if (isNumbers(o.weights) && o.weights.length <= MAX_POINTS && o.weights.every(weightOk))
      spline.weights = [...o.weights];
    else problems.push(t("advanced.state.weights"));
  }
  if (o.interpolate !== undefined) {
    if (typeof o.interpolate === "boolean") spline.interpolate = o.interpolate;
    else problems.push(t("advanced.state.interpolate"));
  }
  return { spline, problems };
}
