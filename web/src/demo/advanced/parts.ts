/**
 * Small pieces the advanced panel's sections share: a titled section, the current settings, and
 * whether the figure shows something other than the notes' uniform cubic curve.
 * @module
 */
import { isUniformCubic, readSpline } from "../../figure/spline.js";
import type { StringKey } from "../../i18n/demo-translator.js";
import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import { h } from "../panels/markup.js";

let sections = 0;

/** A `<section>` with an `<h3>` title, labelled by it. */
export function titledSection(title: StringKey, ...children: (Node | string)[]): HTMLElement {
  const id = `advanced-section-${++sections}`;
  return h(
    "section",
    { class: "adv-section", "aria-labelledby": id },
    h("h3", { id, text: t(title) }),
    ...children,
  );
}

/** Whether the figure's curve is not the notes' uniform cubic curve of its points (the panels
 * written for that curve then hide). */
export function showsGeneral(app: DemoApp): boolean {
  return !isUniformCubic(readSpline(app.figure.spline));
}

/** The full knot vector of an open curve: its own, or the default t_j = j − p. */
export function fullKnots(app: DemoApp): number[] {
  const { figure } = app;
  const s = figure.spline;
  const n = figure.points.length;
  return s.knots ?? Array.from({ length: n + s.degree + 1 }, (_, j) => j - s.degree);
}
