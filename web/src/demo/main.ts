/**
 * The teaching demo page: creates the shared {@link Figure} and the parameter {@link Player},
 * mounts each panel on them and connects their refreshes. Every panel lives in its own module
 * (toolbar, parameter, selection, layers, affine, lessons, export/import, theme, glossary,
 * sticky stage); points and settings are kept in the URL hash and localStorage (persistence.ts).
 * @module
 */
import "./demo.css";
import { adoptFigureStyles, Figure, historyShortcut } from "../figure/index.js";
import { buildCurve, minimumPointsFor, readSpline } from "../figure/spline.js";
import { init } from "../index.js";
import { DESIGN_HEIGHT, DESIGN_WIDTH } from "../model.js";
import { browserScheduler, Player } from "../player.js";
import { type AdvancedPanel, mountAdvancedPanel } from "./advanced/panel.js";
import { checkSpline } from "./advanced/state.js";
import { say } from "./advanced/strings.js";
import { mountAffinePanel } from "./affine-panel.js";
import type { DemoApp } from "./app.js";
import { byId, isTextField } from "./dom.js";
import { mountGlossary } from "./glossary.js";
import { mountIoPanel } from "./io-panel.js";
import { type LayersPanel, mountLayersPanel } from "./layers-panel.js";
import { type LessonPanel, mountLessonPanel } from "./lesson-panel.js";
import { mountParameterPanel, type ParameterPanel } from "./parameter-panel.js";
import { initialState, Persistence, storage } from "./persistence.js";
import { mountSelectionPanel, type SelectionPanel } from "./selection-panel.js";
import { mountStickyStage } from "./stage.js";
import type { DemoState } from "./state.js";
import { mountThemeSelect } from "./theme.js";
import { mountToolbar, type Toolbar } from "./toolbar.js";

/** The panels, once mounted. */
interface Panels {
  toolbar: Toolbar;
  parameter: ParameterPanel;
  selection: SelectionPanel;
  layers: LayersPanel;
  affine: { refresh(): void };
  lessons: LessonPanel;
  advanced: AdvancedPanel;
}

function createFigure(state: DemoState): Figure {
  byId("figure-fallback").remove();
  return new Figure(byId("figure-host"), {
    width: DESIGN_WIDTH,
    height: DESIGN_HEIGHT,
    points: state.points,
    closed: state.closed,
    layers: state.layers,
    sampleStep: state.sampleStep,
    sampleMethod: state.sampleMethod,
    spline: state.spline,
    label: "B-spline curve editor",
  });
}

/** Settings from a link or a session that the core rejects are dropped, and said (#9). */
function checkInitialSpline(state: DemoState, problems: string[]): void {
  state.spline = checkSpline(
    state.points,
    state.closed,
    state.spline,
    (points, closed, s) => {
      const settings = readSpline(s);
      // Too few points for the curve is not an error: the figure says how many to add.
      if (points.length < minimumPointsFor(closed, settings)) return { free() {} };
      return buildCurve(points, closed, settings);
    },
    problems,
  );
}

/** The app the panels share; its refreshes reach the panels through `panels()`. */
function createApp(figure: Figure, state: DemoState, panels: () => Panels): DemoApp {
  const playButton = byId<HTMLButtonElement>("play-button");
  const player = new Player({
    scheduler: browserScheduler,
    onChange: (u) => {
      figure.setParameter(u);
      app.showParameter();
    },
    onPlayingChange: (playing) => {
      playButton.textContent = playing ? "Pause" : "Play";
      if (playing && !figure.layers.weights) {
        figure.setLayers({ weights: true });
        app.syncControls();
      }
      app.save();
    },
  });
  player.speed = state.speed;
  const persistence = new Persistence(() => currentState(app));
  const app: DemoApp = {
    figure,
    player,
    lesson: state.lesson,
    save: () => persistence.save(),
    shareLink: () => persistence.linkNow(),
    refreshAll: () => {
      const p = panels();
      player.setDomain(figure.segmentCount);
      p.parameter.refresh();
      p.toolbar.refresh();
      p.advanced.refresh();
      // The panels of the notes' uniform cubic curve hide while the curve is another (#9).
      if (!p.advanced.general()) {
        p.selection.refresh();
        p.affine.refresh();
      } else figure.setOverlay(null);
      p.layers.refreshDifference();
      app.showParameter();
    },
    showParameter: () => {
      const p = panels();
      if (p.advanced.general()) {
        p.advanced.showParameter();
        return;
      }
      p.selection.refreshJoin();
      p.parameter.show();
      p.advanced.showParameter();
    },
    syncControls: () => panels().layers.sync(),
  };
  return app;
}

/** What the demo saves and shares. */
function currentState({ figure, player, lesson }: DemoApp): DemoState {
  return {
    points: figure.points,
    closed: figure.closed,
    layers: figure.layers,
    sampleStep: figure.sampleStep,
    sampleMethod: figure.sampleMethod,
    speed: player.speed,
    parameter: player.playing ? undefined : player.u,
    lesson,
    advanced: advancedOn(),
    spline: figure.spline,
  };
}

/** Whether advanced mode is on (set once the panel is mounted). */
let advancedOn = () => false;

function mountPanels(app: DemoApp, state: DemoState): Panels {
  const lessons = mountLessonPanel(app);
  const advanced = mountAdvancedPanel(app, state.advanced === true);
  advancedOn = () => advanced.enabled;
  const panels: Panels = {
    toolbar: mountToolbar(app),
    parameter: mountParameterPanel(app),
    selection: mountSelectionPanel(app),
    layers: mountLayersPanel(app),
    affine: mountAffinePanel(app.figure),
    lessons,
    advanced,
  };
  mountIoPanel(app, {
    onImported: () => {
      app.lesson = undefined; // the imported points are the reader's figure, not a lesson's
      lessons.render();
      app.save();
    },
  });
  mountGlossary(byId("glossary-body"));
  const host = byId("figure-host");
  mountStickyStage(host.closest(".stage") as HTMLElement, host);
  return panels;
}

/** The figure's events refresh the panels; the undo shortcut works from anywhere on the page. */
function listen(app: DemoApp, { toolbar, selection, advanced }: Panels): void {
  const { figure, player } = app;
  figure.addEventListener("edit", () => {
    byId("message").textContent = "";
    app.refreshAll();
    app.save();
  });
  figure.addEventListener("selectionchange", () => {
    toolbar.refreshButtons();
    if (!advanced.general()) selection.refresh();
    advanced.refreshSelection();
    toolbar.refreshSelection();
  });
  figure.addEventListener("historychange", () => toolbar.refreshButtons());
  figure.addEventListener("parameterchange", (e) => {
    const u = (e as CustomEvent<{ u: number }>).detail?.u;
    if (typeof u === "number" && Math.abs(u - player.u) > 1e-9) player.set(u);
  });
  // Text fields keep their own undo; from anywhere else (buttons, sliders, selects, check
  // boxes) the figure's undo shortcut undoes the last edit of the figure.
  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented || isTextField(e.target)) return;
    const shortcut = historyShortcut(e);
    if (!shortcut) return;
    e.preventDefault();
    if (shortcut === "undo") figure.undo();
    else figure.redo();
  });
}

async function main(): Promise<void> {
  let redrawForTheme = () => {};
  mountThemeSelect(byId<HTMLSelectElement>("theme-select"), storage(), () => redrawForTheme());
  await init();
  adoptFigureStyles(document);

  const { state, fresh, problems } = initialState();
  checkInitialSpline(state, problems);
  const reducedMotion =
    globalThis.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;
  const figure = createFigure(state);
  let panels: Panels | undefined;
  const app = createApp(figure, state, () => panels as Panels);
  panels = mountPanels(app, state);
  listen(app, panels);
  const { affine, lessons } = panels;
  redrawForTheme = () => {
    figure.refreshTheme();
    app.showParameter();
    if (panels?.advanced.general()) panels.advanced.refresh();
    else affine.refresh();
  };

  app.syncControls();
  if (fresh) {
    lessons.apply(0, false, false);
  } else {
    lessons.render();
    app.refreshAll();
    if (state.parameter !== undefined) app.player.set(state.parameter);
  }
  if (!reducedMotion && state.parameter === undefined) app.player.play();
  else app.showParameter();

  if (problems.length) {
    byId("message").textContent = say("advanced.state.ignored", { problems: problems.join(" ") });
  }
  Object.assign(globalThis, {
    bsplineDemo: { figure, player: app.player, state: () => currentState(app) },
  });
  document.documentElement.dataset.ready = "true";
}

main().catch((e: unknown) => {
  const el = document.getElementById("figure-fallback") ?? document.getElementById("message");
  if (el) el.textContent = `The demo could not start: ${(e as Error).message}`;
  console.error(e);
});
