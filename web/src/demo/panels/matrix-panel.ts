/**
 * The selection panel: for a selected segment, the live matrix equation of the notes
 * [a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ with the actual numbers (x and y); for a selected
 * point, the segments it affects. Numbers come from the curve (wasm) and BASIS_MATRIX; the
 * equations are MathML (formulas.ts), so that screen readers read them as mathematics.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { BSplineCurve } from "../../index.js";
import type { WorldPoint } from "../../model/model.js";
import { subscript } from "../../model/model.js";
import { matrixEquation, matrixEquationWithNumbers } from "../maths/formulas.js";
import { fenced, math, mi, mn, mo, mrow, msub, msup, num, sum } from "../maths/mathml.js";
import { h } from "./markup.js";

export { basisMatrixTimesSix } from "../maths/formulas.js";

/** The data of one axis of the equation, ready for display. */
export interface AxisEquation {
  axis: "x" | "y";
  /** [a, b, c, d] */
  coefficients: [number, number, number, number];
  /** The coordinates of P_{i−3} … P_i on this axis. */
  inputs: [number, number, number, number];
}

export function segmentEquations(
  coefficients: ArrayLike<number>,
  points: readonly WorldPoint[],
  indices: readonly number[],
): AxisEquation[] {
  const c = coefficients;
  const pick = (axis: "x" | "y") =>
    indices.map((i) => points[i]?.[axis] ?? Number.NaN) as [number, number, number, number];
  return [
    { axis: "x", coefficients: [c[0], c[1], c[2], c[3]], inputs: pick("x") },
    { axis: "y", coefficients: [c[4], c[5], c[6], c[7]], inputs: pick("y") },
  ];
}

/** Q_i.axis(t) = a t³ + b t² + c t + d with the numbers, as MathML. */
function polynomial(eq: AxisEquation, segment: number): Element {
  const [a, b, c, d] = eq.coefficients;
  const power = (p: number) => (p === 1 ? mi("t") : msup(mi("t"), mn(String(p))));
  const terms = [a, b, c, d].map((v, k) => ({
    sign: (v < 0 ? -1 : 1) as 1 | -1,
    term: k < 3 ? mrow(num(Math.abs(v), 2), power(3 - k)) : num(Math.abs(v), 2),
  }));
  const name = msub(mi("Q"), mrow(mn(String(segment + 3)), mo(","), mi(eq.axis)));
  return math("block", mrow(name, fenced("(", mi("t"), ")"), mo("="), sum(terms)));
}

/** The smallest size an equation is set at to fit its box (of the panel's text size). */
const SMALLEST = 0.5;

/**
 * Sets an equation smaller until it fits its box, so that every number is visible at once (a
 * 390 px phone cut "90.0" to "90.(" while the box scrolled with nothing to show it): its natural
 * width against the box's, again whenever the box changes width. Below {@link SMALLEST} it
 * scrolls sideways, as before.
 */
function fitEquation(box: HTMLElement): void {
  box.style.fontSize = "";
  const natural = box.scrollWidth;
  const room = box.clientWidth;
  if (room <= 0 || natural <= room) return;
  // A little under the ratio: the brackets and the rounding of glyph widths.
  box.style.fontSize = `${Math.max(SMALLEST, Math.floor((room / natural) * 97) / 100)}em`;
}

const fitting =
  typeof ResizeObserver === "function"
    ? new ResizeObserver((entries) => {
        for (const e of entries) {
          const box = e.target as HTMLElement;
          const width = Math.round(e.contentRect.width);
          if (box.dataset.fitWidth === String(width)) continue; // its own change of size
          box.dataset.fitWidth = String(width);
          fitEquation(box);
        }
      })
    : undefined;

/**
 * Keeps the equation boxes in `host` fitted to their width (`observe`), or stops for the boxes
 * about to leave it. The observer reports a new box after its first layout: no forced layout here.
 */
function fitEquations(host: HTMLElement, observe: boolean): void {
  for (const box of host.querySelectorAll<HTMLElement>(".equation")) {
    if (observe) fitting?.observe(box);
    else fitting?.unobserve(box);
  }
}

/** The attributes of an equation's box: a keyboard-reachable region with a name. */
function scrollable(label: string): Record<string, string> {
  return { class: "equation", tabindex: "0", role: "group", "aria-label": label };
}

/** The matrix equation of one axis, with the corrected entry of the last row marked. */
function equationFor(eq: AxisEquation, pointIndices: readonly number[]): Element {
  const m = matrixEquationWithNumbers(eq.axis, eq.coefficients, eq.inputs, pointIndices);
  const fixed = m.querySelectorAll("mtable")[1]?.querySelectorAll("mtr")[3]?.querySelector("mtd");
  fixed?.classList.add("fixed");
  fixed?.setAttribute("title", t("demo.matrix.typoCell"));
  return m;
}

export function renderSelectionPanel(
  host: HTMLElement,
  curve: BSplineCurve | undefined,
  points: readonly WorldPoint[],
  selection: { kind: "point" | "segment"; index: number } | null,
): void {
  fitEquations(host, false);
  host.replaceChildren();
  if (!curve || curve.segmentCount === 0) {
    host.append(h("p", { text: t("demo.matrix.noCurve") }));
    return;
  }
  if (!selection) {
    host.append(h("p", { text: t("demo.matrix.none") }));
    return;
  }
  if (selection.kind === "point") {
    const i = selection.index;
    const p = points[i];
    if (!p) return;
    const segs = curve.segmentsAffectedBy(i);
    host.append(
      h("p", {}, h("strong", { text: `P${subscript(i)} = ${t.pair(p.x, p.y, 1)}` })),
      h("p", {
        text:
          segs.length === 0
            ? t("demo.matrix.pointNone")
            : t.plural("demo.matrix.point", segs.length, {
                segments: segs.map((k) => `Q${subscript(k + 3)}`).join(", "),
              }),
      }),
    );
    return;
  }
  const k = selection.index;
  if (k < 0 || k >= curve.segmentCount) return;
  const indices = curve.segmentPointIndices(k);
  const label = `Q${subscript(k + 3)}`;
  const names = indices.map((i) => `P${subscript(i)}`);
  const eqs = segmentEquations(curve.segmentCoefficients(k), points, indices);
  host.append(
    h(
      "p",
      {},
      h("strong", { text: t("demo.matrix.segment", { segment: label }) }),
      t(curve.closed ? "demo.matrix.segment.closed" : "demo.matrix.segment.open", {
        i: k + 3,
        points: names.join(", "),
      }),
    ),
    h("p", { class: "eq-caption", text: t("demo.matrix.caption") }),
    // Wide equations scroll sideways on a phone: each is a focusable, named region then.
    h("div", scrollable(t("demo.matrix.general")), matrixEquation()),
    ...eqs.map((eq) =>
      h("div", scrollable(t("demo.matrix.equation", { axis: eq.axis })), equationFor(eq, indices)),
    ),
    ...eqs.map((eq) => h("div", { class: "poly" }, polynomial(eq, k))),
    h("p", {
      class: "typo",
      text: t("demo.matrix.typo"),
    }),
  );
  fitEquations(host, true);
}
