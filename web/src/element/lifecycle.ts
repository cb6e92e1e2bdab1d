/**
 * Where a `<bspline-demo>` is in its life: idle (not on the page), waiting (on the page, the core
 * not asked for), loading, ready (the curve is drawn) or failed. Shown to page CSS as
 * `bspline-demo:state(ready)` (custom states) and inside the shadow root as `data-state`; the
 * element's `ready` promise settles with it. A failed load is said in the element's alert (its
 * `role="alert"` part under the figure): the cause and what the page must allow (core/load-failure.ts).
 * @module
 */

import { loadFailureMessage } from "../core/load-failure.js";
import type { Translator } from "../i18n/index.js";

export type Phase = "idle" | "waiting" | "loading" | "ready" | "failed";

export class ElementState {
  /** Resolves when the figure is first ready; rejects when the core fails to load. */
  readonly ready: Promise<void>;
  readonly #internals: ElementInternals | undefined;
  readonly #stage: HTMLElement;
  readonly #alert: HTMLElement;
  #failure: { error: unknown } | undefined;
  #t: Translator | undefined;
  #phase: Phase = "idle";
  #resolve!: () => void;
  #reject!: (error: unknown) => void;

  /** @param alert where a failed load is said (hidden until then). */
  constructor(internals: ElementInternals | undefined, stage: HTMLElement, alert: HTMLElement) {
    this.#internals = internals;
    this.#stage = stage;
    this.#alert = alert;
    alert.setAttribute("role", "alert");
    alert.hidden = true;
    this.ready = new Promise<void>((resolve, reject) => {
      this.#resolve = resolve;
      this.#reject = reject;
    });
    this.ready.catch(() => {}); // reported on the figure; not an unhandled rejection
    stage.dataset.state = "idle";
  }

  get phase(): Phase {
    return this.#phase;
  }

  set phase(phase: Phase) {
    const states = this.#internals?.states;
    try {
      states?.delete(this.#phase);
      states?.add(phase);
    } catch {
      // Older engines without CustomStateSet: the data-state inside the shadow root still works.
    }
    this.#phase = phase;
    this.#stage.dataset.state = phase;
  }

  /** The figure is drawn: `ready`, and the promise resolves. */
  resolve(): void {
    this.phase = "ready";
    this.#resolve();
  }

  /**
   * The core failed to load: `failed`, the promise rejects, and the alert says why in `t`'s
   * language. Returns what it said.
   */
  reject(error: unknown, t: Translator): string {
    this.phase = "failed";
    this.#failure = { error };
    this.#t = t;
    this.#reject(error);
    return this.#say();
  }

  /** The element's language changed: the alert (if any) is said again in it. */
  set locale(t: Translator) {
    this.#t = t;
    if (this.#failure) this.#say();
  }

  #say(): string {
    if (!this.#failure || !this.#t) return "";
    const text = loadFailureMessage(this.#failure.error, this.#t);
    this.#alert.textContent = text;
    this.#alert.hidden = false;
    return text;
  }
}
