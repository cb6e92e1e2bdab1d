/**
 * Where a `<bspline-demo>` is in its life: idle (not on the page), waiting (on the page, the core
 * not asked for), loading, ready (the curve is drawn) or failed. Shown to page CSS as
 * `bspline-demo:state(ready)` (custom states) and inside the shadow root as `data-state`; the
 * element's `ready` promise settles with it.
 * @module
 */

export type Phase = "idle" | "waiting" | "loading" | "ready" | "failed";

export class ElementState {
  /** Resolves when the figure is first ready; rejects when the core fails to load. */
  readonly ready: Promise<void>;
  readonly #internals: ElementInternals | undefined;
  readonly #stage: HTMLElement;
  #phase: Phase = "idle";
  #resolve!: () => void;
  #reject!: (error: unknown) => void;

  constructor(internals: ElementInternals | undefined, stage: HTMLElement) {
    this.#internals = internals;
    this.#stage = stage;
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

  /** The core failed to load: `failed`, and the promise rejects. */
  reject(error: unknown): void {
    this.phase = "failed";
    this.#reject(error);
  }
}
