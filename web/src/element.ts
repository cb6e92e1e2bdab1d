/**
 * `<bspline-demo>`: a live B-spline figure for a plain HTML page. A thin custom element around the
 * figure layer's {@link Figure} (the same drawing and interaction code as the demo), in an open
 * shadow root.
 *
 * ```html
 * <bspline-demo points="[[40,280],[120,80],[320,60],[400,290],[600,120]]" caption="…"></bspline-demo>
 * ```
 *
 * - Attributes (see README.md, "Embed in a course page"): points, closed, lesson, layers, blending, controls, autoplay,
 *   speed, readonly, width, height, caption. Bad values show a message naming the attribute, warn
 *   once on the console and fall back to the default.
 * - Properties: `points` (a copy as `[x, y][]`; setting re-renders), `closed`, `segmentCount`
 *   (read-only), `ready` (a promise), and one reflecting property per simple attribute.
 * - Event: `change` (bubbles, composed) after each user edit, `detail: { points, closed }`.
 * - Lazy: the WebAssembly core is loaded when a figure first comes within 200px of the viewport;
 *   all figures share one instance.
 * - Language: the `lang` attribute, or the nearest ancestor's (as HTML resolves it), followed when
 *   either changes: the names of the point handles and controls, messages, numbers.
 * - Print: before printing (`beforeprint`, or the print media query) every figure is drawn, also
 *   those that never came near the viewport.
 * - CSP-safe: constructable style sheets only, `textContent` only.
 * @module
 */
import { ensureCore } from "./core-source.js";
import { adoptSheet, constructedSheet, element } from "./dom.js";
import {
  ATTRIBUTE_TABLE,
  ATTRIBUTES,
  type AttributeInfo,
  type AttributeName,
} from "./element-attribute-table.js";
import { type ElementConfig, normalizePoints, resolveConfig } from "./element-attributes.js";
import { ElementControls } from "./element-controls.js";
import { localeOf, observeLanguage, unobserveLanguage } from "./element-language.js";
import { observePrint, unobservePrint } from "./element-print.js";
import { AttributeReport } from "./element-report.js";
import { ElementState } from "./element-state.js";
import { ELEMENT_CSS } from "./element-styles.js";
import { observeVisibility, unobserveVisibility } from "./element-visibility.js";
import { adoptFigureStyles, type EditDetail, Figure } from "./figure/index.js";
import { type Translator, translator } from "./i18n/index.js";
import { lessonPreset } from "./lessons.js";
import { MAX_FIGURE_POINTS } from "./limits.js";
import { segmentCountFor, type Vec2, type WorldPoint } from "./model.js";

export type { BSplineDemoAttributeName, BSplineDemoEventMap } from "./element-types.js";
/** The tag name. */
export const TAG_NAME = "bspline-demo";

/** `detail` of the `change` event. */
export interface BSplineDemoChangeDetail {
  points: Vec2[];
  closed: boolean;
}

const toWorld = (points: readonly Vec2[]): WorldPoint[] => points.map(([x, y]) => ({ x, y }));
const toPairs = (points: readonly WorldPoint[]): Vec2[] => points.map((p) => [p.x, p.y]);
const part = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string, name?: string) =>
  element(document, tag, className, name);

// Where there is no DOM (Node, SSR), importing this module defines nothing and throws nothing.
const Base: typeof HTMLElement =
  typeof HTMLElement === "undefined" ? (class {} as unknown as typeof HTMLElement) : HTMLElement;

/** The `<bspline-demo>` element. Reflecting properties: see {@link ATTRIBUTE_TABLE}. */
export class BSplineDemoElement extends Base {
  static get observedAttributes(): readonly string[] {
    return ATTRIBUTES;
  }

  // Defined on the prototype from ATTRIBUTE_TABLE (the static block below).
  declare lesson: string;
  declare layers: string;
  declare caption: string;
  declare blending: boolean;
  declare controls: boolean;
  declare autoplay: boolean;
  declare readOnly: boolean;
  /** Animation speed in segments per second. */
  declare speed: number;
  /** Design width and height (world units), default 640 × 360. */
  declare width: number;
  declare height: number;

  /**
   * One property per text, flag or number attribute: a text reads the attribute (""), a flag or
   * number the resolved configuration (defaults for bad values); setting writes the attribute.
   */
  static {
    for (const a of ATTRIBUTE_TABLE as readonly AttributeInfo[]) {
      if (a.reflect === "own") continue;
      const key = a.property as keyof ElementConfig;
      Object.defineProperty(BSplineDemoElement.prototype, a.property, {
        configurable: true,
        get(this: BSplineDemoElement) {
          return a.reflect === "text" ? (this.getAttribute(a.name) ?? "") : this.#config[key];
        },
        set(this: BSplineDemoElement, value: unknown) {
          if (a.reflect === "flag") this.toggleAttribute(a.name, Boolean(value));
          else if (a.reflect === "number") this.setAttribute(a.name, String(value));
          else if (value === null || value === undefined || value === "")
            this.removeAttribute(a.name);
          else this.setAttribute(a.name, String(value));
        },
      });
    }
  }

  readonly #root: ShadowRoot;
  readonly #stage: HTMLDivElement;
  readonly #report: AttributeReport;
  readonly #chrome: ElementControls;
  readonly #caption: HTMLElement;

  #config: ElementConfig;
  #points: Vec2[] = [];
  #closed = false;
  #figure: Figure | undefined;
  #visible = false;
  #reflecting = false;
  readonly #life: ElementState;
  /** The language of the element's text (resolved from `lang` when connected). */
  #t: Translator = translator("en");
  /** Printing: every figure is drawn, on screen or not. */
  #printing = false;

  constructor() {
    super();
    const internals =
      typeof this.attachInternals === "function" ? this.attachInternals() : undefined;
    this.#root = this.attachShadow({ mode: "open" });
    adoptFigureStyles(this.#root);
    adoptSheet(this.#root, constructedSheet(ELEMENT_CSS));

    const outer = part("figure", "outer");
    const frame = part("div", "frame");
    this.#stage = part("div", "stage");
    const alert = part("p", "message alert", "message alert");
    this.#life = new ElementState(internals, this.#stage, alert);
    const message = part("p", "message", "message");
    message.setAttribute("role", "status");
    message.hidden = true;
    this.#report = new AttributeReport(message);
    frame.append(this.#stage, alert, message);
    this.#chrome = new ElementControls({ figure: () => this.#figure, element: this.#stage });
    this.#caption = part("figcaption", "caption", "caption");
    this.#caption.hidden = true;
    outer.append(frame, this.#chrome.below, this.#caption);
    this.#root.append(outer);

    this.#config = resolveConfig((name) => this.getAttribute(name), this.#t).config;
    this.#sync(null);
  }

  // ─── lifecycle ──────────────────────────────────────────────────────────────

  connectedCallback(): void {
    observeLanguage(this, () => this.#updateLocale());
    this.#updateLocale();
    observePrint(this, (printing) => this.#onPrint(printing));
    this.#queueReport();
    if (this.#life.phase === "idle") this.#life.phase = "waiting";
    // The canvas, the polygon and the point handles exist at once (they need no WebAssembly);
    // the curve comes when the core is loaded, which waits until the figure is near the viewport.
    if (!this.#figure) this.#build();
    observeVisibility(this, (visible) => this.#onVisible(visible));
  }

  disconnectedCallback(): void {
    this.#chrome.pause();
    // A move in the DOM (disconnect then connect in one task) keeps the figure.
    queueMicrotask(() => {
      if (this.isConnected) return;
      unobserveVisibility(this);
      unobserveLanguage(this);
      unobservePrint(this);
      this.#visible = false;
      this.#teardown();
    });
  }

  /** Removed from the page: free the figure (and its curve); connecting again rebuilds it. */
  #teardown(): void {
    if (!this.#figure) return;
    this.#points = this.points;
    this.#closed = this.closed;
    this.#figure.destroy();
    this.#figure = undefined;
    this.#chrome.destroyPanel();
    this.#life.phase = "idle";
    this.#updateChrome();
  }

  attributeChangedCallback(name: string, oldValue: string | null, value: string | null): void {
    if (oldValue === value || this.#reflecting) return;
    if (name === "lang") this.#updateLocale();
    else this.#sync(name as AttributeName);
  }

  // ─── properties ─────────────────────────────────────────────────────────────

  /** The control points as `[x, y]` pairs in design pixels (a copy). Setting re-renders. */
  get points(): Vec2[] {
    if (this.#figure) return toPairs(this.#figure.points);
    return this.#points.map(([x, y]): Vec2 => [x, y]);
  }
  set points(value: readonly (readonly [number, number] | { x: number; y: number })[]) {
    let points: Vec2[];
    try {
      points = normalizePoints(value);
    } catch (error) {
      const Kind = error instanceof RangeError ? RangeError : TypeError; // too many: a range
      throw new Kind(`<bspline-demo>.points: ${(error as Error).message}`);
    }
    this.#points = points;
    this.#figure?.setPoints(toWorld(points), { record: false });
    this.#afterPointsChange();
  }

  /** Closed curve (reflects the `closed` attribute). */
  get closed(): boolean {
    return this.#figure ? this.#figure.closed : this.#closed;
  }
  set closed(value: boolean) {
    const closed = Boolean(value);
    this.#closed = closed;
    this.#figure?.setClosed(closed, { record: false });
    this.#reflect(() => this.toggleAttribute("closed", closed));
    this.#afterPointsChange();
  }

  /** Number of segments: open n − 3, closed n, 0 with too few points. Read-only. */
  get segmentCount(): number {
    // A count, not maths: right before the core has loaded too.
    return segmentCountFor(this.points.length, this.closed);
  }

  /** Resolves when the figure is drawn (after it first scrolled near the viewport). */
  get ready(): Promise<void> {
    return this.#life.ready;
  }

  #reflect(change: () => void): void {
    this.#reflecting = true;
    try {
      change();
    } finally {
      this.#reflecting = false;
    }
  }

  // ─── attributes → state ─────────────────────────────────────────────────────

  /** Re-reads the attributes. `changed` null: everything (first time). */
  #sync(changed: AttributeName | null): void {
    const previous = this.#config;
    const { config, errors } = resolveConfig((name) => this.getAttribute(name), this.#t);
    const all = changed === null;
    this.#config = config;
    const fromAttributes = all || changed === "points" || changed === "lesson";
    if (fromAttributes) this.#report.errors = errors;
    else
      this.#report.keep(changed, config, errors, {
        count: this.points.length,
        closed: this.closed,
      });
    if (fromAttributes) {
      this.#points = config.points.map(([x, y]): Vec2 => [x, y]);
      this.#closed = config.closed;
      if (this.#figure) {
        this.#figure.setClosed(config.closed, { record: false });
        this.#figure.setPoints(toWorld(this.#points), { record: false });
      }
    } else if (changed === "closed") {
      this.#closed = config.closed;
      this.#figure?.setClosed(config.closed, { record: false });
    }

    const resized = previous.width !== config.width || previous.height !== config.height;
    this.#stage.style.aspectRatio = `${config.width} / ${config.height}`;
    if (this.#figure && resized) this.#rebuild();
    else if (this.#figure) this.#applyOptions();

    this.#caption.textContent = config.caption;
    this.#caption.hidden = config.caption === "";
    this.#updateChrome();
    this.#queueReport();
  }

  /** Follows the language of `lang` (the element's or an ancestor's): names, messages, numbers. */
  #updateLocale(): void {
    const locale = localeOf(this);
    if (locale === this.#t.locale) return;
    const t = translator(locale);
    this.#t = t;
    this.#report.t = t;
    this.#life.locale = t;
    this.#chrome.locale = t;
    const { config, errors } = resolveConfig((name) => this.getAttribute(name), t);
    this.#config = { ...this.#config, caption: config.caption };
    this.#report.relocalize(errors, { count: this.points.length, closed: this.closed });
    this.#caption.textContent = config.caption;
    this.#caption.hidden = config.caption === "";
    if (this.#figure) {
      this.#figure.locale = locale;
      this.#figure.label = config.caption || t("figure.label");
      this.#report.render(this.#figure);
    } else {
      this.#report.render(undefined);
    }
  }

  #queueReport(): void {
    this.#report.queue(this, () => this.#figure);
  }

  #afterPointsChange(): void {
    // A programmatic or user change replaces what the points attribute said.
    this.#report.dropPoints();
    this.#report.render(this.#figure);
    this.#updateChrome();
  }

  /** Shows or hides the controls and the blending panel, updates their ranges, plays or not. */
  #updateChrome(): void {
    const { controls, autoplay, blending, speed } = this.#config;
    const ready = this.#life.phase === "ready";
    const visible = this.#visible;
    const segments = this.segmentCount;
    this.#chrome.update({ controls, autoplay, blending, speed, ready, visible, segments });
  }

  // ─── the figure ─────────────────────────────────────────────────────────────

  #onVisible(visible: boolean): void {
    this.#visible = visible;
    const phase = this.#life.phase;
    if (visible && (phase === "waiting" || phase === "idle")) void this.#load();
    this.#updateChrome();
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

  async #load(): Promise<void> {
    this.#life.phase = "loading";
    try {
      await ensureCore();
    } catch (error) {
      // Said in the element's alert, under what it can draw without the core.
      console.warn(`<bspline-demo> ${this.#life.reject(error, this.#t)}`, this);
      return;
    }
    if (!this.isConnected) {
      this.#life.phase = "idle"; // removed while loading: build when connected again
      return;
    }
    if (this.#figure) this.#figure.attachCore();
    else this.#build();
    await this.#figure?.drawn(); // `ready` means drawn: the curve is on the canvas
    this.#life.resolve();
    this.#updateChrome();
    if (this.#printing) {
      this.#figure?.setPrinting(true);
      this.#chrome.drawNow();
    }
  }

  #build(): void {
    const config = this.#config;
    const figure = new Figure(this.#stage, {
      width: config.width,
      height: config.height,
      points: toWorld(this.#points),
      closed: this.#closed,
      layers: config.layers,
      readOnly: config.readOnly,
      sampleMethod: config.sampleMethod,
      sampleStep: config.sampleStep,
      label: config.caption || this.#t("figure.label"),
      locale: this.#t.locale,
      limits: { points: MAX_FIGURE_POINTS },
    });
    figure.addEventListener("edit", (event) => this.#onEdit(event as CustomEvent<EditDetail>));
    figure.addEventListener("parameterchange", () => {
      if (Math.abs(figure.parameter - this.#chrome.u) > 1e-9) this.#chrome.setU(figure.parameter);
    });
    this.#figure = figure;
    this.#updateChrome();
    // The lesson's selection and cursor belong to its points: not when `points` replaces them.
    const lesson = config.lesson ? lessonPreset(config.lesson) : undefined;
    if (lesson && !this.hasAttribute("points")) {
      if (lesson.selection) figure.select(lesson.selection);
      if (lesson.parameter !== undefined && this.#chrome.u === 0)
        this.#chrome.setU(lesson.parameter);
    }
    if (this.#chrome.u > 0) figure.setParameter(this.#chrome.u);
    this.#report.render(figure); // what was said before the figure existed moves into it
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
    figure.setLayers(this.#config.layers);
    figure.readOnly = this.#config.readOnly;
    figure.label = this.#config.caption || this.#t("figure.label");
  }

  #onEdit(event: CustomEvent<EditDetail>): void {
    const { points, closed } = event.detail;
    this.#points = toPairs(points);
    if (closed !== this.#closed) {
      this.#closed = closed;
      this.#reflect(() => this.toggleAttribute("closed", closed));
    }
    this.#afterPointsChange();
    const detail: BSplineDemoChangeDetail = { points: toPairs(points), closed };
    this.dispatchEvent(new CustomEvent("change", { bubbles: true, composed: true, detail }));
  }
}

declare global {
  interface HTMLElementTagNameMap {
    "bspline-demo": BSplineDemoElement;
  }
}

/**
 * Defines `<bspline-demo>` unless the page already has one (say the npm build and the standalone
 * bundle are both on a page): the first definition wins and nothing throws. Called when this module
 * is imported; exported so that bundles can call it explicitly.
 */
export function defineBSplineDemo(): void {
  if (typeof customElements !== "undefined" && !customElements.get(TAG_NAME)) {
    customElements.define(TAG_NAME, BSplineDemoElement);
  }
}

defineBSplineDemo();
