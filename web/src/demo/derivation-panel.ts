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
import type { OverlayPath } from "../figure/index.js";
import { segmentLabel } from "../figure/index.js";
import type { WorldPoint } from "../model.js";
import { subscript } from "../model.js";
import type { DemoApp } from "./app.js";
import { setHeading } from "./collapsible.js";
import { segmentToExplain } from "./differences-panel.js";
import { byId, fmt, h } from "./dom.js";
import { continuityConditions, knotCondition } from "./formulas.js";
import type { OverlayChannel } from "./overlays.js";
import { say } from "./say.js";
import { uniformCurve } from "./uniform.js";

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
}

/** A world-coordinate line from a to b, for the overlay. */
const line = (a: readonly number[], b: readonly number[]) =>
  new Float64Array([a[0], a[1], b[0], b[1]]);

export function mountDerivationPanel(
  app: DemoApp,
  shiftChannel: OverlayChannel,
  weightsChannel: OverlayChannel,
): DerivationPanel {
  const { figure } = app;
  const body = byId("derivation-body");
  setHeading("derivation-heading", say("derivation.heading"));
  const slider = (axis: "x" | "y") =>
    h("input", {
      type: "range",
      id: `derivation-shift-${axis}`,
      min: "-120",
      max: "120",
      step: "1",
      value: "0",
    });
  const sx = slider("x");
  const sy = slider("y");
  const pin = h("button", { type: "button", id: "derivation-pin", text: say("derivation.pin") });
  const shiftReadout = h("p", { class: "readout", id: "derivation-shift", "aria-live": "polite" });
  const showWeights = h("input", { type: "checkbox", id: "derivation-weights" });
  const pull = h("p", { class: "readout", id: "derivation-pull", "aria-live": "polite" });
  body.replaceChildren(
    h("p", { text: say("derivation.intro") }),
    h("div", { class: "formula" }, continuityConditions()),
    h("p", { text: say("derivation.free") }),
    h(
      "div",
      { class: "row" },
      h("label", { class: "inline", for: sx.id }, say("derivation.shiftX"), sx),
      h("label", { class: "inline", for: sy.id }, say("derivation.shiftY"), sy),
      pin,
    ),
    shiftReadout,
    h("p", { text: say("derivation.condition") }),
    h("div", { class: "formula" }, knotCondition()),
    h(
      "div",
      { class: "row" },
      h(
        "label",
        { class: "check", for: showWeights.id },
        showWeights,
        ` ${say("derivation.weights")}`,
      ),
    ),
    pull,
  );

  let shifted = false;
  const shift = (): [number, number] => [Number(sx.value), Number(sy.value)];
  const segment = () => {
    const curve = uniformCurve(figure);
    return curve
      ? segmentToExplain(figure.selection, (i) => curve.segmentsAffectedBy(i), curve.segmentCount)
      : -1;
  };

  const drawShift = (): OverlayPath[] => {
    const curve = uniformCurve(figure);
    const k = segment();
    const [dx, dy] = shift();
    if (!curve || k < 0 || (dx === 0 && dy === 0)) return [];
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
        label: say("derivation.shifted.label", { segment: segmentLabel(k) }),
      },
    ];
    // The tangents at both ends, on the real and on the shifted segment: the same arrows.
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
  };

  const drawWeights = (): OverlayPath[] => {
    const curve = uniformCurve(figure);
    const k = segment();
    if (!curve || k < 0 || !showWeights.checked) return [];
    const knot = curve.pointAt(k);
    const indices = curve.segmentPointIndices(k);
    const points = figure.points;
    return [1 / 6, 4 / 6, 1 / 6].map((w, j) => {
      const p = points[indices[j]];
      return {
        points: line(knot, [p.x, p.y]),
        color: "--bspline-text",
        width: WEIGHT_WIDTH * 6 * w,
        label: j === 1 ? "4/6" : "1/6",
      };
    });
  };

  const describeShift = () => {
    const curve = uniformCurve(figure);
    const k = segment();
    if (!curve || k < 0) {
      shiftReadout.textContent = say("derivation.none");
      return;
    }
    const [dx, dy] = shift();
    const c = curve.segmentCoefficients(k);
    const d1 = curve.derivativeAt(k, 1);
    const e1 = curve.derivativeAt(k + 1, 1);
    const pair = (x: number, y: number) => `(${fmt(x, 1)}, ${fmt(y, 1)})`;
    shiftReadout.textContent =
      dx === 0 && dy === 0
        ? say("derivation.pinned", { segment: segmentLabel(k), d: pair(c[3], c[7]) })
        : say("derivation.sliding", {
            segment: segmentLabel(k),
            d: pair(c[3] + dx, c[7] + dy),
            pinned: pair(c[3], c[7]),
            start: pair(d1[0], d1[1]),
            end: pair(e1[0], e1[1]),
            gap: fmt(Math.hypot(dx, dy), 1),
          });
  };

  const refresh = () => {
    describeShift();
    shiftChannel.set(drawShift());
    weightsChannel.set(drawWeights());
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
    pull.textContent = showWeights.checked ? say("derivation.pull.hint") : "";
    refresh();
  });

  // How far the knot moves when one point moves: measured from the last settled state.
  let before: { points: WorldPoint[]; knot: readonly number[]; k: number } | undefined;
  const settle = () => {
    const curve = uniformCurve(figure);
    const k = segment();
    before = curve && k >= 0 ? { points: figure.points, knot: curve.pointAt(k), k } : undefined;
  };
  const measurePull = () => {
    const curve = uniformCurve(figure);
    if (!showWeights.checked || !curve || !before) return;
    const now = figure.points;
    if (now.length !== before.points.length || before.k >= curve.segmentCount) return;
    const moved = now.findIndex(
      (p, i) => p.x !== before?.points[i].x || p.y !== before?.points[i].y,
    );
    if (moved < 0) return;
    const dp = Math.hypot(
      now[moved].x - before.points[moved].x,
      now[moved].y - before.points[moved].y,
    );
    const knot = curve.pointAt(before.k);
    const dk = Math.hypot(knot[0] - before.knot[0], knot[1] - before.knot[1]);
    if (dp < 1) return;
    const w = nearestWeight(dk / dp);
    const role = curve.segmentPointIndices(before.k).indexOf(moved);
    pull.textContent = say("derivation.pull", {
      point: `P${subscript(moved)}`,
      moved: fmt(dp, 0),
      knot: fmt(dk, 0),
      ratio: w.label,
      at: `t${subscript(before.k + 3)}`,
    });
    if (role === 1 && w.label === "4/6") app.activity("pulled-4-6");
  };
  figure.addEventListener("input", () => {
    measurePull();
    shiftChannel.set(drawShift());
    weightsChannel.set(drawWeights());
  });
  figure.addEventListener("edit", (e) => {
    const kind = (e as CustomEvent<{ kind: string }>).detail?.kind;
    if (kind === "move") measurePull();
    settle();
  });
  figure.addEventListener("selectionchange", () => {
    settle();
    refresh();
  });
  settle();
  return { refresh };
}
