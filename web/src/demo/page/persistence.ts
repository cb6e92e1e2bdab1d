/**
 * Where the demo keeps its state: the URL hash (the share link) and localStorage. A link with
 * points wins over a saved session; a lesson link (`#lesson=6`, `#lesson=closed-curves`) opens
 * that lesson over the saved session (one undo step brings the session back); a first visit
 * starts from the defaults (and lesson 1). A link that names no lesson keeps the work and says so.
 * @module
 */
import { isLocale } from "../../i18n/demo-translator.js";
import { findLesson, readLink } from "./deep-link.js";
import {
  type DemoState,
  decodeState,
  defaultState,
  encodeState,
  limitProblems,
  parsePoints,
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

/** The saved session, if any (what it had that advanced mode could not read goes to `problems`). */
function savedState(problems: string[]): DemoState | undefined {
  const store = storage();
  try {
    const saved = store?.getItem(STORAGE_KEY);
    if (saved) return decodeState(saved, undefined, problems);
    const old = store?.getItem(OLD_STORAGE_KEY);
    if (old) {
      return decodeState(old, undefined, problems, (v) =>
        /^\d+$/.test(v) ? Number(v) : undefined,
      );
    }
  } catch {
    /* storage disabled */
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
  /** What the link or the saved session had that could not be read (each field named). */
  problems: string[];
}

/** The state to start from (see the module's comment). */
export function initialState(hash = location.hash): Start {
  const problems: string[] = [];
  const link = readLink(hash);
  // A link whose points cannot be read is damaged: the saved work stays (the page says why).
  const damaged =
    link.points && (link.pointsText === undefined || parsePoints(link.pointsText) === undefined);
  if (damaged) {
    decodeState(hash, undefined, problems, (v) => findLesson(v)); // only what it says is wrong
  } else if (link.points) {
    const state = decodeState(hash, undefined, problems, (v) => findLesson(v));
    const saved = state.locale === undefined ? savedState([]) : undefined;
    if (saved?.locale) state.locale = saved.locale;
    const bad = link.lesson !== undefined && state.lesson === undefined;
    const lessonLink = bad ? { bad: link.lesson as string } : undefined;
    return { state, fresh: false, lessonLink, problems };
  }
  const saved = savedState(damaged ? [] : problems);
  const base = saved ?? defaultState();
  if (link.lang !== undefined && isLocale(link.lang)) base.locale = link.lang;
  if (link.lesson === undefined) return { state: base, fresh: !saved, problems };
  const index = findLesson(link.lesson);
  return {
    state: base,
    fresh: !saved,
    lessonLink: index === undefined ? { bad: link.lesson } : { index },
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
