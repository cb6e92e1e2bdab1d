/**
 * Where the demo keeps its state: the URL hash (the share link) and localStorage. Both are read
 * by the one reader (state.ts `readState`) with the same validation, every stored format too. A
 * link with points opens over a saved session as one undo step (`Start.replaced`: Undo brings the
 * saved figure back); a refused link (damaged or empty points, a repeated key, knots that cannot
 * be drawn) changes nothing and says why; a lesson link (`#lesson=6`, `#lesson=closed-curves`)
 * opens that lesson over the saved session (one undo step brings the session back); a first visit
 * starts from the defaults (and lesson 1). A link that names no lesson keeps the work and says so.
 * @module
 */
import { t } from "../../i18n/demo-translator.js";
import { findLesson, readLink } from "./deep-link.js";
import {
  cut,
  type DemoState,
  defaultState,
  encodeState,
  limitProblems,
  readState,
} from "./state.js";

const STORAGE_KEY = "bspline-lab:demo:2";
/** Sessions saved before lessons were numbered from 1 in the saved text. */
const OLD_STORAGE_KEY = "bspline-lab:demo";

/** localStorage, or undefined where it is disabled. */
export function storage(): Storage | undefined {
  try {
    return globalThis.localStorage;
  } catch {
    return undefined;
  }
}

/**
 * Lesson values of the older key's sessions: an index from 0, read by the same {@link findLesson}
 * (so bounded by the lessons there are) as the current one's numbers from 1.
 */
function oldLesson(value: string): number | undefined {
  return /^\d{1,6}$/.test(value) ? findLesson(String(Number(value) + 1)) : undefined;
}

/**
 * The saved session, if any: the current key's, else the older key's, each through the one reader
 * ({@link readState}) with the same validation as a link; a session whose points are refused is
 * not used (what it had that could not be read goes to `problems`).
 */
function savedState(problems: string[]): DemoState | undefined {
  const store = storage();
  for (const [key, lesson] of [
    [STORAGE_KEY, findLesson],
    [OLD_STORAGE_KEY, oldLesson],
  ] as const) {
    let text: string | null | undefined;
    try {
      text = store?.getItem(key);
    } catch {
      return undefined; // storage disabled
    }
    if (!text) continue;
    const read = readState(text, { findLesson: (v) => lesson(v), reportLesson: true });
    problems.push(...read.problems);
    if (read.points === "read") return read.state;
  }
  return undefined;
}

/** What the page starts from. */
export interface Start {
  state: DemoState;
  /** A first visit: no link, no saved session. */
  fresh: boolean;
  /** A lesson link: the lesson to open (index), or the value that names none. */
  lessonLink?: { index: number } | { bad: string };
  /**
   * A link with points over a saved figure: the saved state, which the page starts from and
   * replaces with the link's figure as one undo step (Undo brings the saved figure back).
   */
  replaced?: DemoState;
  /** What the link or the saved session had that could not be read (each field named). */
  problems: string[];
}

/** Whether two states show the same figure (points, closed, curve settings). */
function sameFigure(a: DemoState, b: DemoState): boolean {
  return (
    a.closed === b.closed &&
    a.points.length === b.points.length &&
    a.points.every((p, i) => p.x === b.points[i].x && p.y === b.points[i].y) &&
    JSON.stringify(a.spline ?? null) === JSON.stringify(b.spline ?? null)
  );
}

/** The keys a link without points may carry: the rest is named as ignored. */
const WITHOUT_POINTS = new Set(["lesson", "lang"]);

/** The state to start from (see the module's comment). */
export function initialState(hash = location.hash): Start {
  const link = readState(hash, { findLesson: (v) => findLesson(v) });
  const problems = [...link.problems];
  if (link.points === "read") {
    const state = link.state;
    const saved = savedState([]);
    if (state.locale === undefined && saved?.locale) state.locale = saved.locale;
    const lessonText = readLink(hash).lesson;
    const bad = lessonText !== undefined && state.lesson === undefined;
    const lessonLink = bad ? { bad: lessonText } : undefined;
    const replaced = saved && !sameFigure(saved, state) ? saved : undefined;
    return { state, fresh: false, lessonLink, replaced, problems };
  }
  // A refused link (damaged points, a repeated p=, knots that cannot be drawn) changes nothing:
  // the saved work opens as it was, and the page says why.
  const saved = savedState(link.points === "refused" ? [] : problems);
  const base = saved ?? defaultState();
  if (link.points === "refused") return { state: base, fresh: !saved, problems };
  const ignored = link.keys.filter((k) => !WITHOUT_POINTS.has(k));
  if (ignored.length) {
    const keys = ignored.slice(0, 5).map((k) => `${cut(k)}=`);
    problems.push(t("demo.state.withoutPoints", { keys: keys.join(", ") }));
  }
  if (link.state.locale !== undefined) base.locale = link.state.locale;
  const summary = readLink(hash);
  if (summary.lesson === undefined || link.keys.indexOf("lesson") < 0) {
    return { state: base, fresh: !saved, problems };
  }
  const index = link.state.lesson;
  return {
    state: base,
    fresh: !saved,
    lessonLink: index === undefined ? { bad: summary.lesson } : { index },
    problems,
  };
}

/**
 * Saving `current()`: debounced to storage and the link, or the link at once (sharing). A state
 * beyond what a link holds ({@link limitProblems}) is not written: the saved session and the link
 * keep the last state that fits, and `refused` says why (then `refused(undefined)` once one fits).
 */
export class Persistence {
  readonly #current: () => DemoState;
  readonly #refused: (problems: string[] | undefined) => void;
  #timer: ReturnType<typeof setTimeout> | undefined;
  #wasRefused = false;
  /**
   * The hash as this page last wrote it, or found it at the start. A different one means the
   * reader changed it (an in-page lesson link, the address bar) since: the `hashchange` this
   * queued must still find their link, so the pending save leaves the link alone this time.
   */
  #written = globalThis.location?.hash ?? "";

  constructor(
    current: () => DemoState,
    refused: (problems: string[] | undefined) => void = () => {},
  ) {
    this.#current = current;
    this.#refused = refused;
  }

  /** Saves within 200 ms (later calls restart the wait). */
  save(): void {
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.#write(), 200);
  }

  /** Saves now (before the page goes away, or a language switch). */
  flush(): void {
    if (this.#timer === undefined) return;
    clearTimeout(this.#timer);
    this.#write();
  }

  /** Writes the link now (dropping a pending save) and returns it. */
  linkNow(): string {
    clearTimeout(this.#timer);
    this.#timer = undefined;
    this.#write();
    return location.href;
  }

  #write(): void {
    this.#timer = undefined;
    const state = this.#current();
    const problems = limitProblems(state);
    if (problems.length) {
      this.#wasRefused = true;
      this.#refused(problems);
      return;
    }
    if (this.#wasRefused) {
      this.#wasRefused = false;
      this.#refused(undefined);
    }
    const text = encodeState(state);
    try {
      storage()?.setItem(STORAGE_KEY, text);
      storage()?.removeItem(OLD_STORAGE_KEY);
    } catch {
      /* storage full or disabled: the link still works */
    }
    if (location.hash !== this.#written) {
      this.#written = location.hash; // the hashchange handler opens the link, then saves again
      return;
    }
    history.replaceState(null, "", `#${text}`);
    this.#written = location.hash;
  }
}
