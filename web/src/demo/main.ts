/**
 * The teaching demo page: creates the shared {@link Figure} and the parameter {@link Player},
 * mounts each panel on them and connects their refreshes. Every panel lives in its own module
 * (toolbar, parameter, selection, layers, affine, lessons, export/import, theme, glossary,
 * sticky stage, and the #11 panels: plotting, forward differences, speed, derivation, exercises);
 * points and settings are kept in the URL hash and localStorage (persistence.ts); the language
 * menu relabels the page (locale.ts); lesson links open a lesson (links.ts); printing draws every
 * figure in the light theme (print.ts); on a phone the lesson text sits under the figure (phone.ts).
 * @module
 */
// The page's style sheets, in cascade order.
import "./styles/page.css";
import "./styles/panels.css";
import "./styles/classroom.css";
import "./styles/modes.css";
import { adoptFigureStyles, Figure, historyShortcut } from "../figure/index.js";
import { buildCurve, minimumPointsFor, readSpline } from "../figure/spline.js";
import { t } from "../i18n/demo-translator.js";
import { init } from "../index.js";
import { DESIGN_HEIGHT, DESIGN_WIDTH } from "../model/model.js";
import { browserScheduler, Player } from "../model/player.js";
import { type AdvancedPanel, mountAdvancedPanel } from "./advanced/panel.js";
import { checkSpline } from "./advanced/state.js";
import type { DemoApp } from "./app.js";
import { renderFormulas } from "./maths/formulas.js";
import { followLessonLink, listenToLinks } from "./page/links.js";
import { showLoadFailure } from "./page/load-failed.js";
import { askedLocale, mountLanguageSelect, useLocale } from "./page/locale.js";
import { initialState, Persistence, storage } from "./page/persistence.js";
import { mountPhoneLayout } from "./page/phone.js";
import { mountPrint } from "./page/print.js";
import { mountStickyStage } from "./page/stage.js";
import type { DemoState } from "./page/state.js";
import { MAX_COORDINATE, MAX_POINTS } from "./page/state-limits.js";
import { mountThemeSelect } from "./page/theme-choice.js";
import { mountAffinePanel } from "./panels/affine-panel.js";
import { type BruteForcePanel, mountBruteForcePanel } from "./panels/brute-force-panel.js";
import { mountCollapsibles } from "./panels/collapsible.js";
import { type DerivationPanel, mountDerivationPanel } from "./panels/derivation-panel.js";
import { type DifferencesPanel, mountDifferencesPanel } from "./panels/differences-panel.js";
import { type ExercisePanel, mountExercisePanel } from "./panels/exercise-panel.js";
import { mountGlossary } from "./panels/glossary.js";
import { mountIoPanel } from "./panels/io-panel.js";
import { type LayersPanel, mountLayersPanel } from "./panels/layers-panel.js";
import { type LessonPanel, mountLessonPanel } from "./panels/lesson-panel.js";
import { byId, h, isTextField } from "./panels/markup.js";
import { Overlays } from "./panels/overlays.js";
import { mountParameterPanel, type ParameterPanel } from "./panels/parameter-panel.js";
import { mountSelectionPanel, type SelectionPanel } from "./panels/selection-panel.js";
import { mountSpeedPanel } from "./panels/speed-panel.js";
import { mountToolbar, type Toolbar } from "./panels/toolbar.js";

/** The panels, once mounted. */
interface Panels {
  toolbar: Toolbar;
  parameter: ParameterPanel;
  selection: SelectionPanel;
  layers: LayersPanel;
  affine: { refresh(): void; reset(): void };
  lessons: LessonPanel;
  bruteForce: BruteForcePanel;
  differences: DifferencesPanel;
  derivation: DerivationPanel;
  exercises: ExercisePanel;
  advanced: AdvancedPanel;
  /** The figure's one overlay, shared by the panels that draw on it. */
  overlays: Overlays;
  /** The language changed: everything the panels wrote themselves. */
  relabel(): void;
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
    label: t("demo.figureLabel"),
    // What the link and the saved session hold: what a user builds is restored.
    limits: { points: MAX_POINTS, coordinate: MAX_COORDINATE },
    locale: t.locale,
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
      playButton.textContent = t(playing ? "demo.pause" : "demo.play");
      if (playing && !figure.layers.weights) {
        figure.setLayers({ weights: true });
        app.syncControls();
      }
      app.save();
    },
  });
  player.speed = state.speed;
  let refusal = "";
  const persistence = new Persistence(
    () => currentState(app),
    (problems) => {
      // Beyond what a link holds: nothing is written, and the page says so until it fits again.
      const message = byId("message");
      if (problems)
        message.textContent = refusal = t("demo.state.notSaved", { problems: problems.join("; ") });
      else if (message.textContent === refusal) message.textContent = "";
    },
  );
  addEventListener("pagehide", () => persistence.flush());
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
      } else p.overlays.clear();
      p.layers.refreshDifference();
      if (!p.advanced.general()) {
        p.bruteForce.refresh();
        p.differences.refresh();
        p.derivation.refresh();
      }
      app.showParameter();
      p.exercises.refresh();
      p.lessons.refresh();
    },
    refreshSampling: () => {
      const p = panels();
      p.layers.refreshDifference();
      if (!p.advanced.general()) {
        p.bruteForce.refresh();
        p.differences.refresh();
      }
      p.exercises.check();
    },
    activity: (name) => panels().exercises.activity(name),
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
    lessonOpened: () => {
      const p = panels();
      p.derivation.reset();
      p.bruteForce.reset();
      p.affine.reset();
    },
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
    selection: figure.selection,
    locale: askedLocale(), // what the reader asked for, also while its tables did not load
    advanced: advancedOn(),
    spline: figure.spline,
  };
}

/** Whether advanced mode is on (set once the panel is mounted). */
let advancedOn = () => false;

function mountPanels(app: DemoApp, state: DemoState): Panels {
  mountCollapsibles(document); // before the panels fill them
  const lessons = mountLessonPanel(app);
  const advanced = mountAdvancedPanel(app, state.advanced === true);
  advancedOn = () => panels.advanced.enabled;
  const overlays = new Overlays(app.figure);
  let uniformPanels = new AbortController();
  const mountUniformPanels = () => ({
    bruteForce: mountBruteForcePanel(app, overlays.channel("notes-loop")),
    differences: mountDifferencesPanel(app),
    derivation: mountDerivationPanel(
      app,
      overlays.channel("shifted-d"),
      overlays.channel("knot-weights"),
      uniformPanels.signal,
    ),
  });
  const panels: Panels = {
    toolbar: mountToolbar(app),
    parameter: mountParameterPanel(app),
    selection: mountSelectionPanel(app),
    layers: mountLayersPanel(app),
    affine: mountAffinePanel(app.figure, overlays.channel("affine")),
    lessons,
    ...mountUniformPanels(),
    exercises: mountExercisePanel(app),
    advanced,
    overlays,
    relabel() {
      app.figure.label = t("demo.figureLabel");
      lessons.relabel();
      panels.layers.relabel();
      panels.parameter.relabel();
      panels.exercises.relabel();
      mountGlossary(byId("glossary-body"));
      // These panels write their text when they are built: build them again, in the new language.
      uniformPanels.abort();
      uniformPanels = new AbortController();
      Object.assign(panels, mountUniformPanels());
      mountSpeedPanel(app);
      const enabled = panels.advanced.enabled;
      byId("advanced-panel").replaceWith(h("div", { id: "advanced-host" }));
      panels.advanced = mountAdvancedPanel(app, enabled);
      renderFormulas(document);
      app.refreshAll();
    },
  };
  mountIoPanel(app, {
    onImported: () => {
      app.lesson = undefined; // the imported points are the reader's figure, not a lesson's
      lessons.render();
      app.save();
    },
  });
  mountSpeedPanel(app);
  renderFormulas(document);
  mountGlossary(byId("glossary-body"));
  const host = byId("figure-host");
  mountStickyStage(host.closest(".stage") as HTMLElement, host);
  return panels;
}

/** The figure's events refresh the panels; the undo shortcut works from anywhere on the page. */
function listen(app: DemoApp, panels: Panels): void {
  const { toolbar, selection } = panels;
  const { figure, player } = app;
  figure.addEventListener("edit", () => {
    // What was said (a link copied, an import done) was about the figure before this edit.
    byId("message").textContent = "";
    byId("io-message").textContent = "";
    app.refreshAll();
    app.save();
  });
  figure.addEventListener("selectionchange", () => {
    toolbar.refreshButtons();
    if (!panels.advanced.general()) selection.refresh();
    panels.advanced.refreshSelection();
    toolbar.refreshSelection();
    if (!panels.advanced.general()) panels.differences.refresh();
    app.save();
  });
  figure.addEventListener("historychange", () => toolbar.refreshButtons());
  figure.addEventListener("parameterchange", (e) => {
    const u = (e as CustomEvent<{ u: number }>).detail?.u;
    if (typeof u === "number" && Math.abs(u - player.u) > 1e-9) {
      player.set(u); // the reader dragged Q(u) or moved it with the figure's keys
      app.activity("parameter");
    }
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
  const start = initialState();
  // The core and the saved or linked language's tables load at the same time; the page's first
  // render is in that language (English, with a message, if its tables did not load).
  const core = Promise.resolve()
    .then(() => init())
    .then(
      () => ({ ok: true as const }),
      (error: unknown) => ({ ok: false as const, error }),
    );
  const languageFailed = await useLocale(start.state.locale ?? "en");
  mountThemeSelect(byId<HTMLSelectElement>("theme-select"), storage(), () => redrawForTheme());
  const loaded = await core;
  if (!loaded.ok) {
    showLoadFailure(loaded.error, start); // says what to allow; the lessons' text stays readable
    if (languageFailed) byId("message").textContent = languageFailed;
    console.error(loaded.error);
    return;
  }
  adoptFigureStyles(document);

  const { state, fresh, problems, replaced } = start;
  checkInitialSpline(state, problems);
  if (replaced) checkInitialSpline(replaced, []);
  const reducedMotion =
    globalThis.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;
  // A link with points over a saved figure: the figure starts as the saved one and takes the
  // link's as one undo step, so that Undo brings the visitor's work back (and saves it again).
  const figure = createFigure(
    replaced
      ? { ...state, points: replaced.points, closed: replaced.closed, spline: replaced.spline }
      : state,
  );
  if (replaced) {
    figure.batch("link", () => {
      figure.setSpline(state.spline ?? null, { points: state.points });
      if (figure.closed !== state.closed) figure.setClosed(state.closed, { record: true });
    });
  }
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
  mountLanguageSelect(
    byId<HTMLSelectElement>("language-select"),
    (locale) => {
      figure.locale = locale;
      panels?.relabel();
      app.save();
    },
    (message) => {
      byId("message").textContent = message;
    },
  );
  mountPhoneLayout();
  mountPrint(app, () => affine.refresh());
  listenToLinks(app, lessons);
  figure.fitToView(); // a saved or linked figure with points outside the design area
  if (followLessonLink(lessons, start)) {
    // the linked lesson is open
  } else if (fresh) {
    lessons.apply(0, false, false);
  } else {
    const sel = state.selection;
    if (sel?.kind === "segment" && sel.index >= figure.segmentCount) {
      // A segment the figure does not have is named, not dropped without a word.
      problems.push(t("demo.state.field", { key: "sel", value: JSON.stringify(`s${sel.index}`) }));
    } else if (sel) figure.select(sel);
    lessons.render();
    app.refreshAll();
    if (state.parameter !== undefined) app.player.set(state.parameter);
  }
  if (!reducedMotion && state.parameter === undefined) app.player.play();
  else app.showParameter();

  const said = [
    problems.length ? t("advanced.state.ignored", { problems: problems.join(" ") }) : "",
    languageFailed ?? "",
    replaced ? t.plural("demo.link.replaced", replaced.points.length) : "",
  ];
  if (said.some(Boolean)) byId("message").textContent = said.filter(Boolean).join(" ");
  Object.assign(globalThis, {
    bsplineDemo: { figure, player: app.player, state: () => currentState(app) },
  });
  // Ready once the figure shows the curve (a big one takes a few frames).
  void figure.drawn().then(() => {
    document.documentElement.dataset.ready = "true";
  });
}

main().catch((e: unknown) => {
  const el = document.getElementById("figure-fallback") ?? document.getElementById("message");
  if (el) el.textContent = t("demo.failed", { detail: (e as Error).message });
  console.error(e);
});
