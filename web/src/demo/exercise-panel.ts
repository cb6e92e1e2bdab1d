/**
 * The "Exercises" at the end of the open lesson (the data is exercises.ts): each task with a
 * tick when done, a Hint button and, where asked, an answer field. After every change of the
 * figure, the cursor, the layers or the panels, the checkers of the tasks not yet done run on
 * the current state; a task that passes is ticked, announced and remembered in localStorage, so
 * progress survives a reload.
 * @module
 */
import type { StringKey } from "../i18n/index.js";
import type { DemoApp } from "./app.js";
import { byId, h } from "./dom.js";
import {
  EXERCISES,
  type Exercise,
  type ExerciseState,
  exercisesFor,
  type Shape,
} from "./exercises.js";
import { LESSONS } from "./lessons.js";
import { storage } from "./persistence.js";
import { say } from "./say.js";
import { uniformCurve } from "./uniform.js";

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
  /** Something the reader did in a panel (see `DemoApp.activity`). */
  activity(name: string): void;
}

const copyShape = (s: Shape): Shape => ({
  points: s.points.map((p) => ({ x: p.x, y: p.y })),
  closed: s.closed,
});

export function mountExercisePanel(app: DemoApp): ExercisePanel {
  const { figure } = app;
  const section = byId("exercises");
  const list = byId("exercise-list");
  const progress = byId("exercises-progress");
  const announce = byId("exercises-status");
  const reset = byId<HTMLButtonElement>("exercises-reset");
  byId("exercises-heading").textContent = say("exercises.heading");
  reset.textContent = say("exercises.reset");
  const done = loadProgress(storage());
  const allTotal = Object.values(EXERCISES).reduce((n, l) => n + l.length, 0);

  let shown: number | undefined | null = null; // null: nothing rendered yet
  let start: Shape = { points: [], closed: false };
  let current: Shape = copyShape(figure);
  let lastEdit: ExerciseState["lastEdit"];
  let activities = new Set<string>();
  const answers = new Map<string, string>();
  const items = new Map<string, { li: HTMLElement; status: HTMLElement; doneText: HTMLElement }>();

  const exercises = (): readonly Exercise[] =>
    app.lesson === undefined ? [] : exercisesFor(LESSONS[app.lesson]?.id);

  const state = (answer: string): ExerciseState => ({
    points: figure.points,
    closed: figure.closed,
    curve: uniformCurve(figure), // the checkers ask the notes' curve (none in advanced mode)
    layers: figure.layers,
    selection: figure.selection,
    parameter: figure.parameter,
    sampleStep: figure.sampleStep,
    samplesPerSegment: figure.samplesPerSegment,
    sampleMethod: figure.sampleMethod,
    lastEdit,
    activities,
    start,
    answer,
    weights: figure.spline.weights ? [...figure.spline.weights] : null,
  });

  const showProgress = () => {
    const list = exercises();
    const here = list.filter((e) => done.has(e.id)).length;
    progress.textContent = say("exercises.progress", {
      done: here,
      total: list.length,
      all: [...done].filter((id) =>
        Object.values(EXERCISES).some((l) => l.some((e) => e.id === id)),
      ).length,
      allTotal,
    });
    reset.hidden = here === 0;
  };

  const mark = (e: Exercise, isDone: boolean) => {
    const item = items.get(e.id);
    if (!item) return;
    item.li.dataset.done = String(isDone);
    item.status.textContent = say(isDone ? "exercises.done" : "exercises.todo");
    item.doneText.hidden = !isDone;
  };

  const answerControl = (e: Exercise): HTMLElement | undefined => {
    const a = e.answer;
    if (!a) return undefined;
    const onAnswer = (value: string) => {
      answers.set(e.id, value);
      check();
    };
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
      return h("label", { class: "inline answer-label", for: input.id }, say(a.label), input);
    }
    const name = `answer-${e.id}`;
    return h(
      "fieldset",
      { class: "choices" },
      h("legend", { text: say(a.label) }),
      ...a.options.map((o) => {
        const radio = h("input", { type: "radio", name, value: o.value });
        radio.addEventListener("change", () => {
          if (radio.checked) onAnswer(o.value);
        });
        return h("label", { class: "check" }, radio, ` ${say(o.text)}`);
      }),
    );
  };

  const render = () => {
    items.clear();
    const lessonExercises = exercises();
    section.hidden = lessonExercises.length === 0;
    list.replaceChildren(
      ...lessonExercises.map((e, n) => {
        const hintId = `hint-${e.id.replace(/\W/g, "-")}`;
        const hint = h("p", { class: "hint-text", id: hintId, hidden: true, text: say(e.hint) });
        const hintButton = h("button", {
          type: "button",
          class: "hint-button",
          "aria-expanded": "false",
          "aria-controls": hintId,
          text: say("exercises.hint"),
        });
        hintButton.addEventListener("click", () => {
          hint.hidden = !hint.hidden;
          hintButton.setAttribute("aria-expanded", String(!hint.hidden));
          hintButton.textContent = say(hint.hidden ? "exercises.hint" : "exercises.hideHint");
        });
        const status = h("span", { class: "visually-hidden status" });
        const doneText = h("p", { class: "done-text", hidden: true, text: say(e.done) });
        const li = h(
          "li",
          { class: "exercise", "data-exercise": e.id },
          h("span", { class: "tick", "aria-hidden": "true" }),
          h(
            "div",
            { class: "exercise-body" },
            h("p", { class: "task" }, h("span", { text: `${n + 1}. ${say(e.task)} ` }), status),
            answerControl(e),
            h("div", { class: "row" }, hintButton),
            hint,
            doneText,
          ),
        );
        items.set(e.id, { li, status, doneText });
        return li;
      }),
    );
    for (const e of lessonExercises) mark(e, done.has(e.id));
    showProgress();
  };

  const check = () => {
    let changed = false;
    for (const e of exercises()) {
      if (done.has(e.id)) continue;
      let passed = false;
      try {
        passed = e.check(state(answers.get(e.id) ?? ""));
      } catch {
        passed = false; // a checker never breaks the page
      }
      if (!passed) continue;
      done.add(e.id);
      changed = true;
      mark(e, true);
      announce.textContent = say("exercises.solved", { task: say(e.task) });
    }
    if (changed) {
      saveProgress(storage(), done);
      showProgress();
    }
  };

  /** A new lesson (or the same one reloaded): its figure is the start, nothing done in it yet. */
  const begin = () => {
    start = copyShape(figure);
    current = copyShape(figure);
    lastEdit = undefined;
    activities = new Set();
    answers.clear();
  };

  const refresh = () => {
    if (shown !== app.lesson) {
      shown = app.lesson;
      begin();
      render();
    }
    check();
  };

  figure.addEventListener("edit", (ev) => {
    const kind = (ev as CustomEvent<{ kind: string }>).detail?.kind ?? "";
    const after = copyShape(figure);
    if (kind === "lesson") {
      begin();
    } else {
      lastEdit = { kind, before: current, after };
      current = after;
    }
    check();
  });
  for (const type of ["selectionchange", "parameterchange"]) figure.addEventListener(type, check);
  reset.addEventListener("click", () => {
    for (const e of exercises()) done.delete(e.id);
    saveProgress(storage(), done);
    begin();
    render();
  });

  return {
    refresh,
    check,
    activity(name) {
      activities.add(name);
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
