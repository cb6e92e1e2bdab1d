/**
 * The input of a figure: pointer (pointer.ts: drag, click, insert, dragging Q(u), hover) and keys
 * (keyboard.ts), and the single-pointer "move mode" they share: begun by the host, the next click
 * moves the point there, Escape cancels it.
 * @module
 */
import type { InteractionHost } from "./hosts.js";
import { listenKeys } from "./keyboard.js";
import { pointLabel } from "./labels.js";
import { PointerInput } from "./pointer.js";
import type { Hover } from "./render.js";

export class Interaction {
  readonly #host: InteractionHost;
  readonly #pointer: PointerInput;
  #moveMode: number | undefined;
  /** Ends the page-wide Escape listener of move mode. */
  #moveModeKeys: AbortController | undefined;

  constructor(host: InteractionHost) {
    this.#host = host;
    this.#pointer = new PointerInput(host, this);
  }

  /** Transient pointer feedback for the renderer. */
  get hover(): Hover {
    return this.#pointer.hover;
  }
  /** Whether a point is being dragged. */
  get dragging(): boolean {
    return this.#pointer.dragging;
  }

  /** Forgets the hit-test samples (the curve changed). */
  invalidate(): void {
    this.#pointer.invalidate();
  }

  /** The figure became read-only: no move mode, no drag, no insertion hover. */
  lock(): void {
    this.cancelMoveMode();
    this.#pointer.lock();
  }

  /** The next click on the canvas moves P_i there (the caller checked i and read-only). */
  beginMoveMode(i: number): void {
    this.#moveMode = i;
    this.#host.root.dataset.mode = "move";
    this.#host.prompt(this.#host.t("figure.movePrompt", { point: pointLabel(i) }));
    // "Escape cancels" wherever the focus is (the host's button that started the mode, say).
    this.#moveModeKeys?.abort();
    this.#moveModeKeys = new AbortController();
    this.#host.root.ownerDocument.addEventListener(
      "keydown",
      (e) => {
        if (e.key !== "Escape" || this.#moveMode === undefined || e.defaultPrevented) return;
        e.preventDefault();
        this.cancelMoveMode();
      },
      { signal: this.#moveModeKeys.signal },
    );
  }

  /** Whether the next click moves a point. */
  get inMoveMode(): boolean {
    return this.#moveMode !== undefined;
  }
  /** The point the next click moves, if any. */
  get movingPoint(): number | undefined {
    return this.#moveMode;
  }

  cancelMoveMode(): void {
    if (this.#moveMode === undefined) return;
    this.#moveMode = undefined;
    this.#moveModeKeys?.abort();
    this.#moveModeKeys = undefined;
    delete this.#host.root.dataset.mode;
    this.#host.figure.showMessage("");
  }

  /** Adds every listener, removed when `signal` aborts. */
  listen(signal: AbortSignal): void {
    listenKeys(this.#host, this, signal);
    this.#pointer.listen(signal);
  }
}
