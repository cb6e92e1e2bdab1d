/**
 * The lesson panel: the list of lessons, Previous / Next / Reset, the open lesson's text (static,
 * trusted markup from lessons.ts) and its optional variant; or "Your figure" for a figure that
 * comes from a link, a saved session or an import. Loading a lesson is one undo step, and undoing
 * it brings back the lesson before (its text, layers and selection) with its figure. Under the
 * text a note says when the figure is no longer the lesson's own, so the text never describes a
 * figure that is not there.
 * @module
 */
import type { DemoApp } from "./app.js";
import { openLinkedPanels } from "./collapsible.js";
import { byId, h, setDisabled } from "./dom.js";
import { renderFormulas } from "./formulas.js";
import { LESSONS, type LessonConfig } from "./lessons.js";
import { say } from "./say.js";

export interface LessonPanel {
  /** Shows the open lesson (or "Your figure"). */
  render(): void;
  /** After an edit: says whether the figure is still the lesson's own (the text describes that). */
  refresh(): void;
  /**
   * Opens lesson i (clamped), or its variant. `record: false` loads it as the starting document
   * (a first visit: nothing to undo).
   */
  apply(i: number, variant?: boolean, record?: boolean): void;
}

/** Whether the figure shows exactly `c`'s points (and closed). */
export function showsConfig(
  figure: { points: readonly { x: number; y: number }[]; closed: boolean },
  c: LessonConfig,
): boolean {
  if (figure.closed !== c.closed || figure.points.length !== c.points.length) return false;
  return figure.points.every((p, i) => p.x === c.points[i].x && p.y === c.points[i].y);
}

/** Puts a lesson's canvas on the figure: points and closed (one undo step if `record`), then the rest. */
function loadConfig(app: DemoApp, c: LessonConfig, record: boolean): void {
  const { figure } = app;
  if (record) {
    // Points and closed as one undo step: Undo brings back the whole previous figure.
    figure.batch("lesson", () => {
      figure.setSpline(c.spline ?? null, { points: c.points }); // points with their curve (#9)
      if (figure.closed !== c.closed) figure.setClosed(c.closed, { record: true });
    });
  } else {
    figure.setClosed(c.closed, { record: false });
    figure.setSpline(c.spline ?? null, { points: c.points, record: false });
  }
  figure.fitToView(); // the lesson's points lie in the design area: back to it
  showConfig(app, c);
}

/** A lesson's layers, sampling, selection and cursor (not its points). */
function showConfig(app: DemoApp, c: LessonConfig): void {
  const { figure, player } = app;
  figure.setLayers(c.layers);
  if (c.sampleStep !== undefined) figure.sampleStep = c.sampleStep;
  if (c.sampleMethod !== undefined) figure.sampleMethod = c.sampleMethod;
  figure.select(c.selection);
  player.setDomain(figure.segmentCount);
  player.set(c.parameter ?? 0);
}

/** The note under the lesson's text: "" while the figure is the lesson's own. */
export function lessonNote(app: DemoApp): string {
  const lesson = app.lesson === undefined ? undefined : LESSONS[app.lesson];
  const own =
    !lesson ||
    showsConfig(app.figure, lesson.config) ||
    (lesson.variant !== undefined && showsConfig(app.figure, lesson.variant.config));
  if (own) return "";
  return app.figure.segmentCount === 0
    ? say("lesson.tooFew", { count: app.figure.points.length })
    : say("lesson.changed");
}

/**
 * Which lesson was open at each step of the history, so that undo and redo bring it back (its
 * text, layers and selection; the points come from the history). `remember()` after each step;
 * `onReturn()` is called when an undo or redo came back to another lesson's step.
 */
function trackLessonHistory(app: DemoApp, onReturn: () => void): { remember(): void } {
  const lessonAt = new Map<number, { lesson: number | undefined; key: string }>();
  const key = () => JSON.stringify([app.figure.closed, app.figure.points.map((p) => [p.x, p.y])]);
  const remember = () => lessonAt.set(app.figure.undoDepth, { lesson: app.lesson, key: key() });
  app.figure.addEventListener("edit", (e) => {
    const kind = (e as CustomEvent<{ kind: string }>).detail?.kind;
    if (kind !== "undo" && kind !== "redo") {
      remember();
      return;
    }
    const then = lessonAt.get(app.figure.undoDepth);
    if (!then || then.key !== key() || then.lesson === app.lesson) return;
    app.lesson = then.lesson;
    const lesson = then.lesson === undefined ? undefined : LESSONS[then.lesson];
    if (lesson) {
      const c =
        lesson.variant && showsConfig(app.figure, lesson.variant.config)
          ? lesson.variant.config
          : lesson.config;
      showConfig(app, c);
      app.syncControls();
    }
    onReturn();
    app.save();
  });
  return { remember };
}

export function mountLessonPanel(app: DemoApp): LessonPanel {
  const select = byId<HTMLSelectElement>("lesson-select");
  const body = byId("lesson-body");
  const reload = byId<HTMLButtonElement>("lesson-reload");
  const prev = byId<HTMLButtonElement>("lesson-prev");
  const next = byId<HTMLButtonElement>("lesson-next");
  const counter = byId("lesson-counter");
  const note = byId("lesson-note");
  const title = byId("lesson-title");
  const section = byId("lesson-section");
  select.replaceChildren(
    h("option", { value: "", text: "Your figure (no lesson)", disabled: true }),
    ...LESSONS.map((l, i) => h("option", { value: String(i), text: `${i + 1}. ${l.title}` })),
  );

  const renderOwnFigure = () => {
    counter.textContent = `${LESSONS.length} lessons`;
    title.textContent = "Your figure";
    section.textContent = "";
    body.replaceChildren(
      h("p", {
        text: "This figure is not one of the lessons: it comes from a shared link, a saved session or an import.",
      }),
      h("p", {
        text: "Choose a lesson in the list or press Next to start with lesson 1. Loading a lesson replaces these points; Undo brings them back.",
      }),
    );
    select.value = "";
    setDisabled(reload, true);
    setDisabled(prev, true);
    setDisabled(next, false);
  };
  const render = () => {
    history.remember(); // this step of the history shows this lesson
    refresh();
    const i = app.lesson;
    if (i === undefined) {
      renderOwnFigure();
      return;
    }
    const lesson = LESSONS[i];
    counter.textContent = `Lesson ${i + 1} of ${LESSONS.length}`;
    title.textContent = lesson.title;
    section.textContent = `Notes: ${lesson.notesSection}`;
    // Static, trusted markup written for the demo (see lessons.ts).
    body.innerHTML = lesson.html;
    renderFormulas(body); // the lesson's <div data-formula="…"> as MathML
    openLinkedPanels(body); // the panels the text points to are open
    if (lesson.variant) {
      const button = h("button", { type: "button", class: "variant", text: lesson.variant.label });
      button.addEventListener("click", () => apply(i, true));
      body.append(button);
    }
    select.value = String(i);
    setDisabled(reload, false);
    setDisabled(prev, i === 0);
    setDisabled(next, i === LESSONS.length - 1);
  };
  const apply = (i: number, variant = false, record = true) => {
    const index = Math.max(0, Math.min(LESSONS.length - 1, i));
    app.lesson = index;
    const lesson = LESSONS[index];
    loadConfig(app, variant && lesson.variant ? lesson.variant.config : lesson.config, record);
    app.syncControls();
    render();
    app.refreshAll();
    app.save();
  };
  const refresh = () => {
    note.textContent = lessonNote(app);
    note.hidden = note.textContent === "";
  };
  const history = trackLessonHistory(app, () => render());

  prev.addEventListener("click", () => apply((app.lesson ?? 0) - 1));
  next.addEventListener("click", () => apply(app.lesson === undefined ? 0 : app.lesson + 1));
  reload.addEventListener("click", () => apply(app.lesson ?? 0));
  select.addEventListener("change", () => apply(Number(select.value)));
  return { render, apply, refresh };
}
