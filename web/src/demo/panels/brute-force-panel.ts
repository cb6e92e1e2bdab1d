/**
 * Plotting by brute force, as the notes draw it: the sample points at step δ joined by
 * MoveTo/LineTo (the figure's `polyline` layer, by either method) over the exact curve, and the
 * notes' own loop `for (t = 0; t <= 1; t += δ)` as floating point runs it, beside the robust loop
 * t = j / n of the library. With "the notes' loop" chosen, the figure draws that loop's polyline
 * (each segment from its MoveTo) and rings the points it loses: each segment's end, the knot.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { OverlayPath } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import type { SampleMethod } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { notesLoop } from "../maths/plotting.js";
import { setHeading } from "./collapsible.js";
import { byId, h } from "./markup.js";
import type { OverlayChannel } from "./overlays.js";
import { uniformCurve } from "./uniform-curve.js";

/** The δ buttons: two coarse steps that show the facets, and the notes' own 0.05. */
export const QUICK_STEPS = [0.5, 0.25, 0.1, 0.05] as const;

/** Radius of the rings around lost points (CSS px). */
const RING_RADIUS = 7;

/** A closed ring of 16 points around (x, y) with radius r (world units), for the overlay. */
export function ring(x: number, y: number, r: number): Float64Array {
  const out = new Float64Array(32);
  for (let k = 0; k < 16; k++) {
    out[2 * k] = x + r * Math.cos((k * Math.PI) / 8);
    out[2 * k + 1] = y + r * Math.sin((k * Math.PI) / 8);
  }
  return out;
}

/** A number with all its digits, as a program prints it (0.9500000000000003). */
const full = (v: number) => String(v);

/** The sentence about the notes' loop at step δ, and the robust loop's n. */
export function loopFacts(delta: number, n: number): string {
  const loop = notesLoop(delta);
  const tail = loop.values.slice(-3).map(full).join(", ");
  const parts = [
    t("plotting.facts.runs", {
      delta: full(delta),
      runs: String(loop.runs),
      tail,
      exit: full(loop.exit),
    }),
  ];
  if (loop.intended === undefined) {
    parts.push(t("plotting.facts.notWhole", { n: String(n), step: `1/${n}` }));
  } else if (loop.reachesOne) {
    parts.push(t("plotting.facts.exact", { intended: String(loop.intended) }));
  } else if (loop.runs < loop.intended) {
    parts.push(t("plotting.facts.lost", { intended: String(loop.intended) }));
  } else {
    parts.push(t("plotting.facts.short", { last: full(loop.last) }));
  }
  parts.push(t("plotting.facts.robust", { runs: String(n + 1), n: String(n) }));
  return parts.join(" ");
}

export interface BruteForcePanel {
  /** After an edit, or after δ or the method changed. */
  refresh(): void;
  /** Another lesson opened: back to the library's loop (the notes' rings leave the figure). */
  reset(): void;
}

function code(lines: string[], label: string): HTMLElement {
  return h(
    "figure",
    { class: "code" },
    h("figcaption", { text: label }),
    h("pre", {}, h("code", { text: lines.join("\n") })),
  );
}

/** The panel's controls. */
interface Controls {
  polyline: HTMLInputElement;
  steps: HTMLButtonElement[];
  method: HTMLSelectElement;
  loopRadios: HTMLInputElement[];
  facts: HTMLElement;
  legend: HTMLElement;
}

const NOTES_CODE = [
  "for (t = 0; t <= 1; t += δ)",
  "    x = ax*t^3 + bx*t^2 + cx*t + dx",
  "    y = ay*t^3 + by*t^2 + cy*t + dy",
  "    if (t == 0) MoveTo(x, y)",
  "    else        LineTo(x, y)",
];
const ROBUST_CODE = [
  "n = round(1 / δ)",
  "for (j = 0; j <= n; j++)",
  "    t = j / n        // exactly 1 at j = n",
  "    x = ((ax*t + bx)*t + cx)*t + dx",
  "    y = ((ay*t + by)*t + cy)*t + dy",
  "    if (j == 0) MoveTo(x, y)",
  "    else        LineTo(x, y)",
];

/** Builds the panel's markup into `body` and returns its controls. */
function buildPanel(body: HTMLElement): Controls {
  const c: Controls = {
    polyline: h("input", { type: "checkbox", id: "brute-polyline" }),
    steps: QUICK_STEPS.map((d) =>
      h("button", {
        type: "button",
        class: "step",
        "data-step": String(d),
        text: `δ = ${t.short(d)}`,
      }),
    ),
    method: h(
      "select",
      { id: "brute-method" },
      h("option", { value: "direct", text: t("plotting.method.direct") }),
      h("option", { value: "forward-differences", text: t("plotting.method.fd") }),
    ),
    loopRadios: (["robust", "notes"] as const).map((value) =>
      h("input", { type: "radio", name: "brute-loop", value, checked: value === "robust" }),
    ),
    facts: h("p", { class: "readout", id: "loop-facts", "aria-live": "polite" }),
    legend: h("p", { class: "caption", id: "loop-legend" }),
  };
  const loopLabel = (r: HTMLInputElement) =>
    h(
      "label",
      { class: "check" },
      r,
      ` ${t(r.value === "robust" ? "plotting.loop.robust" : "plotting.loop.notes")}`,
    );
  body.replaceChildren(
    h("p", { text: t("plotting.intro") }),
    h(
      "div",
      { class: "row" },
      h("label", { class: "check", for: c.polyline.id }, c.polyline, ` ${t("plotting.polyline")}`),
      h("label", { class: "inline" }, t("plotting.method"), c.method),
    ),
    h("div", { class: "row", role: "group", "aria-label": t("plotting.steps") }, ...c.steps),
    h(
      "fieldset",
      { class: "method" },
      h("legend", { text: t("plotting.loop") }),
      ...c.loopRadios.map(loopLabel),
    ),
    h(
      "div",
      { class: "code-pair" },
      code(NOTES_CODE, t("plotting.code.notes")),
      code(ROBUST_CODE, t("plotting.code.robust")),
    ),
    c.facts,
    c.legend,
  );
  return c;
}

/**
 * The notes' loop at step δ drawn on the figure: each segment's polyline from its MoveTo (the
 * points from the core's `pointAt`), and a ring of radius `r` (world units) at each point it loses.
 */
export function notesLoopPaths(curve: BSplineCurve, delta: number, r: number): OverlayPath[] {
  const loop = notesLoop(delta);
  const paths: OverlayPath[] = [];
  const segments = curve.segmentCount;
  for (let k = 0; k < segments; k++) {
    const pts = new Float64Array(2 * loop.values.length);
    loop.values.forEach((t, j) => {
      const [x, y] = curve.pointAt(Math.min(k + t, segments));
      pts[2 * j] = x;
      pts[2 * j + 1] = y;
    });
    paths.push({ points: pts, color: "--bspline-text", width: 1.5 });
  }
  if (loop.reachesOne) return paths;
  for (let k = 0; k < segments; k++) {
    const [x, y] = curve.pointAt(k + 1);
    paths.push({
      points: ring(x, y, r),
      closed: true,
      color: "--bspline-text",
      width: 2,
      ...(k === 0 ? { label: t("plotting.lost.label") } : {}),
    });
  }
  return paths;
}

export function mountBruteForcePanel(app: DemoApp, overlay: OverlayChannel): BruteForcePanel {
  const { figure } = app;
  setHeading("brute-force-heading", t("plotting.heading"));
  const { polyline, steps, method, loopRadios, facts, legend } = buildPanel(
    byId("brute-force-body"),
  );
  const notesLoopChosen = () => loopRadios[1].checked;
  const drawNotesLoop = (): OverlayPath[] => {
    const curve = uniformCurve(figure);
    if (!curve || !notesLoopChosen()) return [];
    return notesLoopPaths(curve, figure.sampleStep, figure.viewport.lengthToWorld(RING_RADIUS));
  };

  const refresh = () => {
    polyline.checked = figure.layers.polyline && !notesLoopChosen();
    method.value = figure.sampleMethod;
    for (const b of steps)
      b.setAttribute("aria-pressed", String(Number(b.dataset.step) === figure.sampleStep));
    facts.textContent = loopFacts(figure.sampleStep, figure.samplesPerSegment);
    const paths = drawNotesLoop();
    overlay.set(paths);
    legend.textContent = notesLoopChosen()
      ? t("plotting.legend.notes")
      : figure.layers.polyline
        ? t("plotting.legend.robust")
        : "";
  };

  polyline.addEventListener("change", () => {
    if (polyline.checked) loopRadios[0].checked = true;
    figure.setLayers({ polyline: polyline.checked });
    app.syncControls();
    app.save();
    app.refreshSampling();
  });
  for (const b of steps) {
    b.addEventListener("click", () => {
      figure.sampleStep = Number(b.dataset.step);
      if (!figure.layers.polyline && !notesLoopChosen()) figure.setLayers({ polyline: true });
      app.syncControls();
      app.refreshSampling();
      app.save();
    });
  }
  method.addEventListener("change", () => {
    figure.sampleMethod = method.value as SampleMethod;
    app.syncControls();
    app.refreshSampling();
    app.save();
  });
  for (const r of loopRadios) {
    r.addEventListener("change", () => {
      // The notes' loop replaces the library's polyline (one polyline at a time).
      figure.setLayers({ polyline: r.value === "robust" });
      app.syncControls();
      app.activity(r.value === "notes" ? "notes-loop" : "robust-loop");
      app.save();
      app.refreshSampling();
    });
  }
  return {
    refresh,
    reset() {
      loopRadios[0].checked = true;
      refresh();
    },
  };
}
