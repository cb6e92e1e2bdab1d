/**
 * The interpolation section: "Interpolate the points" makes the figure's points data D₀ … that
 * the curve passes through (`BSplineCurve.interpolate`); the table says how far each data point
 * D_j is from the control point P_{j+1} behind it, next to the notes' trick (triplicate every
 * point). "Use these control points" keeps the same curve as a B-spline of its control points.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { subscript } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { fitAfter } from "../maths/fit.js";
import { fmt, h, setDisabled } from "../panels/markup.js";
import { titledSection } from "./parts.js";

/** The table lists this many data points at most (#20: one row each made 10,000 points slow). */
export const MAX_TABLE_ROWS = 200;

/** Distances |P_{j+1} − D_j| (indices mod the control point count when closed). */
export function dataDistances(
  data: readonly { x: number; y: number }[],
  control: Float64Array,
): number[] {
  const n = control.length / 2;
  return data.map((d, j) => {
    const k = (j + 1) % n;
    return Math.hypot(control[2 * k] - d.x, control[2 * k + 1] - d.y);
  });
}

export function mountInterpolation(app: DemoApp): { element: HTMLElement; refresh(): void } {
  const { figure } = app;
  const box = h("input", { type: "checkbox", id: "interpolate-checkbox" });
  const toggle = h(
    "label",
    { class: "check", for: "interpolate-checkbox" },
    box,
    ` ${t("advanced.interp.toggle")}`,
  );
  const summary = h("p", { class: "readout", "aria-live": "polite" });
  const table = h("table", { class: "adv-table" });
  const use = h("button", { type: "button", text: t("advanced.interp.use") });
  const status = h("p", { class: "adv-status", role: "status" });
  const details = h(
    "div",
    { class: "interp-details" },
    summary,
    table,
    h("div", { class: "row" }, use),
  );

  const refresh = () => {
    const on = figure.spline.interpolate;
    box.checked = on;
    details.hidden = !on;
    const curve = figure.curve;
    setDisabled(use, !on || !curve);
    if (!on) return;
    if (!curve) {
      summary.textContent = t("advanced.interp.tooFew");
      table.replaceChildren();
      return;
    }
    const control = curve.getPoints();
    const d = dataDistances(figure.points, control);
    const max = d.reduce((a, b) => Math.max(a, b), 0);
    const mean = d.reduce((a, b) => a + b, 0) / d.length;
    summary.textContent = t("advanced.interp.summary", {
      data: String(d.length),
      control: String(control.length / 2),
      max: fmt(max, 1),
      mean: fmt(mean, 1),
    });
    const n = control.length / 2;
    table.replaceChildren(
      h(
        "thead",
        {},
        h(
          "tr",
          {},
          h("th", { scope: "col", text: t("advanced.interp.data") }),
          h("th", { scope: "col", text: t("advanced.interp.control") }),
          h("th", { scope: "col", text: t("advanced.interp.distance") }),
        ),
      ),
      h(
        "tbody",
        {},
        ...d
          .slice(0, MAX_TABLE_ROWS)
          .map((dist, j) =>
            h(
              "tr",
              {},
              h("td", { text: `D${subscript(j)}` }),
              h("td", { text: `P${subscript((j + 1) % n)}` }),
              h("td", { text: fmt(dist, 1) }),
            ),
          ),
        ...(d.length > MAX_TABLE_ROWS
          ? [
              h(
                "tr",
                { class: "adv-more" },
                h("td", {
                  colspan: "3",
                  text: t("advanced.interp.more", {
                    count: String(d.length - MAX_TABLE_ROWS),
                    shown: String(MAX_TABLE_ROWS),
                  }),
                }),
              ),
            ]
          : []),
      ),
    );
  };
  box.addEventListener("change", () => {
    status.textContent = "";
    figure.setSpline({ interpolate: box.checked });
  });
  use.addEventListener("click", () => {
    const curve = figure.curve;
    if (!curve) return;
    const flat = curve.getPoints();
    const points = [];
    for (let j = 0; j < flat.length; j += 2) points.push({ x: flat[j], y: flat[j + 1] });
    // The same curve: the notes' uniform cubic curve of the interpolation's control points.
    figure.setSpline(null, { points });
    // Control points of an interpolation overshoot the points it passes through: show them all.
    const fitted = fitAfter(figure, "control-points");
    status.textContent = [t("advanced.interp.used", { count: String(points.length) }), fitted]
      .filter(Boolean)
      .join(" ");
  });
  const element = titledSection(
    "advanced.interp.heading",
    toggle,
    h("p", { class: "caption", text: t("advanced.interp.caption") }),
    details,
    status,
  );
  return { element, refresh };
}
