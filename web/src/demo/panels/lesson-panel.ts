/**
 * The lesson panel: the list of lessons, Previous / Next / Reset, the open lesson's text (static,
 * trusted markup from course.ts) and its optional variant; or "Your figure" for a figure that
 * comes from a link, a saved session or an import. Loading a lesson is one undo step, and undoing
 * it brings back the lesson before (its text, layers and selection) with its figure. Under the
 * text a note says when the figure is no longer the lesson's own, so the text never describes a
 * figure that is not there.
 *
 * Titles, variant labels and texts are translated (i18n/lesson-texts.ts); a lesson's text that has no
 * translation (or only one of an older English text) is shown in English and marked `lang="en"`,
 * so that a screen reader reads it in English on a German page.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { lessonText } from "../../i18n/lesson-texts.js";
import { DEFAULT_SAMPLE_STEP } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { renderFormulas } from "../maths/formulas.js";
import { LESSONS, type Lesson, type LessonConfig } from "../page/course.js";
import { openLinkedPanels } from "./collapsible.js";
import { byId, h, setDisabled } from "./markup.js";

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
  /** The language changed: the list and the open lesson again. */
  relabel(): void;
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
  // Every lesson sets the sampling too: none keeps the δ or the method of the lesson before.
  figure.sampleStep = c.sampleStep ?? DEFAULT_SAMPLE_STEP;
  figure.sampleMethod = c.sampleMethod ?? "direct";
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
    ? t("lesson.tooFew", { count: app.figure.points.length })
    : t("lesson.changed");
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
      app.lessonOpened();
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
  const fillList = () =>
    select.replaceChildren(
      h("option", { value: "", text: t("demo.lesson.ownOption"), disabled: true }),
      ...LESSONS.map((l, i) => {
        const text = localized(l);
        return h("option", {
          value: String(i),
          text: `${i + 1}. ${text.title}`,
          lang: text.lang,
        });
      }),
    );
  fillList();

  const renderOwnFigure = () => {
    counter.textContent = t.plural("demo.lesson.count", LESSONS.length);
    title.textContent = t("demo.lesson.own");
    title.removeAttribute("lang");
    section.textContent = "";
    body.removeAttribute("lang");
    body.replaceChildren(
      h("p", { text: t("demo.lesson.own.where") }),
      h("p", { text: t("demo.lesson.own.how") }),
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
    const text = localized(lesson);
    counter.textContent = t("demo.lesson.counter", { n: i + 1, count: LESSONS.length });
    setText(title, text.title, text.lang);
    // The notes are English: their section names stay as printed.
    section.replaceChildren(
      t("demo.lesson.notes"),
      " ",
      h("span", { lang: "en", text: lesson.notesSection }),
    );
    // Static, trusted markup written for the demo (see course.ts).
    body.innerHTML = text.html;
    setLang(body, text.htmlLang);
    renderFormulas(body); // the lesson's <div data-formula="…"> as MathML
    openLinkedPanels(body); // the panels the text points to are open
    if (lesson.variant) {
      const button = h("button", {
        type: "button",
        class: "variant",
        text: text.variant ?? lesson.variant.label,
        lang: text.variant ? undefined : "en",
      });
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
    app.lessonOpened();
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
  return {
    render,
    apply,
    refresh,
    relabel() {
      fillList();
      render();
    },
  };
}

/** A lesson's texts in the page's language, and which of them stayed English. */
export function localized(lesson: Lesson): {
  title: string;
  html: string;
  variant?: string;
  /** `"en"` where the title has no translation (for the `lang` attribute), else undefined. */
  lang?: string;
  htmlLang?: string;
} {
  const own = lessonText(t.locale, lesson.id, lesson.html);
  const english = t.locale === "en";
  return {
    title: own?.title ?? lesson.title,
    html: own?.html ?? lesson.html,
    variant: english ? lesson.variant?.label : own?.variant,
    lang: english || own?.title ? undefined : "en",
    htmlLang: english || own?.html ? undefined : "en",
  };
}

function setLang(el: HTMLElement, lang: string | undefined): void {
  if (lang) el.lang = lang;
  else el.removeAttribute("lang");
}

function setText(el: HTMLElement, text: string, lang: string | undefined): void {
  el.textContent = text;
  setLang(el, lang);
}
