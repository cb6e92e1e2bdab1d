/**
 * Where the demo keeps its state: the URL hash (the share link) and localStorage. A link wins
 * over a saved session; a first visit starts from the defaults (and lesson 1).
 * @module
 */
import { type DemoState, decodeState, defaultState, encodeState } from "./state.js";

const STORAGE_KEY = "bspline-lab:demo";

/** localStorage, or undefined where it is disabled. */
export function storage(): Storage | undefined {
  try {
    return globalThis.localStorage;
  } catch {
    return undefined;
  }
}

/** The state to start from, whether it is a first visit, and what was ignored (`problems`). */
export function initialState(): { state: DemoState; fresh: boolean; problems: string[] } {
  const problems: string[] = [];
  if (/(^#|&)p=/.test(location.hash))
    return { state: decodeState(location.hash, undefined, problems), fresh: false, problems };
  const saved = storage()?.getItem(STORAGE_KEY);
  if (saved) return { state: decodeState(saved, undefined, problems), fresh: false, problems };
  return { state: defaultState(), fresh: true, problems };
}

/** Saving `current()`: debounced to storage and the link, or the link at once (sharing). */
export class Persistence {
  readonly #current: () => DemoState;
  #timer: ReturnType<typeof setTimeout> | undefined;

  constructor(current: () => DemoState) {
    this.#current = current;
  }

  /** Saves within 200 ms (later calls restart the wait). */
  save(): void {
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      const text = encodeState(this.#current());
      try {
        storage()?.setItem(STORAGE_KEY, text);
      } catch {
        /* storage full or disabled: the link still works */
      }
      history.replaceState(null, "", `#${text}`);
    }, 200);
  }

  /** Writes the link now (dropping a pending save) and returns it. */
  linkNow(): string {
    clearTimeout(this.#timer);
    history.replaceState(null, "", `#${encodeState(this.#current())}`);
    return location.href;
  }
}
