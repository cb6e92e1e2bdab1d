/**
 * The drawing side of a figure: the canvas sized to its host and `devicePixelRatio`, the theme
 * read from CSS, the overlay's colours resolved, and redraws coalesced to one per animation frame.
 * @module
 */
import { overlayColor } from "./layers/overlay.js";
import { type Hot, type RenderState, renderFigure } from "./render.js";
import { StaticPass } from "./static-pass.js";
import { DARK_THEME, LIGHT_THEME, readTheme, type Theme } from "./theme.js";
import type { OverlayPath } from "./types.js";
import { Viewport, type ViewWindow } from "./viewport.js";

/** Resolves the overlay's custom-property colours: theme names from the theme, others from `style`. */
export function resolveOverlay(
  overlay: readonly OverlayPath[],
  theme: Theme,
  style: () => Pick<CSSStyleDeclaration, "getPropertyValue"> | undefined,
): OverlayPath[] {
  let computed: Pick<CSSStyleDeclaration, "getPropertyValue"> | undefined;
  return overlay.map((path) => {
    const c = path.color?.trim();
    if (!c?.startsWith("--") || /^--bspline-(?:fig-)?[a-z0-9]+$/i.test(c)) {
      return { ...path, color: overlayColor(c, theme) };
    }
    try {
      computed ??= style();
    } catch {
      computed = undefined;
    }
    const value = computed?.getPropertyValue(c).trim();
    return { ...path, color: value || theme.accent };
  });
}

/** Whether two resolved overlays draw the same (paths with the same points, colours, labels). */
function sameOverlay(a: readonly OverlayPath[] | null, b: readonly OverlayPath[] | null): boolean {
  if (a === b) return true;
  if (!a || !b || a.length !== b.length) return false;
  return a.every((p, i) => {
    const q = b[i];
    const { points: pp, ...ps } = p;
    const { points: qp, ...qs } = q;
    return (
      pp.length === qp.length &&
      pp.every((v, j) => Object.is(v, qp[j])) &&
      JSON.stringify(ps) === JSON.stringify(qs)
    );
  });
}

/** Figures with more points than this draw in two passes (see `RenderPart`). */
export const LAYERED_POINTS = 300;
/** Smaller figures draw in two passes too while a whole draw takes longer than this (ms): a
 * few hundred points with every layer on (labels, comb, samples) would drop frames otherwise. */
export const LAYERED_DRAW_MS = 24;
/** …but only figures of at least this many points. */
export const LAYERED_MIN_POINTS = 64;

const now = () => globalThis.performance?.now() ?? Date.now();

export class FigureView {
  readonly #root: HTMLElement;
  readonly #canvas: HTMLCanvasElement;
  readonly #width: number;
  readonly #height: number;
  readonly #state: (viewport: Viewport) => RenderState;
  readonly #onError: (e: unknown) => void;
  #viewport: Viewport;
  /** The world window shown; undefined: the design area. */
  #window: ViewWindow | undefined;
  #theme: Theme = LIGHT_THEME;
  #overlay: readonly OverlayPath[] | null = null;
  #overlayDrawn: OverlayPath[] | null = null;
  #frame = 0;
  readonly #settledWaiters: (() => void)[] = [];
  #destroyed = false;
  /** Draw in two passes: a kept bitmap of what is static, then the rest over it each frame. */
  layered = false;
  /** Bumped by every change the static pass shows. */
  #version = 0;
  #hot: Hot | undefined;
  readonly #static: StaticPass;
  /** Whether the canvas shows a drawing of the figure (one made before the current state). */
  #drawn = false;
  /** What the last two whole draws (or static passes) took (ms). */
  #drawMs = [0, 0];
  /** Static passes finished when `#drawMs` was last updated. */
  #builds = 0;

  /**
   * @param state the render state for a viewport (asked for at each draw)
   * @param onError a drawing error (the figure shows it)
   */
  constructor(
    root: HTMLElement,
    canvas: HTMLCanvasElement,
    size: { width: number; height: number },
    state: (viewport: Viewport) => RenderState,
    onError: (e: unknown) => void,
  ) {
    this.#root = root;
    this.#canvas = canvas;
    this.#width = size.width;
    this.#height = size.height;
    this.#state = state;
    this.#onError = onError;
    this.#viewport = new Viewport({ worldWidth: size.width, worldHeight: size.height });
    this.#static = new StaticPass(root.ownerDocument);
  }

  get viewport(): Viewport {
    return this.#viewport;
  }
  get theme(): Theme {
    return this.#theme;
  }

  /** The host's overlay with its colours resolved (for the renderer). */
  get overlay(): OverlayPath[] | null {
    return this.#overlayDrawn;
  }
  /** Sets the overlay to draw (validated paths) and resolves its colours. */
  setOverlay(overlay: readonly OverlayPath[] | null): void {
    const before = this.#overlayDrawn;
    this.#overlay = overlay;
    this.#resolveOverlay();
    // The overlay is part of the dynamic pass (panels change it on every step of a drag).
    if (!sameOverlay(before, this.#overlayDrawn)) this.requestRedraw();
  }

  /** Re-reads the theme from the computed style of the figure (light/dark defaults without one), and the overlay's colours. */
  readTheme(): void {
    const before = JSON.stringify(this.#theme);
    this.#readThemeOnly();
    this.#resolveOverlay();
    // A resize reads the theme too: the kept static pass holds while the colours are the same.
    if (JSON.stringify(this.#theme) !== before) this.#version += 1;
  }

  #resolveOverlay(): void {
    const overlay = this.#overlay;
    this.#overlayDrawn = overlay
      ? resolveOverlay(overlay, this.#theme, () => this.#computedStyle())
      : null;
  }

  #readThemeOnly(): void {
    const view = this.#root.ownerDocument.defaultView;
    // Printed on paper: the light defaults, whatever the screen's scheme.
    const dark =
      (view?.matchMedia?.("(prefers-color-scheme: dark)")?.matches ?? false) &&
      !view?.matchMedia?.("print")?.matches;
    try {
      this.#theme = view
        ? readTheme(view.getComputedStyle(this.#root), dark)
        : dark
          ? DARK_THEME
          : LIGHT_THEME;
    } catch {
      this.#theme = dark ? DARK_THEME : LIGHT_THEME;
    }
  }

  /** The computed style of the figure, for colours that are not theme names. */
  #computedStyle(): Pick<CSSStyleDeclaration, "getPropertyValue"> | undefined {
    return this.#root.ownerDocument.defaultView?.getComputedStyle(this.#root);
  }

  /**
   * Fits the canvas to the figure's width and the device pixel ratio and draws at once (resizing
   * clears the canvas). Returns whether the scale changed (handles must move).
   */
  layout(): boolean {
    if (this.#destroyed) return false;
    const view = this.#root.ownerDocument.defaultView;
    const dpr = view?.devicePixelRatio || 1;
    const measured = this.#root.clientWidth;
    const cssWidth = measured > 0 ? measured : this.#viewport.cssWidth || this.#width;
    const vp = Viewport.fit(this.#width, this.#height, cssWidth, dpr, this.#window);
    const old = this.#viewport;
    this.#viewport = vp;
    const canvas = this.#canvas;
    if (canvas.width !== vp.backingWidth || canvas.height !== vp.backingHeight) {
      canvas.width = vp.backingWidth;
      canvas.height = vp.backingHeight;
      this.#drawn = false; // resizing clears the canvas
    }
    canvas.style.width = `${vp.cssWidth}px`;
    canvas.style.height = `${vp.cssHeight}px`;
    // Sliced: a big figure shows its old static pass (scaled) until the new one is drawn.
    this.draw(true);
    return old.scale !== vp.scale || old.originX !== vp.originX || old.originY !== vp.originY;
  }

  /** Shows another window of the world (undefined: the design area); call `layout()` after. */
  setWindow(window: ViewWindow | undefined): void {
    this.#window = window;
  }

  /**
   * Whether a figure of `points` points should draw in two passes: a big one always, a smaller
   * one while its drawing is slow (its last whole draw or static pass), if it is the notes'
   * `uniform` cubic curve (whose drags redraw only the moved point's segments).
   */
  wantsLayers(points: number, uniform: boolean): boolean {
    if (points > LAYERED_POINTS) return true;
    // The lower of the last two draws (a first draw pays for compiling the code), and never
    // for a lesson's few points: their labels follow a dragged point only in one pass.
    const slow = Math.min(...this.#drawMs) > LAYERED_DRAW_MS;
    return uniform && points >= LAYERED_MIN_POINTS && slow;
  }

  /** The point being moved, and the segments it shapes, if any. */
  get hot(): Hot | undefined {
    return this.#hot;
  }

  /** The point now being moved (its segments are drawn each frame, the rest is kept), or none. */
  setHot(hot: Hot | undefined): void {
    this.#hot = hot;
    this.invalidate();
  }

  /** Something the static pass shows changed: draw it again at the next frame. */
  invalidate(): void {
    this.#version += 1;
    this.requestRedraw();
  }

  /**
   * Resolves once the canvas shows the current state: no draw is scheduled and no static pass is
   * being built (a big figure's new picture takes a few frames). At once if that is so already.
   */
  settled(): Promise<void> {
    if (this.#isSettled()) return Promise.resolve();
    return new Promise((resolve) => this.#settledWaiters.push(resolve));
  }

  #isSettled(): boolean {
    return this.#destroyed || (this.#drawn && !this.#frame && !this.#static.pending);
  }

  #notifySettled(): void {
    if (this.#settledWaiters.length === 0 || !this.#isSettled()) return;
    const waiters = this.#settledWaiters.splice(0);
    for (const resolve of waiters) resolve();
  }

  /** Schedules one draw on the next animation frame (calls within a frame coalesce). */
  requestRedraw(): void {
    if (this.#frame || this.#destroyed) return;
    const raf =
      globalThis.requestAnimationFrame ??
      ((cb: FrameRequestCallback) => setTimeout(() => cb(0), 16));
    this.#frame = raf(() => this.draw(true)) as number;
  }

  /**
   * Draws now (and drops a scheduled draw). `sliced` (the animation frames): a big figure's
   * new static pass may take a few frames, showing the old one meanwhile, or for its first
   * picture what the canvas shows (see `StaticPass`); unsliced, it is drawn at once.
   */
  draw(sliced = false): void {
    this.#cancelFrame();
    if (this.#destroyed) return;
    const ctx = this.#canvas.getContext("2d");
    if (!ctx) {
      this.#drawn = true; // nothing can be drawn: no one waits for it
      this.#notifySettled();
      return;
    }
    try {
      if (this.layered && typeof ctx.drawImage === "function") this.#drawLayered(ctx, sliced);
      else {
        this.#static.clear();
        ctx.setTransform(...this.#viewport.backingTransform());
        const start = now();
        renderFigure(ctx, this.#state(this.#viewport), this.#theme);
        this.#drawMs = [this.#drawMs[1], now() - start];
        this.#drawn = true;
      }
    } catch (e) {
      this.#onError(e);
    }
    this.#notifySettled();
  }

  /** The static pass from the kept bitmap (drawn again if anything changed), the dynamic pass over it. */
  #drawLayered(ctx: CanvasRenderingContext2D, sliced: boolean): void {
    const vp = this.#viewport;
    const state = this.#state(vp);
    const hot = this.#hot ?? { segments: new Set<number>() };
    // The canvas keeps what it shows until the new static pass is ready: the old picture, or
    // nothing yet for a big figure's first one, which is built in slices too (so that no first
    // draw of ten thousand points is one long task; `drawn()` resolves when it is shown).
    const bitmap = this.#static.bitmap(vp, this.#version, hot, () => state, this.#theme, sliced);
    if (this.#static.pending) this.requestRedraw();
    else if (this.#static.builds !== this.#builds) {
      this.#builds = this.#static.builds;
      this.#drawMs = [this.#drawMs[1], this.#static.lastBuildMs];
    }
    if (!bitmap) return;
    this.#drawn = true;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(bitmap.canvas, 0, 0, vp.backingWidth, vp.backingHeight);
    ctx.setTransform(...vp.backingTransform());
    // What the bitmap shown leaves out, the point moved now and the segment hovered.
    const hovered = state.hover?.kind === "segment" ? [state.hover.index] : [];
    const segments = new Set([...bitmap.hot.segments, ...hot.segments, ...hovered]);
    const dynamic = { point: hot.point ?? bitmap.hot.point, segments };
    renderFigure(ctx, { ...state, part: { kind: "dynamic", hot: dynamic } }, this.#theme);
  }

  /**
   * Watches the host's size, the colour scheme and the device pixel ratio (zoom, another screen)
   * until `signal` aborts or the view is destroyed.
   */
  observe(
    host: HTMLElement,
    signal: AbortSignal,
    on: { resize(): void; scheme(): void; dpr(): void },
  ): void {
    if (typeof ResizeObserver !== "undefined") {
      const observer = new ResizeObserver(() => on.resize());
      observer.observe(host);
      signal.addEventListener("abort", () => observer.disconnect(), { once: true });
    }
    const view = this.#root.ownerDocument.defaultView;
    if (!view?.matchMedia) return;
    // A window whose document is gone (a removed iframe) answers null (#20).
    view.matchMedia("(prefers-color-scheme: dark)")?.addEventListener("change", on.scheme, {
      signal,
    });
    const watchDpr = () => {
      if (this.#destroyed) return;
      view.matchMedia(`(resolution: ${view.devicePixelRatio || 1}dppx)`)?.addEventListener(
        "change",
        () => {
          on.dpr();
          watchDpr();
        },
        { once: true, signal },
      );
    };
    watchDpr();
  }

  destroy(): void {
    this.#destroyed = true;
    this.#cancelFrame();
    this.#notifySettled();
  }

  #cancelFrame(): void {
    if (this.#frame) (globalThis.cancelAnimationFrame ?? clearTimeout)(this.#frame);
    this.#frame = 0;
  }
}
