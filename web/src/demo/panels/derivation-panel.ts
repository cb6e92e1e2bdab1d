/**
 * The derivation, interactively. The four continuity conditions involve only Q′ and Q″, so only
 * a, b and c: d is free. Shifting d (two sliders) slides the selected segment as a whole, drawn
 * dashed on the figure with its end tangents, which stay exactly those of the real segment while
 * the joins with its neighbours break; "Pin d" applies the notes' extra condition
 * Q(0) = (P_{i−3} + 4P_{i−2} + P_{i−1})/6 and the segment joins up again.
 *
 * And "P_{i−2} pulls 4 times as hard": the weights 1/6, 4/6, 1/6 of the segment's first knot drawn
 * as lines of those widths, and, while a point is dragged (or moved with the keys), how far the
 * knot moved compared with the point: 1/6, 4/6 or 0 of it.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { OverlayPath } from "../../figure/index.js";
import { segmentLabel } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import type { WorldPoint } from "../../model/model.js";
import { subscript } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { continuityConditions, knotCondition } from "../maths/formulas.js";
import { setHeading } from "./collapsible.js";
import { segmentToExplain } from "./differences-panel.js";
import { byId, fmt, h } from "./markup.js";
import type { OverlayChannel } from "./overlays.js";
import { uniformCurve } from "./uniform-curve.js";

/** Samples of the shifted segment on the overlay. */
const SEGMENT_SAMPLES = 24;
/** Tangent arrows are drawn at this fraction of Q′ (as the derivatives layer does). */
const TANGENT_SCALE = 1 / 3;
/** Line widths (CSS px) of the knot's weights: width = this × weight × 6. */
const WEIGHT_WIDTH = 1.6;

/** The knot weight closest to `ratio` (of 0, 1/6, 4/6, 1): how hard the moved point pulls. */
export function nearestWeight(ratio: number): { label: string; value: number } {
  const candidates = [
    { label: "0", value: 0 },
    { label: "1/6", value: 1 / 6 },
    { label: "4/6", value: 4 / 6 },
    { label: "1", value: 1 },
  ];
  return candidates.reduce((best, c) =>
    Math.abs(c.value - ratio) < Math.abs(best.value - ratio) ? c : best,
  );
}

export interface DerivationPanel {
  refresh(): void;
  /** Another lesson opened: d pinned, the knot's weights hidden (nothing of the last one stays). */
  reset(): void;
}

/** A world-coordinate line from a to b, for the overlay. */
const line = (a: readonly number[], b: readonly number[]) =>
  new Float64Array([a[0], a[1], b[0], b[1]]);

/** The shifted segment k (dashed) and the tangents at both ends, on it and on the real segment. */
export function shiftPaths(curve: BSplineCurve, k: number, dx: number, dy: number): OverlayPath[] {
  if (dx === 0 && dy === 0) return [];
  const samples = curve.sample(SEGMENT_SAMPLES);
  const piece = samples.slice(2 * k * SEGMENT_SAMPLES, 2 * (k + 1) * SEGMENT_SAMPLES + 2);
  for (let j = 0; j < piece.length; j += 2) {
    piece[j] += dx;
    piece[j + 1] += dy;
  }
  const paths: OverlayPath[] = [
    {
      points: piece,
      color: "--bspline-text",
      width: 2.5,
      dash: [7, 5],
      label: t("derivation.shifted.label", { segment: segmentLabel(k) }),
    },
  ];
  for (const u of [k, k + 1]) {
    const p = curve.pointAt(u);
    const d = curve.derivativeAt(u, 1);
    for (const [ox, oy] of [
      [0, 0],
      [dx, dy],
    ]) {
      const a = [p[0] + ox, p[1] + oy];
      const b = [a[0] + TANGENT_SCALE * d[0], a[1] + TANGENT_SCALE * d[1]];
      paths.push({ points: line(a, b), color: "--bspline-text", width: 2.5 });
    }
  }
  return paths;
}

/** The first knot of segment k joined to P_{i−3}, P_{i−2}, P_{i−1} by lines of widths 1 : 4 : 1. */
export function weightPaths(
  curve: BSplineCurve,
  points: readonly WorldPoint[],
  k: number,
): OverlayPath[] {
  const knot = curve.pointAt(k);
  const indices = curve.segmentPointIndices(k);
  return [1 / 6, 4 / 6, 1 / 6].map((w, j) => {
    const p = points[indices[j]];
    return {
      points: line(knot, [p.x, p.y]),
      color: "--bspline-text",
      width: WEIGHT_WIDTH * 6 * w,
      label: j === 1 ? "4/6" : "1/6",
    };
  });
}

/** The readout under the sliders: d pinned, or d shifted with the unchanged end tangents. */
export function describeShift(curve: BSplineCurve, k: number, dx: number, dy: number): string {
  const c = curve.segmentCoefficients(k);
  const d1 = curve.derivativeAt(k, 1);
  const e1 = curve.derivativeAt(k + 1, 1);
  const pair = (x: number, y: number) => `(${fmt(x, 1)}, ${fmt(y, 1)})`;
  if (dx === 0 && dy === 0)
    return t("derivation.pinned", { segment: segmentLabel(k), d: pair(c[3], c[7]) });
  return t("derivation.sliding", {
    segment: segmentLabel(k),
    d: pair(c[3] + dx, c[7] + dy),
    pinned: pair(c[3], c[7]),
    start: pair(d1[0], d1[1]),
    end: pair(e1[0], e1[1]),
    gap: fmt(Math.hypot(dx, dy), 1),
  });
}

/** How far the first knot of a segment moved when one point moved, from the last settled state. */
export class PullMeter {
  #before: { points: WorldPoint[]; knot: readonly number[]; k: number } | undefined;

  /** Remembers the figure as it is now (after an edit, or a new selection). */
  settle(curve: BSplineCurve | undefined, points: WorldPoint[], k: number): void {
    this.#before = curve && k >= 0 ? { points, knot: curve.pointAt(k), k } : undefined;
  }

  /** The moved point, the distances and the weight they come to; undefined if none moved. */
  measure(
    curve: BSplineCurve | undefined,
    now: readonly WorldPoint[],
  ): { moved: number; dp: number; dk: number; k: number; role: number; ratio: string } | undefined {
    const before = this.#before;
    if (!curve || !before || now.length !== before.points.length) return undefined;
    if (before.k >= curve.segmentCount) return undefined;
    const moved = now.findIndex((p, i) => p.x !== before.points[i].x || p.y !== before.points[i].y);
    if (moved < 0) return undefined;
    const dp = Math.hypot(
      now[moved].x - before.points[moved].x,
      now[moved].y - before.points[moved].y,
    );
    if (dp < 1) return undefined;
    const knot = curve.pointAt(before.k);
    const dk = Math.hypot(knot[0] - before.knot[0], knot[1] - before.knot[1]);
    const role = curve.segmentPointIndices(before.k).indexOf(moved);
    return { moved, dp, dk, k: before.k, role, ratio: nearestWeight(dk / dp).label };
  }
}

/** The panel's controls. */
interface Controls {
  sx: HTMLInputElement;
  sy: HTMLInputElement;
  pin: HTMLButtonElement;
  shiftReadout: HTMLElement;
  showWeights: HTMLInputElement;
  pull: HTMLElement;
}

function buildPanel(body: HTMLElement): Controls {
  const slider = (axis: "x" | "y") =>
    h("input", {
      type: "range",
      id: `derivation-shift-${axis}`,
      min: "-120",
      max: "120",
      step: "1",
      value: "0",
    });
  const c: Controls = {
    sx: slider("x"),
    sy: slider("y"),
    pin: h("button", { type: "button", id: "derivation-pin", text: t("derivation.pin") }),
    shiftReadout: h("p", { class: "readout", id: "derivation-shift", "aria-live": "polite" }),
    showWeights: h("input", { type: "checkbox", id: "derivation-weights" }),
    pull: h("p", { class: "readout", id: "derivation-pull", "aria-live": "polite" }),
  };
  body.replaceChildren(
    h("p", { text: t("derivation.intro") }),
    h("div", { class: "formula" }, continuityConditions()),
    h("p", { text: t("derivation.free") }),
    h(
      "div",
      { class: "row" },
      h("label", { class: "inline", for: c.sx.id }, t("derivation.shiftX"), c.sx),
      h("label", { class: "inline", for: c.sy.id }, t("derivation.shiftY"), c.sy),
      c.pin,
    ),
    c.shiftReadout,
    h("p", { text: t("derivation.condition") }),
    h("div", { class: "formula" }, knotCondition()),
    h(
      "div",
      { class: "row" },
      h(
        "label",
        { class: "check", for: c.showWeights.id },
        c.showWeights,
        ` ${t("derivation.weights")}`,
      ),
    ),
    c.pull,
  );
  return c;
}

export function mountDerivationPanel(
  app: DemoApp,
  shiftChannel: OverlayChannel,
  weightsChannel: OverlayChannel,
  /** Ends the panel's figure listeners (the panel is built again in another language). */
  signal?: AbortSignal,
): DerivationPanel {
  const { figure } = app;
  setHeading("derivation-heading", t("derivation.heading"));
  const { sx, sy, pin, shiftReadout, showWeights, pull } = buildPanel(byId("derivation-body"));
  let shifted = false;
  const shift = (): [number, number] => [Number(sx.value), Number(sy.value)];
  const segment = () => {
    const curve = uniformCurve(figure);
    return curve
      ? segmentToExplain(figure.selection, (i) => curve.segmentsAffectedBy(i), curve.segmentCount)
      : -1;
  };
  const draw = () => {
    const curve = uniformCurve(figure);
    const k = segment();
    const ok = curve !== undefined && k >= 0;
    shiftChannel.set(ok ? shiftPaths(curve, k, ...shift()) : []);
    weightsChannel.set(ok && showWeights.checked ? weightPaths(curve, figure.points, k) : []);
  };
  const refresh = () => {
    const curve = uniformCurve(figure);
    const k = segment();
    shiftReadout.textContent =
      curve && k >= 0 ? describeShift(curve, k, ...shift()) : t("derivation.none");
    draw();
    pin.disabled = shift()[0] === 0 && shift()[1] === 0;
  };
  for (const s of [sx, sy]) {
    s.addEventListener("input", () => {
      if (!shifted) app.activity("d-shifted");
      shifted = true;
      refresh();
    });
  }
  pin.addEventListener("click", () => {
    sx.value = "0";
    sy.value = "0";
    if (shifted) app.activity("d-pinned");
    shifted = false;
    refresh();
    sx.focus();
  });
  showWeights.addEventListener("change", () => {
    pull.textContent = showWeights.checked ? t("derivation.pull.hint") : "";
    refresh();
  });

  const meter = new PullMeter();
  const settle = () => meter.settle(uniformCurve(figure), figure.points, segment());
  const measurePull = () => {
    if (!showWeights.checked) return;
    const m = meter.measure(uniformCurve(figure), figure.points);
    if (!m) return;
    pull.textContent = t("derivation.pull", {
      point: `P${subscript(m.moved)}`,
      moved: fmt(m.dp, 0),
      knot: fmt(m.dk, 0),
      ratio: m.ratio,
      at: `t${subscript(m.k + 3)}`,
    });
    if (m.role === 1 && m.ratio === "4/6") app.activity("pulled-4-6");
  };
  figure.addEventListener(
    "input",
    () => {
      measurePull();
      draw();
    },
    { signal },
  );
  figure.addEventListener(
    "edit",
    (e) => {
      if ((e as CustomEvent<{ kind: string }>).detail?.kind === "move") measurePull();
      settle();
    },
    { signal },
  );
  figure.addEventListener(
    "selectionchange",
    () => {
      settle();
      refresh();
    },
    { signal },
  );
  settle();
  return {
    refresh,
    reset() {
      sx.value = "0";
      sy.value = "0";
      shifted = false;
      showWeights.checked = false;
      pull.textContent = "";
      refresh();
    },
  };
}
