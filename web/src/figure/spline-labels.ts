/**
 * The figure's words for curves other than the notes' uniform cubic one (#9): the canvas'
 * accessible name, the selection messages, the names of data points. Strings come from the
 * string tables (`i18n/`), in the language of the page.
 * @module
 */
import { resolveLocale, type StringKey, translator } from "../i18n/index.js";
import { subscript } from "../model/model.js";
import type { SpanGeometry } from "./spans.js";
import type { SplineSettings } from "./spline.js";

type Say = (key: StringKey, params?: Readonly<Record<string, string | number>>) => string;
let cached: { lang: string; say: Say } | undefined;

/** The translator for the page's language (`<html lang>`). */
export function pageSay(): Say {
  const lang = globalThis.document?.documentElement?.lang ?? "en";
  if (cached?.lang !== lang) cached = { lang, say: translator(resolveLocale(lang)) };
  return cached.say;
}

/** "D₀": data point j of an interpolation. */
export function dataPointLabel(j: number): string {
  return `D${subscript(j)}`;
}

/** The accessible name of a data point's handle: "Data point D3 at (120, 45)". */
export function dataHandleName(
  j: number,
  p: { x: number; y: number },
  say: Say = pageSay(),
): string {
  const r = (v: number) => {
    const x = Math.round(v);
    return Object.is(x, -0) ? 0 : x;
  };
  return say("advanced.figure.dataHandle", {
    index: String(j),
    x: String(r(p.x)),
    y: String(r(p.y)),
  });
}

/** The canvas' accessible name for a general curve or an interpolation. */
export function splineDescription(
  points: number,
  spans: number,
  closed: boolean,
  spline: SplineSettings,
  say: Say = pageSay(),
): string {
  if (spline.interpolate) {
    return say(
      closed
        ? "advanced.figure.describeInterpolationClosed"
        : "advanced.figure.describeInterpolation",
      {
        points: String(points),
        spans: String(spans),
      },
    );
  }
  return say(
    spline.weights
      ? closed
        ? "advanced.figure.describeRationalClosed"
        : "advanced.figure.describeRational"
      : closed
        ? "advanced.figure.describeClosed"
        : "advanced.figure.describe",
    { degree: String(spline.degree), points: String(points), spans: String(spans) },
  );
}

/** What a selection shows on a general curve, for the live region. */
export function spanSelectionMessage(
  selection: { kind: "point" | "segment"; index: number },
  g: SpanGeometry | undefined,
  spline: SplineSettings,
  say: Say = pageSay(),
): string {
  const { kind, index } = selection;
  if (kind === "point") {
    if (spline.interpolate)
      return say("advanced.figure.dataSelected", { point: dataPointLabel(index) });
    const spans = g ? g.affectedBy(index) : [];
    const point = `P${subscript(index)}`;
    return spans.length
      ? say("advanced.figure.pointShapes", {
          point,
          spans: spans.map((k) => g?.label(k)).join(", "),
        })
      : say("advanced.figure.pointSelected", { point });
  }
  if (!g || index >= g.count) return "";
  return say("advanced.figure.spanSelected", {
    span: g.label(index),
    points: g
      .pointsOf(index)
      .map((i) => `P${subscript(i)}`)
      .join(", "),
  });
}
