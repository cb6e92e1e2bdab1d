/**
 * The knot-vector editor: the basis functions N_{i,p} over the whole knot range (the domain
 * [t_p, t_n] shaded, the cursor at the current u, the selected point's function strong) and,
 * under them, the knots on a number line with their multiplicities. Every knot is a focusable
 * slider ("Knot t3"): arrow keys move it (Shift: ×10), Page Up/Down by 1, Home/End onto its
 * neighbour (raising the multiplicity); the pointer drags a knot, or the end of a stack of equal
 * knots that the drag points away from. Knots keep their order; a vector the core rejects is not
 * applied and the status line says why. One drag or one focus visit is one undo step.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { BSplineCurve, type CurveOptions } from "../../index.js";
import { plotScales } from "../maths/plot.js";
import { fmt, h } from "../panels/markup.js";
import { type KnotModel, KnotPlot, knotGroups, knotList, PLOT_HEIGHT } from "./knot-plot.js";

export { type KnotModel, knotGroups } from "./knot-plot.js";

/** Pointer values snap to this step, and onto a neighbour within this many CSS px. */
const SNAP_STEP = 0.05;
const SNAP_PX = 8;
/**
 * At most this many knots have a slider at a time (#20: 10,008 sliders made advanced mode slow):
 * a window around the selected point's knots, or the focused knot, moved on as focus nears an end.
 */
export const MAX_KNOT_HANDLES = 120;
/** Focus this close to an end of the window moves the window. */
const WINDOW_EDGE = 8;

export interface KnotEditorHost {
  /** The constructor options the new knots would make, for checking them in the core. */
  optionsFor(knots: number[]): { points: [number, number][]; options: CurveOptions };
  /** Applies new knots; `session` names one drag or focus visit (one undo step). */
  apply(knots: number[], session: string): void;
}

export class KnotEditor {
  readonly element: HTMLElement;
  readonly #canvas: HTMLCanvasElement;
  readonly #line: HTMLElement;
  readonly #vector: HTMLElement;
  readonly #status: HTMLElement;
  /** Which basis functions the plot draws, when not all of them. */
  readonly #note: HTMLElement;
  readonly #host: KnotEditorHost;
  #handles: HTMLElement[] = [];
  /** The knot index of the first slider. */
  #first = 0;
  #model: KnotModel | undefined;
  #range: [number, number] = [0, 1];
  #frozen = false;
  #session = 0;
  readonly #plot: KnotPlot;
  #drag: { pointerId: number; group: [number, number]; index?: number; x0: number } | undefined;

  constructor(host: KnotEditorHost) {
    this.#host = host;
    this.#canvas = h("canvas", { class: "basis-plot", role: "img" });
    this.#plot = new KnotPlot(this.#canvas, () => this.draw());
    this.#line = h("div", {
      class: "knot-line",
      role: "group",
      "aria-label": t("advanced.knots.line"),
    });
    this.#vector = h("p", { class: "readout knot-vector" });
    this.#status = h("p", { class: "knot-status", role: "status" });
    this.#note = h("p", { class: "hint knot-note", hidden: "" });
    this.element = h(
      "div",
      { class: "knot-editor" },
      h("div", { class: "knot-stage" }, this.#canvas, this.#line),
      this.#note,
      this.#vector,
      this.#status,
    );
    this.#listen();
  }

  /** Shows `model` (rebuilding the handles if the knot count changed) and redraws. */
  show(model: KnotModel): void {
    this.#model = model;
    const { knots } = model;
    if (!this.#frozen) {
      const lo = knots[0];
      const hi = knots[knots.length - 1];
      const pad = (hi - lo) * 0.04 || 0.5;
      this.#range = [lo - pad, hi + pad];
    }
    const count = Math.min(knots.length, MAX_KNOT_HANDLES);
    while (this.#handles.length < count) this.#handles.push(this.#addHandle());
    for (const extra of this.#handles.splice(count)) extra.remove();
    this.#first = this.#windowStart(model);
    this.element.classList.toggle("locked", !model.editable);
    this.#syncHandles();
    const p = model.degree;
    const n = knots.length - p - 1;
    this.#vector.textContent = t("advanced.knots.vector", {
      knots: knotList(knots, t("number.listSeparator")),
      start: fmt(knots[p], 2),
      end: fmt(knots[n], 2),
    });
    this.draw();
  }

  /** Redraws the plot and the number line (after a theme or size change, or a new u). */
  draw(): void {
    if (!this.#model) return;
    const note = this.#plot.draw(this.#model, this.#range);
    if (this.#note.textContent !== note) this.#note.textContent = note;
    this.#note.hidden = note === "";
  }

  /** Moves the cursor to u (the current parameter) and redraws. */
  cursor(u: number | undefined): void {
    if (!this.#model || this.#model.u === u) return;
    this.#model = { ...this.#model, u };
    this.draw();
  }

  /** The status line (errors of the last edit, or a hint). */
  say(text: string, kind: "info" | "error" = "info"): void {
    this.#status.textContent = text;
    this.#status.dataset.kind = kind;
  }

  /** The first knot with a slider: the window keeps the focused knot, else shows the selected
   * point's knots t_i … t_{i+p+1}. */
  #windowStart(model: KnotModel): number {
    const count = model.knots.length;
    const size = Math.min(count, MAX_KNOT_HANDLES);
    if (size === count) return 0;
    const slot = this.#handles.indexOf(document.activeElement as HTMLElement);
    const keep = slot >= 0 ? this.#first + slot : this.#drag?.index;
    const centre =
      keep ??
      (model.selected !== undefined ? model.selected + (model.degree + 1) / 2 : undefined) ??
      this.#first + size / 2;
    const start = keep !== undefined && keep - this.#first >= 0 && keep - this.#first < size;
    const first = start ? this.#first : Math.round(centre - size / 2);
    return Math.max(0, Math.min(count - size, first));
  }

  /** Gives knot j a slider (moving the window onto it) and returns that slider. */
  #handleOf(j: number): HTMLElement | undefined {
    const model = this.#model;
    if (!model) return undefined;
    const size = this.#handles.length;
    if (j < this.#first || j >= this.#first + size) {
      this.#first = Math.max(0, Math.min(model.knots.length - size, j - Math.floor(size / 2)));
      this.#syncHandles();
    }
    return this.#handles[j - this.#first];
  }

  #addHandle(): HTMLElement {
    const el = h("div", { class: "knot-handle", role: "slider", tabindex: "0" });
    el.addEventListener("keydown", (e) => {
      const slot = this.#handles.indexOf(el);
      this.#onKey(e, slot < 0 ? -1 : this.#first + slot);
    });
    el.addEventListener("focus", () => {
      this.#session++;
      // Near an end of the window: move it on, keeping the same knot focused.
      const model = this.#model;
      const slot = this.#handles.indexOf(el);
      const size = this.#handles.length;
      if (!model || slot < 0 || size === model.knots.length) return;
      const j = this.#first + slot;
      const atStart = slot < WINDOW_EDGE && this.#first > 0;
      const atEnd = slot >= size - WINDOW_EDGE && this.#first + size < model.knots.length;
      if (!atStart && !atEnd) return;
      this.#first = Math.max(0, Math.min(model.knots.length - size, j - Math.floor(size / 2)));
      this.#syncHandles();
      const moved = this.#handles[j - this.#first];
      if (moved !== el) moved?.focus({ preventScroll: true });
    });
    this.#line.append(el);
    return el;
  }

  #syncHandles(): void {
    const model = this.#model as KnotModel;
    const { knots } = model;
    const groups = knotGroups(knots);
    const [lo, hi] = this.#range;
    const from = this.#first;
    const to = from + this.#handles.length;
    for (const [first, last] of groups) {
      if (last < from || first >= to) continue;
      for (let j = Math.max(first, from); j <= Math.min(last, to - 1); j++) {
        const el = this.#handles[j - from];
        const m = last - first + 1;
        el.setAttribute("aria-label", t("advanced.knots.knot", { index: String(j) }));
        el.setAttribute("aria-valuenow", String(knots[j]));
        el.setAttribute("aria-valuemin", String(j > 0 ? knots[j - 1] : lo));
        el.setAttribute("aria-valuemax", String(j + 1 < knots.length ? knots[j + 1] : hi));
        el.setAttribute(
          "aria-valuetext",
          t("advanced.knots.value", {
            index: String(j),
            value: fmt(knots[j], 2),
            multiplicity: String(m),
          }),
        );
        el.setAttribute("aria-disabled", String(!model.editable));
        el.style.left = `${(100 * (knots[j] - lo)) / (hi - lo)}%`;
        el.style.setProperty("--rank", String(j - first));
      }
    }
  }

  /** Knot j moved to `value`, kept between its neighbours and rounded; checked by the core. */
  #move(j: number, value: number, session: string): void {
    const model = this.#model;
    if (!model?.editable) return;
    const knots = [...model.knots];
    const lo = j > 0 ? knots[j - 1] : this.#range[0];
    const hi = j + 1 < knots.length ? knots[j + 1] : this.#range[1];
    const v = Math.min(hi, Math.max(lo, Math.round(value * 1e6) / 1e6));
    if (v === knots[j]) return;
    knots[j] = v;
    const { points, options } = this.#host.optionsFor(knots);
    try {
      new BSplineCurve(points, options).free();
    } catch (e) {
      this.say(t("advanced.knots.rejected", { reason: (e as Error).message }), "error");
      return;
    }
    this.say("");
    this.#host.apply(knots, session);
  }

  #onKey(e: KeyboardEvent, j: number): void {
    const model = this.#model;
    if (!model || j < 0 || e.altKey || e.ctrlKey || e.metaKey) return;
    const knots = model.knots;
    const big = e.shiftKey ? 10 : 1;
    const moves: Record<string, () => number> = {
      ArrowRight: () => knots[j] + 0.1 * big,
      ArrowUp: () => knots[j] + 0.1 * big,
      ArrowLeft: () => knots[j] - 0.1 * big,
      ArrowDown: () => knots[j] - 0.1 * big,
      PageUp: () => knots[j] + 1,
      PageDown: () => knots[j] - 1,
      Home: () => (j > 0 ? knots[j - 1] : this.#range[0]),
      End: () => (j + 1 < knots.length ? knots[j + 1] : this.#range[1]),
    };
    const target = moves[e.key];
    if (!target) return;
    e.preventDefault();
    if (!model.editable) {
      this.say(t("advanced.knots.locked"));
      return;
    }
    const before = knots[j];
    this.#move(j, target(), `key:${this.#session}`);
    if (this.#model?.knots[j] === before && this.#status.dataset.kind !== "error") {
      this.say(t("advanced.knots.held", { index: String(j) }));
    }
  }

  #valueAt(clientX: number): number {
    const rect = this.#canvas.getBoundingClientRect();
    const s = plotScales({
      width: rect.width,
      height: PLOT_HEIGHT,
      xMin: this.#range[0],
      xMax: this.#range[1],
      yMax: 1,
    });
    const [lo, hi] = this.#range;
    const x0 = s.x(lo);
    const x1 = s.x(hi);
    return lo + ((clientX - rect.left - x0) / (x1 - x0)) * (hi - lo);
  }

  #pxPerUnit(): number {
    const rect = this.#canvas.getBoundingClientRect();
    const s = plotScales({ width: rect.width, height: PLOT_HEIGHT, xMin: 0, xMax: 1, yMax: 1 });
    return (s.x(1) - s.x(0)) / (this.#range[1] - this.#range[0]);
  }

  #listen(): void {
    const line = this.#line;
    line.addEventListener("pointerdown", (e) => {
      const model = this.#model;
      if (!model?.editable || this.#drag || (e.pointerType === "mouse" && e.button !== 0)) return;
      const v = this.#valueAt(e.clientX);
      const px = this.#pxPerUnit();
      let best: [number, number] | undefined;
      let bestD = 14;
      for (const g of knotGroups(model.knots)) {
        const d = Math.abs(model.knots[g[0]] - v) * px;
        if (d <= bestD) {
          best = g;
          bestD = d;
        }
      }
      if (!best) return;
      e.preventDefault();
      this.#session++;
      this.#frozen = true;
      this.#drag = { pointerId: e.pointerId, group: best, x0: e.clientX };
      // A single knot is the one dragged; a stack gives its first or last knot, by direction.
      if (best[0] === best[1]) this.#drag.index = best[0];
      this.#handleOf(best[0] === best[1] ? best[0] : best[1])?.focus({ preventScroll: true });
      line.setPointerCapture?.(e.pointerId);
    });
    line.addEventListener("pointermove", (e) => {
      const drag = this.#drag;
      const model = this.#model;
      if (!drag || !model || e.pointerId !== drag.pointerId) return;
      if (drag.index === undefined) {
        if (Math.abs(e.clientX - drag.x0) < 3) return;
        drag.index = e.clientX > drag.x0 ? drag.group[1] : drag.group[0];
        this.#handleOf(drag.index)?.focus({ preventScroll: true });
      }
      const j = drag.index;
      let v = Math.round(this.#valueAt(e.clientX) / SNAP_STEP) * SNAP_STEP;
      const px = this.#pxPerUnit();
      for (const nb of [j - 1, j + 1]) {
        const t = model.knots[nb];
        if (t !== undefined && Math.abs(this.#valueAt(e.clientX) - t) * px <= SNAP_PX) v = t;
      }
      this.#move(j, v, `drag:${this.#session}`);
    });
    const end = (e: PointerEvent) => {
      if (!this.#drag || e.pointerId !== this.#drag.pointerId) return;
      this.#drag = undefined;
      this.#frozen = false;
      if (this.#model) this.show(this.#model);
    };
    line.addEventListener("pointerup", end);
    line.addEventListener("pointercancel", end);
  }
}
