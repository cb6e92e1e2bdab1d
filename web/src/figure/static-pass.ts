/**
 * The kept bitmap of a big figure's static pass (see `RenderPart`), built in slices of time: when
 * what it shows changes (a selection, a layer, the theme, a drag that starts or ends), the new
 * bitmap is drawn into a second canvas a few layers per animation frame, each slice flushed to
 * the rasterizer, while the old one stays on screen; then the two swap. So no change makes one
 * long task of drawing ten thousand points: the figure shows the change a few frames later.
 * @module
 */
import type { Frame } from "./layers/frame.js";
import { beginFigure, type Hot, RENDER_LAYERS, type RenderState } from "./render.js";
import type { Theme } from "./theme.js";
import type { Viewport } from "./viewport.js";

/** A slice of a build stops before a layer that would take it past this (ms). */
export const SLICE_MS = 24;
/**
 * After this many builds in a row were given up unfinished (the figure changes faster than a
 * build finishes: a general curve dragged, say), the next is drawn at once, as a whole draw
 * would be, so that the picture catches up.
 */
const ABANDONED_BUILDS = 3;

/** A drawn static pass: its canvas, the version of the figure it shows and the hot part it leaves out. */
export interface StaticBitmap {
  readonly canvas: HTMLCanvasElement;
  readonly version: number;
  readonly hot: Hot;
}

interface Build {
  canvas: HTMLCanvasElement;
  ctx: CanvasRenderingContext2D;
  version: number;
  hot: Hot;
  frame: Frame;
  /** The next layer to draw (an index into RENDER_LAYERS). */
  next: number;
}

const now = () => globalThis.performance?.now() ?? Date.now();

export class StaticPass {
  readonly #doc: Document;
  #front: StaticBitmap | undefined;
  #build: Build | undefined;
  #spare: HTMLCanvasElement | undefined;
  #probe: CanvasRenderingContext2D | null | undefined;
  /** What each layer took the last time it was drawn (ms, flush included). */
  readonly #cost = new Map<string, number>();
  /** Builds given up unfinished in a row (the figure changed again before they were done). */
  #abandoned = 0;
  /** What the last finished build took, all its layers (ms), and how many builds finished. */
  lastBuildMs = 0;
  builds = 0;

  constructor(doc: Document) {
    this.#doc = doc;
  }

  /** Whether a build is under way (its next slice is due at the next frame). */
  get pending(): boolean {
    return this.#build !== undefined;
  }

  /**
   * The bitmap to draw under the dynamic pass for `version`: the kept one if it is current;
   * otherwise, if `sliced`, one more slice of the new one, and while that is not finished the old
   * bitmap (to be drawn scaled to the canvas) or, before the first one, undefined (the canvas
   * keeps what it shows); else the new one, drawn at once.
   */
  bitmap(
    vp: Viewport,
    version: number,
    hot: Hot,
    state: () => RenderState,
    theme: Theme,
    sliced: boolean,
  ): StaticBitmap | undefined {
    const fits = (c: HTMLCanvasElement) =>
      c.width === vp.backingWidth && c.height === vp.backingHeight;
    const front = this.#front;
    if (front && front.version === version && fits(front.canvas)) {
      this.#build = undefined;
      return front;
    }
    let build = this.#build;
    if (!build || build.version !== version || !fits(build.canvas)) {
      if (build && build.next > 0) this.#abandoned += 1;
      build = this.#start(vp, version, hot, state(), theme);
      this.#build = build;
      if (!build) return front;
    }
    // The old bitmap stands in meanwhile, scaled if the canvas was resized; without one (the
    // first picture, or the figure just grew big), what the canvas shows stays.
    const inSlices = sliced && this.#abandoned < ABANDONED_BUILDS;
    if (!this.#run(build, inSlices ? SLICE_MS : Number.POSITIVE_INFINITY)) return front;
    this.#build = undefined;
    this.#abandoned = 0;
    if (front) this.#spare = front.canvas;
    this.#front = { canvas: build.canvas, version: build.version, hot: build.hot };
    return this.#front;
  }

  /** Forgets both bitmaps (the next one is drawn at once). */
  clear(): void {
    this.#front = undefined;
    this.#build = undefined;
  }

  #start(
    vp: Viewport,
    version: number,
    hot: Hot,
    state: RenderState,
    theme: Theme,
  ): Build | undefined {
    const spare = this.#spare;
    this.#spare = undefined;
    const canvas =
      spare && spare !== this.#front?.canvas ? spare : this.#doc.createElement("canvas");
    canvas.width = vp.backingWidth;
    canvas.height = vp.backingHeight;
    const ctx = canvas.getContext("2d");
    if (!ctx) return undefined;
    ctx.setTransform(...vp.backingTransform());
    const part = { kind: "static", hot } as const;
    const frame = beginFigure(ctx, { ...state, hover: null, part }, theme);
    return { canvas, ctx, version, hot, frame, next: 0 };
  }

  /** Draws layers of `build` until done (true) or until the next would pass `budget` ms. */
  #run(build: Build, budget: number): boolean {
    const sliced = Number.isFinite(budget);
    const start = now();
    const first = build.next;
    while (build.next < RENDER_LAYERS.length) {
      const layer = RENDER_LAYERS[build.next];
      const expected = this.#cost.get(layer.name) ?? 0;
      if (sliced && build.next > first && now() - start + expected > budget) return false;
      const t = now();
      layer.draw(build.frame);
      // Rasterize now, not when the bitmap is first drawn (which would be one long task), and
      // so that the cost of the layer (what the next slices plan with) includes it.
      this.#flush(build.canvas);
      this.#cost.set(layer.name, now() - t);
      build.next += 1;
    }
    build.ctx.restore();
    this.builds += 1;
    this.lastBuildMs = 0;
    for (const layer of RENDER_LAYERS) this.lastBuildMs += this.#cost.get(layer.name) ?? 0;
    return true;
  }

  /** Makes the canvas draw what was recorded so far (a snapshot of it into a 1 × 1 canvas). */
  #flush(canvas: HTMLCanvasElement): void {
    if (this.#probe === undefined) {
      const probe = this.#doc.createElement("canvas");
      probe.width = 1;
      probe.height = 1;
      this.#probe = probe.getContext("2d");
    }
    this.#probe?.drawImage(canvas, 0, 0, 1, 1, 0, 0, 1, 1);
  }
}
