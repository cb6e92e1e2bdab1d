/**
 * The accessible point handles: one `<button>` per control point, positioned over it (through the
 * CSSOM, which CSP allows), named "Control point P3 at (120, 45)", pressed while selected. They
 * carry the keyboard focus and the pointer presses on points.
 * @module
 */
import { type Translator, translator } from "../i18n/index.js";
import type { WorldPoint } from "../model.js";
import { handleName } from "./labels.js";
import { dataHandleName } from "./spline-labels.js";
import type { Selection } from "./types.js";
import type { Viewport } from "./viewport.js";

export const HANDLE_CLASS = "bspline-figure__handle";

/** A handle of a point off the canvas stays this far (CSS px) outside it: focusable, not shown. */
const OFF_CANVAS = 1000;

/** Puts a handle over its point (a point far off the canvas: just outside it). */
function place(b: HTMLElement, p: WorldPoint, viewport: Viewport): void {
  const s = viewport.toScreen(p);
  const x = Math.min(viewport.cssWidth + OFF_CANVAS, Math.max(-OFF_CANVAS, s.x));
  const y = Math.min(viewport.cssHeight + OFF_CANVAS, Math.max(-OFF_CANVAS, s.y));
  b.style.transform = `translate(${x.toFixed(2)}px, ${y.toFixed(2)}px) translate(-50%, -50%)`;
}

/** The focused element of the document or shadow root that `node` is in. */
export function activeElementOf(node: Node): Element | null {
  return (node.getRootNode() as Document | ShadowRoot).activeElement ?? null;
}

export class PointHandles {
  readonly #layer: HTMLElement;
  readonly #descriptionId: string;
  readonly #buttons: HTMLButtonElement[] = [];
  /** The language of the handles' names (set by the figure, English by default). */
  t: Translator = translator("en");

  /** @param layer the element the buttons live in; @param descriptionId the keyboard help's id. */
  constructor(layer: HTMLElement, descriptionId: string) {
    this.#layer = layer;
    this.#descriptionId = descriptionId;
  }

  get count(): number {
    return this.#buttons.length;
  }

  /** The handle of P_i, if there is one. */
  get(i: number): HTMLButtonElement | undefined {
    return this.#buttons[i];
  }

  /** The index of the handle `target` is in, if any. */
  indexOf(target: EventTarget | null): number | undefined {
    const el = (target as Element | null)?.closest?.(`.${HANDLE_CLASS}`);
    if (!el) return undefined;
    const i = this.#buttons.indexOf(el as HTMLButtonElement);
    return i >= 0 ? i : undefined;
  }

  /** The index of the handle that has the focus in `root`'s tree, if any. */
  focusedIndex(root: Node): number | undefined {
    const i = this.#buttons.indexOf(activeElementOf(root) as HTMLButtonElement);
    return i >= 0 ? i : undefined;
  }

  /** Focuses the handle of P_i, or `fallback` without one. */
  focus(i: number, fallback: HTMLElement): void {
    (this.#buttons[i] ?? fallback).focus({ preventScroll: true });
  }

  /**
   * One handle per point with its name and pressed state, positioned (`data`: the points are an
   * interpolation's data points D₀…, not control points). Handles of removed points
   * go; if one of them had the focus, it moves to the last handle (or `fallback`, the figure).
   */
  sync(
    points: readonly WorldPoint[],
    selection: Selection,
    viewport: Viewport,
    fallback: HTMLElement,
    data = false,
  ): void {
    const active = activeElementOf(fallback);
    const n = points.length;
    while (this.#buttons.length < n) this.#add();
    if (this.#buttons.length > n) {
      const removed = this.#buttons.splice(n);
      const hadFocus = removed.some((b) => b === active);
      for (const b of removed) b.remove();
      if (hadFocus) (n > 0 ? this.#buttons[n - 1] : fallback).focus({ preventScroll: true });
    }
    this.#buttons.forEach((b, i) => {
      const name = data ? dataHandleName(i, points[i], this.t) : handleName(i, points[i], this.t);
      if (b.getAttribute("aria-label") !== name) b.setAttribute("aria-label", name);
    });
    this.press(selection);
    this.position(points, viewport);
  }

  /** `aria-pressed` on the selected point's handle only. */
  press(selection: Selection): void {
    this.#buttons.forEach((b, i) => {
      b.setAttribute("aria-pressed", String(selection?.kind === "point" && selection.index === i));
    });
  }

  /** Moves every handle over its point. */
  position(points: readonly WorldPoint[], viewport: Viewport): void {
    this.#buttons.forEach((b, i) => {
      place(b, points[i], viewport);
    });
  }

  /** Updates the handle of the one point that moved: its name and its place. */
  moved(i: number, points: readonly WorldPoint[], viewport: Viewport): void {
    const b = this.#buttons[i];
    if (!b || !points[i]) return;
    const name = handleName(i, points[i], this.t);
    if (b.getAttribute("aria-label") !== name) b.setAttribute("aria-label", name);
    place(b, points[i], viewport);
  }

  #add(): void {
    const b = this.#layer.ownerDocument.createElement("button");
    b.type = "button";
    b.className = HANDLE_CLASS;
    b.setAttribute("part", "handle");
    b.setAttribute("aria-describedby", this.#descriptionId);
    b.dataset.index = String(this.#buttons.length);
    b.setAttribute("aria-pressed", "false");
    this.#buttons.push(b);
    this.#layer.append(b);
  }
}
