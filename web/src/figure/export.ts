/**
 * Exports of a figure: SVG (the same renderer drawing onto an SVG-building context) and PNG (onto
 * an offscreen canvas at a chosen scale), optionally clean for slides: no selection, hover or
 * overlay, the light theme, a transparent background.
 * @module
 */
import type { RenderState } from "./render.js";
import { renderFigure } from "./render.js";
import { SvgContext } from "./svg-context.js";
import type { Theme } from "./theme.js";
import { Viewport, type ViewWindow } from "./viewport.js";

/** How an export looks (`Figure.toSVG`, `Figure.toPNGBlob`). */
export interface ExportOptions {
  /**
   * Only the figure: no selection (its highlight and hull), no host overlay (such as the demo's
   * affine preview). The hover is never exported. Layers stay as they are shown.
   */
  clean?: boolean;
  /**
   * `"page"` (default): the figure's current colours. `"light"`: the light theme, also on a dark
   * page. `"transparent"`: the light theme with no background (for slides of any colour).
   */
  background?: "page" | "light" | "transparent";
}

/** Whether a CSS hex or rgb() colour is dark (relative luminance below one half); false if unknown. */
export function isDarkColour(colour: string): boolean {
  const c = colour.trim().toLowerCase();
  let rgb: number[] | undefined;
  const hex = /^#([0-9a-f]{3}|[0-9a-f]{6})$/.exec(c);
  if (hex) {
    const h = hex[1].length === 3 ? [...hex[1]].map((d) => d + d).join("") : hex[1];
    rgb = [0, 2, 4].map((i) => Number.parseInt(h.slice(i, i + 2), 16));
  } else {
    const m = /^rgba?\(\s*([\d.]+)[,\s]+([\d.]+)[,\s]+([\d.]+)/.exec(c);
    if (m) rgb = [m[1], m[2], m[3]].map(Number);
  }
  if (!rgb) return false;
  const [r, g, b] = rgb.map((v) => {
    const s = v / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b < 0.5;
}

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

/** The class of the print copy (styles.ts shows it, and hides the canvas, in print only). */
export const PRINT_COPY_CLASS = "bspline-figure__print";

/**
 * Puts `svg` (an SVG document from {@link figureToSVG}) into `root` as its print copy, replacing
 * an earlier one; `undefined` removes it. Parsed as XML and imported: no markup is injected as
 * HTML, and the SVG uses presentation attributes only, so a strict CSP allows it.
 */
export function showPrintCopy(
  root: HTMLElement,
  svg: string | undefined,
  sketch?: PrintSketch,
): void {
  root.querySelector(`:scope > .${PRINT_COPY_CLASS}`)?.remove();
  if (svg === undefined) return;
  const doc = root.ownerDocument;
  const parsed = new DOMParser().parseFromString(svg, "image/svg+xml").documentElement;
  if (parsed.nodeName !== "svg") return;
  const copy = doc.importNode(parsed, true) as unknown as SVGSVGElement;
  copy.classList.add(PRINT_COPY_CLASS);
  copy.setAttribute("aria-hidden", "true");
  copy.removeAttribute("width");
  copy.removeAttribute("height");
  if (sketch) {
    // Over the background, under everything else (the polygon, the points, the labels).
    const path = doc.createElementNS(SVG_NS, "path");
    path.setAttribute("d", sketch.d);
    path.setAttribute("fill", "none");
    path.setAttribute("stroke", sketch.stroke);
    path.setAttribute("stroke-width", String(sketch.width));
    path.setAttribute("stroke-linecap", "round");
    path.setAttribute("data-sketch", "");
    const first = [...copy.children].find((c) => c.localName !== "title" && c.localName !== "rect");
    copy.insertBefore(path, first ?? null);
  }
  root.prepend(copy);
}

const SVG_NS = "http://www.w3.org/2000/svg";

/** The curve of a print copy made before the core loaded: SVG path data and its stroke. */
export interface PrintSketch {
  d: string;
  stroke: string;
  width: number;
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
