/**
 * What a figure shows, apart from its points: the layers, the samples layer's step and method,
 * the selection, the current parameter u and the host's overlay. Validates what it is given and
 * reports changes through {@link DisplayEvents}. No DOM.
 *
 * Invariants: the selection names an existing point or segment (or is null); u ∈ [0, segmentCount].
 * @module
 */
import {
  DEFAULT_LAYERS,
  DEFAULT_SAMPLE_STEP,
  isSampleMethod,
  LAYER_KEYS,
  type Layers,
  type SampleMethod,
} from "../model/model.js";
import { readOverlay } from "./overlay.js";
import type { OverlayPath, Selection } from "./types.js";

/** Most samples per segment the samples layer draws (δ ≥ 0.0001). */
const MAX_SAMPLES_PER_SEGMENT = 10000;

export interface DisplayEvents {
  /** Something drawn changed. */
  redraw(): void;
  /** Only u changed (what hangs on the current point is drawn again). */
  redrawCurrent(): void;
  selectionChanged(selection: Selection): void;
  parameterChanged(u: number): void;
}

/** How many points and segments there are (the selection and u must stay within them). */
export interface Extent {
  points: number;
  segments: number;
}

export class DisplayState {
  readonly #events: DisplayEvents;
  readonly #extent: () => Extent;
  #layers: Layers = { ...DEFAULT_LAYERS };
  #sampleStep = DEFAULT_SAMPLE_STEP;
  #sampleMethod: SampleMethod = "direct";
  #selection: Selection = null;
  #parameter = 0;
  #overlay: OverlayPath[] | null = null;
  #deBoorLevels = Number.POSITIVE_INFINITY;

  constructor(extent: () => Extent, events: DisplayEvents) {
    this.#extent = extent;
    this.#events = events;
  }

  /** The layers (the state's own object: read, do not change). */
  get layers(): Readonly<Layers> {
    return this.#layers;
  }
  /** Turns layers on or off; unknown keys are ignored. */
  setLayers(partial: Partial<Layers>): void {
    if (!partial || typeof partial !== "object") throw new TypeError("layers must be an object");
    for (const key of LAYER_KEYS) {
      if (key in partial && partial[key] !== undefined) this.#layers[key] = Boolean(partial[key]);
    }
    this.#events.redraw();
  }
  /** Whether Q(u) is drawn (the weights, derivatives or de Boor layer is on). */
  get showsCurrentPoint(): boolean {
    return this.#layers.weights || this.#layers.derivatives || this.#layers.deBoor;
  }

  /** Levels of the de Boor construction drawn: 0 (the control points of Q(u)) … the degree
   * (Q(u)); Infinity: all. */
  get deBoorLevels(): number {
    return this.#deBoorLevels;
  }
  set deBoorLevels(levels: number) {
    if (typeof levels !== "number" || Number.isNaN(levels) || levels < 0)
      throw new RangeError(`deBoorLevels must be a number ≥ 0, got ${String(levels)}`);
    this.#deBoorLevels = levels === Infinity ? levels : Math.floor(levels);
    this.#events.redraw();
  }

  get sampleStep(): number {
    return this.#sampleStep;
  }
  set sampleStep(step: number) {
    if (
      typeof step !== "number" ||
      !Number.isFinite(step) ||
      step <= 0 ||
      step > 1 ||
      Math.round(1 / step) > MAX_SAMPLES_PER_SEGMENT
    ) {
      throw new RangeError(`sampleStep must be a number in [0.0001, 1], got ${String(step)}`);
    }
    this.#sampleStep = step;
    this.#events.redraw();
  }
  /** round(1/δ), at least 1. */
  get samplesPerSegment(): number {
    return Math.max(1, Math.round(1 / this.#sampleStep));
  }

  get sampleMethod(): SampleMethod {
    return this.#sampleMethod;
  }
  set sampleMethod(method: SampleMethod) {
    if (!isSampleMethod(method)) {
      throw new RangeError(
        `sampleMethod must be "direct" or "forward-differences", got ${JSON.stringify(method)}`,
      );
    }
    this.#sampleMethod = method;
    this.#events.redraw();
  }

  get selection(): Selection {
    return this.#selection;
  }
  /** Selects a point, a segment or nothing; anything else, or an index out of range, selects nothing. */
  select(sel: Selection): void {
    let next: Selection = null;
    if (
      sel &&
      (sel.kind === "point" || sel.kind === "segment") &&
      Number.isInteger(sel.index) &&
      sel.index >= 0
    ) {
      const extent = this.#extent();
      const limit = sel.kind === "point" ? extent.points : extent.segments;
      if (sel.index < limit) next = { kind: sel.kind, index: sel.index };
    }
    this.#setSelection(next);
  }

  get parameter(): number {
    return this.#parameter;
  }
  /** Sets u clamped to [0, segmentCount] (a non-finite u counts as 0). */
  setParameter(u: number): void {
    const clamped = Math.min(Math.max(Number.isFinite(u) ? u : 0, 0), this.#extent().segments);
    if (clamped === this.#parameter) return;
    this.#parameter = clamped;
    if (this.showsCurrentPoint) this.#events.redrawCurrent();
    this.#events.parameterChanged(clamped);
  }

  /** After the points changed: drops a selection that no longer exists and clamps u. */
  revalidate(): void {
    const sel = this.#selection;
    const extent = this.#extent();
    if (sel && sel.index >= (sel.kind === "point" ? extent.points : extent.segments))
      this.#setSelection(null);
    this.setParameter(this.#parameter);
  }

  /** After an edit moved point indices: the selected point stays selected (or goes with it). */
  remap(remap: (i: number) => number | undefined): void {
    const sel = this.#selection;
    if (sel?.kind !== "point") return;
    const j = remap(sel.index);
    this.#setSelection(j === undefined ? null : { kind: "point", index: j });
  }

  /** The host's overlay paths (validated copies), or null. */
  get overlay(): readonly OverlayPath[] | null {
    return this.#overlay;
  }
  /** Validates and keeps the overlay; the view draws it (in a big figure's dynamic pass). */
  set overlay(paths: unknown) {
    this.#overlay = readOverlay(paths);
  }

  #setSelection(next: Selection): void {
    const prev = this.#selection;
    if (prev === next || (prev && next && prev.kind === next.kind && prev.index === next.index))
      return;
    this.#selection = next;
    this.#events.selectionChanged(next);
  }
}
