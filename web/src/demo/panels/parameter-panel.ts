/**
 * The parameter u: the player's controls (Play, Step, Speed, Step size), the slider with its
 * readout, the weights list "Bᵢ₋₃(t) = … × P₂" with Q′, Q″ and κ, and the blending-function
 * plots with their cursor.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { WeightsAtParameter } from "../../index.js";
import { BLENDING_FUNCTIONS, subscript } from "../../model/model.js";
import { nextOnGrid } from "../../model/player.js";
import type { DemoApp } from "../app.js";
import { SPEED_RANGE } from "../page/state-limits.js";
import { isDark } from "../page/theme-choice.js";
import { BlendingPanel } from "./blending-panel.js";
import { byId, fmt, h } from "./markup.js";

export interface ParameterPanel {
  /** After an edit: the slider's range. */
  refresh(): void;
  /** After u or the curve changed: readout, weights, plots. */
  show(): void;
  /** The language changed: Play/Pause, the step sizes, the speed (the readout: `show`). */
  relabel(): void;
}

/** The step sizes in the page's language (the "1 (a segment)" entry is marked up). */
function relabelSteps(select: HTMLSelectElement): void {
  for (const option of select.options) {
    if (!option.dataset.i18n) option.textContent = t.short(Number(option.value));
  }
}

/**
 * Arrow keys move u to the next multiple of the chosen Step (the slider's own step, 0.001, is for
 * dragging); Page Up / Page Down move it by a whole segment (`step` undefined: no grid).
 */
function keyStep(key: string, step: number): { direction: number; step?: number } | undefined {
  const steps: Record<string, { direction: number; step?: number }> = {
    ArrowRight: { direction: 1, step },
    ArrowUp: { direction: 1, step },
    ArrowLeft: { direction: -1, step },
    ArrowDown: { direction: -1, step },
    PageUp: { direction: 1 },
    PageDown: { direction: -1 },
  };
  return steps[key];
}

function mountPlayerControls(app: DemoApp, input: HTMLInputElement): void {
  const { player } = app;
  const speedInput = byId<HTMLInputElement>("speed-input");
  speedInput.min = String(SPEED_RANGE.min);
  speedInput.max = String(SPEED_RANGE.max);
  const speedOutput = byId<HTMLOutputElement>("speed-output");
  speedInput.value = String(player.speed);
  speedOutput.textContent = fmt(player.speed, 2);
  byId("play-button").addEventListener("click", () => player.toggle());
  for (const [id, direction] of [
    ["step-back-button", -1],
    ["step-forward-button", 1],
  ] as const) {
    byId(id).addEventListener("click", () => {
      player.pause();
      player.stepBy(direction);
      app.activity("parameter");
      app.save();
    });
  }
  speedInput.addEventListener("input", () => {
    player.speed = Number(speedInput.value);
    speedOutput.textContent = fmt(player.speed, 2);
    app.save();
  });
  const stepSelect = byId<HTMLSelectElement>("step-select");
  stepSelect.addEventListener("change", () => {
    player.step = Number(stepSelect.value);
  });
  // Page Up / Page Down move by a whole segment; Home / End work natively.
  input.addEventListener("keydown", (e) => {
    const k = keyStep(e.key, player.step);
    if (k === undefined || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    player.pause();
    player.set(
      k.step === undefined
        ? Math.round((player.u + k.direction) / 1e-9) * 1e-9
        : nextOnGrid(player.u, k.step, k.direction),
    );
    app.activity("parameter");
    app.save();
  });
  input.addEventListener("input", () => {
    player.pause();
    player.set(Number(input.value));
    app.activity("parameter");
    app.save();
  });
}

/** The weights list and the point Q(t) it sums to. */
function weightsList(w: WeightsAtParameter, q: readonly [number, number]): HTMLElement[] {
  const dark = isDark();
  const rows = w.indices.map((idx, r) => {
    const weight = w.weights[r];
    const info = BLENDING_FUNCTIONS[r];
    const bar = h("span", { class: "bar", "aria-hidden": "true" });
    bar.style.width = `${Math.max(0, weight) * 100}%`;
    bar.style.height = `${2 + weight * 14}px`;
    bar.style.background = dark ? info.dark : info.light;
    return h(
      "li",
      {},
      h("span", { class: "w-name", text: `${info.name}(t) = ${fmt(weight, 3)}` }),
      h("span", { class: "w-times", text: `× P${subscript(idx)}` }),
      h("span", { class: "bar-track" }, bar),
    );
  });
  const sum = w.weights.reduce((a, b) => a + b, 0);
  return [
    h("ol", { class: "weight-list" }, ...rows),
    h("p", {
      class: "sum",
      text: `Σ = ${fmt(sum, 3)}  ·  Q(u) = ${t.pair(q[0], q[1], 1)}`,
    }),
  ];
}

export function mountParameterPanel(app: DemoApp): ParameterPanel {
  const { figure, player } = app;
  const input = byId<HTMLInputElement>("parameter-input");
  const readout = byId("parameter-readout");
  const weightsBody = byId("weights-body");
  const blending = new BlendingPanel(
    byId<HTMLCanvasElement>("local-plot"),
    byId<HTMLCanvasElement>("global-plot"),
    () => app.showParameter(),
  );
  mountPlayerControls(app, input);

  const show = () => {
    const curve = figure.curve;
    const u = player.u;
    input.value = String(u);
    if (!curve || curve.segmentCount === 0) {
      readout.textContent = t("demo.readout.none");
      weightsBody.replaceChildren(h("p", { text: "—" }));
      blending.draw(figure.curve, { u }, isDark());
      return;
    }
    const uu = Math.min(u, curve.segmentCount);
    const w = curve.weightsAt(uu);
    const [x, y] = curve.pointAt(uu);
    const segment = `Q${subscript(w.segment + 3)}`;
    readout.textContent = t("demo.readout", {
      u: fmt(u, 3),
      segment,
      t: fmt(w.t, 3),
      q: t.pair(x, y, 1),
    });
    input.setAttribute(
      "aria-valuetext",
      t("demo.readout.value", { u: fmt(u, 2), segment: `Q${w.segment + 3}`, t: fmt(w.t, 2) }),
    );
    const d1 = curve.derivativeAt(uu, 1);
    const d2 = curve.derivativeAt(uu, 2);
    weightsBody.replaceChildren(
      ...weightsList(w, [x, y]),
      h("p", {
        class: "derivs",
        text: `Q′(u) = ${t.pair(d1[0], d1[1], 1)} · Q″(u) = ${t.pair(d2[0], d2[1], 1)} · κ = ${fmt(curve.curvatureAt(uu), 4)}`,
      }),
    );
    blending.draw(figure.curve, { u, at: w }, isDark());
  };
  const stepSelect = byId<HTMLSelectElement>("step-select");
  const speedOutput = byId<HTMLOutputElement>("speed-output");
  const playButton = byId<HTMLButtonElement>("play-button");
  const relabel = () => {
    relabelSteps(stepSelect);
    speedOutput.textContent = fmt(player.speed, 2);
    playButton.textContent = t(player.playing ? "demo.pause" : "demo.play");
    // The readout and the weights follow with the app's showParameter (which knows the curve).
  };
  relabel();
  return {
    refresh() {
      input.max = String(Math.max(0, figure.segmentCount));
    },
    show,
    relabel,
  };
}
