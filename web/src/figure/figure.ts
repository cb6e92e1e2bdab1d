/**
 * The `Figure`: one interactive B-spline figure (canvas + point handles + live region), shared by
 * the demo page and the `<bspline-demo>` element. A façade over its parts: the point document
 * (points, closed, curve, history), the interaction (pointer and keyboard), the point handles,
 * the message area, the view (canvas, theme, redraws) and the exports.
 * @module
 */
import type { BSplineCurve } from "../curve/bspline-curve.js";
import { type Locale, resolveLocale } from "../i18n/index.js";
import type { Affine, Layers, SampleMethod, WorldPoint } from "../model/model.js";
import { checkIndex, copyPoints, type PointsArg } from "./arguments.js";
import * as commands from "./commands.js";
import { type ExportOptions, figureToPNG, figureToSVG } from "./export.js";
import { readFigureOptions } from "./options.js";
import { readOverlay } from "./overlay.js";
import { FigureParts } from "./parts.js";
import { spanGeometry } from "./spans.js";
import { copySpline, readSpline } from "./spline.js";
import type {
  FigureOptions,
  MessageOptions,
  OverlayPath,
  Selection,
  SplineOptions,
} from "./types.js";
import type { Viewport, ViewWindow } from "./viewport.js";

/** The curve's settings as `Figure.spline` returns them. */
export type SplineOptionsValue = ReturnType<typeof copySpline>;

/**
 * One interactive figure. Events (all `CustomEvent`s on the instance):
 * - `"edit"` `{ points, closed, kind }` after every user or API edit (not for `setPoints`/`setClosed`
 *   with `record: false`); a drag fires one, kind "move", at its end;
 * - `"input"` `{ points, closed, kind: "drag" }` on every pointer move during a drag (not recorded);
 * - `"selectionchange"` `Selection`; `"parameterchange"` `{ u }`; `"historychange"`;
 * - `"viewchange"` `{ x, y, width }` after {@link Figure.fitToView} changed the window shown.
 */
export class Figure extends EventTarget {
  /** The wrapper element (part="figure"), appended to the host. */
  readonly root: HTMLElement;
  /** The canvas (part="canvas"). */
  readonly canvas: HTMLCanvasElement;
  readonly #p: FigureParts;
  #label: string;
  #readOnly: boolean;

  constructor(host: HTMLElement, options: FigureOptions = {}) {
    super();
    if (!host || typeof host.appendChild !== "function")
      throw new TypeError("host must be an HTMLElement");
    const config = readFigureOptions(options);
    this.#label = config.label;
    this.#readOnly = config.readOnly;
    this.#p = new FigureParts(this, host, config);
    this.root = this.#p.root;
    this.canvas = this.#p.canvas;
  }

  // ---------------------------------------------------------------- state
  /** A copy of the control points. */
  get points(): WorldPoint[] {
    return copyPoints(this.#p.doc.points);
  }
  get closed(): boolean {
    return this.#p.doc.closed;
  }
  /**
   * The curve's degree, knots, weights and whether the points are interpolated (a copy; the
   * notes' uniform cubic curve is `{ degree: 3, knots: null, weights: null, interpolate: false }`).
   */
  get spline(): SplineOptionsValue {
    return copySpline(this.#p.doc.spline);
  }

  /**
   * Changes the curve's settings; missing fields keep their value, `null` is the notes' uniform
   * cubic curve. An undoable edit "spline" (with the same `coalesce` key in a row: one step; with
   * `points`: the points change with it in the same step), or with `record: false` a new
   * document. Returns false when the core rejects the settings (the message says why; nothing
   * changes). @throws TypeError for a malformed argument.
   */
  setSpline(
    spline: SplineOptions | null,
    opts: { record?: boolean; coalesce?: string; points?: PointsArg } = {},
  ): boolean {
    const next = readSpline(spline, this.#p.doc.spline);
    const { coalesce, points } = opts;
    return this.#p.doc.setSpline(next, { record: opts.record !== false, coalesce, points });
  }

  /** The curve's own parameter u (in its domain) at the figure's parameter (see `spans.ts`). */
  get curveParameter(): number {
    const curve = this.#p.doc.curve;
    return curve ? spanGeometry(curve).uAt(this.#p.display.parameter) : 0;
  }

  /**
   * Inserts a knot at the current parameter: one more control point around the same curve, one
   * undo step "insert-knot" (the parameter stays at the same point of the curve). Returns false
   * (with a message) where it cannot: no curve, a closed curve, an interpolation, or a knot
   * already of multiplicity = degree there.
   */
  insertKnot(): boolean {
    return this.#p.insertKnot(this.curveParameter);
  }

  /** Levels of the de Boor construction drawn (0 … degree; Infinity, the default: all). */
  get deBoorLevels(): number {
    return this.#p.display.deBoorLevels;
  }
  set deBoorLevels(levels: number) {
    this.#p.display.deBoorLevels = levels;
  }
  /** Number of curve segments (0 while there are too few points). */
  get segmentCount(): number {
    return this.#p.doc.segmentCount;
  }
  /** The live curve, or undefined while there are too few points. Call read-only methods only. */
  get curve(): BSplineCurve | undefined {
    return this.#p.doc.curve;
  }
  /** Design width and height (world units). */
  get width(): number {
    return this.#p.width;
  }
  get height(): number {
    return this.#p.height;
  }
  /** The current world ↔ screen mapping. */
  get viewport(): Viewport {
    return this.#p.view.viewport;
  }
  /** The world window shown: the design area, unless {@link fitToView} fitted another. */
  get viewWindow(): ViewWindow {
    return { ...this.#p.view.viewport.window };
  }
  /** How many control points lie outside the window shown. */
  get pointsOutOfView(): number {
    const vp = this.#p.view.viewport;
    return this.#p.doc.points.filter((p) => !vp.contains(p)).length;
  }
  /**
   * Shows every control point: the design area when they all lie in it, else a window around
   * them with the design's aspect ratio (drags are then kept inside that window). Returns whether
   * the window changed.
   */
  fitToView(): boolean {
    return this.#p.fitToView();
  }

  /** Accessible name of the figure region. */
  get label(): string {
    return this.#label;
  }
  set label(text: string) {
    this.#label = String(text);
    this.root.setAttribute("aria-label", this.#label);
  }

  /**
   * The language of the figure's text (handle names, help, hint, messages, numbers on the
   * canvas): a supported locale, English by default. Setting a BCP 47 tag picks the best match
   * (`"de-AT"` → `"de"`); the figure's label is the host's to translate.
   */
  get locale(): Locale {
    return this.#p.t.locale;
  }
  set locale(tag: string) {
    this.#p.setLocale(resolveLocale(tag));
  }

  /** A copy of the visible layers. */
  get layers(): Layers {
    return { ...this.#p.display.layers };
  }
  set layers(layers: Layers) {
    this.setLayers(layers);
  }
  /** Turns layers on/off (unknown keys are ignored). */
  setLayers(partial: Partial<Layers>): void {
    this.#p.display.setLayers(partial);
  }

  /** δ of the samples layer, in (0, 1]. samplesPerSegment = round(1/δ). */
  get sampleStep(): number {
    return this.#p.display.sampleStep;
  }
  set sampleStep(step: number) {
    this.#p.display.sampleStep = step;
  }
  /** Samples per segment of the samples layer: round(1/δ). */
  get samplesPerSegment(): number {
    return this.#p.display.samplesPerSegment;
  }
  get sampleMethod(): SampleMethod {
    return this.#p.display.sampleMethod;
  }
  set sampleMethod(method: SampleMethod) {
    this.#p.display.sampleMethod = method;
  }
  /** Largest coordinate difference |direct − forward differences| over the samples at step δ (0 without a curve). */
  get maxSampleDifference(): number {
    return this.#p.doc.maxSampleDifference(this.samplesPerSegment);
  }
  /** The current parameter u ∈ [0, segmentCount] (weights and derivatives layers). */
  get parameter(): number {
    return this.#p.display.parameter;
  }
  /** Sets u, clamped to [0, segmentCount]. Fires "parameterchange" if it changed. */
  setParameter(u: number): void {
    if (typeof u !== "number" || Number.isNaN(u))
      throw new TypeError(`u must be a number, got ${String(u)}`);
    this.#p.display.setParameter(u);
  }
  get selection(): Selection {
    const sel = this.#p.display.selection;
    return sel ? { ...sel } : null;
  }
  /** Selects a point, a segment or nothing. Out-of-range indices select nothing. */
  select(sel: Selection): void {
    this.#p.display.select(sel);
  }
  get readOnly(): boolean {
    return this.#readOnly;
  }
  set readOnly(value: boolean) {
    this.#readOnly = Boolean(value);
    commands.showReadOnly(this.#p, this.#readOnly);
  }
  get canUndo(): boolean {
    return this.#p.doc.canUndo;
  }
  get canRedo(): boolean {
    return this.#p.doc.canRedo;
  }
  /** How many undo steps there are: the position in the history (an undo lowers it by one). */
  get undoDepth(): number {
    return this.#p.doc.undoDepth;
  }

  // ---------------------------------------------------------------- edits
  /** Replaces the points. `record: false` loads them as a new document: no edit event, history cleared. */
  setPoints(points: PointsArg, opts: { record?: boolean } = {}): void {
    this.#p.doc.setPoints(points, opts.record !== false);
  }
  /** Opens or closes the curve. `record: false`: no edit event, history cleared. */
  setClosed(closed: boolean, opts: { record?: boolean } = {}): void {
    this.#p.doc.setClosed(Boolean(closed), opts.record !== false);
  }
  /** Appends P_{m+1} = p. */
  appendPoint(p: WorldPoint): void {
    this.#p.doc.append(p);
  }
  /** Inserts p before index (0 … n; n appends). */
  insertPoint(index: number, p: WorldPoint): void {
    this.#p.doc.insert(index, p);
  }
  /** Moves P_i to p (one undo step). */
  movePoint(i: number, p: WorldPoint): void {
    this.#p.doc.move(i, p);
  }
  /** Removes P_i. Never throws: a bad index or a library error is shown with showMessage. */
  deletePoint(i: number): void {
    commands.deletePoint(this.#p, i);
  }
  /** Makes P_i a triple point (two copies inserted after it), so the curve passes through it. */
  triplicatePoint(i: number): void {
    this.#p.doc.triplicate(i);
  }
  /** Triplicates the first and last points (open curves) so the curve starts at P₀ and ends at P_m. */
  clampEnds(): void {
    commands.clampEnds(this.#p);
  }
  /** Applies x' = a x + c y + e, y' = b x + d y + f to every point (about the world origin). */
  transformPoints(m: Affine): void {
    this.#p.doc.transform(m);
  }

  /**
   * Runs several edits (setPoints, setClosed, movePoint, …) as ONE undo step and ONE "edit" event
   * `{ kind: label }` (none if they changed nothing). Batches nest: inner ones join the outer one.
   * If `fn` throws, the figure goes back to the state before the batch and the error is rethrown.
   * Inside a batch, undo()/redo() do nothing and return false; `record: false` loads still reset
   * the history (the batch's step then starts from the loaded state).
   */
  batch(label: string, fn: () => void): void {
    this.#p.doc.batch(label, fn);
  }
  /** Whether a {@link batch} is running (its edits become one undo step). */
  get inBatch(): boolean {
    return this.#p.doc.inBatch;
  }

  /**
   * Extra paths drawn above the curve by the figure's own renderer (also in toSVG / toPNGBlob),
   * e.g. a dashed ghost of a transformed curve; `null` removes them. Points are copied.
   * @throws TypeError for malformed paths (naming the index).
   */
  setOverlay(paths: OverlayPath[] | null): void {
    this.#p.display.overlay = paths;
    this.#p.view.setOverlay(this.#p.display.overlay);
  }
  /** A copy of the overlay paths, or null. */
  get overlay(): OverlayPath[] | null {
    return readOverlay(this.#p.display.overlay);
  }
  /** Undoes the last edit; false if there was nothing to undo. */
  undo(): boolean {
    return this.#p.doc.travel("undo", this.#p.input.dragging);
  }
  /** Redoes the last undone edit; false if there was nothing to redo. */
  redo(): boolean {
    return this.#p.doc.travel("redo", this.#p.input.dragging);
  }

  /** Single-pointer alternative to dragging: the next click on the canvas moves P_i there (Escape cancels). */
  beginMoveMode(i: number): void {
    checkIndex(i, this.#p.doc.points.length, "i");
    commands.beginMoveMode(this.#p, i, this.#readOnly);
  }

  // ---------------------------------------------------------------- output
  /**
   * The figure as an SVG document (the same renderer, drawing onto an SVG-building context).
   * `options`: a clean figure for slides (no selection or overlay), light or transparent.
   */
  toSVG(options: ExportOptions = {}): string {
    return figureToSVG(this.#p.exportSource(this.#label, options));
  }
  /** The figure as a PNG at `scale` × the design size (default 2); `options` as for {@link toSVG}. */
  toPNGBlob(scale = 2, options: ExportOptions = {}): Promise<Blob> {
    return figureToPNG(this.#p.exportSource(this.#label, options), this.root.ownerDocument, scale);
  }

  /**
   * Resolves once the figure shows its current state: after the next draw, and for a big figure
   * once its picture, built over a few frames, is complete (at once if nothing is pending).
   */
  drawn(): Promise<void> {
    return this.#p.view.settled();
  }
  /** Draws now instead of on the next animation frame (before printing, say). */
  drawNow(): void {
    if (!this.#p.destroyed) this.#p.view.draw();
  }

  /**
   * Prepares the figure for printing (`true`, on `beforeprint`) or back for the screen (`false`):
   * while printing, a vector copy of the figure (its SVG export in the light theme) stands in for
   * the canvas, so the paper gets sharp lines at any resolution. Calling it again while printing
   * redraws the copy (after the core has loaded, say).
   */
  setPrinting(printing: boolean): void {
    commands.setPrinting(this.#p, this, printing);
  }

  /**
   * Shows a message in the figure's message area (a live region). Transient messages (the
   * default) fade after 5 s (errors after 10 s) and then give way to the sticky message, if any.
   * `{ sticky: true }`: stays until `clearMessage()` or the next sticky message; an empty sticky
   * text removes the sticky message only (a transient one showing stays). An empty transient text
   * ends the transient message (the sticky one shows again).
   */
  showMessage(text: string, kind: "info" | "error" = "info", options: MessageOptions = {}): void {
    this.#p.showMessage(String(text ?? ""), kind, Boolean(options?.sticky));
  }
  /** Clears the message area: the sticky message and any transient one. */
  clearMessage(): void {
    if (!this.#p.destroyed) this.#p.messages.clear();
  }
  /** What the message area shows now (`sticky`: it is the sticky message), or null. */
  get message(): { text: string; kind: "info" | "error"; sticky: boolean } | null {
    return this.#p.messages.current;
  }

  /** Schedules one redraw on the next animation frame (calls within a frame coalesce). */
  requestRedraw(): void {
    this.#p.view.invalidate();
  }
  /** Re-reads the theme from CSS (call after changing `--bspline-*` properties or overlay colours). */
  refreshTheme(): void {
    this.#p.view.readTheme();
    this.requestRedraw();
  }

  /**
   * Builds the curve once the WebAssembly core has loaded, for a figure created before it (the
   * lazy custom element shows its points, polygon and handles at once and compiles the core only
   * when it scrolls near the viewport). Does nothing if there is a curve already.
   */
  attachCore(): void {
    if (!this.#p.destroyed) this.#p.doc.attachCore();
  }

  /** Removes the figure from its host, its listeners and observers, and frees the curve. */
  destroy(): void {
    this.#p.destroy();
  }
}
