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
 * - CSP-safe: constructable style sheets only, `textContent` only.
 * @module
 */
import { ensureCore } from "./core-source.js";
import {
  ATTRIBUTES,
  type AttributeError,
  type AttributeName,
  type ElementConfig,
  normalizePoints,
  type PointPair,
  resolveConfig,
  segmentCountFor,
  tooFewPointsMessage,
} from "./element-attributes.js";
import { BlendingPanel, type PanelTheme } from "./element-blending.js";
import { adoptFigureStyles, Figure } from "./figure/index.js";
import { readTheme } from "./figure/theme.js";
import type { EditDetail, WorldPoint } from "./figure/types.js";
import { lessonPreset } from "./lessons.js";

export type { BSplineDemoAttributeName, BSplineDemoEventMap } from "./element-types.js";
/** The tag name. */
export const TAG_NAME = "bspline-demo";

/** `detail` of the `change` event. */
export interface BSplineDemoChangeDetail {
  points: PointPair[];
  closed: boolean;
}

const ELEMENT_CSS = `
:host {
  display: block;
  box-sizing: border-box;
  width: 100%;
  color-scheme: light dark;
  font: var(--bspline-font, 14px system-ui, sans-serif);
  color: var(--bspline-text, CanvasText);
}
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.outer { margin: 0; padding: 0; }
.frame { position: relative; width: 100%; }
.stage {
  position: relative;
  width: 100%;
  background: var(--bspline-background, Canvas);
}
.stage[data-state="ready"] { background: none; }
.message {
  position: absolute;
  z-index: 3;
  left: 8px;
  right: 8px;
  bottom: 8px;
  margin: 0;
  padding: 4px 8px;
  border-radius: 4px;
  border: 1px solid var(--bspline-accent, #D55E00);
  background: var(--bspline-background, Canvas);
  color: var(--bspline-text, CanvasText);
  font-size: 0.85em;
  white-space: pre-line;
  overflow-wrap: anywhere;
  pointer-events: none;
}
.below {
  display: flex;
  flex-wrap: wrap;
  align-items: center;
  gap: 6px 16px;
  margin-top: 6px;
}
.below:not(:has(> :not([hidden]))) { display: none; }
.controls {
  display: flex;
  align-items: center;
  gap: 8px;
  flex: 1 1 240px;
  min-width: 0;
}
.controls button {
  font: inherit;
  min-width: 5.5em;
  min-height: 32px;
  padding: 2px 10px;
  border-radius: 4px;
  border: 1px solid var(--bspline-polygon, GrayText);
  background: var(--bspline-background, ButtonFace);
  color: inherit;
  cursor: pointer;
}
.controls button:focus-visible, .controls input:focus-visible {
  outline: 2px solid var(--bspline-focus, Highlight);
  outline-offset: 2px;
}
.controls input { flex: 1 1 auto; min-width: 80px; accent-color: var(--bspline-curve, #0072B2); }
.controls output { font-variant-numeric: tabular-nums; white-space: nowrap; font-size: 0.9em; }
.blending {
  display: block;
  flex: 0 1 340px;
  width: 340px;
  max-width: 100%;
  height: 120px;
}
.caption { margin: 6px 0 0; font-size: 0.92em; line-height: 1.4; }
`;

let elementSheet: CSSStyleSheet | undefined;
function sheet(): CSSStyleSheet {
  if (!elementSheet) {
    elementSheet = new CSSStyleSheet();
    elementSheet.replaceSync(ELEMENT_CSS);
  }
  return elementSheet;
}

// One IntersectionObserver for every figure on the page: the core is loaded when the first
// figure comes within 200px of the viewport; afterwards it pauses animations off screen.
let observer: IntersectionObserver | undefined;
const onVisibility = new WeakMap<Element, (visible: boolean) => void>();
function observe(el: Element, callback: (visible: boolean) => void): void {
  if (typeof IntersectionObserver === "undefined") {
    callback(true);
    return;
  }
  observer ??= new IntersectionObserver(
    (entries) => {
      for (const entry of entries) onVisibility.get(entry.target)?.(entry.isIntersecting);
    },
    { rootMargin: "200px" },
  );
  onVisibility.set(el, callback);
  observer.observe(el);
}
function unobserve(el: Element): void {
  observer?.unobserve(el);
  onVisibility.delete(el);
}

const reducedMotion = (): boolean =>
  typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;

const toWorld = (points: readonly PointPair[]): WorldPoint[] => points.map(([x, y]) => ({ x, y }));
const toPairs = (points: readonly WorldPoint[]): PointPair[] => points.map((p) => [p.x, p.y]);

function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  part?: string,
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  el.className = className;
  if (part) el.setAttribute("part", part);
  return el;
}

// Where there is no DOM (Node, SSR), importing this module defines nothing and throws nothing.
const Base: typeof HTMLElement =
  typeof HTMLElement === "undefined" ? (class {} as unknown as typeof HTMLElement) : HTMLElement;

type State = "idle" | "waiting" | "loading" | "ready" | "failed";

/** The `<bspline-demo>` element. */
export class BSplineDemoElement extends Base {
  static get observedAttributes(): readonly string[] {
    return ATTRIBUTES;
  }

  readonly #root: ShadowRoot;
  readonly #stage: HTMLDivElement;
  readonly #message: HTMLParagraphElement;
  readonly #below: HTMLDivElement;
  readonly #controls: HTMLDivElement;
  readonly #play: HTMLButtonElement;
  readonly #slider: HTMLInputElement;
  readonly #readout: HTMLOutputElement;
  readonly #blendingCanvas: HTMLCanvasElement;
  readonly #caption: HTMLElement;

  #config: ElementConfig;
  #errors: AttributeError[] = [];
  readonly #warned = new Set<string>();
  #points: PointPair[] = [];
  #closed = false;
  #figure: Figure | undefined;
  #panel: BlendingPanel | undefined;
  #state: State = "idle";
  #visible = false;
  #parameter = 0;
  /** The reader's choice (play/pause button); `undefined` until they choose. */
  #wantsPlay: boolean | undefined;
  #frame = 0;
  #lastTime = 0;
  #reflecting = false;
  #reportQueued = false;
  readonly #internals: ElementInternals | undefined;
  /** Listeners outside the element (media queries), removed on teardown. */
  #listeners = new AbortController();
  #ready: Promise<void>;
  #resolveReady!: () => void;
  #rejectReady!: (error: unknown) => void;

  constructor() {
    super();
    this.#ready = new Promise<void>((resolve, reject) => {
      this.#resolveReady = resolve;
      this.#rejectReady = reject;
    });
    this.#ready.catch(() => {}); // reported on the figure; not an unhandled rejection

    this.#internals =
      typeof this.attachInternals === "function" ? this.attachInternals() : undefined;
    this.#root = this.attachShadow({ mode: "open" });
    adoptFigureStyles(this.#root);
    this.#root.adoptedStyleSheets = [...this.#root.adoptedStyleSheets, sheet()];

    const outer = element("figure", "outer");
    const frame = element("div", "frame");
    this.#stage = element("div", "stage");
    this.#stage.dataset.state = "idle";
    this.#message = element("p", "message", "message");
    this.#message.setAttribute("role", "status");
    this.#message.hidden = true;
    frame.append(this.#stage, this.#message);

    this.#below = element("div", "below");
    this.#controls = element("div", "controls", "controls");
    this.#controls.hidden = true;
    this.#play = element("button", "play");
    this.#play.type = "button";
    this.#play.textContent = "Play";
    this.#play.setAttribute("aria-pressed", "false");
    this.#play.addEventListener("click", () => this.#togglePlay());
    this.#slider = element("input", "parameter");
    this.#slider.type = "range";
    this.#slider.min = "0";
    this.#slider.max = "1";
    this.#slider.step = "0.01";
    this.#slider.value = "0";
    this.#slider.setAttribute("aria-label", "Parameter u");
    this.#slider.addEventListener("input", () => {
      this.#wantsPlay = false;
      this.#stopLoop();
      this.#setParameter(Number(this.#slider.value));
    });
    this.#readout = element("output", "readout");
    this.#readout.setAttribute("aria-live", "off");
    this.#controls.append(this.#play, this.#slider, this.#readout);
    this.#blendingCanvas = element("canvas", "blending", "blending");
    this.#blendingCanvas.hidden = true;
    this.#below.append(this.#controls, this.#blendingCanvas);

    this.#caption = element("figcaption", "caption", "caption");
    this.#caption.hidden = true;
    outer.append(frame, this.#below, this.#caption);
    this.#root.append(outer);

    this.#config = resolveConfig((name) => this.getAttribute(name)).config;
    this.#sync(null);
  }

  // ─── lifecycle ──────────────────────────────────────────────────────────────

  connectedCallback(): void {
    this.#queueReport();
    if (this.#state === "idle") this.#setState("waiting");
    // The canvas, the polygon and the point handles exist at once (they need no WebAssembly);
    // the curve comes when the core is loaded, which waits until the figure is near the viewport.
    if (!this.#figure) this.#build();
    observe(this, (visible) => this.#onVisible(visible));
  }

  disconnectedCallback(): void {
    this.#stopLoop();
    // A move in the DOM (disconnect then connect in one task) keeps the figure.
    queueMicrotask(() => {
      if (this.isConnected) return;
      unobserve(this);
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
    this.#panel?.destroy();
    this.#panel = undefined;
    this.#listeners.abort();
    this.#listeners = new AbortController();
    this.#setState("idle");
    this.#updateChrome();
  }

  attributeChangedCallback(name: string, oldValue: string | null, value: string | null): void {
    if (oldValue === value || this.#reflecting) return;
    this.#sync(name as AttributeName);
  }

  // ─── properties ─────────────────────────────────────────────────────────────

  /** The control points as `[x, y]` pairs in design pixels (a copy). Setting re-renders. */
  get points(): PointPair[] {
    if (this.#figure) return toPairs(this.#figure.points);
    return this.#points.map(([x, y]): PointPair => [x, y]);
  }
  set points(value: readonly (readonly [number, number] | { x: number; y: number })[]) {
    let points: PointPair[];
    try {
      points = normalizePoints(value);
    } catch (error) {
      throw new TypeError(`<bspline-demo>.points: ${(error as Error).message}`);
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
    return this.#ready;
  }

  get lesson(): string {
    return this.getAttribute("lesson") ?? "";
  }
  set lesson(value: string) {
    this.#setText("lesson", value);
  }
  get layers(): string {
    return this.getAttribute("layers") ?? "";
  }
  set layers(value: string) {
    this.#setText("layers", value);
  }
  get caption(): string {
    return this.getAttribute("caption") ?? "";
  }
  set caption(value: string) {
    this.#setText("caption", value);
  }
  get blending(): boolean {
    return this.#config.blending;
  }
  set blending(value: boolean) {
    this.toggleAttribute("blending", Boolean(value));
  }
  get controls(): boolean {
    return this.#config.controls;
  }
  set controls(value: boolean) {
    this.toggleAttribute("controls", Boolean(value));
  }
  get autoplay(): boolean {
    return this.#config.autoplay;
  }
  set autoplay(value: boolean) {
    this.toggleAttribute("autoplay", Boolean(value));
  }
  get readOnly(): boolean {
    return this.#config.readOnly;
  }
  set readOnly(value: boolean) {
    this.toggleAttribute("readonly", Boolean(value));
  }
  /** Animation speed in segments per second. */
  get speed(): number {
    return this.#config.speed;
  }
  set speed(value: number) {
    this.setAttribute("speed", String(value));
  }
  /** Design width (world units), default 640. */
  get width(): number {
    return this.#config.width;
  }
  set width(value: number) {
    this.setAttribute("width", String(value));
  }
  /** Design height (world units), default 360. */
  get height(): number {
    return this.#config.height;
  }
  set height(value: number) {
    this.setAttribute("height", String(value));
  }

  #setText(name: AttributeName, value: string | null | undefined): void {
    if (value === null || value === undefined || value === "") this.removeAttribute(name);
    else this.setAttribute(name, String(value));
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
    const { config, errors } = resolveConfig((name) => this.getAttribute(name));
    const all = changed === null;
    this.#config = config;
    if (all || changed === "points" || changed === "lesson") {
      this.#errors = errors;
    } else {
      // The points did not come from the attributes this time (they may have been edited since):
      // keep what was said about them, dropping a too-few message that no longer holds.
      const closed = changed === "closed" ? config.closed : this.closed;
      const few = tooFewPointsMessage(this.points.length, closed);
      const kept = this.#errors.filter((e) => e.attribute === "points" && !e.tooFew);
      if (few && this.#errors.some((e) => e.tooFew)) {
        kept.push({ attribute: "points", message: few, tooFew: true });
      }
      this.#errors = [...errors.filter((e) => e.attribute !== "points"), ...kept];
    }

    if (all || changed === "points" || changed === "lesson") {
      this.#points = config.points.map(([x, y]): PointPair => [x, y]);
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

  /** Shows the attribute errors (and the too-few-points hint) and warns once per distinct error. */
  #queueReport(): void {
    if (this.#reportQueued) return;
    this.#reportQueued = true;
    queueMicrotask(() => {
      this.#reportQueued = false;
      if (!this.isConnected) return;
      for (const error of this.#errors) {
        const key = `${error.attribute}\n${error.message}`;
        if (this.#warned.has(key)) continue;
        this.#warned.add(key);
        console.warn(`<bspline-demo> ${error.message}`, this);
      }
      this.#renderMessage();
    });
  }

  #renderMessage(extra?: string): void {
    const lines = this.#errors.map((e) => e.message);
    if (extra) lines.push(extra);
    if (this.#figure) {
      // Once there is a figure, through its own message area (sticky until the errors go), so
      // that two overlays never cover each other; the element's own is for before (load errors).
      this.#figure.showMessage(lines.join("\n"), "error", { sticky: true });
      this.#message.textContent = "";
      this.#message.hidden = true;
      return;
    }
    this.#message.textContent = lines.join("\n");
    this.#message.hidden = lines.length === 0;
  }

  #afterPointsChange(): void {
    // A programmatic or user change replaces what the points attribute said.
    this.#errors = this.#errors.filter((e) => e.attribute !== "points");
    this.#renderMessage();
    this.#updateChrome();
  }

  /** Shows or hides the controls and the blending panel, and updates their ranges. */
  #updateChrome(): void {
    const config = this.#config;
    const ready = this.#state === "ready";
    this.#controls.hidden = !(config.controls || config.autoplay || config.blending);
    this.#blendingCanvas.hidden = !config.blending;
    this.#play.disabled = !ready;
    this.#slider.disabled = !ready;
    const segments = this.segmentCount;
    this.#slider.max = String(Math.max(segments, 0.01));
    if (this.#parameter > segments) this.#parameter = segments;
    if (ready && config.blending && !this.#panel) {
      this.#panel = new BlendingPanel(this.#blendingCanvas, this.#panelTheme());
      // Follow a switch between light and dark (the figure re-reads its own theme).
      matchMedia("(prefers-color-scheme: dark)").addEventListener(
        "change",
        () => {
          requestAnimationFrame(() => {
            if (this.#panel) this.#panel.theme = this.#panelTheme();
          });
        },
        { signal: this.#listeners.signal },
      );
    }
    this.#showParameter();
    this.#updatePlayback();
  }

  // ─── the figure ─────────────────────────────────────────────────────────────

  /** Also exposed to page CSS as `bspline-demo:state(ready)` (and loading, failed). */
  #setState(state: State): void {
    const states = this.#internals?.states;
    try {
      states?.delete(this.#state);
      states?.add(state);
    } catch {
      // Older engines without CustomStateSet: the data-state inside the shadow root still works.
    }
    this.#state = state;
    this.#stage.dataset.state = state;
  }

  #onVisible(visible: boolean): void {
    this.#visible = visible;
    if (visible && (this.#state === "waiting" || this.#state === "idle")) void this.#load();
    this.#updatePlayback();
  }

  async #load(): Promise<void> {
    this.#setState("loading");
    try {
      await ensureCore();
    } catch (error) {
      this.#setState("failed");
      const message = `could not load the B-spline core (${(error as Error)?.message ?? error})`;
      console.warn(`<bspline-demo> ${message}`, this);
      this.#renderMessage(message);
      this.#rejectReady(error);
      return;
    }
    if (!this.isConnected) {
      this.#setState("idle"); // removed while loading: build when connected again
      return;
    }
    if (this.#figure) this.#figure.attachCore();
    else this.#build();
    this.#setState("ready");
    this.#updateChrome();
    this.#resolveReady();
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
      label: config.caption || "B-spline figure",
    });
    figure.addEventListener("edit", (event) => this.#onEdit(event as CustomEvent<EditDetail>));
    figure.addEventListener("parameterchange", () => {
      if (Math.abs(figure.parameter - this.#parameter) > 1e-9) {
        this.#parameter = figure.parameter;
        this.#showParameter();
      }
    });
    this.#figure = figure;
    // The lesson's selection and cursor belong to its points: not when `points` replaces them.
    const lesson = config.lesson ? lessonPreset(config.lesson) : undefined;
    if (lesson && !this.hasAttribute("points")) {
      if (lesson.selection) figure.select(lesson.selection);
      if (lesson.parameter !== undefined && this.#parameter === 0) {
        this.#parameter = Math.min(lesson.parameter, this.segmentCount);
      }
    }
    if (this.#parameter > 0) figure.setParameter(this.#parameter);
    this.#renderMessage(); // what was said before the figure existed moves into it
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
    figure.label = this.#config.caption || "B-spline figure";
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

  // ─── parameter, animation, blending panel ───────────────────────────────────

  #setParameter(u: number): void {
    const segments = this.segmentCount;
    this.#parameter = segments > 0 ? Math.min(Math.max(u, 0), segments) : 0;
    this.#figure?.setParameter(this.#parameter);
    this.#showParameter();
  }

  #showParameter(): void {
    const u = this.#parameter;
    const segments = this.segmentCount;
    this.#slider.value = String(u);
    if (segments === 0 || this.#state !== "ready" || !this.#figure) {
      this.#readout.textContent = "";
      return;
    }
    const k = Math.min(Math.floor(u), segments - 1);
    const t = u - k;
    this.#readout.textContent = `u = ${u.toFixed(2)} · Q${subscriptDigits(k + 3)}, t = ${t.toFixed(2)}`;
    if (this.#panel && !this.#blendingCanvas.hidden) {
      const w = this.#figure.curve?.weightsAt(u);
      this.#panel.update({ t: w ? w.t : t, indices: w ? w.indices : null });
    }
  }

  #panelTheme(): PanelTheme {
    const source = this.#figure?.root ?? this.#stage;
    const style = getComputedStyle(source);
    const dark =
      typeof matchMedia === "function" && matchMedia("(prefers-color-scheme: dark)").matches;
    const theme = readTheme(style, dark);
    const p = theme.palette;
    return {
      text: theme.text,
      axis: theme.polygon,
      font: theme.font,
      colours: [p[0 % p.length], p[1 % p.length], p[2 % p.length], p[3 % p.length]],
    };
  }

  #playing(): boolean {
    const wants = this.#wantsPlay ?? (this.#config.autoplay && !reducedMotion());
    return wants && this.#state === "ready" && this.#visible && this.segmentCount > 0;
  }

  #togglePlay(): void {
    this.#wantsPlay = !(this.#wantsPlay ?? (this.#config.autoplay && !reducedMotion()));
    this.#updatePlayback();
  }

  #updatePlayback(): void {
    const wants = this.#wantsPlay ?? (this.#config.autoplay && !reducedMotion());
    this.#play.textContent = wants ? "Pause" : "Play";
    this.#play.setAttribute("aria-pressed", String(wants));
    if (this.#playing()) this.#startLoop();
    else this.#stopLoop();
  }

  #startLoop(): void {
    if (this.#frame) return;
    this.#lastTime = 0;
    const tick = (now: number) => {
      this.#frame = 0;
      if (!this.#playing()) return;
      const dt = this.#lastTime ? Math.min((now - this.#lastTime) / 1000, 0.1) : 0;
      this.#lastTime = now;
      const segments = this.segmentCount;
      let u = this.#parameter + dt * this.#config.speed;
      if (u > segments) u = 0;
      this.#setParameter(u);
      this.#frame = requestAnimationFrame(tick);
    };
    this.#frame = requestAnimationFrame(tick);
  }

  #stopLoop(): void {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#frame = 0;
  }
}

function subscriptDigits(n: number): string {
  return String(n).replace(/\d/g, (d) => "₀₁₂₃₄₅₆₇₈₉"[Number(d)]);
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
