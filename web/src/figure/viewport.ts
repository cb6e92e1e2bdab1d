/**
 * World ↔ screen mapping. World = the figure's design-size pixels; screen = CSS pixels of the
 * canvas; backing = device pixels of the canvas' backing store (screen × devicePixelRatio).
 * The mapping is a uniform scale (no offset): the figure keeps its aspect ratio and fills the
 * container's width.
 * @module
 */
import {
  DESIGN_HEIGHT,
  DESIGN_WIDTH,
  type ScreenPoint,
  screenPoint,
  type WorldPoint,
} from "../model.js";

/** Parameters of a {@link Viewport}. */
export interface ViewportInit {
  /** Design size in world units. */
  worldWidth: number;
  worldHeight: number;
  /** Displayed width of the canvas in CSS pixels (default: the world width, scale 1). */
  cssWidth?: number;
  /** Device pixels per CSS pixel (default 1). */
  dpr?: number;
}

function positive(value: number | undefined, fallback: number): number {
  return typeof value === "number" && Number.isFinite(value) && value > 0 ? value : fallback;
}

/** An immutable world ↔ screen mapping. */
export class Viewport {
  readonly worldWidth: number;
  readonly worldHeight: number;
  /** CSS pixels per world unit. */
  readonly scale: number;
  /** Device pixels per CSS pixel. */
  readonly dpr: number;

  constructor(init: ViewportInit) {
    this.worldWidth = positive(init.worldWidth, DESIGN_WIDTH);
    this.worldHeight = positive(init.worldHeight, DESIGN_HEIGHT);
    const cssWidth = positive(init.cssWidth, this.worldWidth);
    this.scale = cssWidth / this.worldWidth;
    this.dpr = positive(init.dpr, 1);
  }

  /** The viewport that shows a world of the given size in a container `containerWidth` CSS px wide. */
  static fit(worldWidth: number, worldHeight: number, containerWidth: number, dpr = 1): Viewport {
    return new Viewport({ worldWidth, worldHeight, cssWidth: containerWidth, dpr });
  }

  /** Displayed size of the canvas in CSS pixels (the height keeps the aspect ratio). */
  get cssWidth(): number {
    return this.worldWidth * this.scale;
  }
  get cssHeight(): number {
    return this.worldHeight * this.scale;
  }
  /** Size of the canvas backing store in device pixels (integers, at least 1). */
  get backingWidth(): number {
    return Math.max(1, Math.round(this.cssWidth * this.dpr));
  }
  get backingHeight(): number {
    return Math.max(1, Math.round(this.cssHeight * this.dpr));
  }

  /** World → screen (CSS px). */
  toScreen(p: WorldPoint): ScreenPoint {
    return screenPoint(p.x * this.scale, p.y * this.scale);
  }
  /** Screen (CSS px) → world. */
  toWorld(p: ScreenPoint): WorldPoint {
    return { x: p.x / this.scale, y: p.y / this.scale };
  }
  /** A screen length (CSS px) in world units. */
  lengthToWorld(cssPixels: number): number {
    return cssPixels / this.scale;
  }
  /** A world length in CSS px. */
  lengthToScreen(worldUnits: number): number {
    return worldUnits * this.scale;
  }
  /** Whether a world point lies within the design area. */
  contains(p: WorldPoint): boolean {
    return p.x >= 0 && p.y >= 0 && p.x <= this.worldWidth && p.y <= this.worldHeight;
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
  /** Clamps a world point into the design area. */
  clamp(p: WorldPoint): WorldPoint {
    return {
      x: Math.min(this.worldWidth, Math.max(0, p.x)),
      y: Math.min(this.worldHeight, Math.max(0, p.y)),
    };
  }
  /** The canvas transform that lets a renderer draw in CSS px onto the backing store. */
  backingTransform(): [number, number, number, number, number, number] {
    const sx = this.backingWidth / this.cssWidth;
    const sy = this.backingHeight / this.cssHeight;
    return [sx, 0, 0, sy, 0, 0];
  }
  /** A copy with another displayed width and/or dpr. */
  with(changes: { cssWidth?: number; dpr?: number }): Viewport {
    return new Viewport({
      worldWidth: this.worldWidth,
      worldHeight: this.worldHeight,
      cssWidth: changes.cssWidth ?? this.cssWidth,
      dpr: changes.dpr ?? this.dpr,
    });
  }
}
