/**
 * Names used by the UI, in the lecture notes' notation: points P₀…P_m, segments Q₃…Q_m (segment k,
 * 0-based, is Q_{k+3}), knots t₃… (knot k, at u = k, is t_{k+3}); and the figure's sentences,
 * in the language of a {@link Translator} (English by default).
 * @module
 */

import type { BSplineCurve } from "../curve/bspline-curve.js";
import { type Translator, translator } from "../i18n/index.js";
import { minimumPoints, subscript } from "../model/model.js";

export { subscript };

/** The default (English) strings. */
const EN = translator("en");

/** "P₀" for index 0. */
export function pointLabel(i: number): string {
  return `P${subscript(i)}`;
}
/** "Q₃" for segment 0. */
export function segmentLabel(k: number): string {
  return `Q${subscript(k + 3)}`;
}
/** "t₃" for the knot at u = 0. */
export function knotLabel(k: number): string {
  return `t${subscript(k + 3)}`;
}

/** The accessible name of a point handle, e.g. "Control point P0 at (120, 45)" (ASCII digits). */
export function handleName(i: number, p: { x: number; y: number }, t: Translator = EN): string {
  const position = `(${t.int(p.x)}${t("number.pairSeparator")}${t.int(p.y)})`;
  return t("figure.handle", { index: String(i), position });
}

/**
 * The hint shown while there are too few points, or "" when there are enough:
 * "Add 2 more points to see the first segment Q₃".
 */
export function pointsNeededHint(count: number, closed: boolean, t: Translator = EN): string {
  const missing = minimumPoints(closed) - count;
  if (missing <= 0) return "";
  return t.plural(closed ? "figure.hint.closed" : "figure.hint.open", missing);
}

/** The canvas' accessible name: "Open uniform cubic B-spline: 7 control points, 4 segments (Q₃…Q₆)". */
export function figureDescription(
  points: number,
  segments: number,
  closed: boolean,
  t: Translator = EN,
): string {
  const range = segments > 0 ? ` (${segmentLabel(0)}…${segmentLabel(segments - 1)})` : "";
  return t(closed ? "figure.description.closed" : "figure.description.open", {
    points: t.plural("count.points", points),
    segments: t.plural("count.segments", segments),
    range,
  });
}

/** What a selection shows, for the live region: "P₄ selected: it shapes Q₄, Q₅, Q₆, Q₇." */
export function selectionMessage(
  selection: { kind: "point" | "segment"; index: number },
  curve: Pick<BSplineCurve, "segmentsAffectedBy" | "segmentPointIndices"> | undefined,
  t: Translator = EN,
): string {
  const { kind, index } = selection;
  if (kind === "point") {
    const segs = curve ? curve.segmentsAffectedBy(index) : [];
    const point = pointLabel(index);
    return segs.length
      ? t("figure.selected.pointShapes", { point, segments: segs.map(segmentLabel).join(", ") })
      : t("figure.selected.point", { point });
  }
  if (!curve) return "";
  const points = curve.segmentPointIndices(index).map(pointLabel).join(", ");
  return t("figure.selected.segment", { segment: segmentLabel(index), points });
}
