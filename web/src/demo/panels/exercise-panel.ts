/**
 * The "Exercises" at the end of the open lesson (the data is exercises.ts): each task with a
 * tick when done, a Hint button and, where asked, an answer field. After every change of the
 * figure, the cursor, the layers or the panels, the checkers of the tasks not yet done run on
 * the current state; a task that passes is ticked, announced and remembered in localStorage, so
 * progress survives a reload.
 * @module
 */
import type { StringKey } from "../../i18n/demo-translator.js";
import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import { LESSONS } from "../page/course.js";
import {
  EXERCISES,
  type Exercise,
  type ExerciseState,
  exercisesFor,
  type Shape,
} from "../page/exercises.js";
import { storage } from "../page/persistence.js";
import { byId, h } from "./markup.js";
import { uniformCurve } from "./uniform-curve.js";

export const PROGRESS_KEY = "bspline-lab:exercises";

/** The ids of the exercises done, from storage (a damaged entry counts as none). */
export function loadProgress(store: Pick<Storage, "getItem"> | undefined): Set<string> {
  try {
    const data: unknown = JSON.parse(store?.getItem(PROGRESS_KEY) ?? "null");
    const done = (data as { done?: unknown } | null)?.done;
    return new Set(Array.isArray(done) ? done.filter((d) => typeof d === "string") : []);
  } catch {
    return new Set();
  }
}

export function saveProgress(store: Pick<Storage, "setItem"> | undefined, done: Set<string>): void {
  try {
    store?.setItem(PROGRESS_KEY, JSON.stringify({ done: [...done].sort() }));
  } catch {
    /* storage full or disabled: progress lasts for this visit */
  }
}

export interface ExercisePanel {
  /** Shows the open lesson's exercises (when the lesson changed) and checks them. */
  refresh(): void;
  /** Runs the checkers of the open lesson's exercises that are not done. */
  check(): void;
  /** The language changed: the heading and the exercises again, in the new one. */
  relabel(): void;
  /** Something the reader did in a panel (see `DemoApp.activity`). */
  activity(name: string): void;
}

const copyShape = (s: Shape): Shape => ({
  points: s.points.map((p) => ({ x: p.x, y: p.y })),
  closed: s.closed,
});

/** The answer field of an exercise that asks for one: a number typed, or one of its choices. */
function answerControl(e: Exercise, onAnswer: (value: string) => void): HTMLElement | undefined {
  const a = e.answer;
  if (!a) return undefined;
  if (a.kind === "number") {
    const input = h("input", {
      type: "text",
      inputmode: "numeric",
      autocomplete: "off",
      class: "answer",
      id: `answer-${e.id}`,
      size: 6,
    });
    input.addEventListener("input", () => onAnswer(input.value));
    return h("label", { class: "inline answer-label", for: input.id }, t(a.label), input);
  }
  const name = `answer-${e.id}`;
  return h(
    "fieldset",
    { class: "choices" },
    h("legend", { text: t(a.label) }),
    ...a.options.map((o) => {
      const radio = h("input", { type: "radio", name, value: o.value });
      radio.addEventListener("change", () => {
        if (radio.checked) onAnswer(o.value);
      });
      return h("label", { class: "check" }, radio, ` ${t(o.text)}`);
    }),
  );
}

/** One task of the list: its tick, text, answer field, Hint button and the text once done. */
interface ExerciseItem {
  li: HTMLElement;
  status: HTMLElement;
  doneText: HTMLElement;
}

function exerciseItem(e: Exercise, n: number, onAnswer: (value: string) => void): ExerciseItem {
  const hintId = `hint-${e.id.replace(/\W/g, "-")}`;
  const hint = h("p", { class: "hint-text", id: hintId, hidden: true, text: t(e.hint) });
  const hintButton = h("button", {
    type: "button",
    class: "hint-button",
    "aria-expanded": "false",
    "aria-controls": hintId,
    text: t("exercises.hint"),
  });
  hintButton.addEventListener("click", () => {
    hint.hidden = !hint.hidden;
    hintButton.setAttribute("aria-expanded", String(!hint.hidden));
    hintButton.textContent = t(hint.hidden ? "exercises.hint" : "exercises.hideHint");
  });
  const status = h("span", { class: "visually-hidden status" });
  const doneText = h("p", { class: "done-text", hidden: true, text: t(e.done) });
  const li = h(
    "li",
    { class: "exercise", "data-exercise": e.id },
    h("span", { class: "tick", "aria-hidden": "true" }),
    h(
      "div",
      { class: "exercise-body" },
      h("p", { class: "task" }, h("span", { text: `${n + 1}. ${t(e.task)} ` }), status),
      answerControl(e, onAnswer),
      h("div", { class: "row" }, hintButton),
      hint,
      doneText,
    ),
  );
  return { li, status, doneText };
}

/**
 * What the reader did since the lesson opened: the lesson's own figure, the last edit (with the
 * figure before and after it), the panels' activities and the answers typed or chosen.
 */
export class ExerciseSession {
  start: Shape = { points: [], closed: false };
  lastEdit: ExerciseState["lastEdit"];
  activities = new Set<string>();
  /** The reader set u since the lesson opened, and no animation moved it since. */
  parameterChosen = false;
  readonly answers = new Map<string, string>();
  #current: Shape = { points: [], closed: false };

  /** A new lesson (or the same one reloaded): `shape` is its figure, nothing done in it yet. */
  begin(shape: Shape): void {
    this.start = copyShape(shape);
    this.#current = copyShape(shape);
    this.lastEdit = undefined;
    this.activities = new Set();
    this.parameterChosen = false;
    // The answers typed stay: they belong to the list shown, which a variant does not rebuild.
  }

  /** An edit of the figure, which now is `shape` ("lesson": a lesson was loaded). */
  edited(kind: string, shape: Shape): void {
    if (kind === "lesson") {
      this.begin(shape);
      return;
    }
    const after = copyShape(shape);
    this.lastEdit = { kind, before: this.#current, after };
    this.#current = after;
  }
}

/** The figure's state for the checkers. */
function exerciseState(
  { figure, player }: Pick<DemoApp, "figure" | "player">,
  session: ExerciseSession,
  answer: string,
): ExerciseState {
  return {
    parameterChosen: session.parameterChosen && !player.playing,
    points: figure.points,
    closed: figure.closed,
    curve: uniformCurve(figure), // the checkers ask the notes' curve (none in advanced mode)
    layers: figure.layers,
    selection: figure.selection,
    parameter: figure.parameter,
    sampleStep: figure.sampleStep,
    samplesPerSegment: figure.samplesPerSegment,
    sampleMethod: figure.sampleMethod,
    lastEdit: session.lastEdit,
    activities: session.activities,
    start: session.start,
    answer,
    weights: figure.spline.weights ? [...figure.spline.weights] : null,
  };
}

/** The ids of `done` that name an exercise (old ids in storage do not count). */
function countDone(done: ReadonlySet<string>): number {
  const ids = new Set(Object.values(EXERCISES).flatMap((l) => l.map((e) => e.id)));
  return [...done].filter((id) => ids.has(id)).length;
}

/** Shows an item as done (tick, "Done" for screen readers, why it works) or not yet. */
function markItem(item: ExerciseItem, isDone: boolean): void {
  item.li.dataset.done = String(isDone);
  item.status.textContent = t(isDone ? "exercises.done" : "exercises.todo");
  item.doneText.hidden = !isDone;
}

/** Fills `list` with the items of `exercises`; returns them by id. */
function renderList(
  list: HTMLElement,
  exercises: readonly Exercise[],
  onAnswer: (e: Exercise, value: string) => void,
): Map<string, ExerciseItem> {
  const items = new Map<string, ExerciseItem>();
  list.replaceChildren(
    ...exercises.map((e, n) => {
      const item = exerciseItem(e, n, (value) => onAnswer(e, value));
      items.set(e.id, item);
      return item.li;
    }),
  );
  return items;
}

export function mountExercisePanel(app: DemoApp): ExercisePanel {
  const { figure } = app;
  const section = byId("exercises");
  const list = byId("exercise-list");
  const progress = byId("exercises-progress");
  const announce = byId("exercises-status");
  const reset = byId<HTMLButtonElement>("exercises-reset");
  const label = () => {
    byId("exercises-heading").textContent = t("exercises.heading");
    reset.textContent = t("exercises.reset");
  };
  label();
  const done = loadProgress(storage());
  const allTotal = Object.values(EXERCISES).reduce((n, l) => n + l.length, 0);
  const session = new ExerciseSession();
  let items = new Map<string, ExerciseItem>();
  let shown: number | undefined | null = null; // null: nothing rendered yet

  const exercises = (): readonly Exercise[] =>
    app.lesson === undefined ? [] : exercisesFor(LESSONS[app.lesson]?.id);
  const showProgress = () => {
    const here = exercises().filter((e) => done.has(e.id)).length;
    progress.textContent = t("exercises.progress", {
      done: here,
      total: exercises().length,
      all: countDone(done),
      allTotal,
    });
    reset.hidden = here === 0;
  };
  const mark = (e: Exercise, isDone: boolean) => {
    const item = items.get(e.id);
    if (item) markItem(item, isDone);
  };
  const check = () => {
    // A lesson being opened: its list and session start with the panel's refresh.
    if (shown !== app.lesson) return;
    const solved = exercises().filter((e) => {
      if (done.has(e.id)) return false;
      try {
        return e.check(exerciseState(app, session, session.answers.get(e.id) ?? ""));
      } catch {
        return false; // a checker never breaks the page
      }
    });
    for (const e of solved) {
      done.add(e.id);
      mark(e, true);
      announce.textContent = t("exercises.solved", { task: t(e.task) });
    }
    if (solved.length === 0) return;
    saveProgress(storage(), done);
    showProgress();
  };
  const render = () => {
    section.hidden = exercises().length === 0;
    session.answers.clear(); // new fields, empty
    items = renderList(list, exercises(), (e, value) => {
      session.answers.set(e.id, value);
      check();
    });
    for (const e of exercises()) mark(e, done.has(e.id));
    showProgress();
  };

  figure.addEventListener("edit", (ev) => {
    session.edited((ev as CustomEvent<{ kind: string }>).detail?.kind ?? "", figure);
    check();
  });
  figure.addEventListener("selectionchange", check);
  figure.addEventListener("parameterchange", () => {
    // The animation moved the cursor: where it is now is not the reader's choice.
    if (app.player.playing) session.parameterChosen = false;
    check();
  });
  reset.addEventListener("click", () => {
    for (const e of exercises()) done.delete(e.id);
    saveProgress(storage(), done);
    session.begin(figure);
    render();
  });
  return {
    refresh() {
      if (shown !== app.lesson) {
        shown = app.lesson;
        session.begin(figure);
        render();
      }
      check();
    },
    check,
    relabel() {
      label();
      render();
    },
    activity(name) {
      if (name === "parameter") session.parameterChosen = true;
      else session.activities.add(name);
      check();
    },
  };
}

/** For tests: every text key the exercises use. */
export function exerciseKeys(): StringKey[] {
  return Object.values(EXERCISES).flatMap((l) =>
    l.flatMap((e) => [
      e.task,
      e.hint,
      e.done,
      ...(e.answer ? [e.answer.label] : []),
      ...(e.answer?.kind === "choice" ? e.answer.options.map((o) => o.text) : []),
    ]),
  );
}
