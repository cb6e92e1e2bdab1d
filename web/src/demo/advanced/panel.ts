/**
 * "Beyond the notes" (#9): the advanced mode of the demo. Off, the page is the notes' uniform
 * cubic lessons, unchanged. On: the "Degree" select (`DEGREE_RANGE` of page/state-limits.ts),
 * knot-vector presets (uniform, clamped, Bézier, the exact circle), the knot editor with the
 * basis functions, "Weight of P<i>", de Boor's construction level by level, "Insert knot" at the
 * current parameter, and interpolation. Every change of the curve is one undo step of the figure.
 *
 * While the curve is not the notes' uniform cubic curve of its points, the panels written for
 * that curve (weighted sum, blending functions, matrix equation, affine invariance) hide
 * (`body[data-curve="general"]`) and this panel says so.
 * @module
 */
import "./advanced.css";
import { spanGeometry } from "../../figure/spans.js";
import { isClampedVector } from "../../figure/spline.js";
import { t } from "../../i18n/demo-translator.js";
import { clampedKnots } from "../../index.js";
import { EXACT_CIRCLE_PRESET } from "../../lessons/catalogue.js";
import type { DemoApp } from "../app.js";
import { DEGREE_RANGE } from "../page/state-limits.js";
import { byId, fmt, h, setDisabled } from "../panels/markup.js";
import { mountDeBoor } from "./de-boor.js";
import { mountInterpolation } from "./interpolation.js";
import { KnotEditor } from "./knot-editor.js";
import { fullKnots, showsGeneral, titledSection } from "./parts.js";
import { mountWeights } from "./weights.js";

export interface AdvancedPanel {
  /** Whether advanced mode is on. */
  readonly enabled: boolean;
  /** Turns advanced mode on or off (off: back to the notes' curve, one undo step). */
  setEnabled(on: boolean, record?: boolean): void;
  /** Whether the curve is other than the notes' uniform cubic one (the uniform panels hide). */
  general(): boolean;
  /** After an edit, a lesson or an undo. */
  refresh(): void;
  /** After u changed: the parameter readout of a general curve, the de Boor readout, the plot. */
  showParameter(): void;
  /** After the selection changed. */
  refreshSelection(): void;
}

function degreeSelect(): HTMLSelectElement {
  const select = h("select", { id: "degree-select" });
  for (let p = DEGREE_RANGE.min; p <= DEGREE_RANGE.max; p++) {
    select.append(
      h("option", { value: String(p), text: t("advanced.degree.option", { degree: String(p) }) }),
    );
  }
  return select;
}

export function mountAdvancedPanel(app: DemoApp, enabled: boolean): AdvancedPanel {
  const { figure } = app;
  const toggleBox = h("input", { type: "checkbox", id: "advanced-checkbox" });
  const degree = degreeSelect();
  const presetButtons = {
    uniform: h("button", { type: "button", text: t("advanced.preset.uniform") }),
    clamped: h("button", { type: "button", text: t("advanced.preset.clamped") }),
    bezier: h("button", { type: "button", text: t("advanced.preset.bezier") }),
    circle: h("button", { type: "button", text: t("advanced.preset.circle") }),
  };
  const curveStatus = h("p", { class: "adv-status", role: "status" });
  const hiddenNote = h("p", { class: "note adv-note", text: t("advanced.hiddenNote") });
  const insert = h("button", {
    type: "button",
    id: "insert-knot-button",
    text: t("advanced.insert.button"),
  });
  const insertCaption = h("p", { class: "caption" });
  const insertStatus = h("p", { class: "adv-status", role: "status" });
  const editor = new KnotEditor({
    optionsFor: (knots) => {
      const s = figure.spline;
      return {
        points: figure.points.map((p): [number, number] => [p.x, p.y]),
        options: { degree: s.degree, knots, weights: s.weights ?? undefined },
      };
    },
    apply: (knots, session) => figure.setSpline({ knots }, { coalesce: `knots:${session}` }),
  });
  const knotNote = h("p", { class: "hint" });
  const weights = mountWeights(app);
  const deBoor = mountDeBoor(app);
  const interpolation = mountInterpolation(app);
  const body = h(
    "div",
    { class: "advanced-body" },
    h("p", { class: "caption", text: t("advanced.intro") }),
    h(
      "div",
      { class: "row adv-curve" },
      h("label", { class: "inline", for: "degree-select" }, t("advanced.degree"), " ", degree),
      h(
        "fieldset",
        { class: "adv-presets" },
        h("legend", { text: t("advanced.presets") }),
        ...Object.values(presetButtons),
      ),
    ),
    curveStatus,
    hiddenNote,
    titledSection(
      "advanced.knots.heading",
      h("p", { class: "caption", text: t("advanced.knots.caption") }),
      knotNote,
      editor.element,
    ),
    weights.element,
    deBoor.element,
    titledSection(
      "advanced.insert.heading",
      insertCaption,
      h("div", { class: "row" }, insert),
      insertStatus,
    ),
    interpolation.element,
  );
  const offNote = h("p", { class: "caption", text: t("advanced.offNote") });
  const section = h(
    "section",
    { class: "panel advanced", id: "advanced-panel", "aria-labelledby": "advanced-heading" },
    h(
      "div",
      { class: "panel-head" },
      h("h2", { id: "advanced-heading", text: t("advanced.heading") }),
      h(
        "label",
        { class: "check", for: "advanced-checkbox" },
        toggleBox,
        ` ${t("advanced.toggle")}`,
      ),
    ),
    offNote,
    body,
  );
  byId("advanced-host").replaceWith(section);
  let on = enabled;

  const setCurve = (changes: Parameters<typeof figure.setSpline>[0], text = "") => {
    curveStatus.textContent = "";
    if (figure.setSpline(changes)) curveStatus.textContent = text;
  };
  const n = () => figure.points.length;
  degree.addEventListener("change", () => {
    const p = Number(degree.value);
    const s = figure.spline;
    // A clamped vector stays clamped at the new degree; any other becomes the uniform one.
    const clamped = s.knots && isClampedVector(s.knots, s.degree) && n() > p;
    setCurve({
      degree: p,
      knots: clamped ? Array.from(clampedKnots(n(), p)) : null,
      interpolate: false,
    });
  });
  presetButtons.uniform.addEventListener("click", () =>
    setCurve({ knots: null, interpolate: false }),
  );
  presetButtons.clamped.addEventListener("click", () => {
    const p = figure.spline.degree;
    setCurve({ knots: Array.from(clampedKnots(n(), p)), interpolate: false });
  });
  presetButtons.bezier.addEventListener("click", () => {
    const p = n() - 1;
    if (p < DEGREE_RANGE.min || p > DEGREE_RANGE.max) {
      curveStatus.textContent = t("advanced.preset.bezierCount", {
        points: String(n()),
        max: String(DEGREE_RANGE.max + 1),
      });
      return;
    }
    setCurve(
      { degree: p, knots: Array.from(clampedKnots(n(), p)), interpolate: false },
      t("advanced.preset.bezierDone", { points: String(n()), degree: String(p) }),
    );
  });
  presetButtons.circle.addEventListener("click", () => {
    const preset = EXACT_CIRCLE_PRESET;
    const points = preset.points.map(([x, y]) => ({ x, y }));
    figure.batch("exact-circle", () => {
      if (figure.closed) figure.setClosed(false);
      figure.setSpline({ ...preset.spline, interpolate: false }, { points });
    });
    curveStatus.textContent = t("advanced.preset.circleDone");
  });
  let ghost: ReturnType<typeof setTimeout> | undefined;
  insert.addEventListener("click", () => {
    const u = figure.curveParameter;
    const before = new Float64Array(figure.points.flatMap((p) => [p.x, p.y]));
    if (!figure.insertKnot()) {
      insertStatus.textContent = t("advanced.insert.failed");
      return;
    }
    insertStatus.textContent = t("advanced.insert.done", { u: fmt(u, 3), points: String(n()) });
    // The polygon before, dashed, for a few seconds (or until the next edit): the new one
    // appears around the same curve.
    figure.setOverlay([
      {
        points: before,
        color: "--bspline-accent",
        width: 1.5,
        dash: [3, 4],
        label: t("advanced.insert.before"),
      },
    ]);
    clearTimeout(ghost);
    ghost = setTimeout(() => {
      if (figure.overlay?.[0]?.label === t("advanced.insert.before")) figure.setOverlay(null);
    }, 5000);
  });
  toggleBox.addEventListener("change", () => panel.setEnabled(toggleBox.checked));

  const refreshControls = () => {
    const s = figure.spline;
    const curve = figure.curve;
    const open = !figure.closed;
    degree.value = String(s.degree);
    for (const option of degree.options) option.disabled = open && Number(option.value) >= n();
    setDisabled(degree as unknown as HTMLInputElement, s.interpolate);
    setDisabled(presetButtons.uniform, s.interpolate || (!s.knots && s.degree === 3));
    setDisabled(presetButtons.clamped, s.interpolate || !open || n() <= s.degree);
    setDisabled(presetButtons.bezier, s.interpolate || !open);
    setDisabled(insert, !curve || !open || s.interpolate);
    hiddenNote.hidden = !showsGeneral(app);
    // The knot editor: open curves of control points edit their knots; others show them.
    const editable = open && !s.interpolate && n() > s.degree;
    knotNote.textContent = s.interpolate
      ? t("advanced.knots.interpolation")
      : !open
        ? t("advanced.knots.closed")
        : n() <= s.degree
          ? t("advanced.knots.tooFew", { degree: String(s.degree), needed: String(s.degree + 1) })
          : "";
    knotNote.hidden = knotNote.textContent === "";
    const g = curve && spanGeometry(curve);
    const knots = s.interpolate || !open ? (g?.knots ?? null) : fullKnots(app);
    editor.element.hidden = !knots;
    if (knots) {
      const sel = figure.selection;
      editor.show({
        degree: g && (s.interpolate || !open) ? g.degree : s.degree,
        knots,
        editable,
        u: curve ? figure.curveParameter : undefined,
        selected: sel?.kind === "point" ? sel.index : undefined,
      });
    }
  };

  const showParameter = () => {
    const curve = figure.curve;
    insertCaption.textContent = curve
      ? t("advanced.insert.caption", { u: fmt(figure.curveParameter, 3) })
      : t("advanced.noCurve");
    deBoor.show();
    if (!on) return;
    if (!editor.element.hidden) editor.cursor(curve ? figure.curveParameter : undefined);
    if (!panel.general() || !curve || curve.segmentCount === 0) return;
    // The parameter panel's readout is the uniform cubic curve's: for other curves, say u here.
    const g = spanGeometry(curve);
    const u = figure.curveParameter;
    const span = g.label(g.spanAt(u));
    const [x, y] = curve.pointAt(u);
    const input = byId<HTMLInputElement>("parameter-input");
    input.value = String(app.player.u);
    input.setAttribute("aria-valuetext", t("advanced.readoutValue", { u: fmt(u, 2), span }));
    byId("parameter-readout").textContent = t("advanced.readout", {
      u: fmt(u, 3),
      span,
      x: fmt(x, 1),
      y: fmt(y, 1),
    });
  };

  /** The counts line under the toolbar, for a curve that is not the notes' (spans Q_i…). */
  const refreshCounts = () => {
    const curve = figure.curve;
    if (!panel.general() || !curve || curve.segmentCount === 0) return;
    const g = spanGeometry(curve);
    byId("counts").textContent = figure.spline.interpolate
      ? t("advanced.countsInterpolation", {
          points: String(n()),
          control: String(curve.pointCount),
          spans: String(g.count),
        })
      : t("advanced.counts", {
          points: String(n()),
          degree: String(g.degree),
          spans: String(g.count),
          first: g.label(0),
          last: g.label(g.count - 1),
        });
  };

  const panel: AdvancedPanel = {
    get enabled() {
      return on;
    },
    setEnabled(next, record = true) {
      on = next;
      toggleBox.checked = on;
      body.hidden = !on;
      offNote.hidden = on;
      if (!on) {
        deBoor.stop();
        // Off is the notes' curve: the uniform cubic curve of the points (one undo step).
        if (showsGeneral(app)) figure.setSpline(null, { record });
      }
      panel.refresh();
      app.save();
    },
    general: () => showsGeneral(app),
    refresh() {
      document.body.dataset.curve = panel.general() ? "general" : "uniform";
      refreshCounts();
      // Undo or a link may bring back a curve of another kind: show what it is.
      if (!on && panel.general()) {
        on = true;
        toggleBox.checked = true;
        body.hidden = false;
        offNote.hidden = true;
      }
      if (!on) return;
      refreshControls();
      weights.refresh();
      interpolation.refresh();
      showParameter();
    },
    showParameter,
    refreshSelection() {
      if (!on) return;
      weights.refresh();
      refreshControls();
    },
  };
  body.hidden = !on;
  offNote.hidden = on;
  toggleBox.checked = on;
  return panel;
}
