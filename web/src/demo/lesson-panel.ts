/**
 * The lesson panel: the list of lessons, Previous / Next / Reset, the open lesson's text (static,
 * trusted markup from lessons.ts) and its optional variant; or "Your figure" for a figure that
 * comes from a link, a saved session or an import. Loading a lesson is one undo step.
 * @module
 */
import type { DemoApp } from "./app.js";
import { byId, h, setDisabled } from "./dom.js";
import { LESSONS, type LessonConfig } from "./lessons.js";

export interface LessonPanel {
  /** Shows the open lesson (or "Your figure"). */
  render(): void;
  /**
   * Opens lesson i (clamped), or its variant. `record: false` loads it as the starting document
   * (a first visit: nothing to undo).
   */
  apply(i: number, variant?: boolean, record?: boolean): void;
}

/** Puts a lesson's canvas on the figure: points and closed (one undo step if `record`), then the rest. */
function loadConfig(app: DemoApp, c: LessonConfig, record: boolean): void {
  const { figure, player } = app;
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
  figure.setLayers(c.layers);
  if (c.sampleStep !== undefined) figure.sampleStep = c.sampleStep;
  if (c.sampleMethod !== undefined) figure.sampleMethod = c.sampleMethod;
  figure.select(c.selection);
  player.setDomain(figure.segmentCount);
  player.set(c.parameter ?? 0);
}

export function mountLessonPanel(app: DemoApp): LessonPanel {
  const select = byId<HTMLSelectElement>("lesson-select");
  const body = byId("lesson-body");
  const reload = byId<HTMLButtonElement>("lesson-reload");
  const prev = byId<HTMLButtonElement>("lesson-prev");
  const next = byId<HTMLButtonElement>("lesson-next");
  const counter = byId("lesson-counter");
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
  prev.addEventListener("click", () => apply((app.lesson ?? 0) - 1));
  next.addEventListener("click", () => apply(app.lesson === undefined ? 0 : app.lesson + 1));
  reload.addEventListener("click", () => apply(app.lesson ?? 0));
  select.addEventListener("change", () => apply(Number(select.value)));
  return { render, apply };
}
