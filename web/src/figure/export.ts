/**
 * Exports of a figure: SVG (the same renderer drawing onto an SVG-building context) and PNG (onto
 * an offscreen canvas at a chosen scale).
 * @module
 */
import type { RenderState } from "./render.js";
import { renderFigure } from "./render.js";
import { SvgContext } from "./svg-context.js";
import type { Theme } from "./theme.js";
import { Viewport, type ViewWindow } from "./viewport.js";

/** What an export draws: the design size, the theme, the render state for a viewport, a title. */
export interface ExportSource {
  width: number;
  height: number;
  theme: Theme;
  state(viewport: Viewport): RenderState;
  title: string;
  /** The world window the figure shows (default: the design area), so that exports match it. */
  window?: ViewWindow;
}

/** The figure as an SVG document at its design size. */
export function figureToSVG(source: ExportSource): string {
  const { width, height } = source;
  const svg = new SvgContext(width, height);
  renderFigure(
    svg,
    source.state(new Viewport({ worldWidth: width, worldHeight: height, window: source.window })),
    source.theme,
  );
  return svg.toString(source.title);
}

/** The figure as a PNG at `scale` × the design size, drawn on a canvas of `doc`. */
export function figureToPNG(source: ExportSource, doc: Document, scale: number): Promise<Blob> {
  if (typeof scale !== "number" || !Number.isFinite(scale) || scale <= 0 || scale > 16) {
    return Promise.reject(new RangeError(`scale must be in (0, 16], got ${String(scale)}`));
  }
  const vp = new Viewport({
    worldWidth: source.width,
    worldHeight: source.height,
    dpr: scale,
    window: source.window,
  });
  const canvas = doc.createElement("canvas");
  canvas.width = vp.backingWidth;
  canvas.height = vp.backingHeight;
  const ctx = canvas.getContext("2d");
  if (!ctx) return Promise.reject(new Error("no 2D canvas context available"));
  ctx.setTransform(...vp.backingTransform());
  try {
    renderFigure(ctx, source.state(vp), source.theme);
  } catch (e) {
    return Promise.reject(e);
  }
  return new Promise((resolve, reject) =>
    canvas.toBlob(
      (blob) => (blob ? resolve(blob) : reject(new Error("PNG encoding failed"))),
      "image/png",
    ),
  );
}
