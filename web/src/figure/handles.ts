/**
 * The accessible point handles: one `<button>` per control point, positioned over it (through the
 * CSSOM, which CSP allows), named "Control point P3 at (120, 45)", pressed while selected. They
 * carry the keyboard focus and the pointer presses on points.
 * @module
 */
import { type Translator, translator } from "../i18n/index.js";
import type { WorldPoint } from "../model/model.js";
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

/** Figures with more points than this get one roving handle instead of one per point. */
export const HANDLE_BUDGET = 2000;

/**
 * The handles of a figure. Up to {@link HANDLE_BUDGET} points, one button per point (Tab goes
 * from point to point). Beyond, one roving button stands for the current point (the selected
 * one, or the one last focused) and Page Up / Page Down move it to the neighbours: thousands of
 * buttons would cost seconds of layout and thousands of Tab presses.
 */
export class PointHandles {
  readonly #layer: HTMLElement;
  readonly #help: HTMLElement;
  readonly #descriptionId: string;
  readonly #buttons: HTMLButtonElement[] = [];
  #points: readonly WorldPoint[] = [];
  #viewport: Viewport | undefined;
  #selection: Selection = null;
  /** Roving: the point the one button stands for. */
  #current = 0;
  /** The points are an interpolation's data points D₀…, not control points. */
  #data = false;
  /** The language of the handles' names and help (set by the figure, English by default). */
  t: Translator = translator("en");

  /** @param layer the element the buttons live in; @param help the keyboard help they point to. */
  constructor(layer: HTMLElement, help: HTMLElement) {
    this.#layer = layer;
    this.#help = help;
    this.#descriptionId = help.id;
  }

  /** Whether one roving button stands for every point. */
  get roving(): boolean {
    return this.#points.length > HANDLE_BUDGET;
  }

  /** The handle of P_i (a roving handle moves to P_i), if there is one. */
  handleFor(i: number): HTMLButtonElement | undefined {
    if (!this.roving) return this.#buttons[i];
    if (i < 0 || i >= this.#points.length) return undefined;
    this.#rove(i);
    return this.#buttons[0];
  }

  /** The index of the point whose handle `target` is in, if any. */
  indexOf(target: EventTarget | null): number | undefined {
    const el = (target as Element | null)?.closest?.(`.${HANDLE_CLASS}`);
    if (!el) return undefined;
    const i = this.#buttons.indexOf(el as HTMLButtonElement);
    if (i < 0) return undefined;
    return this.roving ? this.#current : i;
  }

  /** The index of the point whose handle has the focus in `root`'s tree, if any. */
  focusedIndex(root: Node): number | undefined {
    const i = this.#buttons.indexOf(activeElementOf(root) as HTMLButtonElement);
    if (i < 0) return undefined;
    return this.roving ? this.#current : i;
  }

  /** Focuses the handle of P_i, or `fallback` without one. */
  focus(i: number, fallback: HTMLElement, options: FocusOptions = { preventScroll: true }): void {
    (this.handleFor(i) ?? fallback).focus(options);
  }

  /** Roving: moves the handle (and the focus) by `delta` points. */
  step(delta: number, fallback: HTMLElement): void {
    const n = this.#points.length;
    if (!this.roving || n === 0) return;
    this.focus(Math.min(n - 1, Math.max(0, this.#current + delta)), fallback);
  }

  /**
   * One handle per point (or the roving one) with its name and pressed state, positioned
   * (`data`: the points are an interpolation's data points D₀…, not control points). Handles
   * of removed points go; if one of them had the focus, it moves to the last handle (or
   * `fallback`, the figure).
   */
  sync(
    points: readonly WorldPoint[],
    selection: Selection,
    viewport: Viewport,
    fallback: HTMLElement,
    data = false,
  ): void {
    const active = activeElementOf(fallback);
    const focused = this.#buttons.indexOf(active as HTMLButtonElement);
    const wasRoving = this.roving;
    this.#data = data;
    this.#points = points;
    this.#viewport = viewport;
    this.#selection = selection;
    const n = this.roving ? 1 : points.length;
    if (this.roving && !wasRoving && focused >= 0) this.#current = focused;
    this.#current = Math.min(this.#current, Math.max(0, points.length - 1));
    this.#help.textContent = this.t(this.roving ? "figure.helpRoving" : "figure.help");
    while (this.#buttons.length < n) this.#add();
    if (this.#buttons.length > n) {
      const removed = this.#buttons.splice(n);
      const hadFocus = removed.some((b) => b === active);
      for (const b of removed) b.remove();
      if (hadFocus) (n > 0 ? this.#buttons[n - 1] : fallback).focus({ preventScroll: true });
    }
    this.#buttons.forEach((b, i) => {
      this.#name(b, this.roving ? this.#current : i);
    });
    this.press(selection);
    this.position(points, viewport);
  }

  /** `aria-pressed` on the selected point's handle only (a roving handle goes to the selected point). */
  press(selection: Selection): void {
    this.#selection = selection;
    if (this.roving && selection?.kind === "point") this.#rove(selection.index);
    this.#buttons.forEach((b, i) => {
      const index = this.roving ? this.#current : i;
      b.setAttribute(
        "aria-pressed",
        String(selection?.kind === "point" && selection.index === index),
      );
    });
  }

  /** Moves every handle over its point. */
  position(points: readonly WorldPoint[], viewport: Viewport): void {
    this.#buttons.forEach((b, i) => {
      const index = this.roving ? this.#current : i;
      if (points[index]) place(b, points[index], viewport);
    });
  }

  /** Updates the handle of the one point that moved: its name and its place. */
  moved(i: number, points: readonly WorldPoint[], viewport: Viewport): void {
    this.#points = points;
    const b = this.roving ? (i === this.#current ? this.#buttons[0] : undefined) : this.#buttons[i];
    if (!b || !points[i]) return;
    this.#name(b, i);
    place(b, points[i], viewport);
  }

  #rove(i: number): void {
    if (i === this.#current && this.#buttons[0]?.dataset.index === String(i)) return;
    this.#current = i;
    const b = this.#buttons[0];
    if (!b || !this.#points[i]) return;
    this.#name(b, i);
    const sel = this.#selection;
    b.setAttribute("aria-pressed", String(sel?.kind === "point" && sel.index === i));
    if (this.#viewport) place(b, this.#points[i], this.#viewport);
  }

  #name(b: HTMLButtonElement, i: number): void {
    const p = this.#points[i];
    const name =
      (typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__) && this.#data
        ? dataHandleName(i, p, this.t)
        : handleName(i, p, this.t);
    if (b.getAttribute("aria-label") !== name) b.setAttribute("aria-label", name);
    b.dataset.index = String(i);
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
