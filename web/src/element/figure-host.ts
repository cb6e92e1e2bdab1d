/**
 * The figure of a `<bspline-demo>` and its life: the parts of the shadow root (the stage, the
 * alert and the message under it, the controls, the caption), the {@link Figure} in the stage and
 * the points it shows (kept while there is none). Built when connected (the canvas, the polygon
 * and the point handles need no WebAssembly); the core loaded when the figure first comes near
 * the viewport or the page prints; a failed load said in the alert; `ready` once the curve is
 * drawn; rebuilt for a new design size; freed when the element leaves the page. The element
 * (element.ts) maps its attributes and properties onto it.
 * @module
 */

import { MAX_FIGURE_POINTS } from "../curve/limits.js";
import { adoptSheet, constructedSheet, element } from "../figure/csp-dom.js";
import { adoptFigureStyles, type EditDetail, Figure } from "../figure/index.js";
import type { Translator } from "../i18n/index.js";
import { lessonPreset } from "../lessons/catalogue.js";
import { segmentCountFor, type Vec2, type WorldPoint } from "../model/model.js";
import type { AttributeError, ElementConfig } from "./attributes.js";
import { observePrint, unobservePrint } from "./before-print.js";
import { ElementControls } from "./controls.js";
import { ensureCore } from "./core-source.js";
import { ElementState } from "./lifecycle.js";
import { AttributeReport } from "./report.js";
import { ELEMENT_CSS } from "./shadow-styles.js";
import { observeVisibility, unobserveVisibility } from "./visibility.js";

/** What the figure reads from its element, and tells it. */
export interface FigureHost {
  /** The element (whether it is connected, its `points` attribute; named in console warnings). */
  readonly element: HTMLElement;
  /** The attributes as resolved now. */
  config(): ElementConfig;
  /** The element's language now. */
  t(): Translator;
  /** The reader edited the figure: its points and closed flag (a copy), and whether closed changed. */
  edited(detail: { points: Vec2[]; closed: boolean }, closedChanged: boolean): void;
}

const toWorld = (points: readonly Vec2[]): WorldPoint[] => points.map(([x, y]) => ({ x, y }));
const toPairs = (points: readonly WorldPoint[]): Vec2[] => points.map((p) => [p.x, p.y]);
const part = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string, name?: string) =>
  element(document, tag, className, name);

export class ElementFigure {
  /** What the element says about its attributes (under the figure, or in it once there is one). */
  readonly report: AttributeReport;
  readonly #host: FigureHost;
  readonly #stage: HTMLDivElement;
  readonly #chrome: ElementControls;
  readonly #caption: HTMLElement;
  readonly #life: ElementState;
  #points: Vec2[] = [];
  #closed = false;
  #figure: Figure | undefined;
  #visible = false;
  /** Printing: every figure is drawn, on screen or not. */
  #printing = false;
  readonly #root: ShadowRoot;

  /** Builds the parts into `root` (the element's shadow root). */
  constructor(root: ShadowRoot, internals: ElementInternals | undefined, host: FigureHost) {
    this.#host = host;
    this.#root = root;
    this.adoptStyles();

    const outer = part("figure", "outer");
    const frame = part("div", "frame");
    this.#stage = part("div", "stage");
    const alert = part("p", "message alert", "message alert");
    this.#life = new ElementState(internals, this.#stage, alert);
    const message = part("p", "message", "message");
    message.setAttribute("role", "status");
    message.hidden = true;
    this.report = new AttributeReport(message);
    frame.append(this.#stage, alert, message);
    this.#chrome = new ElementControls({ figure: () => this.#figure, element: this.#stage });
    this.#caption = part("figcaption", "caption", "caption");
    this.#caption.hidden = true;
    outer.append(frame, this.#chrome.below, this.#caption);
    root.append(outer);
  }

  /** Resolves when the figure is drawn (after it first scrolled near the viewport). */
  get ready(): Promise<void> {
    return this.#life.ready;
  }

  // ─── the points ─────────────────────────────────────────────────────────────

  /** The control points as `[x, y]` pairs (a copy): the figure's, or those it will show. */
  get points(): Vec2[] {
    if (this.#figure) return toPairs(this.#figure.points);
    return this.#points.map(([x, y]): Vec2 => [x, y]);
  }
  get closed(): boolean {
    return this.#figure ? this.#figure.closed : this.#closed;
  }
  /** Open n − 3, closed n, 0 with too few points (a count: before the core has loaded too). */
  get segmentCount(): number {
    return segmentCountFor(this.points.length, this.closed);
  }

  /** Replaces the points (not an undo step). */
  setPoints(points: Vec2[]): void {
    this.#points = points;
    this.#figure?.setPoints(toWorld(points), { record: false });
  }
  /** Opens or closes the curve (not an undo step). */
  setClosed(closed: boolean): void {
    this.#closed = closed;
    this.#figure?.setClosed(closed, { record: false });
  }
  /** Both, as the attributes say them (a copy of `points`). */
  reset(points: readonly Vec2[], closed: boolean): void {
    this.#points = points.map(([x, y]): Vec2 => [x, y]);
    this.#closed = closed;
    if (this.#figure) {
      this.#figure.setClosed(closed, { record: false });
      this.#figure.setPoints(toWorld(this.#points), { record: false });
    }
  }

  /** After a programmatic or user change of the points: it replaces what the attribute said. */
  pointsChanged(): void {
    this.report.dropPoints();
    this.report.render(this.#figure);
    this.updateChrome();
  }

  // ─── the attributes and the language ───────────────────────────────────────

  /**
   * The attributes were read again: the stage's aspect ratio, the figure's options (a new figure
   * when the design size changed), the caption, the controls, the report.
   */
  update(resized: boolean): void {
    const config = this.#host.config();
    this.#stage.style.aspectRatio = `${config.width} / ${config.height}`;
    if (this.#figure && resized) this.#rebuild();
    else if (this.#figure) this.#applyOptions();
    this.#showCaption(config.caption);
    this.updateChrome();
    this.queueReport();
  }

  /**
   * The element's language is now `t` (its attributes read again in it: `errors`): the names of
   * the controls, the alert, the report, the caption and the figure's label and numbers.
   */
  relocalize(t: Translator, errors: AttributeError[]): void {
    this.report.t = t;
    this.#life.locale = t;
    this.#chrome.locale = t;
    this.report.relocalize(errors, { count: this.points.length, closed: this.closed });
    this.#showCaption(this.#host.config().caption);
    if (this.#figure) {
      this.#figure.locale = t.locale;
      this.#figure.label = this.#label();
    }
    this.report.render(this.#figure);
  }

  /** Shows or hides the controls and the blending panel, updates their ranges, plays or not. */
  updateChrome(): void {
    const { controls, autoplay, blending, speed } = this.#host.config();
    const ready = this.#life.phase === "ready";
    const visible = this.#visible;
    const segments = this.segmentCount;
    this.#chrome.update({ controls, autoplay, blending, speed, ready, visible, segments });
  }

  queueReport(): void {
    this.report.queue(this.#host.element, () => this.#figure);
  }

  #showCaption(caption: string): void {
    this.#caption.textContent = caption;
    this.#caption.hidden = caption === "";
  }

  /** The figure's accessible name: the caption, else the default. */
  #label(): string {
    return this.#host.config().caption || this.#host.t()("figure.label");
  }

  // ─── on the page ────────────────────────────────────────────────────────────

  /** The element was connected: the figure is built, the core waits for the viewport or print. */
  /**
   * The shadow root's sheets, made for the document the element is in now (#20: moved into an
   * iframe's document, the old document's sheets cannot be adopted there).
   */
  adoptStyles(): void {
    const root = this.#root;
    adoptFigureStyles(root);
    adoptSheet(root, constructedSheet(ELEMENT_CSS, root.ownerDocument ?? undefined));
  }

  connect(): void {
    this.adoptStyles();
    const el = this.#host.element;
    observePrint(el, (printing) => this.#onPrint(printing));
    this.queueReport();
    if (this.#life.phase === "idle") this.#life.phase = "waiting";
    // The canvas, the polygon and the point handles exist at once (they need no WebAssembly);
    // the curve comes when the core is loaded, which waits until the figure is near the viewport.
    if (!this.#figure) this.#build();
    observeVisibility(el, (visible) => this.#onVisible(visible));
  }

  /** The element was disconnected: the animation stops (until it is known whether it moved). */
  pause(): void {
    this.#chrome.pause();
  }

  /** The element left the page (not a move): free the figure; connecting again rebuilds it. */
  disconnect(): void {
    unobserveVisibility(this.#host.element);
    unobservePrint(this.#host.element);
    this.#visible = false;
    if (!this.#figure) return;
    this.#points = this.points;
    this.#closed = this.closed;
    this.#figure.destroy();
    this.#figure = undefined;
    this.#chrome.destroyPanel();
    this.#life.phase = "idle";
    this.updateChrome();
  }

  #onVisible(visible: boolean): void {
    this.#visible = visible;
    const phase = this.#life.phase;
    if (visible && (phase === "waiting" || phase === "idle")) void this.#load();
    this.updateChrome();
  }

  /**
   * Printing starts (or ends): a figure that never came near the viewport loads the core now, and
   * every figure is drawn at once with the print theme, so the printout has every curve.
   */
  #onPrint(printing: boolean): void {
    this.#printing = printing;
    const phase = this.#life.phase;
    if (printing && (phase === "waiting" || phase === "idle")) void this.#load();
    this.#figure?.refreshTheme();
    this.#figure?.setPrinting(printing);
    this.#chrome.drawNow();
  }

  // ─── the figure ─────────────────────────────────────────────────────────────

  async #load(): Promise<void> {
    this.#life.phase = "loading";
    try {
      await ensureCore();
    } catch (error) {
      // Said in the element's alert, under what it can draw without the core.
      const said = this.#life.reject(error, this.#host.t());
      console.warn(`<bspline-demo> ${said}`, this.#host.element);
      return;
    }
    if (!this.#host.element.isConnected) {
      this.#life.phase = "idle"; // removed while loading: build when connected again
      return;
    }
    if (this.#figure) this.#figure.attachCore();
    else this.#build();
    await this.#figure?.drawn(); // `ready` means drawn: the curve is on the canvas
    this.#life.resolve();
    this.updateChrome();
    if (this.#printing) {
      this.#figure?.setPrinting(true);
      this.#chrome.drawNow();
    }
  }

  #build(): void {
    const config = this.#host.config();
    const figure = new Figure(this.#stage, {
      width: config.width,
      height: config.height,
      points: toWorld(this.#points),
      closed: this.#closed,
      layers: config.layers,
      readOnly: config.readOnly,
      sampleMethod: config.sampleMethod,
      sampleStep: config.sampleStep,
      label: this.#label(),
      locale: this.#host.t().locale,
      limits: { points: MAX_FIGURE_POINTS },
    });
    figure.addEventListener("edit", (event) => this.#onEdit(event as CustomEvent<EditDetail>));
    figure.addEventListener("parameterchange", () => {
      if (Math.abs(figure.parameter - this.#chrome.u) > 1e-9) this.#chrome.setU(figure.parameter);
    });
    this.#figure = figure;
    this.updateChrome();
    // The lesson's selection and cursor belong to its points: not when `points` replaces them.
    const lesson = config.lesson ? lessonPreset(config.lesson) : undefined;
    if (lesson && !this.#host.element.hasAttribute("points")) {
      if (lesson.selection) figure.select(lesson.selection);
      if (lesson.parameter !== undefined && this.#chrome.u === 0)
        this.#chrome.setU(lesson.parameter);
    }
    if (this.#chrome.u > 0) figure.setParameter(this.#chrome.u);
    this.report.render(figure); // what was said before the figure existed moves into it
  }

  /** The design size changed: a new Figure with the current points. */
  #rebuild(): void {
    const points = this.points;
    const closed = this.closed;
    this.#figure?.destroy();
    this.#figure = undefined;
    this.#points = points;
    this.#closed = closed;
    this.#build();
  }

  #applyOptions(): void {
    const figure = this.#figure;
    if (!figure) return;
    const config = this.#host.config();
    figure.setLayers(config.layers);
    figure.readOnly = config.readOnly;
    figure.label = this.#label();
  }

  #onEdit(event: CustomEvent<EditDetail>): void {
    const { points, closed } = event.detail;
    this.#points = toPairs(points);
    const closedChanged = closed !== this.#closed;
    this.#closed = closed;
    this.#host.edited({ points: toPairs(points), closed }, closedChanged);
  }
}
