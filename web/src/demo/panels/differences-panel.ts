/**
 * Forward differences with numbers: for the selected segment (the first one if none is) at the
 * figure's step δ = 1/n, the derivation of Δf, Δ²f, Δ³f (MathML), the start values f₀, Δf₀,
 * Δ²f₀, Δ³f with their values for x and y, and the first rows of the table a student can follow
 * by hand (f += Δf, Δf += Δ²f, Δ²f += Δ³f), checked against the library's own samples. The
 * numbers are computed from the segment's coefficients (`segmentCoefficients`) by plotting.ts.
 * @module
 */
import { segmentLabel } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import { differenceFormulas, differenceStartFormulas, differenceStep } from "../maths/formulas.js";
import {
  axisCubics,
  type DifferenceRow,
  type DifferenceStart,
  differenceStart,
  differenceTable,
} from "../maths/plotting.js";
import { setHeading } from "./collapsible.js";
import { byId, fmt, h } from "./markup.js";
import { uniformCurve } from "./uniform-curve.js";

/** Rows of the table shown from the start (then the last one, t = 1). */
export const FIRST_ROWS = 6;

export interface DifferencesPanel {
  refresh(): void;
}

/** Which segment the panel explains: the selected one, one the selected point shapes, or the first. */
export function segmentToExplain(
  selection: { kind: "point" | "segment"; index: number } | null,
  affected: (point: number) => number[],
  segmentCount: number,
): number {
  if (segmentCount === 0) return -1;
  if (selection?.kind === "segment" && selection.index < segmentCount) return selection.index;
  if (selection?.kind === "point") return affected(selection.index)[0] ?? 0;
  return 0;
}

/** The rows to show for n steps: the first {@link FIRST_ROWS}, then (if n is larger) the last. */
export function rowsToShow(all: DifferenceRow[]): { rows: DifferenceRow[]; skipped: boolean } {
  if (all.length <= FIRST_ROWS + 1) return { rows: all, skipped: false };
  return { rows: [...all.slice(0, FIRST_ROWS), all[all.length - 1]], skipped: true };
}

const cell = (v: number) => h("td", { text: fmt(v, 4) });

/** The start values f₀, Δf₀, Δ²f₀, Δ³f with their formulas, for x and y. */
function startTable(start: { x: DifferenceStart; y: DifferenceStart }): HTMLElement {
  const row = (name: string, formula: string, key: keyof DifferenceStart) =>
    h(
      "tr",
      {},
      h("th", { scope: "row", text: name }),
      h("td", { class: "formula-cell", text: formula }),
      cell(start.x[key]),
      cell(start.y[key]),
    );
  return h(
    "table",
    { class: "numbers", id: "differences-start" },
    h("caption", { text: t("differences.start.caption") }),
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        h("td", {}),
        h("th", { scope: "col", text: t("differences.formula") }),
        h("th", { scope: "col", text: "x" }),
        h("th", { scope: "col", text: "y" }),
      ),
    ),
    h(
      "tbody",
      {},
      row("f₀", "d", "f"),
      row("Δf₀", "aδ³ + bδ² + cδ", "d1"),
      row("Δ²f₀", "6aδ³ + 2bδ²", "d2"),
      row("Δ³f", "6aδ³", "d3"),
    ),
  );
}

/**
 * The step-by-step table of one axis: the first rows (and the last) with the library's value
 * beside each f (`library(j)`); returns it and the largest difference from the library.
 */
function stepsTable(
  axis: "x" | "y",
  start: DifferenceStart,
  n: number,
  library: (j: number) => number,
): { table: HTMLElement; worst: number } {
  const { rows, skipped } = rowsToShow(differenceTable(start, 1 / n, n + 1));
  let worst = 0;
  const body = rows.map((row) => {
    const exact = library(row.j);
    worst = Math.max(worst, Math.abs(exact - row.f));
    return h(
      "tr",
      {},
      h("th", { scope: "row", text: String(row.j) }),
      h("td", { text: fmt(row.j / n, 4) }),
      cell(row.f),
      cell(row.d1),
      cell(row.d2),
      cell(exact),
    );
  });
  if (skipped)
    body.splice(
      FIRST_ROWS,
      0,
      h("tr", { class: "gap" }, h("td", { colspan: "6", text: t("differences.skipped") })),
    );
  const head = ["j", "t = j/n", `f = ${axis}`, "Δf", "Δ²f", t("differences.library")];
  const table = h(
    "table",
    { class: "numbers", id: "differences-steps" },
    h("caption", { text: t("differences.steps.caption", { axis, d3: fmt(start.d3, 4) }) }),
    h("thead", {}, h("tr", {}, ...head.map((t) => h("th", { scope: "col", text: t })))),
    h("tbody", {}, ...body),
  );
  return { table, worst };
}

export function mountDifferencesPanel(app: DemoApp): DifferencesPanel {
  const { figure } = app;
  const body = byId("differences-body");
  setHeading("differences-heading", t("differences.heading"));
  const axis = h(
    "select",
    { id: "differences-axis" },
    h("option", { value: "x", text: "x" }),
    h("option", { value: "y", text: "y" }),
  );
  const heading = h("p", { class: "readout", id: "differences-segment" });
  const starts = h("div", { class: "table-wrap" });
  const steps = h("div", { class: "table-wrap" });
  const check = h("p", { class: "readout", id: "differences-check", "aria-live": "polite" });
  body.replaceChildren(
    h("p", { text: t("differences.intro") }),
    h("div", { class: "formula" }, differenceFormulas()),
    h("p", { text: t("differences.atZero") }),
    h("div", { class: "formula" }, differenceStartFormulas()),
    h("p", { text: t("differences.step") }),
    h("div", { class: "formula" }, differenceStep()),
    heading,
    starts,
    h("div", { class: "row" }, h("label", { class: "inline" }, t("differences.axis"), axis)),
    steps,
    check,
  );

  const refresh = () => {
    const curve = uniformCurve(figure);
    const k = curve
      ? segmentToExplain(figure.selection, (i) => curve.segmentsAffectedBy(i), curve.segmentCount)
      : -1;
    if (!curve || k < 0) {
      heading.textContent = t("differences.none");
      starts.replaceChildren();
      steps.replaceChildren();
      check.textContent = "";
      return;
    }
    const n = figure.samplesPerSegment;
    const cubics = axisCubics(curve.segmentCoefficients(k));
    const start = { x: differenceStart(cubics.x, 1 / n), y: differenceStart(cubics.y, 1 / n) };
    const pair = (j: number) => `(${fmt(cubics.x[j], 2)}, ${fmt(cubics.y[j], 2)})`;
    heading.textContent = t("differences.segment", {
      segment: segmentLabel(k),
      n: String(n),
      delta: fmt(1 / n, 4),
      a: pair(0),
      b: pair(1),
      c: pair(2),
      d: pair(3),
    });
    starts.replaceChildren(startTable(start));
    const a = axis.value === "y" ? "y" : "x";
    const exact = curve.sample(n);
    const offset = a === "x" ? 0 : 1;
    const { table, worst } = stepsTable(a, start[a], n, (j) => exact[2 * (k * n + j) + offset]);
    steps.replaceChildren(table);
    check.textContent = t("differences.check", {
      worst: worst === 0 ? "0" : worst.toExponential(1),
    });
  };
  axis.addEventListener("change", refresh);
  return { refresh };
}
