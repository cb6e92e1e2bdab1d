/**
 * The selection panel: for a selected segment, the live matrix equation of the notes
 * [a b c d]ᵀ = M_BS · [P_{i−3} P_{i−2} P_{i−1} P_i]ᵀ with the actual numbers (x and y); for a selected
 * point, the segments it affects. Numbers come from the curve (wasm) and BASIS_MATRIX.
 * @module
 */

import { BASIS_MATRIX, type BSplineCurve } from "../index.js";
import type { WorldPoint } from "../model.js";
import { subscript } from "../model.js";
import { fmt, h } from "./dom.js";
import { t } from "./locale.js";

/** M_BS × 6, as integers for display (the 1/6 is written in front). */
export function basisMatrixTimesSix(): number[][] {
  return BASIS_MATRIX.map((row) => row.map((v) => Math.round(v * 6)));
}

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

function bracketColumn(cells: string[], cls = ""): HTMLElement {
  return h(
    "span",
    { class: `mat col ${cls}`.trim() },
    ...cells.map((c) => h("span", { class: "cell", text: c })),
  );
}

function matrix(rows: number[][]): HTMLElement {
  const el = h("span", { class: "mat grid4" });
  rows.forEach((row, r) => {
    row.forEach((v, c) => {
      const cell = h("span", { class: "cell", text: fmt(v, 0) });
      if (r === 3 && c === 0) {
        cell.classList.add("fixed");
        cell.title = t("demo.matrix.typoCell");
      }
      el.append(cell);
    });
  });
  return el;
}

function equationFor(eq: AxisEquation, pointNames: string[]): HTMLElement {
  const lhs = bracketColumn(
    ["a", "b", "c", "d"].map((n, k) => `${n}${eq.axis} = ${fmt(eq.coefficients[k], 2)}`),
  );
  const rhs = bracketColumn(eq.inputs.map((v, k) => `${pointNames[k]}.${eq.axis} = ${fmt(v, 1)}`));
  return h(
    "div",
    {
      class: "equation",
      role: "group",
      "aria-label": t("demo.matrix.equation", { axis: eq.axis }),
    },
    lhs,
    h("span", { class: "op", text: "=" }),
    h("span", { class: "op", text: "⅙ ·" }),
    matrix(basisMatrixTimesSix()),
    h("span", { class: "op", text: "·" }),
    rhs,
  );
}

function polynomial(eq: AxisEquation, label: string): string {
  const [a, b, c, d] = eq.coefficients;
  const term = (v: number, s: string, first = false) => {
    const sign = v < 0 ? " − " : first ? "" : " + ";
    return `${first && v < 0 ? "−" : sign}${fmt(Math.abs(v), 2)}${s}`;
  };
  return `${label}.${eq.axis}(t) = ${term(a, "t³", true)}${term(b, "t²")}${term(c, "t")}${term(d, "")}`;
}

export function renderSelectionPanel(
  host: HTMLElement,
  curve: BSplineCurve | undefined,
  points: readonly WorldPoint[],
  selection: { kind: "point" | "segment"; index: number } | null,
): void {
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
  const names = ["i−3", "i−2", "i−1", "i"].map((_, j) => `P${subscript(indices[j])}`);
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
    h(
      "p",
      { class: "eq-caption" },
      "[a b c d]ᵀ = M",
      h("sub", { text: "BS" }),
      t("demo.matrix.caption"),
    ),
    ...eqs.map((eq) => equationFor(eq, names)),
    ...eqs.map((eq) => h("p", { class: "poly", text: polynomial(eq, label) })),
    h("p", {
      class: "typo",
      text: t("demo.matrix.typo"),
    }),
  );
}
