/**
 * World ↔ screen mapping. World = the figure's design-size pixels; screen = CSS pixels of the
 * canvas; backing = device pixels of the canvas' backing store (screen × devicePixelRatio).
 * The mapping is a uniform scale: the figure keeps its aspect ratio and fills the container's
 * width. It shows a window of the world: the design area by default, or another rectangle of
 * the same aspect ratio ("Fit to view" after points went outside, see {@link fitWindow}).
 * @module
 */
import {
  DESIGN_HEIGHT,
  DESIGN_WIDTH,
  type ScreenPoint,
  screenPoint,
  type WorldPoint,
} from "../model/model.js";

/** Parameters of a {@link Viewport}. */
export interface ViewportInit {
  /** Design size in world units. */
  worldWidth: number;
  worldHeight: number;
  /** Displayed width of the canvas in CSS pixels (default: the world width, scale 1). */
  cssWidth?: number;
  /** Device pixels per CSS pixel (default 1). */
  dpr?: number;
  /** The world window shown (default: the design area). Its height follows the aspect ratio. */
  window?: ViewWindow;
}

/** A window of the world: its top-left corner and its width (world units). */
export interface ViewWindow {
  readonly x: number;
  readonly y: number;
  readonly width: number;
}

/** The design area as a window. */
export function designWindow(worldWidth: number): ViewWindow {
  return { x: 0, y: 0, width: worldWidth };
}

/**
 * The window that shows every point with a margin (a fraction of the size), keeping the aspect
 * ratio worldWidth : worldHeight and centred on the points' bounding box; the design area itself
 * when the points fit into it (so that "fit" never zooms in past the figure's own scale).
 */
export function fitWindow(
  points: readonly WorldPoint[],
  worldWidth: number,
  worldHeight: number,
  margin = 0.08,
): ViewWindow {
  const inside = points.every(
    (p) => p.x >= 0 && p.y >= 0 && p.x <= worldWidth && p.y <= worldHeight,
  );
  if (points.length === 0 || inside) return designWindow(worldWidth);
  let minX = 0;
  let minY = 0;
  let maxX = worldWidth;
  let maxY = worldHeight;
  for (const p of points) {
    minX = Math.min(minX, p.x);
    minY = Math.min(minY, p.y);
    maxX = Math.max(maxX, p.x);
    maxY = Math.max(maxY, p.y);
  }
  const aspect = worldWidth / worldHeight;
  const w = maxX - minX;
  const h = maxY - minY;
  const width = Math.max(w, h * aspect) * (1 + 2 * margin);
  const height = width / aspect;
  return { x: (minX + maxX) / 2 - width / 2, y: (minY + maxY) / 2 - height / 2, width };
}

function positive(value: number | undefined, fallback: number): number {
  return typeof value === "number" && Number.isFinite(value) && value > 0 ? value : fallback;
}

/** An immutable world ↔ screen mapping. */
/**
 * The largest canvas backing store that every current browser draws: 16,384 device pixels a side
 * and 16,777,216 in all (Safari's area limit; Chromium and Firefox allow more). A larger canvas
 * stays blank, so the viewport reduces its backing store to fit.
 */
export const MAX_BACKING_SIDE = 16_384;
export const MAX_BACKING_AREA = 16_777_216;

/** Device pixels of a side: rounded at full resolution, rounded down when reduced (to stay within
 * the limits). */
function backingPixels(devicePixels: number, reduction: number): number {
  return Math.max(
    1,
    reduction < 1 ? Math.floor(devicePixels * reduction) : Math.round(devicePixels),
  );
}

export class Viewport {
  readonly worldWidth: number;
  readonly worldHeight: number;
  /** CSS pixels per world unit. */
  readonly scale: number;
  /** Device pixels per CSS pixel. */
  readonly dpr: number;
  /** The world window shown. */
  readonly window: ViewWindow;
  readonly #cssWidth: number;

  constructor(init: ViewportInit) {
    this.worldWidth = positive(init.worldWidth, DESIGN_WIDTH);
    this.worldHeight = positive(init.worldHeight, DESIGN_HEIGHT);
    const cssWidth = positive(init.cssWidth, this.worldWidth);
    const w = init.window;
    this.window =
      w && Number.isFinite(w.x) && Number.isFinite(w.y) && positive(w.width, 0) > 0
        ? { x: w.x, y: w.y, width: w.width }
        : designWindow(this.worldWidth);
    this.#cssWidth = cssWidth;
    this.scale = cssWidth / this.window.width;
    this.dpr = positive(init.dpr, 1);
  }

  /** The viewport that shows a world of the given size in a container `containerWidth` CSS px wide. */
  static fit(
    worldWidth: number,
    worldHeight: number,
    containerWidth: number,
    dpr = 1,
    window?: ViewWindow,
  ): Viewport {
    return new Viewport({ worldWidth, worldHeight, cssWidth: containerWidth, dpr, window });
  }

  /** The world x and y at the canvas' top-left corner. */
  get originX(): number {
    return this.window.x;
  }
  get originY(): number {
    return this.window.y;
  }
  /** Whether the window is the design area (nothing fitted). */
  get isDesignWindow(): boolean {
    return this.window.x === 0 && this.window.y === 0 && this.window.width === this.worldWidth;
  }

  /** Displayed size of the canvas in CSS pixels (the height keeps the aspect ratio). */
  get cssWidth(): number {
    return this.#cssWidth;
  }
  get cssHeight(): number {
    return (this.#cssWidth * this.worldHeight) / this.worldWidth;
  }
  /**
   * How much the backing store is reduced from `css size × dpr` so that every browser draws it
   * ({@link MAX_BACKING_SIDE}, {@link MAX_BACKING_AREA}): 1 when it fits, else below 1 (the
   * figure is drawn at that fraction of the device's resolution instead of not at all).
   */
  get backingReduction(): number {
    const w = this.cssWidth * this.dpr;
    const h = this.cssHeight * this.dpr;
    return Math.min(
      1,
      MAX_BACKING_SIDE / w,
      MAX_BACKING_SIDE / h,
      Math.sqrt(MAX_BACKING_AREA / (w * h)),
    );
  }
  /** Size of the canvas backing store in device pixels (integers, at least 1, within the limits). */
  get backingWidth(): number {
    return backingPixels(this.cssWidth * this.dpr, this.backingReduction);
  }
  get backingHeight(): number {
    return backingPixels(this.cssHeight * this.dpr, this.backingReduction);
  }

  /** World → screen (CSS px). */
  toScreen(p: WorldPoint): ScreenPoint {
    return screenPoint((p.x - this.window.x) * this.scale, (p.y - this.window.y) * this.scale);
  }
  /** A world x on screen (CSS px), for hot loops over interleaved coordinates. */
  screenX(x: number): number {
    return (x - this.window.x) * this.scale;
  }
  /** A world y on screen (CSS px). */
  screenY(y: number): number {
    return (y - this.window.y) * this.scale;
  }
  /** Screen (CSS px) → world. */
  toWorld(p: ScreenPoint): WorldPoint {
    return { x: p.x / this.scale + this.window.x, y: p.y / this.scale + this.window.y };
  }
  /** A screen length (CSS px) in world units. */
  lengthToWorld(cssPixels: number): number {
    return cssPixels / this.scale;
  }
  /** A world length in CSS px. */
  lengthToScreen(worldUnits: number): number {
    return worldUnits * this.scale;
  }
  /** The world height of the window. */
  get windowHeight(): number {
    return (this.window.width * this.worldHeight) / this.worldWidth;
  }
  /** Whether a world point lies within the window shown (the design area unless fitted). */
  contains(p: WorldPoint): boolean {
    const { x, y, width } = this.window;
    return p.x >= x && p.y >= y && p.x <= x + width && p.y <= y + this.windowHeight;
  }
  /** Whether a screen point lies on the canvas, or within `margin` CSS px of it. */
  showsScreenPoint(p: { x: number; y: number }, margin = 0): boolean {
    return (
      p.x >= -margin &&
      p.y >= -margin &&
      p.x <= this.cssWidth + margin &&
      p.y <= this.cssHeight + margin
    );
  }
  /** Clamps a world point into the window shown (the design area unless fitted). */
  clamp(p: WorldPoint): WorldPoint {
    const { x, y, width } = this.window;
    return {
      x: Math.min(x + width, Math.max(x, p.x)),
      y: Math.min(y + this.windowHeight, Math.max(y, p.y)),
    };
  }
  /** The canvas transform that lets a renderer draw in CSS px onto the backing store. */
  backingTransform(): [number, number, number, number, number, number] {
    const sx = this.backingWidth / this.cssWidth;
    const sy = this.backingHeight / this.cssHeight;
    return [sx, 0, 0, sy, 0, 0];
  }
  /** A copy with another displayed width, dpr and/or window. */
  with(changes: { cssWidth?: number; dpr?: number; window?: ViewWindow }): Viewport {
    return new Viewport({
      worldWidth: this.worldWidth,
      worldHeight: this.worldHeight,
      cssWidth: changes.cssWidth ?? this.cssWidth,
      dpr: changes.dpr ?? this.dpr,
      window: changes.window ?? this.window,
    });
  }
}
