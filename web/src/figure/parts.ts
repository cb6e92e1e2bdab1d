/**
 * The parts of one figure and how they are connected: the elements, the point document, the
 * display state, the handles, the message area, the view and the interaction. The `Figure` is the
 * public face of these; here each part's report turns into the other parts' updates and into the
 * figure's events:
 *
 *   input → document edit → `applied` → selection/u re-checked, handles and text synced, redraw
 *                          → `remapped` → selection follows its point
 *                          → history and edit events
 * @module
 */
import { type Locale, type Translator, translator } from "../i18n/index.js";
import { copyPoints } from "./arguments.js";
import { DisplayState } from "./display.js";
import { PointDocument } from "./document.js";
import { buildFigureElements } from "./elements.js";
import { type ExportOptions, type ExportSource, isDarkColour } from "./export.js";
import { PointHandles } from "./handles.js";
import type { FigureCallbacks, FigureConfig } from "./hosts.js";
import { Interaction } from "./interaction.js";
import { figureDescription, pointsNeededHint, selectionMessage } from "./labels.js";
import { MessageArea } from "./messages.js";
import type { RenderState } from "./render.js";
import { spanGeometry } from "./spans.js";
import { copySpline, isGeneralCurve } from "./spline.js";
import { spanSelectionMessage, splineDescription } from "./spline-labels.js";
import { adoptFigureStyles } from "./styles.js";
import { LIGHT_THEME } from "./theme.js";
import type { EditDetail, Selection } from "./types.js";
import { FigureView } from "./view.js";
import { fitWindow, type Viewport } from "./viewport.js";

export class FigureParts {
  readonly figure: FigureCallbacks;
  readonly host: HTMLElement;
  readonly root: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly handleLayer: HTMLElement;
  readonly hint: HTMLElement;
  readonly help: HTMLElement;
  readonly messages: MessageArea;
  readonly handles: PointHandles;
  readonly display: DisplayState;
  readonly view: FigureView;
  readonly doc: PointDocument;
  readonly input: Interaction;
  readonly width: number;
  readonly height: number;
  readonly #abort = new AbortController();
  #destroyed = false;
  /** The figure's strings, in its language. */
  #t: Translator;
  /** The selection message showing, withdrawn when the selection it describes changes. */
  #selectionText = "";

  /** Checks the display options (which may throw) before it touches the host. */
  constructor(figure: FigureCallbacks, host: HTMLElement, config: FigureConfig) {
    this.figure = figure;
    this.host = host;
    this.width = config.width;
    this.height = config.height;
    this.#t = translator(config.locale);
    this.display = new DisplayState(
      () => ({ points: this.doc.points.length, segments: this.doc.segmentCount }),
      {
        // The display is configured before the view exists: nothing to redraw yet.
        redraw: () => this.view?.invalidate(),
        redrawCurrent: () => this.view?.requestRedraw(),
        selectionChanged: (sel) => {
          this.#refreshSelectionText();
          this.handles.press(sel);
          this.view.invalidate();
          this.emit("selectionchange", sel ? { ...sel } : null);
        },
        parameterChanged: (u) => this.emit("parameterchange", { u }),
      },
    );
    if (config.layers) this.display.setLayers(config.layers);
    if (config.sampleStep !== undefined) this.display.sampleStep = config.sampleStep;
    if (config.sampleMethod !== undefined) this.display.sampleMethod = config.sampleMethod;

    const el = buildFigureElements(host, config.label, config.readOnly);
    this.root = el.root;
    this.canvas = el.canvas;
    this.handleLayer = el.handleLayer;
    this.hint = el.hint;
    this.help = el.help;
    this.messages = new MessageArea(el.message);
    this.handles = new PointHandles(el.handleLayer, el.help);
    this.handles.t = this.#t;
    this.help.textContent = this.#t("figure.help");
    this.adoptStyles();
    this.view = new FigureView(
      this.root,
      this.canvas,
      { width: this.width, height: this.height },
      (vp) => this.renderState(vp, false),
      (e) => this.reportError(e),
    );
    this.doc = new PointDocument(
      config.closed,
      {
        applied: (moved) => this.#onApplied(moved),
        remapped: (remap) => this.display.remap(remap),
        historyChanged: () => this.emit("historychange", undefined),
        edited: (type, kind) => this.#emitEdit(type, kind),
        failed: (e) => this.reportError(e),
        refused: (limit, max) =>
          this.showMessage(
            this.#t(limit === "points" ? "figure.limit.points" : "figure.limit.coordinate", {
              max: this.#t.count(max),
            }),
            "error",
          ),
      },
      config.limits,
    );
    this.input = new Interaction(this);
    this.doc.reset(config.points, config.closed, config.spline);
    this.#listen();
    this.view.readTheme();
    this.layout();
  }

  get destroyed(): boolean {
    return this.#destroyed;
  }

  /** The figure's strings. */
  get t(): Translator {
    return this.#t;
  }

  /** Switches the figure's language: names, help, hint, canvas text (a transient message ends). */
  setLocale(locale: Locale): void {
    if (this.#destroyed || locale === this.#t.locale) return;
    this.#t = translator(locale);
    this.handles.t = this.#t; // their sync, from #onApplied below, writes the keyboard help
    this.messages.show("", "info", false); // a transient message in the old language ends
    this.#selectionText = "";
    this.#onApplied();
  }

  emit(type: string, detail: unknown): void {
    if (!this.#destroyed) this.figure.dispatchEvent(new CustomEvent(type, { detail }));
  }

  /** See `Figure.showMessage`. */
  showMessage(text: string, kind: "info" | "error" = "info", sticky = false): void {
    if (!this.#destroyed) this.messages.show(text, kind, sticky);
  }

  reportError(e: unknown): void {
    this.showMessage(e instanceof Error ? e.message : String(e), "error");
  }

  /** A message that lasts until it is replaced or ended (move mode's prompt). */
  prompt(text: string): void {
    if (!this.#destroyed) this.messages.show(text, "info", false, true);
  }

  /** Selects because of user input and says what the selection shows in the live region. */
  userSelect(sel: Selection): void {
    const before = this.display.selection;
    this.display.select(sel);
    const now = this.display.selection;
    if (!now || (before && before.kind === now.kind && before.index === now.index)) return;
    const text = this.#describeSelection(now);
    if (!text) return;
    this.showMessage(text);
    this.#selectionText = text;
  }

  /** What a selection shows, for the live region (the notes' curve, or a general one). */
  #describeSelection(sel: NonNullable<Selection>): string {
    const { curve, spline } = this.doc;
    return (typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__) &&
      (isGeneralCurve(curve) || spline.interpolate)
      ? spanSelectionMessage(sel, curve && spanGeometry(curve), spline, this.#t)
      : selectionMessage(sel, curve, this.#t);
  }

  /**
   * A selection message describes the selection now, never a past one: when the selection or the
   * curve changes it is rewritten (the same selection) or withdrawn (another one, or none).
   */
  #refreshSelectionText(): void {
    const shown = this.#selectionText;
    if (!shown || this.messages.current?.text !== shown) {
      this.#selectionText = "";
      return;
    }
    const sel = this.display.selection;
    const text = sel ? this.#describeSelection(sel) : "";
    if (text === shown) return;
    this.messages.withdraw(shown);
    this.#selectionText = "";
  }

  /** See `Figure.insertKnot`: the knot at the curve's parameter u; the parameter stays at its point. */
  insertKnot(u: number): boolean {
    try {
      if (!this.doc.insertKnot(u)) return false;
    } catch (e) {
      this.reportError(e);
      return false;
    }
    const curve = this.doc.curve;
    if (curve) this.display.setParameter(spanGeometry(curve).sAt(u));
    return true;
  }

  /** See `Figure.fitToView`. */
  fitToView(): boolean {
    const next = fitWindow(this.doc.points, this.width, this.height);
    const old = this.view.viewport.window;
    if (old.x === next.x && old.y === next.y && old.width === next.width) return false;
    this.view.setWindow(next);
    this.layout();
    this.input.invalidate();
    this.emit("viewchange", { ...next });
    return true;
  }

  adoptStyles(): void {
    const rootNode = this.host.getRootNode();
    if ("adoptedStyleSheets" in rootNode) adoptFigureStyles(rootNode as Document | ShadowRoot);
  }

  /** Fits the canvas to the host (moving the handles if the scale changed) and draws. */
  layout(): void {
    if (this.#destroyed) return;
    if (this.view.layout()) this.handles.position(this.doc.points, this.view.viewport);
    // A canvas larger than browsers draw is reduced (see Viewport.backingReduction): said in a
    // message that lasts while it holds (edits do not end it), once per change of the reduction.
    const reduction = this.view.viewport.backingReduction;
    if (reduction === this.#reduction) return;
    this.#reduction = reduction;
    if (this.#reductionText) this.messages.withdraw(this.#reductionText);
    this.#reductionText =
      reduction < 1
        ? this.#t("figure.canvasReduced", { percent: Math.max(1, Math.floor(reduction * 100)) })
        : "";
    if (this.#reductionText) this.prompt(this.#reductionText);
  }
  /** The backing-store reduction of the last layout, and the message that says it ("" if none). */
  #reduction = 1;
  #reductionText = "";

  /**
   * Everything the renderer draws, for the figure's viewport or an export's (`clean`: without
   * what belongs to the session, the selection and the host's overlay; `transparent`: no
   * background).
   */
  renderState(viewport: Viewport, forExport: boolean, options: ExportOptions = {}): RenderState {
    const { doc, display } = this;
    const { points, closed } = doc;
    return {
      viewport,
      points,
      closed,
      curve: doc.curve,
      spline: doc.spline,
      deBoorLevels: display.deBoorLevels,
      layers: display.layers,
      selection: options.clean ? null : display.selection,
      parameter: display.parameter,
      samplesPerSegment: display.samplesPerSegment,
      sampleMethod: display.sampleMethod,
      hover: forExport ? null : this.input.hover,
      overlay: options.clean ? null : this.view.overlay,
      transparent: options.background === "transparent",
      hint: forExport ? pointsNeededHint(points.length, closed, this.#t) || undefined : undefined,
      t: this.#t,
    };
  }

  exportSource(title: string, options: ExportOptions = {}): ExportSource {
    const page = this.view.theme;
    const light = options.background === "light" || options.background === "transparent";
    return {
      width: this.width,
      height: this.height,
      window: this.view.viewport.window,
      theme: light && isDarkColour(page.background) ? LIGHT_THEME : page,
      state: (vp) => this.renderState(vp, true, options),
      title,
    };
  }

  destroy(): void {
    if (this.#destroyed) return;
    this.input.cancelMoveMode();
    this.#destroyed = true;
    this.view.destroy();
    this.messages.destroy();
    this.#abort.abort();
    this.root.remove();
    this.doc.destroy();
  }

  /** After every change of the document: keep selection and u valid, update handles and text. */
  #onApplied(moved?: number): void {
    this.input.invalidate();
    this.display.revalidate();
    const { points, closed, segmentCount, spline, curve } = this.doc;
    if (moved !== undefined && !spline.interpolate) {
      this.handles.moved(moved, points, this.view.viewport);
    } else {
      this.handles.sync(
        points,
        this.display.selection,
        this.view.viewport,
        this.root,
        spline.interpolate,
      );
    }
    this.hint.textContent = curve ? "" : pointsNeededHint(points.length, closed, this.#t);
    this.canvas.setAttribute(
      "aria-label",
      (typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__) &&
        (isGeneralCurve(curve) || spline.interpolate)
        ? splineDescription(points.length, segmentCount, closed, spline, this.#t)
        : figureDescription(points.length, segmentCount, closed, this.#t),
    );
    // Messages describe the figure as it is: what was said about it before this change ends.
    this.messages.withdrawFading(this.#selectionText);
    this.#refreshSelectionText();
    const uniform = !isGeneralCurve(curve) && !spline.interpolate;
    this.view.layered = this.view.wantsLayers(points.length, uniform);
    // A move of the hot point is drawn by the dynamic pass: the kept bitmap still holds.
    if (moved === undefined || moved !== this.view.hot?.point) this.view.invalidate();
    else this.view.requestRedraw();
  }

  /** P_i is being moved: its segments are drawn every frame, the rest is kept (big figures).
   * Only for the uniform cubic curve: a general curve or an interpolation redraws whole. */
  heat(i: number): void {
    // A small figure whose drawing got slow (layers turned on) drags in two passes too.
    const { curve, spline } = this.doc;
    const uniform = !isGeneralCurve(curve) && !spline.interpolate;
    this.view.layered = this.view.wantsLayers(this.doc.points.length, uniform);
    if (!this.view.layered || this.view.hot?.point === i) return;
    if (!curve || !uniform) return;
    const segments = new Set(curve.segmentsAffectedBy(i));
    this.view.setHot({ point: i, segments });
  }

  /** No point is being moved any more: the whole figure is drawn again. */
  cool(): void {
    if (this.view.hot) this.view.setHot(undefined);
  }

  #emitEdit(type: "edit" | "input", kind: string): void {
    const detail: EditDetail = {
      points: copyPoints(this.doc.points),
      closed: this.doc.closed,
      spline: copySpline(this.doc.spline),
      kind,
    };
    this.emit(type, detail);
  }

  #listen(): void {
    const signal = this.#abort.signal;
    this.input.listen(signal);
    this.view.observe(this.host, signal, {
      resize: () => {
        this.adoptStyles();
        this.view.readTheme();
        this.layout();
      },
      scheme: () => this.figure.refreshTheme(),
      dpr: () => this.layout(),
    });
  }
}
