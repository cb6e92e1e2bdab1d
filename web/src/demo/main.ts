/**
 * The teaching demo page: wires the shared {@link Figure} to the toolbar, the parameter player, the
 * panels (selection & matrix equation, blending functions, layers, affine invariance, export/import),
 * the lessons and glossary, and keeps points + settings in the URL hash and localStorage.
 * @module
 */
import "./demo.css";
import { adoptFigureStyles, Figure } from "../figure/index.js";
import { init } from "../index.js";
import {
  BLENDING_FUNCTIONS,
  DESIGN_HEIGHT,
  DESIGN_WIDTH,
  LAYERS,
  type LayerKey,
  type SampleMethod,
  subscript,
} from "../model.js";
import { browserScheduler, Player } from "../player.js";
import { type AffineControls, isIdentity, NEUTRAL_CONTROLS } from "./affine.js";
import { affineOverlay, compareAffine } from "./affine-panel.js";
import { BlendingPanel } from "./blending-panel.js";
import { byId, fmt, fmtSmall, h, isTextField, setDisabled } from "./dom.js";
import { GLOSSARY } from "./glossary.js";
import { download, parsePointsJSON, pointsToJSON } from "./io.js";
import { renderJoinPanel } from "./join-panel.js";
import { LESSONS } from "./lessons.js";
import { renderSelectionPanel } from "./matrix-panel.js";
import { type DemoState, decodeState, defaultState, encodeState } from "./state.js";
import { applyTheme, isDark, readThemeChoice, THEME_KEY, type ThemeChoice } from "./theme.js";

const STORAGE_KEY = "bspline-lab:demo";

function storage(): Storage | undefined {
  try {
    return globalThis.localStorage;
  } catch {
    return undefined;
  }
}

function initialState(): { state: DemoState; fresh: boolean } {
  if (/(^#|&)p=/.test(location.hash)) return { state: decodeState(location.hash), fresh: false };
  const saved = storage()?.getItem(STORAGE_KEY);
  if (saved) return { state: decodeState(saved), fresh: false };
  return { state: defaultState(), fresh: true };
}

async function main(): Promise<void> {
  const themeSelect = byId<HTMLSelectElement>("theme-select");
  const themeChoice = readThemeChoice(storage());
  applyTheme(themeChoice);
  themeSelect.value = themeChoice;

  await init();
  adoptFigureStyles(document);

  const { state, fresh } = initialState();
  const reducedMotion =
    globalThis.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;

  const host = byId("figure-host");
  byId("figure-fallback").remove();
  const figure = new Figure(host, {
    width: DESIGN_WIDTH,
    height: DESIGN_HEIGHT,
    points: state.points,
    closed: state.closed,
    layers: state.layers,
    sampleStep: state.sampleStep,
    sampleMethod: state.sampleMethod,
    label: "B-spline curve editor",
  });

  // ---------- elements ----------
  const undoButton = byId<HTMLButtonElement>("undo-button");
  const redoButton = byId<HTMLButtonElement>("redo-button");
  const deleteButton = byId<HTMLButtonElement>("delete-button");
  const moveButton = byId<HTMLButtonElement>("move-button");
  const triplicateButton = byId<HTMLButtonElement>("triplicate-button");
  const clampButton = byId<HTMLButtonElement>("clamp-button");
  const closedBox = byId<HTMLInputElement>("closed-checkbox");
  const counts = byId("counts");
  const message = byId("message");
  const playButton = byId<HTMLButtonElement>("play-button");
  const speedInput = byId<HTMLInputElement>("speed-input");
  const speedOutput = byId<HTMLOutputElement>("speed-output");
  const stepSelect = byId<HTMLSelectElement>("step-select");
  const parameterInput = byId<HTMLInputElement>("parameter-input");
  const readout = byId("parameter-readout");
  const weightsBody = byId("weights-body");
  const selectionBody = byId("selection-body");
  const joinBody = byId("join-body");
  const segmentSelect = byId<HTMLSelectElement>("segment-select");
  const layerList = byId("layer-list");
  const deltaInput = byId<HTMLInputElement>("delta-input");
  const deltaOutput = byId<HTMLOutputElement>("delta-output");
  const differenceOutput = byId("difference-output");
  const ioMessage = byId("io-message");
  const blending = new BlendingPanel(
    byId<HTMLCanvasElement>("local-plot"),
    byId<HTMLCanvasElement>("global-plot"),
  );

  // ---------- persistence ----------
  let saveTimer: ReturnType<typeof setTimeout> | undefined;
  const currentState = (): DemoState => ({
    points: figure.points.map((p) => ({ x: p.x, y: p.y })),
    closed: figure.closed,
    layers: figure.layers,
    sampleStep: figure.sampleStep,
    sampleMethod: figure.sampleMethod,
    speed: player.speed,
    parameter: player.playing ? undefined : player.u,
    lesson: lessonIndex,
  });
  const save = () => {
    clearTimeout(saveTimer);
    saveTimer = setTimeout(() => {
      const text = encodeState(currentState());
      try {
        storage()?.setItem(STORAGE_KEY, text);
      } catch {
        /* storage full or disabled: the link still works */
      }
      history.replaceState(null, "", `#${text}`);
    }, 200);
  };

  // ---------- player ----------
  const player = new Player({
    scheduler: browserScheduler,
    onChange: (u) => {
      figure.setParameter(u);
      showParameter();
    },
    onPlayingChange: (playing) => {
      playButton.textContent = playing ? "Pause" : "Play";
      if (playing && !figure.layers.weights) {
        figure.setLayers({ weights: true });
        syncLayerBoxes();
      }
      save();
    },
  });
  player.speed = state.speed;
  speedInput.value = String(state.speed);
  speedOutput.textContent = fmt(state.speed, 2);

  let lessonIndex: number | undefined = state.lesson;

  // ---------- renderers ----------
  function showParameter(): void {
    const curve = figure.curve;
    const u = player.u;
    parameterInput.value = String(u);
    renderJoin();
    if (!curve || curve.segmentCount === 0) {
      readout.textContent = "No curve yet: add control points.";
      weightsBody.replaceChildren(h("p", { text: "—" }));
      drawBlending();
      return;
    }
    const w = curve.weightsAt(Math.min(u, curve.segmentCount));
    const [x, y] = curve.pointAt(Math.min(u, curve.segmentCount));
    readout.textContent = `u = ${fmt(u, 3)} · segment Q${subscript(w.segment + 3)} · local t = ${fmt(w.t, 3)} · Q = (${fmt(x, 1)}, ${fmt(y, 1)})`;
    parameterInput.setAttribute(
      "aria-valuetext",
      `u = ${fmt(u, 2)}, segment Q${w.segment + 3}, t = ${fmt(w.t, 2)}`,
    );
    renderWeights(w, [x, y]);
    const uu = Math.min(u, curve.segmentCount);
    const d1 = curve.derivativeAt(uu, 1);
    const d2 = curve.derivativeAt(uu, 2);
    weightsBody.append(
      h("p", {
        class: "derivs",
        text: `Q′(t) = (${fmt(d1[0], 1)}, ${fmt(d1[1], 1)}) · Q″(t) = (${fmt(d2[0], 1)}, ${fmt(d2[1], 1)}) · κ = ${fmt(curve.curvatureAt(uu), 4)}`,
      }),
    );
    drawBlending(w);
  }

  function renderWeights(
    w: { segment: number; t: number; indices: number[]; weights: number[] },
    q: [number, number],
  ): void {
    const dark = isDark();
    const rows = w.indices.map((idx, r) => {
      const weight = w.weights[r];
      const bar = h("span", { class: "bar", "aria-hidden": "true" });
      bar.style.width = `${Math.max(0, weight) * 100}%`;
      bar.style.height = `${2 + weight * 14}px`;
      bar.style.background = dark ? BLENDING_FUNCTIONS[r].dark : BLENDING_FUNCTIONS[r].light;
      return h(
        "li",
        {},
        h("span", {
          class: "w-name",
          text: `${BLENDING_FUNCTIONS[r].name}(t) = ${fmt(weight, 3)}`,
        }),
        h("span", { class: "w-times", text: `× P${subscript(idx)}` }),
        h("span", { class: "bar-track" }, bar),
      );
    });
    const sum = w.weights.reduce((a, b) => a + b, 0);
    weightsBody.replaceChildren(
      h("ol", { class: "weight-list" }, ...rows),
      h("p", {
        class: "sum",
        text: `Σ = ${fmt(sum, 3)}  ·  Q(t) = (${fmt(q[0], 1)}, ${fmt(q[1], 1)})`,
      }),
    );
  }

  function drawBlending(w?: { segment: number; t: number; indices: number[]; weights: number[] }) {
    blending.draw(figure.curve, { u: player.u, at: w }, isDark());
  }

  function renderCounts(): void {
    const n = figure.points.length;
    const segs = figure.segmentCount;
    const range = segs > 0 ? ` (Q${subscript(3)}…Q${subscript(segs + 2)})` : "";
    counts.textContent = `${n} control point${n === 1 ? "" : "s"}${n > 0 ? ` (m = ${n - 1})` : ""} · ${segs} segment${segs === 1 ? "" : "s"}${range}${figure.closed ? " · closed" : ""}`;
    counts.dataset.segments = String(segs);
  }

  function renderSegmentSelect(): void {
    const segs = figure.segmentCount;
    const sel = figure.selection;
    const options = [h("option", { value: "", text: "none" })];
    for (let k = 0; k < segs; k++)
      options.push(h("option", { value: String(k), text: `Q${subscript(k + 3)}` }));
    segmentSelect.replaceChildren(...options);
    segmentSelect.value = sel?.kind === "segment" ? String(sel.index) : "";
  }

  function renderToolbar(): void {
    setDisabled(undoButton, !figure.canUndo);
    setDisabled(redoButton, !figure.canRedo);
    const sel = figure.selection;
    const point = sel?.kind === "point";
    setDisabled(deleteButton, !point);
    setDisabled(moveButton, !point);
    setDisabled(triplicateButton, !point);
    setDisabled(clampButton, figure.points.length < 2 || figure.closed);
    closedBox.checked = figure.closed;
  }

  function renderSelection(): void {
    const sel = figure.selection;
    renderSelectionPanel(selectionBody, figure.curve, figure.points, sel);
    segmentSelect.value = sel?.kind === "segment" ? String(sel.index) : "";
    renderJoin();
  }

  /** Q, Q′, Q″, Q‴ on both sides of the knot at the cursor or at the selected segment's start. */
  function renderJoin(): void {
    const curve = figure.curve;
    const u = curve ? Math.min(player.u, curve.segmentCount) : 0;
    renderJoinPanel(joinBody, curve, u, figure.selection);
  }

  function renderDifference(): void {
    const d = figure.maxSampleDifference;
    const spp = Math.max(1, Math.round(1 / figure.sampleStep));
    differenceOutput.textContent =
      figure.segmentCount > 0 && typeof d === "number"
        ? `${spp} steps per segment. Largest distance between brute-force and forward-difference points: ${fmtSmall(d)} px.`
        : "";
  }

  // ---------- affine ----------
  const affineInputs = {
    rotate: byId<HTMLInputElement>("affine-rotate"),
    scaleX: byId<HTMLInputElement>("affine-sx"),
    scaleY: byId<HTMLInputElement>("affine-sy"),
    shear: byId<HTMLInputElement>("affine-shear"),
  };
  const affineOutputs = {
    rotate: byId("affine-rotate-out"),
    scaleX: byId("affine-sx-out"),
    scaleY: byId("affine-sy-out"),
    shear: byId("affine-shear-out"),
  };
  const affineDeviation = byId("affine-deviation");
  const affinePanel = byId("affine-heading").closest("section") as HTMLElement;
  const affineApply = byId<HTMLButtonElement>("affine-apply");
  const affineReset = byId<HTMLButtonElement>("affine-reset");
  const affineControls = (): AffineControls => ({
    rotate: Number(affineInputs.rotate.value),
    scaleX: Number(affineInputs.scaleX.value),
    scaleY: Number(affineInputs.scaleY.value),
    shear: Number(affineInputs.shear.value),
  });
  function renderAffine(): void {
    const c = affineControls();
    for (const k of Object.keys(affineInputs) as (keyof AffineControls)[]) {
      affineOutputs[k].textContent = String(c[k]);
    }
    const identity = isIdentity(c);
    const cmp = compareAffine(figure.points, figure.closed, c);
    // Preview on the figure itself while the map is not the identity.
    figure.setOverlay(cmp && !identity ? affineOverlay(cmp, figure.closed) : null);
    affinePanel.classList.toggle("previewing", Boolean(cmp && !identity));
    affineDeviation.textContent = !cmp
      ? "Add points to get a curve."
      : identity
        ? "Move a slider: the figure previews the map until you apply or reset it."
        : `Previewed on the figure. Wide line: the curve of the transformed points. Dashed: the original curve's samples, transformed. Largest deviation: ${fmtSmall(cmp.deviation)} px (rounding only).`;
    setDisabled(affineApply, !cmp || identity);
    setDisabled(affineReset, identity);
  }

  // ---------- layers ----------
  const layerBoxes = new Map<LayerKey, HTMLInputElement>();
  for (const { key, label } of LAYERS) {
    const box = h("input", { type: "checkbox", id: `layer-${key}` });
    box.addEventListener("change", () => {
      figure.setLayers({ [key]: box.checked });
      save();
      renderDifference();
    });
    layerBoxes.set(key, box);
    layerList.append(h("label", { class: "check", for: `layer-${key}` }, box, ` ${label}`));
  }
  function syncLayerBoxes(): void {
    const layers = figure.layers;
    for (const [key, box] of layerBoxes) box.checked = layers[key];
  }
  function syncSampling(): void {
    deltaInput.value = String(figure.sampleStep);
    deltaOutput.textContent = fmt(figure.sampleStep, 2);
    for (const radio of document.querySelectorAll<HTMLInputElement>('input[name="method"]')) {
      radio.checked = radio.value === figure.sampleMethod;
    }
  }

  // ---------- lessons ----------
  const lessonSelect = byId<HTMLSelectElement>("lesson-select");
  lessonSelect.replaceChildren(
    h("option", { value: "", text: "Your figure (no lesson)", disabled: true }),
    ...LESSONS.map((l, i) => h("option", { value: String(i), text: `${i + 1}. ${l.title}` })),
  );
  /** The lesson panel: the open lesson, or "Your figure" (a shared link, a saved or imported figure). */
  function renderLesson(): void {
    const i = lessonIndex;
    const body = byId("lesson-body");
    const reload = byId<HTMLButtonElement>("lesson-reload");
    if (i === undefined) {
      byId("lesson-counter").textContent = `${LESSONS.length} lessons`;
      byId("lesson-title").textContent = "Your figure";
      byId("lesson-section").textContent = "";
      body.replaceChildren(
        h("p", {
          text: "This figure is not one of the lessons: it comes from a shared link, a saved session or an import.",
        }),
        h("p", {
          text: "Choose a lesson in the list or press Next to start with lesson 1. Loading a lesson replaces these points; Undo brings them back.",
        }),
      );
      lessonSelect.value = "";
      setDisabled(reload, true);
      setDisabled(byId<HTMLButtonElement>("lesson-prev"), true);
      setDisabled(byId<HTMLButtonElement>("lesson-next"), false);
      return;
    }
    const lesson = LESSONS[i];
    byId("lesson-counter").textContent = `Lesson ${i + 1} of ${LESSONS.length}`;
    byId("lesson-title").textContent = lesson.title;
    byId("lesson-section").textContent = `Notes: ${lesson.notesSection}`;
    // Static, trusted markup written for the demo (see lessons.ts).
    body.innerHTML = lesson.html;
    if (lesson.variant) {
      const button = h("button", { type: "button", class: "variant", text: lesson.variant.label });
      button.addEventListener("click", () => applyLesson(i, true));
      body.append(button);
    }
    lessonSelect.value = String(i);
    setDisabled(reload, false);
    setDisabled(byId<HTMLButtonElement>("lesson-prev"), i === 0);
    setDisabled(byId<HTMLButtonElement>("lesson-next"), i === LESSONS.length - 1);
  }
  /** `record: false` loads the lesson as the starting document (first visit: nothing to undo). */
  function applyLesson(i: number, variant = false, record = true): void {
    lessonIndex = Math.max(0, Math.min(LESSONS.length - 1, i));
    const lesson = LESSONS[lessonIndex];
    const c = variant && lesson.variant ? lesson.variant.config : lesson.config;
    if (record) {
      // Points and closed as one undo step: Undo brings back the whole previous figure.
      figure.batch("lesson", () => {
        figure.setPoints(c.points, { record: true });
        if (figure.closed !== c.closed) figure.setClosed(c.closed, { record: true });
      });
    } else {
      figure.setClosed(c.closed, { record: false });
      figure.setPoints(c.points, { record: false });
    }
    figure.setLayers(c.layers);
    if (c.sampleStep !== undefined) setSampleStep(c.sampleStep);
    if (c.sampleMethod !== undefined) setSampleMethod(c.sampleMethod);
    figure.select(c.selection);
    player.setDomain(figure.segmentCount);
    player.set(c.parameter ?? 0);
    syncLayerBoxes();
    syncSampling();
    renderLesson();
    refreshAll();
    save();
  }

  function setSampleStep(d: number): void {
    figure.sampleStep = d;
  }
  function setSampleMethod(m: SampleMethod): void {
    figure.sampleMethod = m;
  }

  // ---------- everything after an edit ----------
  function refreshAll(): void {
    player.setDomain(figure.segmentCount);
    parameterInput.max = String(Math.max(0, figure.segmentCount));
    renderCounts();
    renderSegmentSelect();
    renderToolbar();
    renderSelection();
    renderDifference();
    renderAffine();
    showParameter();
  }

  figure.addEventListener("edit", () => {
    message.textContent = "";
    refreshAll();
    save();
  });
  figure.addEventListener("selectionchange", () => {
    renderToolbar();
    renderSelection();
  });
  figure.addEventListener("historychange", renderToolbar);
  figure.addEventListener("parameterchange", (e) => {
    const u = (e as CustomEvent<{ u: number }>).detail?.u;
    if (typeof u === "number" && Math.abs(u - player.u) > 1e-9) player.set(u);
  });

  // ---------- toolbar ----------
  undoButton.addEventListener("click", () => figure.undo());
  redoButton.addEventListener("click", () => figure.redo());
  const selectedPoint = (): number | undefined => {
    const sel = figure.selection;
    return sel?.kind === "point" ? sel.index : undefined;
  };
  deleteButton.addEventListener("click", () => {
    const i = selectedPoint();
    if (i !== undefined) figure.deletePoint(i);
  });
  moveButton.addEventListener("click", () => {
    const i = selectedPoint();
    if (i === undefined) return;
    figure.beginMoveMode(i); // the figure says "Click where P_i should go" in its live region
  });
  triplicateButton.addEventListener("click", () => {
    const i = selectedPoint();
    if (i !== undefined) figure.triplicatePoint(i);
  });
  clampButton.addEventListener("click", () => figure.clampEnds());
  closedBox.addEventListener("change", () => figure.setClosed(closedBox.checked, { record: true }));
  segmentSelect.addEventListener("change", () => {
    const v = segmentSelect.value;
    figure.select(v === "" ? null : { kind: "segment", index: Number(v) });
  });

  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented) return;
    // Text fields keep their own undo; from anywhere else (buttons, sliders, selects, check
    // boxes, the figure) Ctrl+Z undoes the last edit of the figure.
    if (isTextField(e.target)) return;
    const mod = e.ctrlKey || e.metaKey;
    if (!mod) return;
    const key = e.key.toLowerCase();
    if (key === "z" && !e.shiftKey) {
      e.preventDefault();
      figure.undo();
    } else if ((key === "z" && e.shiftKey) || key === "y") {
      e.preventDefault();
      figure.redo();
    }
  });

  // ---------- player controls ----------
  playButton.addEventListener("click", () => player.toggle());
  byId("step-back-button").addEventListener("click", () => {
    player.pause();
    player.stepBy(-1);
    save();
  });
  byId("step-forward-button").addEventListener("click", () => {
    player.pause();
    player.stepBy(1);
    save();
  });
  speedInput.addEventListener("input", () => {
    player.speed = Number(speedInput.value);
    speedOutput.textContent = fmt(player.speed, 2);
    save();
  });
  stepSelect.addEventListener("change", () => {
    player.step = Number(stepSelect.value);
  });
  // Arrow keys move u by the chosen Step (the slider's own step, 0.001, is for dragging);
  // Page Up / Page Down by a whole segment; Home / End work natively.
  parameterInput.addEventListener("keydown", (e) => {
    const delta: Record<string, number> = {
      ArrowRight: player.step,
      ArrowUp: player.step,
      ArrowLeft: -player.step,
      ArrowDown: -player.step,
      PageUp: 1,
      PageDown: -1,
    };
    const d = delta[e.key];
    if (d === undefined || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    player.pause();
    player.set(Math.round((player.u + d) / 1e-9) * 1e-9);
    save();
  });
  parameterInput.addEventListener("input", () => {
    player.pause();
    player.set(Number(parameterInput.value));
    save();
  });

  // ---------- sampling ----------
  deltaInput.addEventListener("input", () => {
    setSampleStep(Number(deltaInput.value));
    deltaOutput.textContent = fmt(Number(deltaInput.value), 2);
    renderDifference();
    save();
  });
  for (const radio of document.querySelectorAll<HTMLInputElement>('input[name="method"]')) {
    radio.addEventListener("change", () => {
      if (!radio.checked) return;
      setSampleMethod(radio.value as SampleMethod);
      if (!figure.layers.samples) {
        figure.setLayers({ samples: true });
        syncLayerBoxes();
      }
      renderDifference();
      save();
    });
  }

  // ---------- affine ----------
  for (const input of Object.values(affineInputs)) input.addEventListener("input", renderAffine);
  const resetAffine = () => {
    affineInputs.rotate.value = String(NEUTRAL_CONTROLS.rotate);
    affineInputs.scaleX.value = String(NEUTRAL_CONTROLS.scaleX);
    affineInputs.scaleY.value = String(NEUTRAL_CONTROLS.scaleY);
    affineInputs.shear.value = String(NEUTRAL_CONTROLS.shear);
    renderAffine();
  };
  affineReset.addEventListener("click", () => {
    // Keep the keyboard in the panel: the button disables itself.
    resetAffine();
    affineInputs.rotate.focus();
  });
  affineApply.addEventListener("click", () => {
    const cmp = compareAffine(figure.points, figure.closed, affineControls());
    if (!cmp) return;
    // Neutral controls first, so that the edit's refresh draws no stale preview.
    resetAffine();
    figure.transformPoints(cmp.matrix); // one edit: one undo step
    affineInputs.rotate.focus();
  });
  // Escape in the panel cancels the preview.
  affinePanel.addEventListener("keydown", (e) => {
    if (e.key === "Escape" && !isIdentity(affineControls())) {
      e.preventDefault();
      resetAffine();
    }
  });

  // ---------- lessons ----------
  byId("lesson-prev").addEventListener("click", () => applyLesson((lessonIndex ?? 0) - 1));
  byId("lesson-next").addEventListener("click", () =>
    applyLesson(lessonIndex === undefined ? 0 : lessonIndex + 1),
  );
  byId("lesson-reload").addEventListener("click", () => applyLesson(lessonIndex ?? 0));
  lessonSelect.addEventListener("change", () => applyLesson(Number(lessonSelect.value)));

  // ---------- glossary ----------
  byId("glossary-body").replaceChildren(
    ...GLOSSARY.map((g) => {
      const body = h("div", { class: "glossary-text" });
      body.innerHTML = g.html; // static markup from glossary.ts
      return h("details", {}, h("summary", { text: g.term }), body);
    }),
  );

  // ---------- export / import ----------
  byId("export-svg").addEventListener("click", () => {
    download(new Blob([figure.toSVG()], { type: "image/svg+xml" }), "bspline.svg");
  });
  byId("export-png").addEventListener("click", async () => {
    try {
      download(await figure.toPNGBlob(), "bspline.png");
    } catch (e) {
      ioMessage.textContent = `Could not make the PNG: ${(e as Error).message}`;
    }
  });
  byId("export-json").addEventListener("click", () => {
    download(
      new Blob([pointsToJSON(figure.points, figure.closed)], { type: "application/json" }),
      "bspline-points.json",
    );
  });
  const importText = (text: string, source: string) => {
    const result = parsePointsJSON(text);
    if (!result.ok) {
      ioMessage.dataset.kind = "error";
      ioMessage.textContent = `Could not import ${source}: ${result.error}. Your points are unchanged.`;
      return;
    }
    const { points, closed } = result.value;
    figure.batch("import", () => {
      figure.setPoints(points, { record: true });
      if (closed !== undefined && closed !== figure.closed)
        figure.setClosed(closed, { record: true });
    });
    lessonIndex = undefined; // the imported points are the reader's figure, not a lesson's
    renderLesson();
    save();
    ioMessage.dataset.kind = "ok";
    ioMessage.textContent = `Imported ${points.length} points from ${source}. Undo brings back the previous ones.`;
  };
  byId("import-button").addEventListener("click", () => {
    importText(byId<HTMLTextAreaElement>("import-text").value, "the pasted text");
  });
  byId<HTMLInputElement>("import-file").addEventListener("change", async (e) => {
    const input = e.target as HTMLInputElement;
    const file = input.files?.[0];
    if (!file) return;
    importText(await file.text(), file.name);
    input.value = "";
  });
  byId("share-button").addEventListener("click", async () => {
    clearTimeout(saveTimer);
    const text = encodeState(currentState());
    history.replaceState(null, "", `#${text}`);
    const url = location.href;
    const fallback = byId("share-fallback");
    const field = byId<HTMLInputElement>("share-url");
    field.value = url;
    try {
      await navigator.clipboard.writeText(url);
      message.textContent = "Share link copied: it contains the points and the settings.";
    } catch {
      fallback.hidden = false;
      field.focus();
      field.select();
      message.textContent = "Copy the share link from the Export & import panel.";
    }
  });

  // ---------- theme ----------
  const redrawForTheme = () => {
    figure.refreshTheme();
    showParameter();
    renderAffine();
  };
  themeSelect.addEventListener("change", () => {
    const choice = themeSelect.value as ThemeChoice;
    applyTheme(choice);
    try {
      storage()?.setItem(THEME_KEY, choice);
    } catch {
      /* ignore */
    }
    redrawForTheme();
  });
  globalThis
    .matchMedia?.("(prefers-color-scheme: dark)")
    .addEventListener("change", redrawForTheme);
  new ResizeObserver(() => {
    showParameter();
  }).observe(byId("blending-heading").parentElement as HTMLElement);

  // ---------- sticky stage ----------
  // On wide screens the stage stays in view while the panels scroll. When it is taller than the
  // window it sticks further up, by its bottom edge, but never so far that the figure's top leaves
  // the window: the figure (where the affine preview shows) stays whole, the toolbar comes back
  // at the top of the page and the end of the weights list at its end.
  const stage = byId("figure-host").closest(".stage") as HTMLElement;
  // A focused control of the stage (the toolbar, say) is kept in the window too: the keyboard
  // focus never hides above it.
  const placeStage = (focused: Element | null = stageFocus()) => {
    const stageTop = stage.getBoundingClientRect().top;
    const figureTop = host.getBoundingClientRect().top - stageTop;
    const byBottom = Math.min(8, window.innerHeight - stage.offsetHeight - 8);
    let top = Math.max(byBottom, 8 - figureTop);
    if (focused) top = Math.max(top, 8 - (focused.getBoundingClientRect().top - stageTop));
    stage.style.top = `${Math.min(8, top)}px`;
  };
  const stageFocus = (): Element | null => {
    const a = document.activeElement;
    return a && a !== document.body && stage.contains(a) ? a : null;
  };
  new ResizeObserver(() => placeStage()).observe(stage);
  window.addEventListener("resize", () => placeStage());
  stage.addEventListener("focusin", (e) => placeStage(e.target as Element));
  stage.addEventListener("focusout", (e) => {
    const next = e.relatedTarget as Element | null;
    if (!next || !stage.contains(next)) placeStage(null);
  });

  // ---------- start ----------
  syncLayerBoxes();
  syncSampling();
  if (fresh) {
    applyLesson(0, false, false);
  } else {
    renderLesson();
    refreshAll();
    if (state.parameter !== undefined) player.set(state.parameter);
  }
  if (!reducedMotion && state.parameter === undefined) player.play();
  else showParameter();

  Object.assign(globalThis, { bsplineDemo: { figure, player, state: currentState } });
  document.documentElement.dataset.ready = "true";
}

main().catch((e: unknown) => {
  const el = document.getElementById("figure-fallback") ?? document.getElementById("message");
  if (el) el.textContent = `The demo could not start: ${(e as Error).message}`;
  console.error(e);
});
