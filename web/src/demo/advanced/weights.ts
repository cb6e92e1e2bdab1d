/**
 * The weights section: "Weight of P3" for the selected point (a rational curve, NURBS: a heavier
 * point pulls the curve towards itself), and "All weights 1". Typing or arrow keys in one visit
 * of the field are one undo step.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import { fmt, h, setDisabled } from "../panels/markup.js";
import { titledSection } from "./parts.js";

/** The weights the field takes (its min and max): outside, a value is refused and the range said. */
export const WEIGHT_RANGE = { min: 0.1, max: 100 } as const;

export function mountWeights(app: DemoApp): { element: HTMLElement; refresh(): void } {
  const { figure } = app;
  const input = h("input", {
    type: "number",
    id: "weight-input",
    min: String(WEIGHT_RANGE.min),
    max: String(WEIGHT_RANGE.max),
    step: "0.1",
    inputmode: "decimal",
  });
  const label = h("label", { for: "weight-input", class: "inline" });
  const row = h("div", { class: "row weight-row" }, label, input);
  const hint = h("p", { class: "hint" });
  const status = h("p", { class: "adv-status", role: "status" });
  const reset = h("button", { type: "button", text: t("advanced.weights.reset") });
  const formula = h("p", { class: "caption", text: t("advanced.weights.formula") });
  let session = 0;
  let index = -1;

  const refresh = () => {
    const sel = figure.selection;
    const s = figure.spline;
    const n = figure.points.length;
    index = sel?.kind === "point" && !s.interpolate ? sel.index : -1;
    row.hidden = index < 0;
    hint.hidden = index >= 0;
    hint.textContent = t(
      s.interpolate ? "advanced.weights.interpolation" : "advanced.weights.none",
    );
    if (index >= 0) {
      label.textContent = t("advanced.weights.label", { index: String(index) });
      const w = s.weights?.[index] ?? 1;
      if (Number(input.value) !== w || input.value === "") input.value = String(w);
    }
    setDisabled(reset, !s.weights || n === 0);
  };
  input.addEventListener("focus", () => {
    session++;
  });
  input.addEventListener("input", () => {
    const w = Number(input.value);
    if (index < 0 || input.value.trim() === "") return;
    if (!(w >= WEIGHT_RANGE.min && w <= WEIGHT_RANGE.max)) {
      // Refused, not clamped: the field keeps what was typed, the curve its weight, until it fits.
      status.textContent = t("advanced.weights.invalid", {
        min: fmt(WEIGHT_RANGE.min, 1),
        max: fmt(WEIGHT_RANGE.max, 0),
      });
      input.setAttribute("aria-invalid", "true");
      return;
    }
    input.removeAttribute("aria-invalid");
    status.textContent = "";
    const n = figure.points.length;
    const weights = figure.spline.weights ?? new Array<number>(n).fill(1);
    const next = weights.map((v, i) => (i === index ? w : v));
    figure.setSpline(
      { weights: next.every((v) => v === 1) ? null : next },
      { coalesce: `weight:${index}:${session}` },
    );
  });
  reset.addEventListener("click", () => {
    figure.setSpline({ weights: null });
    status.textContent = t("advanced.weights.wasReset");
  });
  const element = titledSection(
    "advanced.weights.heading",
    formula,
    hint,
    row,
    h("div", { class: "row" }, reset),
    status,
  );
  return { element, refresh };
}
