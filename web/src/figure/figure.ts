/**
 * The `Figure`: one interactive B-spline figure (canvas + point handles + live region), shared by
 * the demo page and the `<bspline-demo>` element. State → `renderFigure` → canvas; pointer and
 * keyboard input → edits → undo history → "edit" events.
 * @module
 */
import { BSplineCurve } from "../curve.js";
import { isReady } from "../loader.js";
import {
  DEFAULT_LAYERS,
  DEFAULT_SAMPLE_STEP,
  DESIGN_HEIGHT,
  DESIGN_WIDTH,
  isSampleMethod,
  type Layers,
  minimumPoints,
  type SampleMethod,
  screenPoint,
  type WorldPoint,
} from "../model.js";
import { toFlatCoordinates } from "../points.js";
import { History, type Snapshot } from "./history.js";
import { type Hit, hitRadiusFor, hitTest, nearestCurveSegment } from "./hit-test.js";
import { handleName, pointLabel, pointsNeededHint, segmentLabel } from "./labels.js";
import { overlayColor } from "./layers/overlay.js";
import { type Hover, type RenderState, renderFigure } from "./render.js";
import { adoptFigureStyles } from "./styles.js";
import { SvgContext } from "./svg-context.js";
import { DARK_THEME, LIGHT_THEME, readTheme, type Theme } from "./theme.js";
import type { EditDetail, FigureOptions, MessageOptions, OverlayPath, Selection } from "./types.js";
import { Viewport } from "./viewport.js";

/** Curve samples per segment used for hit testing the curve. */
const HIT_SAMPLES_PER_SEGMENT = 24;
/** A press that moves less than this (CSS px) is a click, not a drag. */
const CLICK_SLOP = 6;
/** Focus moved because of a pointer press: no focus ring (where the browser supports the option). */
const POINTER_FOCUS = { preventScroll: true, focusVisible: false } as FocusOptions;
/** Info messages disappear after this many ms (errors after twice as long). */
const MESSAGE_MS = 5000;

let figureCount = 0;

type PointsArg =
  | WorldPoint[]
  | [number, number][]
  | readonly (WorldPoint | readonly [number, number])[];

/** Reads points in either accepted shape, validating them (TypeError naming the index). */
function readPoints(points: PointsArg, name = "points"): WorldPoint[] {
  if (!Array.isArray(points)) throw new TypeError(`${name} must be an array of {x, y} or [x, y]`);
  const flat = toFlatCoordinates(points, name);
  const out: WorldPoint[] = [];
  for (let i = 0; i < flat.length; i += 2) out.push({ x: flat[i], y: flat[i + 1] });
  return out;
}

function readPoint(p: WorldPoint, name: string): WorldPoint {
  return readPoints([p], name)[0];
}

function copyPoints(points: readonly WorldPoint[]): WorldPoint[] {
  return points.map((p) => ({ x: p.x, y: p.y }));
}

function checkIndex(i: unknown, n: number, name: string): number {
  if (typeof i !== "number" || !Number.isInteger(i))
    throw new TypeError(`${name} must be an integer, got ${String(i)}`);
  if (i < 0 || i >= n)
    throw new RangeError(`${name} = ${i} is out of range: there are ${n} control points`);
  return i;
}

/** Validates and copies the overlay paths of `setOverlay`. */
function readOverlay(paths: unknown): OverlayPath[] | null {
  if (paths === null || paths === undefined) return null;
  if (!Array.isArray(paths)) throw new TypeError("overlay must be an array of paths or null");
  return paths.map((path: unknown, i): OverlayPath => {
    const name = `overlay[${i}]`;
    if (!path || typeof path !== "object") throw new TypeError(`${name} must be an object`);
    const p = path as Record<string, unknown>;
    const pts = p.points;
    if (!(pts instanceof Float64Array) && !Array.isArray(pts))
      throw new TypeError(`${name}.points must be a Float64Array of interleaved x, y`);
    const coords = Float64Array.from(pts as ArrayLike<number>);
    if (coords.length % 2 !== 0)
      throw new TypeError(
        `${name}.points has an odd length (${coords.length}): expected x, y pairs`,
      );
    const bad = coords.findIndex((v) => !Number.isFinite(v));
    if (bad >= 0) throw new TypeError(`${name}.points[${bad}] is not a finite number`);
    const out: OverlayPath = { points: coords };
    if (p.closed !== undefined) out.closed = Boolean(p.closed);
    if (p.dash !== undefined) {
      const dash = p.dash;
      if (
        !Array.isArray(dash) ||
        !dash.every((v) => typeof v === "number" && Number.isFinite(v) && v >= 0)
      )
        throw new TypeError(`${name}.dash must be an array of non-negative numbers`);
      out.dash = [...dash];
    }
    if (p.width !== undefined) {
      if (typeof p.width !== "number" || !Number.isFinite(p.width) || p.width <= 0)
        throw new TypeError(`${name}.width must be a positive number of CSS px`);
      out.width = p.width;
    }
    if (p.color !== undefined) {
      if (typeof p.color !== "string") throw new TypeError(`${name}.color must be a string`);
      out.color = p.color;
    }
    if (p.label !== undefined) out.label = String(p.label);
    return out;
  });
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

interface Drag {
  pointerId: number;
  index: number;
  offset: WorldPoint;
  start: { x: number; y: number };
  moved: boolean;
  element: Element;
}

interface Press {
  pointerId: number;
  start: { x: number; y: number };
  pointerType: string;
}

/**
 * One interactive figure. Events (all `CustomEvent`s on the instance):
 * - `"edit"` `{ points, closed, kind }` after every user or API edit (not for `setPoints`/`setClosed`
 *   with `record: false`); a drag fires one, kind "move", at its end;
 * - `"input"` `{ points, closed, kind: "drag" }` on every pointer move during a drag (not recorded);
 * - `"selectionchange"` `Selection`; `"parameterchange"` `{ u }`; `"historychange"`.
 */
export class Figure extends EventTarget {
  /** The wrapper element (part="figure"), appended to the host. */
  readonly root: HTMLElement;
  /** The canvas (part="canvas"). */
  readonly canvas: HTMLCanvasElement;
  readonly #host: HTMLElement;
  readonly #handleLayer: HTMLElement;
  readonly #hint: HTMLElement;
  readonly #message: HTMLElement;
  readonly #descriptionId: string;
  readonly #handles: HTMLButtonElement[] = [];
  readonly #abort = new AbortController();
  readonly #width: number;
  readonly #height: number;
  #label: string;
  #points: WorldPoint[] = [];
  #closed = false;
  #curve: BSplineCurve | undefined;
  #layers: Layers;
  #selection: Selection = null;
  #parameter = 0;
  #sampleStep = DEFAULT_SAMPLE_STEP;
  #sampleMethod: SampleMethod = "direct";
  #readOnly = false;
  #history: History;
  #viewport: Viewport;
  #theme: Theme = LIGHT_THEME;
  #hover: Hover = null;
  #frame = 0;
  #drag: Drag | undefined;
  #parameterDrag: number | undefined;
  #press: Press | undefined;
  #moveMode: number | undefined;
  #hitSamples: Float64Array | undefined;
  #resizeObserver: ResizeObserver | undefined;
  #messageTimer: ReturnType<typeof setTimeout> | undefined;
  /** The sticky message, shown whenever no transient one is. */
  #sticky: { text: string; kind: "info" | "error" } | undefined;
  /** The open batch (see `batch`): its label and nesting depth. */
  #batch: { label: string; depth: number } | undefined;
  /** The host's overlay, as given (validated copies), and with colours resolved for drawing. */
  #overlay: OverlayPath[] | null = null;
  #overlayDrawn: OverlayPath[] | null = null;
  #darkQuery: MediaQueryList | undefined;
  #dprQuery: MediaQueryList | undefined;
  #destroyed = false;

  constructor(host: HTMLElement, options: FigureOptions = {}) {
    super();
    if (!host || typeof host.appendChild !== "function")
      throw new TypeError("host must be an HTMLElement");
    const positive = (v: unknown, fallback: number, name: string) => {
      if (v === undefined) return fallback;
      if (typeof v !== "number" || !Number.isFinite(v) || v <= 0) {
        throw new RangeError(`options.${name} must be a positive number, got ${String(v)}`);
      }
      return v;
    };
    this.#width = positive(options.width, DESIGN_WIDTH, "width");
    this.#height = positive(options.height, DESIGN_HEIGHT, "height");
    this.#host = host;
    this.#label = options.label ?? "B-spline figure";
    this.#layers = { ...DEFAULT_LAYERS };
    if (options.layers) this.#mergeLayers(options.layers);
    if (options.sampleStep !== undefined) this.sampleStep = options.sampleStep;
    if (options.sampleMethod !== undefined) this.sampleMethod = options.sampleMethod;
    this.#readOnly = options.readOnly === true;
    const initialPoints = options.points ? readPoints(options.points, "options.points") : [];
    const initialClosed = options.closed === true;

    const doc = host.ownerDocument;
    figureCount += 1;
    this.#descriptionId = `bspline-figure-${figureCount}-help`;

    this.root = doc.createElement("div");
    this.root.className = "bspline-figure";
    this.root.setAttribute("part", "figure");
    this.root.setAttribute("role", "group");
    this.root.setAttribute("aria-label", this.#label);
    this.root.tabIndex = -1;
    if (this.#readOnly) this.root.dataset.readOnly = "";

    this.canvas = doc.createElement("canvas");
    this.canvas.className = "bspline-figure__canvas";
    this.canvas.setAttribute("part", "canvas");
    this.canvas.setAttribute("role", "img");

    this.#handleLayer = doc.createElement("div");
    this.#handleLayer.className = "bspline-figure__handles";
    this.#handleLayer.setAttribute("part", "handles");

    const help = doc.createElement("span");
    help.id = this.#descriptionId;
    help.className = "bspline-figure__sr";
    help.textContent =
      "Arrow keys move the point by 1 (with Shift by 10). Delete removes it. Enter selects it. Ctrl+Z undoes.";

    this.#hint = doc.createElement("p");
    this.#hint.className = "bspline-figure__hint";
    this.#hint.setAttribute("part", "hint");

    this.#message = doc.createElement("div");
    this.#message.className = "bspline-figure__message";
    this.#message.setAttribute("part", "message");
    this.#message.setAttribute("role", "status");

    this.root.append(this.canvas, this.#handleLayer, this.#hint, this.#message, help);
    host.append(this.root);
    this.#adoptStyles();

    this.#viewport = new Viewport({ worldWidth: this.#width, worldHeight: this.#height });
    this.#history = new History({ points: [], closed: initialClosed });
    this.#closed = initialClosed;
    if (!this.#applyState(initialPoints, initialClosed)) this.#applyState([], initialClosed);
    this.#history.reset({ points: this.#points, closed: this.#closed });

    this.#listen();
    this.#readThemeNow();
    this.#layout();
  }

  // ---------------------------------------------------------------- state getters

  /** A copy of the control points. */
  get points(): WorldPoint[] {
    return copyPoints(this.#points);
  }
  get closed(): boolean {
    return this.#closed;
  }
  /** Number of curve segments (0 while there are too few points). */
  get segmentCount(): number {
    return this.#curve ? this.#curve.segmentCount : 0;
  }
  /** The live curve, or undefined while there are too few points. Call read-only methods only. */
  get curve(): BSplineCurve | undefined {
    return this.#curve;
  }
  /** Design width and height (world units). */
  get width(): number {
    return this.#width;
  }
  get height(): number {
    return this.#height;
  }
  /** The current world ↔ screen mapping. */
  get viewport(): Viewport {
    return this.#viewport;
  }
  /** Accessible name of the figure region. */
  get label(): string {
    return this.#label;
  }
  set label(text: string) {
    this.#label = String(text);
    this.root.setAttribute("aria-label", this.#label);
  }

  /** A copy of the visible layers. */
  get layers(): Layers {
    return { ...this.#layers };
  }
  set layers(layers: Layers) {
    this.setLayers(layers);
  }
  /** Turns layers on/off (unknown keys are ignored). */
  setLayers(partial: Partial<Layers>): void {
    this.#mergeLayers(partial);
    this.requestRedraw();
  }

  /** δ of the samples layer, in (0, 1]. samplesPerSegment = round(1/δ). */
  get sampleStep(): number {
    return this.#sampleStep;
  }
  set sampleStep(step: number) {
    if (
      typeof step !== "number" ||
      !Number.isFinite(step) ||
      step <= 0 ||
      step > 1 ||
      Math.round(1 / step) > 10000
    ) {
      throw new RangeError(`sampleStep must be a number in [0.0001, 1], got ${String(step)}`);
    }
    this.#sampleStep = step;
    this.requestRedraw();
  }
  /** Samples per segment of the samples layer: round(1/δ). */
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
    this.requestRedraw();
  }
  /** Largest coordinate difference |direct − forward differences| over the samples at step δ (0 without a curve). */
  get maxSampleDifference(): number {
    const curve = this.#curve;
    if (!curve) return 0;
    const a = curve.sample(this.samplesPerSegment, { method: "direct" });
    const b = curve.sample(this.samplesPerSegment, { method: "forward-differences" });
    let max = 0;
    for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i] - b[i]));
    return max;
  }

  /** The current parameter u ∈ [0, segmentCount] (weights and derivatives layers). */
  get parameter(): number {
    return this.#parameter;
  }
  /** Sets u, clamped to [0, segmentCount]. Fires "parameterchange" if it changed. */
  setParameter(u: number): void {
    if (typeof u !== "number" || Number.isNaN(u))
      throw new TypeError(`u must be a number, got ${String(u)}`);
    this.#setParameterClamped(u);
  }

  get selection(): Selection {
    return this.#selection ? { ...this.#selection } : null;
  }
  /** Selects a point, a segment or nothing. Out-of-range indices select nothing. */
  select(sel: Selection): void {
    let next: Selection = null;
    if (
      sel &&
      (sel.kind === "point" || sel.kind === "segment") &&
      Number.isInteger(sel.index) &&
      sel.index >= 0
    ) {
      const limit = sel.kind === "point" ? this.#points.length : this.segmentCount;
      if (sel.index < limit) next = { kind: sel.kind, index: sel.index };
    }
    this.#setSelection(next);
  }

  get readOnly(): boolean {
    return this.#readOnly;
  }
  set readOnly(value: boolean) {
    this.#readOnly = Boolean(value);
    if (this.#readOnly) {
      this.root.dataset.readOnly = "";
      this.#cancelMoveMode();
      this.#drag = undefined;
      if (this.#hover?.kind === "insert") this.#setHover(null);
    } else {
      delete this.root.dataset.readOnly;
    }
  }

  get canUndo(): boolean {
    return this.#history.canUndo;
  }
  get canRedo(): boolean {
    return this.#history.canRedo;
  }

  // ---------------------------------------------------------------- edits

  /** Replaces the points. `record: false` loads them as a new document: no edit event, history cleared. */
  setPoints(points: PointsArg, opts: { record?: boolean } = {}): void {
    const next = readPoints(points);
    if (opts.record === false) {
      if (this.#applyState(next, this.#closed)) this.#resetHistory();
    } else {
      this.#edit(next, this.#closed, "set");
    }
  }

  /** Opens or closes the curve. `record: false`: no edit event, history cleared. */
  setClosed(closed: boolean, opts: { record?: boolean } = {}): void {
    const value = Boolean(closed);
    if (opts.record === false) {
      if (this.#applyState(this.#points, value)) this.#resetHistory();
    } else if (value !== this.#closed) {
      this.#edit(this.#points, value, "closed");
    }
  }

  /** Appends P_{m+1} = p. */
  appendPoint(p: WorldPoint): void {
    const q = readPoint(p, "p");
    this.#edit([...this.#points, q], this.#closed, "append");
  }

  /** Inserts p before index (0 … n; n appends). */
  insertPoint(index: number, p: WorldPoint): void {
    checkIndex(index, this.#points.length + 1, "index");
    const q = readPoint(p, "p");
    const next = [...this.#points];
    next.splice(index, 0, q);
    this.#edit(next, this.#closed, "insert", { remap: (i) => (i >= index ? i + 1 : i) });
  }

  /** Moves P_i to p. */
  movePoint(i: number, p: WorldPoint): void {
    checkIndex(i, this.#points.length, "i");
    const q = readPoint(p, "p");
    const next = [...this.#points];
    next[i] = q;
    this.#edit(next, this.#closed, "move", { moved: i });
  }

  /** Removes P_i. Never throws: a bad index or a library error is shown with showMessage. */
  deletePoint(i: number): void {
    if (!Number.isInteger(i) || i < 0 || i >= this.#points.length) {
      this.showMessage(`There is no control point P${String(i)} to delete.`, "error");
      return;
    }
    const focusedHandle = this.#focusedHandleIndex();
    const next = [...this.#points];
    next.splice(i, 1);
    const ok = this.#edit(next, this.#closed, "delete", {
      remap: (j) => (j === i ? undefined : j > i ? j - 1 : j),
    });
    if (ok && focusedHandle !== undefined) {
      const target =
        focusedHandle > i
          ? focusedHandle - 1
          : focusedHandle === i
            ? Math.min(i, next.length - 1)
            : focusedHandle;
      this.#focusHandle(target);
    }
  }

  /** Makes P_i a triple point (two copies inserted after it), so the curve passes through it. */
  triplicatePoint(i: number): void {
    checkIndex(i, this.#points.length, "i");
    const p = this.#points[i];
    const next = [...this.#points];
    next.splice(i + 1, 0, { ...p }, { ...p });
    this.#edit(next, this.#closed, "triplicate", { remap: (j) => (j > i ? j + 2 : j) });
  }

  /** Triplicates the first and last points (open curves) so the curve starts at P₀ and ends at P_m. */
  clampEnds(): void {
    if (this.#closed) {
      this.showMessage("Clamping the ends applies to open curves only.", "info");
      return;
    }
    const pts = this.#points;
    if (pts.length < 2) {
      this.showMessage("Add at least 2 points before clamping the ends.", "info");
      return;
    }
    const same = (a: WorldPoint, b: WorldPoint) => a.x === b.x && a.y === b.y;
    let lead = 1;
    while (lead < 3 && lead < pts.length && same(pts[lead], pts[0])) lead++;
    let trail = 1;
    while (
      trail < 3 &&
      trail < pts.length &&
      same(pts[pts.length - 1 - trail], pts[pts.length - 1])
    )
      trail++;
    const first = pts[0];
    const last = pts[pts.length - 1];
    const addFront = 3 - lead;
    const next = [
      ...Array.from({ length: addFront }, () => ({ ...first })),
      ...pts,
      ...Array.from({ length: 3 - trail }, () => ({ ...last })),
    ];
    if (next.length === pts.length) {
      this.showMessage("The ends are already clamped.", "info");
      return;
    }
    this.#edit(next, this.#closed, "clamp", { remap: (j) => j + addFront });
  }

  /** Applies x' = a x + c y + e, y' = b x + d y + f to every point (about the world origin). */
  transformPoints(m: [a: number, b: number, c: number, d: number, e: number, f: number]): void {
    if (
      !Array.isArray(m) ||
      m.length !== 6 ||
      !m.every((v) => typeof v === "number" && Number.isFinite(v))
    ) {
      throw new TypeError("m must be 6 finite numbers [a, b, c, d, e, f]");
    }
    const [a, b, c, d, e, f] = m;
    const next = this.#points.map((p) => ({ x: a * p.x + c * p.y + e, y: b * p.x + d * p.y + f }));
    readPoints(next, "transformed points");
    this.#edit(next, this.#closed, "transform");
  }

  /**
   * Runs several edits (setPoints, setClosed, movePoint, …) as ONE undo step and ONE "edit" event
   * `{ kind: label }` (none if they changed nothing). Batches nest: inner ones join the outer one.
   * If `fn` throws, the figure goes back to the state before the batch and the error is rethrown.
   * Inside a batch, undo()/redo() do nothing and return false; `record: false` loads still reset
   * the history (the batch's step then starts from the loaded state).
   */
  batch(label: string, fn: () => void): void {
    if (typeof fn !== "function") throw new TypeError("batch(label, fn): fn must be a function");
    if (this.#batch) {
      this.#batch.depth += 1;
      try {
        fn();
      } finally {
        this.#batch.depth -= 1;
      }
      return;
    }
    this.#batch = { label: String(label), depth: 1 };
    try {
      fn();
    } catch (e) {
      this.#batch = undefined;
      // Back to the state the history holds (the one before the batch, or a load inside it).
      this.#applyState(copyPoints(this.#history.present.points), this.#history.present.closed);
      throw e;
    }
    const kind = this.#batch.label;
    this.#batch = undefined;
    if (this.#history.commit({ points: this.#points, closed: this.#closed })) {
      this.#emit("historychange", undefined);
      this.#emitEdit("edit", kind);
    }
  }

  /** Whether a `batch` is running. */
  get inBatch(): boolean {
    return this.#batch !== undefined;
  }

  /**
   * Extra paths drawn above the curve by the figure's own renderer (also in toSVG / toPNGBlob),
   * e.g. a dashed ghost of a transformed curve; `null` removes them. Points are copied.
   * @throws TypeError for malformed paths (naming the index).
   */
  setOverlay(paths: OverlayPath[] | null): void {
    this.#overlay = readOverlay(paths);
    this.#resolveOverlay();
    this.requestRedraw();
  }

  /** A copy of the overlay paths, or null. */
  get overlay(): OverlayPath[] | null {
    return this.#overlay ? readOverlay(this.#overlay) : null;
  }

  /** Undoes the last edit; false if there was nothing to undo. */
  undo(): boolean {
    return this.#travel(this.#history.undo(), "undo", () => this.#history.redo());
  }
  /** Redoes the last undone edit; false if there was nothing to redo. */
  redo(): boolean {
    return this.#travel(this.#history.redo(), "redo", () => this.#history.undo());
  }

  /** Single-pointer alternative to dragging: the next click on the canvas moves P_i there (Escape cancels). */
  beginMoveMode(i: number): void {
    checkIndex(i, this.#points.length, "i");
    if (this.#readOnly) {
      this.showMessage("This figure is read-only.", "info");
      return;
    }
    this.#moveMode = i;
    this.root.dataset.mode = "move";
    this.showMessage(`Click where ${pointLabel(i)} should go. Escape cancels.`);
  }

  // ---------------------------------------------------------------- output

  /** The figure as an SVG document (the same renderer, drawing onto an SVG-building context). */
  toSVG(): string {
    const svg = new SvgContext(this.#width, this.#height);
    renderFigure(
      svg,
      this.#renderState(new Viewport({ worldWidth: this.#width, worldHeight: this.#height }), true),
      this.#theme,
    );
    return svg.toString(this.#label);
  }

  /** The figure as a PNG at `scale` × the design size (default 2). */
  toPNGBlob(scale = 2): Promise<Blob> {
    if (typeof scale !== "number" || !Number.isFinite(scale) || scale <= 0 || scale > 16) {
      return Promise.reject(new RangeError(`scale must be in (0, 16], got ${String(scale)}`));
    }
    const vp = new Viewport({ worldWidth: this.#width, worldHeight: this.#height, dpr: scale });
    const canvas = this.root.ownerDocument.createElement("canvas");
    canvas.width = vp.backingWidth;
    canvas.height = vp.backingHeight;
    const ctx = canvas.getContext("2d");
    if (!ctx) return Promise.reject(new Error("no 2D canvas context available"));
    ctx.setTransform(...vp.backingTransform());
    try {
      renderFigure(ctx, this.#renderState(vp, true), this.#theme);
    } catch (e) {
      return Promise.reject(e);
    }
    return new Promise((resolve, reject) =>
      canvas.toBlob(
        (blob) => (blob ? resolve(blob) : reject(new Error("PNG encoding failed"))),
        "image/png",
      ),
    );
  }

  /**
   * Shows a message in the figure's message area (a live region). Transient messages (the
   * default) fade after 5 s (errors after 10 s) and then give way to the sticky message, if any.
   * `{ sticky: true }`: stays until `clearMessage()` or the next sticky message; an empty sticky
   * text removes the sticky message only (a transient one showing stays). An empty transient text
   * ends the transient message (the sticky one shows again).
   */
  showMessage(text: string, kind: "info" | "error" = "info", options: MessageOptions = {}): void {
    if (this.#destroyed) return;
    const value = String(text ?? "");
    const k = kind === "error" ? "error" : "info";
    if (options?.sticky) {
      this.#sticky = value ? { text: value, kind: k } : undefined;
      // A new sticky message shows at once; clearing it leaves a transient message showing.
      if (!value && this.#messageTimer !== undefined) return;
      clearTimeout(this.#messageTimer);
      this.#messageTimer = undefined;
      this.#showMessageText(value, k);
      return;
    }
    clearTimeout(this.#messageTimer);
    this.#messageTimer = undefined;
    if (!value) {
      this.#showMessageText(this.#sticky?.text ?? "", this.#sticky?.kind ?? "info");
      return;
    }
    this.#showMessageText(value, k);
    this.#messageTimer = setTimeout(
      () => {
        this.#messageTimer = undefined;
        this.#showMessageText(this.#sticky?.text ?? "", this.#sticky?.kind ?? "info");
      },
      k === "error" ? 2 * MESSAGE_MS : MESSAGE_MS,
    );
  }

  /** Clears the message area: the sticky message and any transient one. */
  clearMessage(): void {
    if (this.#destroyed) return;
    clearTimeout(this.#messageTimer);
    this.#messageTimer = undefined;
    this.#sticky = undefined;
    this.#showMessageText("", "info");
  }

  /** What the message area shows now (`sticky`: it is the sticky message), or null. */
  get message(): { text: string; kind: "info" | "error"; sticky: boolean } | null {
    const text = this.#message.textContent ?? "";
    if (!text) return null;
    const kind = this.#message.dataset.kind === "error" ? "error" : "info";
    const sticky =
      this.#messageTimer === undefined && this.#sticky !== undefined && this.#sticky.text === text;
    return { text, kind, sticky };
  }

  #showMessageText(text: string, kind: "info" | "error"): void {
    // Same text and kind: leave the live region alone (no repeated announcement).
    if (this.#message.textContent === text && this.#message.dataset.kind === kind) return;
    this.#message.textContent = text;
    this.#message.dataset.kind = kind;
  }

  /** Schedules one redraw on the next animation frame (calls within a frame coalesce). */
  requestRedraw(): void {
    if (this.#frame || this.#destroyed) return;
    const raf =
      globalThis.requestAnimationFrame ??
      ((cb: FrameRequestCallback) => setTimeout(() => cb(0), 16));
    this.#frame = raf(() => this.#draw()) as number;
  }

  /** Re-reads the theme from CSS (call after changing `--bspline-*` properties or overlay colours). */
  refreshTheme(): void {
    this.#readThemeNow();
    this.requestRedraw();
  }

  /** Removes the figure from its host, its listeners and observers, and frees the curve. */
  destroy(): void {
    if (this.#destroyed) return;
    this.#destroyed = true;
    if (this.#frame) (globalThis.cancelAnimationFrame ?? clearTimeout)(this.#frame);
    this.#frame = 0;
    clearTimeout(this.#messageTimer);
    this.#abort.abort();
    this.#resizeObserver?.disconnect();
    this.#resizeObserver = undefined;
    this.root.remove();
    this.#curve?.free();
    this.#curve = undefined;
  }

  // ---------------------------------------------------------------- internals: state

  #mergeLayers(partial: Partial<Layers>): void {
    if (!partial || typeof partial !== "object") throw new TypeError("layers must be an object");
    for (const key of Object.keys(DEFAULT_LAYERS) as (keyof Layers)[]) {
      if (key in partial && partial[key] !== undefined) this.#layers[key] = Boolean(partial[key]);
    }
  }

  /**
   * Builds the curve once the WebAssembly core has loaded, for a figure created before it (the
   * lazy custom element shows its points, polygon and handles at once and compiles the core only
   * when it scrolls near the viewport). Does nothing if there is a curve already.
   */
  attachCore(): void {
    if (this.#destroyed || this.#curve || !isReady()) return;
    this.#applyState(this.#points, this.#closed);
  }

  /**
   * Makes (points, closed) the figure state: updates the curve (setPoint for a single moved point,
   * otherwise a new BSplineCurve). On a library error shows it and changes nothing.
   */
  #applyState(next: WorldPoint[], closed: boolean, moved?: number): boolean {
    let curve = this.#curve;
    try {
      if (
        moved !== undefined &&
        curve &&
        closed === this.#closed &&
        next.length === this.#points.length
      ) {
        curve.setPoint(moved, next[moved].x, next[moved].y);
      } else if (next.length >= minimumPoints(closed) && isReady()) {
        curve = new BSplineCurve(next, { closed });
      } else {
        // Too few points, or the WebAssembly core is not loaded yet (a lazy <bspline-demo>):
        // points, polygon and handles work without it; attachCore() adds the curve later.
        curve = undefined;
      }
    } catch (e) {
      this.#reportError(e);
      return false;
    }
    if (curve !== this.#curve) this.#curve?.free();
    this.#curve = curve;
    this.#points = copyPoints(next);
    this.#closed = closed;
    this.#hitSamples = undefined;
    // Keep selection and parameter valid.
    const sel = this.#selection;
    if (sel && sel.index >= (sel.kind === "point" ? this.#points.length : this.segmentCount))
      this.#setSelection(null);
    this.#setParameterClamped(this.#parameter);
    this.#syncHandles();
    this.#syncText();
    this.requestRedraw();
    return true;
  }

  /** An undoable edit: apply, record, emit. */
  #edit(
    next: WorldPoint[],
    closed: boolean,
    kind: string,
    opts: { moved?: number; coalesce?: string; remap?: (i: number) => number | undefined } = {},
  ): boolean {
    const before = this.#selection;
    if (!this.#applyState(next, closed, opts.moved)) return false;
    if (opts.remap && before?.kind === "point") {
      const j = opts.remap(before.index);
      this.#setSelection(j === undefined ? null : { kind: "point", index: j });
    }
    if (this.#batch) return true; // recorded and announced once, when the batch ends
    if (this.#history.commit({ points: this.#points, closed: this.#closed }, opts.coalesce)) {
      this.#emit("historychange", undefined);
    }
    this.#emitEdit("edit", kind);
    return true;
  }

  #travel(snapshot: Snapshot | undefined, kind: string, revert: () => void): boolean {
    if (!snapshot || this.#drag || this.#batch) {
      if (snapshot) revert();
      return false;
    }
    if (!this.#applyState(copyPoints(snapshot.points), snapshot.closed)) {
      revert();
      return false;
    }
    this.#emit("historychange", undefined);
    this.#emitEdit("edit", kind);
    return true;
  }

  #resetHistory(): void {
    this.#history.reset({ points: this.#points, closed: this.#closed });
    this.#emit("historychange", undefined);
  }

  #setSelection(next: Selection): void {
    const prev = this.#selection;
    if (prev === next || (prev && next && prev.kind === next.kind && prev.index === next.index))
      return;
    this.#selection = next;
    this.#handles.forEach((h, i) => {
      h.setAttribute("aria-pressed", String(next?.kind === "point" && next.index === i));
    });
    this.requestRedraw();
    this.#emit("selectionchange", this.selection);
  }

  #setParameterClamped(u: number): void {
    const clamped = Math.min(Math.max(Number.isFinite(u) ? u : 0, 0), this.segmentCount);
    if (clamped === this.#parameter) return;
    this.#parameter = clamped;
    if (this.#layers.weights || this.#layers.derivatives) this.requestRedraw();
    this.#emit("parameterchange", { u: clamped });
  }

  #emit(type: string, detail: unknown): void {
    if (this.#destroyed) return;
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  #emitEdit(type: "edit" | "input", kind: string): void {
    const detail: EditDetail = { points: this.points, closed: this.#closed, kind };
    this.#emit(type, detail);
  }

  #reportError(e: unknown): void {
    this.showMessage(errorText(e), "error");
  }

  // ---------------------------------------------------------------- internals: DOM

  #adoptStyles(): void {
    const rootNode = this.#host.getRootNode();
    if ("adoptedStyleSheets" in rootNode) adoptFigureStyles(rootNode as Document | ShadowRoot);
  }

  #syncHandles(): void {
    const doc = this.root.ownerDocument;
    const n = this.#points.length;
    while (this.#handles.length < n) {
      const b = doc.createElement("button");
      b.type = "button";
      b.className = "bspline-figure__handle";
      b.setAttribute("part", "handle");
      b.setAttribute("aria-describedby", this.#descriptionId);
      b.dataset.index = String(this.#handles.length);
      b.setAttribute("aria-pressed", "false");
      this.#handles.push(b);
      this.#handleLayer.append(b);
    }
    if (this.#handles.length > n) {
      const removed = this.#handles.splice(n);
      const hadFocus = removed.some((b) => b === this.#activeElement());
      for (const b of removed) b.remove();
      if (hadFocus) {
        if (n > 0) this.#handles[n - 1].focus({ preventScroll: true });
        else this.root.focus({ preventScroll: true });
      }
    }
    const sel = this.#selection;
    this.#handles.forEach((b, i) => {
      const name = handleName(i, this.#points[i]);
      if (b.getAttribute("aria-label") !== name) b.setAttribute("aria-label", name);
      b.setAttribute("aria-pressed", String(sel?.kind === "point" && sel.index === i));
    });
    this.#positionHandles();
  }

  #positionHandles(): void {
    this.#handles.forEach((b, i) => {
      const s = this.#viewport.toScreen(this.#points[i]);
      b.style.transform = `translate(${s.x.toFixed(2)}px, ${s.y.toFixed(2)}px) translate(-50%, -50%)`;
    });
  }

  #syncText(): void {
    this.#hint.textContent = pointsNeededHint(this.#points.length, this.#closed);
    const n = this.#points.length;
    const segs = this.segmentCount;
    const range = segs > 0 ? ` (${segmentLabel(0)}…${segmentLabel(segs - 1)})` : "";
    this.canvas.setAttribute(
      "aria-label",
      `${this.#closed ? "Closed" : "Open"} uniform cubic B-spline: ${n} control point${n === 1 ? "" : "s"}, ${segs} segment${segs === 1 ? "" : "s"}${range}`,
    );
  }

  #activeElement(): Element | null {
    const rootNode = this.root.getRootNode() as Document | ShadowRoot;
    return rootNode.activeElement ?? null;
  }

  #focusedHandleIndex(): number | undefined {
    const active = this.#activeElement();
    const i = this.#handles.indexOf(active as HTMLButtonElement);
    return i >= 0 ? i : undefined;
  }

  #focusHandle(i: number): void {
    const h = this.#handles[i];
    if (h) h.focus({ preventScroll: true });
    else this.root.focus({ preventScroll: true });
  }

  /** Resolves the overlay's custom-property colours that are not theme names from the computed style. */
  #resolveOverlay(): void {
    const overlay = this.#overlay;
    if (!overlay) {
      this.#overlayDrawn = null;
      return;
    }
    const view = this.root.ownerDocument.defaultView;
    let style: Pick<CSSStyleDeclaration, "getPropertyValue"> | undefined;
    this.#overlayDrawn = overlay.map((path) => {
      const c = path.color?.trim();
      if (!c?.startsWith("--") || /^--bspline-(?:fig-)?[a-z0-9]+$/i.test(c)) {
        return { ...path, color: overlayColor(c, this.#theme) };
      }
      try {
        style ??= view?.getComputedStyle(this.root);
      } catch {
        style = undefined;
      }
      const value = style?.getPropertyValue(c).trim();
      return { ...path, color: value || this.#theme.accent };
    });
  }

  #readThemeNow(): void {
    const view = this.root.ownerDocument.defaultView;
    const dark = view?.matchMedia?.("(prefers-color-scheme: dark)").matches ?? false;
    try {
      this.#theme = view
        ? readTheme(view.getComputedStyle(this.root), dark)
        : dark
          ? DARK_THEME
          : LIGHT_THEME;
    } catch {
      this.#theme = dark ? DARK_THEME : LIGHT_THEME;
    }
    this.#resolveOverlay();
  }

  #layout(): void {
    if (this.#destroyed) return;
    const view = this.root.ownerDocument.defaultView;
    const dpr = view?.devicePixelRatio || 1;
    const measured = this.root.clientWidth;
    const cssWidth = measured > 0 ? measured : this.#viewport.cssWidth || this.#width;
    const vp = Viewport.fit(this.#width, this.#height, cssWidth, dpr);
    const old = this.#viewport;
    this.#viewport = vp;
    if (this.canvas.width !== vp.backingWidth || this.canvas.height !== vp.backingHeight) {
      this.canvas.width = vp.backingWidth;
      this.canvas.height = vp.backingHeight;
    }
    this.canvas.style.width = `${vp.cssWidth}px`;
    this.canvas.style.height = `${vp.cssHeight}px`;
    if (old.scale !== vp.scale) this.#positionHandles();
    this.#draw(); // resizing cleared the canvas: draw now, not next frame
  }

  #renderState(viewport: Viewport, forExport = false): RenderState {
    return {
      viewport,
      points: this.#points,
      closed: this.#closed,
      curve: this.#curve,
      layers: this.#layers,
      selection: this.#selection,
      parameter: this.#parameter,
      samplesPerSegment: this.samplesPerSegment,
      sampleMethod: this.#sampleMethod,
      hover: forExport ? null : this.#hover,
      overlay: this.#overlayDrawn,
      hint: forExport
        ? pointsNeededHint(this.#points.length, this.#closed) || undefined
        : undefined,
    };
  }

  #draw(): void {
    if (this.#frame) (globalThis.cancelAnimationFrame ?? clearTimeout)(this.#frame);
    this.#frame = 0;
    if (this.#destroyed) return;
    const ctx = this.canvas.getContext("2d");
    if (!ctx) return;
    ctx.setTransform(...this.#viewport.backingTransform());
    try {
      renderFigure(ctx, this.#renderState(this.#viewport), this.#theme);
    } catch (e) {
      this.#reportError(e);
    }
  }

  // ---------------------------------------------------------------- internals: input

  #listen(): void {
    const signal = this.#abort.signal;
    const view = this.root.ownerDocument.defaultView;
    this.root.addEventListener("keydown", (e) => this.#onKeyDown(e), { signal });
    this.root.addEventListener(
      "focusout",
      (e) => {
        if ((e.target as Element).classList?.contains("bspline-figure__handle"))
          this.#history.breakCoalescing();
      },
      { signal },
    );
    this.#handleLayer.addEventListener(
      "click",
      (e) => {
        const i = this.#handleIndexOf(e.target);
        if (i === undefined) return;
        if (this.#moveMode !== undefined) this.#canvasClick({ ...this.#points[i] }, "mouse");
        else this.#userSelect({ kind: "point", index: i });
      },
      { signal },
    );
    this.#handleLayer.addEventListener("pointerdown", (e) => this.#onHandlePointerDown(e), {
      signal,
    });
    for (const el of [this.#handleLayer, this.canvas]) {
      el.addEventListener("pointermove", (e) => this.#onPointerMove(e), { signal });
      el.addEventListener("pointerup", (e) => this.#onPointerUp(e), { signal });
      el.addEventListener("pointercancel", (e) => this.#onPointerCancel(e), { signal });
      el.addEventListener("lostpointercapture", (e) => this.#onPointerCancel(e), { signal });
    }
    this.canvas.addEventListener("pointerdown", (e) => this.#onCanvasPointerDown(e), { signal });
    this.canvas.addEventListener(
      "pointerleave",
      () => {
        if (!this.#drag) this.#setHover(null);
      },
      { signal },
    );

    if (typeof ResizeObserver !== "undefined") {
      this.#resizeObserver = new ResizeObserver(() => {
        this.#adoptStyles();
        this.#readThemeNow();
        this.#layout();
      });
      this.#resizeObserver.observe(this.#host);
    }
    if (view?.matchMedia) {
      this.#darkQuery = view.matchMedia("(prefers-color-scheme: dark)");
      this.#darkQuery.addEventListener("change", () => this.refreshTheme(), { signal });
      this.#watchDpr();
    }
  }

  /** Re-lays out when devicePixelRatio changes (zoom, moving to another screen). */
  #watchDpr(): void {
    const view = this.root.ownerDocument.defaultView;
    if (!view?.matchMedia || this.#destroyed) return;
    this.#dprQuery = view.matchMedia(`(resolution: ${view.devicePixelRatio || 1}dppx)`);
    this.#dprQuery.addEventListener(
      "change",
      () => {
        this.#layout();
        this.#watchDpr();
      },
      { once: true, signal: this.#abort.signal },
    );
  }

  #handleIndexOf(target: EventTarget | null): number | undefined {
    const el = (target as Element | null)?.closest?.(".bspline-figure__handle");
    if (!el) return undefined;
    const i = this.#handles.indexOf(el as HTMLButtonElement);
    return i >= 0 ? i : undefined;
  }

  /** Pointer position in CSS px of the canvas (robust to CSS scaling of the canvas). */
  #screenOf(e: PointerEvent) {
    const r = this.canvas.getBoundingClientRect();
    const fx = r.width > 0 ? this.#viewport.cssWidth / r.width : 1;
    const fy = r.height > 0 ? this.#viewport.cssHeight / r.height : 1;
    return screenPoint((e.clientX - r.left) * fx, (e.clientY - r.top) * fy);
  }

  #worldOf(e: PointerEvent): WorldPoint {
    return this.#viewport.toWorld(this.#screenOf(e));
  }

  #hitAt(p: WorldPoint, pointerType: string): Hit {
    const curve = this.#curve;
    if (curve && !this.#hitSamples) {
      try {
        this.#hitSamples = curve.sample(HIT_SAMPLES_PER_SEGMENT);
      } catch {
        this.#hitSamples = undefined;
      }
    }
    return hitTest(
      {
        points: this.#points,
        closed: this.#closed,
        samples: this.#hitSamples,
        samplesPerSegment: HIT_SAMPLES_PER_SEGMENT,
      },
      p,
      this.#viewport.lengthToWorld(hitRadiusFor(pointerType)),
    );
  }

  #isPrimary(e: PointerEvent): boolean {
    return e.isPrimary !== false && (e.pointerType !== "mouse" || e.button === 0);
  }

  #startDrag(e: PointerEvent, index: number, element: Element): void {
    const w = this.#worldOf(e);
    const p = this.#points[index];
    this.#drag = {
      pointerId: e.pointerId,
      index,
      offset: { x: p.x - w.x, y: p.y - w.y },
      start: { x: e.clientX, y: e.clientY },
      moved: false,
      element,
    };
    try {
      element.setPointerCapture(e.pointerId);
    } catch {
      // capture is best effort (e.g. synthetic events)
    }
  }

  #onHandlePointerDown(e: PointerEvent): void {
    const i = this.#handleIndexOf(e.target);
    if (i === undefined || !this.#isPrimary(e) || this.#drag) return;
    if (this.#moveMode !== undefined) return; // the click completes the move mode
    e.preventDefault(); // no text selection / compat mouse events; focus is set by hand
    this.#handles[i].focus(POINTER_FOCUS);
    if (this.#readOnly) return; // the click selects
    this.#startDrag(e, i, this.#handles[i]);
  }

  #onCanvasPointerDown(e: PointerEvent): void {
    if (!this.#isPrimary(e) || this.#drag) return;
    e.preventDefault();
    const w = this.#worldOf(e);
    const hit =
      this.#moveMode === undefined ? this.#hitAt(w, e.pointerType) : ({ kind: "empty" } as Hit);
    if (hit.kind === "point" && !this.#readOnly) {
      this.#handles[hit.index]?.focus(POINTER_FOCUS);
      this.#startDrag(e, hit.index, this.canvas);
      return;
    }
    this.root.focus(POINTER_FOCUS);
    if (this.#moveMode === undefined && this.#nearCurrentPoint(w, e.pointerType)) {
      // Drag the current point Q(u) along the curve.
      this.#parameterDrag = e.pointerId;
      try {
        this.canvas.setPointerCapture(e.pointerId);
      } catch {
        // best effort
      }
      return;
    }
    this.#press = {
      pointerId: e.pointerId,
      start: { x: e.clientX, y: e.clientY },
      pointerType: e.pointerType,
    };
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // best effort
    }
  }

  #onPointerMove(e: PointerEvent): void {
    const drag = this.#drag;
    if (drag && e.pointerId === drag.pointerId) {
      if (!drag.moved && Math.hypot(e.clientX - drag.start.x, e.clientY - drag.start.y) < 2) return;
      drag.moved = true;
      const w = this.#worldOf(e);
      const target = this.#viewport.clamp({ x: w.x + drag.offset.x, y: w.y + drag.offset.y });
      const next = [...this.#points];
      next[drag.index] = target;
      if (this.#applyState(next, this.#closed, drag.index)) this.#emitEdit("input", "drag");
      return;
    }
    if (this.#parameterDrag !== undefined) {
      if (e.pointerId === this.#parameterDrag) this.#dragParameter(this.#worldOf(e));
      return;
    }
    if (this.#press || e.target !== this.canvas) return;
    if (e.pointerType === "touch") return;
    if (this.#moveMode !== undefined) {
      this.#setHover(null);
      return;
    }
    const w = this.#worldOf(e);
    const hit = this.#hitAt(w, e.pointerType);
    let hover: Hover = null;
    if (hit.kind !== "point" && this.#nearCurrentPoint(w, e.pointerType))
      hover = { kind: "parameter" };
    else if (hit.kind === "point") hover = { kind: "point", index: hit.index };
    else if (hit.kind === "segment") hover = { kind: "segment", index: hit.index };
    else if (hit.kind === "edge" && !this.#readOnly)
      hover = { kind: "insert", at: hit.at, index: hit.index };
    this.#setHover(hover);
  }

  #setHover(hover: Hover): void {
    const prev = this.#hover;
    const same =
      prev === hover ||
      (prev !== null &&
        hover !== null &&
        prev.kind === hover.kind &&
        (prev.kind === "parameter" || (hover.kind !== "parameter" && prev.index === hover.index)) &&
        (prev.kind !== "insert" ||
          (hover.kind === "insert" && prev.at.x === hover.at.x && prev.at.y === hover.at.y)));
    if (same) return;
    this.#hover = hover;
    if (hover) this.root.dataset.hover = hover.kind;
    else delete this.root.dataset.hover;
    this.requestRedraw();
  }

  #onPointerUp(e: PointerEvent): void {
    if (this.#parameterDrag !== undefined && e.pointerId === this.#parameterDrag) {
      this.#parameterDrag = undefined;
      return;
    }
    const drag = this.#drag;
    if (drag && e.pointerId === drag.pointerId) {
      this.#finishDrag();
      return;
    }
    const press = this.#press;
    if (!press || e.pointerId !== press.pointerId) return;
    this.#press = undefined;
    if (Math.hypot(e.clientX - press.start.x, e.clientY - press.start.y) > CLICK_SLOP) return;
    const w = this.#worldOf(e);
    this.#canvasClick(w, press.pointerType);
  }

  #onPointerCancel(e: PointerEvent): void {
    if (e.pointerId === this.#parameterDrag) this.#parameterDrag = undefined;
    if (this.#drag && e.pointerId === this.#drag.pointerId) this.#finishDrag();
    if (this.#press && e.pointerId === this.#press.pointerId && e.type === "pointercancel")
      this.#press = undefined;
  }

  /** Whether p is on the current-point marker Q(u) (shown by the weights and derivatives layers). */
  #nearCurrentPoint(p: WorldPoint, pointerType: string): boolean {
    const curve = this.#curve;
    if (!curve || !(this.#layers.weights || this.#layers.derivatives)) return false;
    try {
      const [x, y] = curve.pointAt(this.#parameter);
      const r = this.#viewport.lengthToWorld(hitRadiusFor(pointerType) + 4);
      return Math.hypot(p.x - x, p.y - y) <= r;
    } catch {
      return false;
    }
  }

  /** Moves u to the curve sample nearest to p. */
  #dragParameter(p: WorldPoint): void {
    this.#hitAt(p, "mouse"); // fills the sample cache
    if (!this.#hitSamples) return;
    const near = nearestCurveSegment(
      this.#hitSamples,
      HIT_SAMPLES_PER_SEGMENT,
      p,
      Number.POSITIVE_INFINITY,
    );
    if (near) this.#setParameterClamped(near.u);
  }

  /** Selects because of user input and says what the selection shows in the live region. */
  #userSelect(sel: Selection): void {
    const before = this.#selection;
    this.select(sel);
    const now = this.#selection;
    if (!now || (before && before.kind === now.kind && before.index === now.index)) return;
    const curve = this.#curve;
    if (now.kind === "point") {
      const segs = curve ? curve.segmentsAffectedBy(now.index) : [];
      this.showMessage(
        segs.length
          ? `${pointLabel(now.index)} selected: it shapes ${segs.map(segmentLabel).join(", ")}.`
          : `${pointLabel(now.index)} selected.`,
      );
    } else if (curve) {
      const pts = curve.segmentPointIndices(now.index).map(pointLabel).join(", ");
      this.showMessage(
        `${segmentLabel(now.index)} selected: made by ${pts}, inside their convex hull.`,
      );
    }
  }

  #finishDrag(): void {
    const drag = this.#drag;
    this.#drag = undefined;
    if (!drag) return;
    if (!drag.moved) {
      // A press on a point without moving selects it (the handle's own click does this for handles).
      if (drag.element === this.canvas) this.#userSelect({ kind: "point", index: drag.index });
      return;
    }
    if (this.#history.commit({ points: this.#points, closed: this.#closed }))
      this.#emit("historychange", undefined);
    this.#emitEdit("edit", "move");
  }

  #canvasClick(w: WorldPoint, pointerType: string): void {
    try {
      if (this.#moveMode !== undefined) {
        const i = this.#moveMode;
        this.#cancelMoveMode();
        if (i < this.#points.length) {
          this.movePoint(i, this.#viewport.clamp(w));
          this.#focusHandle(i);
        }
        return;
      }
      const hit = this.#hitAt(w, pointerType);
      switch (hit.kind) {
        case "point":
          this.#userSelect({ kind: "point", index: hit.index });
          break;
        case "segment":
          this.#userSelect({ kind: "segment", index: hit.index });
          if (this.#layers.weights || this.#layers.derivatives) this.setParameter(hit.u);
          break;
        case "edge":
          if (this.#readOnly) this.select(null);
          else this.insertPoint(hit.index, hit.at);
          break;
        default:
          this.select(null);
          if (!this.#readOnly) this.appendPoint(this.#viewport.clamp(w));
      }
    } catch (e) {
      this.#reportError(e);
    }
  }

  #cancelMoveMode(): void {
    if (this.#moveMode === undefined) return;
    this.#moveMode = undefined;
    delete this.root.dataset.mode;
    this.showMessage("");
  }

  #onKeyDown(e: KeyboardEvent): void {
    const mod = e.ctrlKey || e.metaKey;
    const key = e.key;
    if (mod && !e.altKey && (key === "z" || key === "Z")) {
      e.preventDefault();
      if (e.shiftKey) this.redo();
      else this.undo();
      return;
    }
    if (mod && !e.altKey && (key === "y" || key === "Y")) {
      e.preventDefault();
      this.redo();
      return;
    }
    if (key === "Escape") {
      if (this.#moveMode !== undefined) {
        this.#cancelMoveMode();
        e.preventDefault();
      } else if (this.#selection) {
        this.select(null);
        e.preventDefault();
      }
      return;
    }
    const i = this.#handleIndexOf(e.target);
    if (i === undefined || mod || e.altKey) return;
    const steps: Record<string, [number, number]> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, -1],
      ArrowDown: [0, 1],
    };
    const step = steps[key];
    if (step) {
      e.preventDefault();
      if (this.#readOnly) return;
      const f = e.shiftKey ? 10 : 1;
      const p = this.#points[i];
      const target = this.#viewport.clamp({ x: p.x + step[0] * f, y: p.y + step[1] * f });
      const next = [...this.#points];
      next[i] = target;
      this.#edit(next, this.#closed, "move", { moved: i, coalesce: `key-move:${i}` });
      return;
    }
    if (key === "Delete" || key === "Backspace") {
      e.preventDefault();
      if (this.#readOnly) return;
      this.deletePoint(i);
    }
  }
}
