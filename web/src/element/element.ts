/**
 * The `<bspline-demo>` element class and its registration; the package's `bspline-lab/element`
 * entry (web/src/element.ts) exports this module, and documents the element.
 * @module
 */

import { type Translator, translator } from "../i18n/index.js";
import type { Vec2 } from "../model/model.js";
import {
  ATTRIBUTE_TABLE,
  ATTRIBUTES,
  type AttributeInfo,
  type AttributeName,
} from "./attribute-table.js";
import { type ElementConfig, normalizePoints, resolveConfig } from "./attributes.js";
import { ElementFigure } from "./figure-host.js";
import { localeOf, observeLanguage, unobserveLanguage } from "./language.js";

import type { BSplineDemoChangeDetail } from "./types.js";

export type {
  BSplineDemoAttributeName,
  BSplineDemoChangeDetail,
  BSplineDemoEventMap,
} from "./types.js";
/** The tag name. */
export const TAG_NAME = "bspline-demo";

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
          if (a.reflect === "text") return this.getAttribute(a.name) ?? "";
          this.#flush();
          return this.#config[key];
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

  /** The shadow root's parts, the figure and its life (figure-host.ts). */
  readonly #figure: ElementFigure;
  #config: ElementConfig;
  #reflecting = false;
  /** Attributes changed since the last update (#20: 3,000 changes in one task were 3,000
   * updates, 9.8 s): read again once, in a microtask, or when a property is read first. */
  #pending: Set<AttributeName> | null = null;
  /** The language of the element's text (resolved from `lang` when connected). */
  #t: Translator = translator("en");

  constructor() {
    super();
    const internals =
      typeof this.attachInternals === "function" ? this.attachInternals() : undefined;
    this.#figure = new ElementFigure(this.attachShadow({ mode: "open" }), internals, {
      element: this,
      config: () => this.#config,
      t: () => this.#t,
      edited: (detail, closedChanged) => this.#onEdit(detail, closedChanged),
    });
    this.#config = resolveConfig((name) => this.getAttribute(name), this.#t).config;
    this.#sync(null);
  }

  // ─── lifecycle ──────────────────────────────────────────────────────────────

  connectedCallback(): void {
    observeLanguage(this, () => this.#updateLocale());
    this.#updateLocale();
    this.#figure.connect();
  }

  /** Moved into another document (a same-origin iframe's): its style sheets are made again for
   * that document (#20). */
  adoptedCallback(): void {
    this.#figure.adoptStyles();
  }

  disconnectedCallback(): void {
    this.#figure.pause();
    // A move in the DOM (disconnect then connect in one task) keeps the figure.
    queueMicrotask(() => {
      if (this.isConnected) return;
      unobserveLanguage(this);
      this.#figure.disconnect();
    });
  }

  attributeChangedCallback(name: string, oldValue: string | null, value: string | null): void {
    if (oldValue === value || this.#reflecting) return;
    if (name === "lang") {
      this.#flush();
      this.#updateLocale();
      return;
    }
    if (!this.#pending) {
      this.#pending = new Set();
      queueMicrotask(() => this.#flush());
    }
    this.#pending.add(name as AttributeName);
  }

  /** The attribute changes not read yet: one update for all of them. */
  #flush(): void {
    const pending = this.#pending;
    if (!pending) return;
    this.#pending = null;
    if (pending.has("points") || pending.has("lesson")) this.#sync(null);
    else this.#sync(pending);
  }

  // ─── properties ─────────────────────────────────────────────────────────────

  /** The control points as `[x, y]` pairs in design pixels (a copy). Setting re-renders. */
  get points(): Vec2[] {
    this.#flush();
    return this.#figure.points;
  }
  set points(value: readonly (readonly [number, number] | { x: number; y: number })[]) {
    let points: Vec2[];
    try {
      points = normalizePoints(value);
    } catch (error) {
      const Kind = error instanceof RangeError ? RangeError : TypeError; // too many: a range
      throw new Kind(`<bspline-demo>.points: ${(error as Error).message}`);
    }
    this.#flush();
    this.#figure.setPoints(points);
    this.#figure.pointsChanged();
  }

  /** Closed curve (reflects the `closed` attribute). */
  get closed(): boolean {
    this.#flush();
    return this.#figure.closed;
  }
  set closed(value: boolean) {
    this.#flush();
    const closed = Boolean(value);
    this.#figure.setClosed(closed);
    this.#reflect(() => this.toggleAttribute("closed", closed));
    this.#figure.pointsChanged();
  }

  /** Number of segments: open n − 3, closed n, 0 with too few points. Read-only. */
  get segmentCount(): number {
    this.#flush();
    return this.#figure.segmentCount;
  }

  /** Resolves when the figure is drawn (after it first scrolled near the viewport). */
  get ready(): Promise<void> {
    this.#flush();
    return this.#figure.ready;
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

  /**
   * Re-reads the attributes. `changed` null: everything (first time, or the points or the lesson
   * changed); else the attributes that changed.
   */
  #sync(changed: ReadonlySet<AttributeName> | null): void {
    const previous = this.#config;
    const { config, errors } = resolveConfig((name) => this.getAttribute(name), this.#t);
    const all = changed === null;
    this.#config = config;
    const report = this.#figure.report;
    if (all) report.errors = errors;
    else {
      const current = { count: this.#figure.points.length, closed: this.#figure.closed };
      // keep() reads `changed` only for `closed`: one call stands for them all.
      const name = changed.has("closed")
        ? "closed"
        : (changed.values().next().value as AttributeName);
      report.keep(name, config, errors, current);
    }
    // A points or lesson change among others: everything is read again, their errors with it.
    if (all) this.#figure.reset(config.points, config.closed);
    else if (changed.has("closed")) this.#figure.setClosed(config.closed);
    this.#figure.update(previous.width !== config.width || previous.height !== config.height);
  }

  /** Follows the language of `lang` (the element's or an ancestor's): names, messages, numbers. */
  #updateLocale(): void {
    const locale = localeOf(this);
    if (locale === this.#t.locale) return;
    const t = translator(locale);
    this.#t = t;
    const { config, errors } = resolveConfig((name) => this.getAttribute(name), t);
    this.#config = { ...this.#config, caption: config.caption };
    this.#figure.relocalize(t, errors);
  }

  /** The reader edited the figure: `closed` reflected, the report and controls, `change`. */
  #onEdit(detail: BSplineDemoChangeDetail, closedChanged: boolean): void {
    if (closedChanged) this.#reflect(() => this.toggleAttribute("closed", detail.closed));
    this.#figure.pointsChanged();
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
