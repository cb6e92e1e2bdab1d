/**
 * A small function plotter for the blending-function panel. It draws onto an injected context (a
 * canvas 2D context in the page, a recording context in unit tests) and computes nothing about
 * B-splines: the values come from `blendingFunctions` / `curve.basisFunction` (wasm).
 * @module
 */
import type { DrawingContext } from "../../figure/index.js";

export interface PlotSeries {
  /** Values at x = x0 + j·(x1 − x0)/(values.length − 1), or at `xs[j]`; NaN breaks the line. */
  values: ArrayLike<number>;
  /** The x of each value, when they are not evenly spaced from x0 to x1. */
  xs?: ArrayLike<number>;
  x0: number;
  x1: number;
  color: string;
  dash?: number[];
  width?: number;
  label?: string;
  /** Value at the cursor (a dot is drawn there when given). */
  cursorValue?: number;
  /** Text drawn above the series' highest value (e.g. "P₃" on its basis function). */
  peakLabel?: string;
}

export interface PlotTheme {
  background: string;
  axis: string;
  grid: string;
  text: string;
  cursor: string;
}

export interface PlotOptions {
  width: number;
  height: number;
  xMin: number;
  xMax: number;
  yMax: number;
  series: PlotSeries[];
  xTicks: { value: number; label: string }[];
  yTicks?: number[];
  cursor?: number;
  theme: PlotTheme;
  /** Legend entries drawn in the top-left corner, in order. */
  legend?: boolean;
  /** How the y ticks are written (the page's language); `String` by default. */
  formatY?: (value: number) => string;
}

export const PLOT_MARGIN = { left: 40, right: 10, top: 12, bottom: 24 } as const;
/** Extra room above the plot for the legend row. */
export const LEGEND_HEIGHT = 18;

/** Maps plot coordinates to context coordinates. */
export function plotScales(
  o: Pick<PlotOptions, "width" | "height" | "xMin" | "xMax" | "yMax" | "legend">,
) {
  const top = PLOT_MARGIN.top + (o.legend ? LEGEND_HEIGHT : 0);
  const w = o.width - PLOT_MARGIN.left - PLOT_MARGIN.right;
  const h = o.height - top - PLOT_MARGIN.bottom;
  const span = o.xMax - o.xMin || 1;
  return {
    x: (v: number) => PLOT_MARGIN.left + ((v - o.xMin) / span) * w,
    y: (v: number) => top + h - (v / (o.yMax || 1)) * h,
  };
}

type Scales = ReturnType<typeof plotScales>;

/** The x of value j of a series. */
function seriesX(s: PlotSeries, j: number): number {
  if (s.xs) return s.xs[j];
  const n = s.values.length;
  return n === 1 ? s.x0 : s.x0 + ((s.x1 - s.x0) * j) / (n - 1);
}

function drawGrid(ctx: DrawingContext, o: PlotOptions, { x, y }: Scales): void {
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.strokeStyle = o.theme.grid;
  ctx.fillStyle = o.theme.text;
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (const v of o.yTicks ?? [0, 0.5, 1]) {
    ctx.beginPath();
    ctx.moveTo(x(o.xMin), y(v));
    ctx.lineTo(x(o.xMax), y(v));
    ctx.stroke();
    ctx.fillText((o.formatY ?? String)(v), PLOT_MARGIN.left - 4, y(v));
  }
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  for (const t of o.xTicks) {
    ctx.beginPath();
    ctx.moveTo(x(t.value), y(0));
    ctx.lineTo(x(t.value), y(o.yMax));
    ctx.stroke();
    ctx.fillText(t.label, x(t.value), y(0) + 4);
  }
  ctx.strokeStyle = o.theme.axis;
  ctx.beginPath();
  ctx.moveTo(x(o.xMin), y(0));
  ctx.lineTo(x(o.xMax), y(0));
  ctx.stroke();
}

/** Each series as one polyline, then the peak labels. */
function drawSeries(ctx: DrawingContext, o: PlotOptions, { x, y }: Scales): void {
  for (const s of o.series) {
    const n = s.values.length;
    if (n === 0) continue;
    ctx.strokeStyle = s.color;
    ctx.lineWidth = s.width ?? 2;
    ctx.setLineDash(s.dash ?? []);
    ctx.beginPath();
    let open = false;
    for (let j = 0; j < n; j++) {
      const v = s.values[j];
      if (Number.isNaN(v)) open = false;
      else if (!open) {
        ctx.moveTo(x(seriesX(s, j)), y(v));
        open = true;
      } else ctx.lineTo(x(seriesX(s, j)), y(v));
    }
    ctx.stroke();
  }
  ctx.setLineDash([]);
  ctx.textAlign = "center";
  ctx.textBaseline = "bottom";
  for (const s of o.series) {
    const n = s.values.length;
    if (!s.peakLabel || n === 0) continue;
    let best = 0;
    for (let j = 1; j < n; j++) if (s.values[j] > s.values[best]) best = j;
    ctx.fillStyle = s.color;
    ctx.fillText(s.peakLabel, x(seriesX(s, best)), y(s.values[best]) - 3);
  }
}

/** The cursor with a dot on every series that has a value there. */
function drawCursor(ctx: DrawingContext, o: PlotOptions, { x, y }: Scales, cursor: number): void {
  ctx.strokeStyle = o.theme.cursor;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(x(cursor), y(0));
  ctx.lineTo(x(cursor), y(o.yMax));
  ctx.stroke();
  for (const s of o.series) {
    if (s.cursorValue === undefined) continue;
    ctx.fillStyle = s.color;
    ctx.beginPath();
    ctx.arc(x(cursor), y(s.cursorValue), 4, 0, 2 * Math.PI);
    ctx.fill();
  }
}

function drawLegend(ctx: DrawingContext, o: PlotOptions): void {
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  let lx = PLOT_MARGIN.left + 6;
  const ly = 6 + LEGEND_HEIGHT / 2;
  for (const s of o.series) {
    if (!s.label) continue;
    ctx.strokeStyle = s.color;
    ctx.lineWidth = s.width ?? 2;
    ctx.setLineDash(s.dash ?? []);
    ctx.beginPath();
    ctx.moveTo(lx, ly);
    ctx.lineTo(lx + 16, ly);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = o.theme.text;
    ctx.fillText(s.label, lx + 20, ly);
    lx += 20 + s.label.length * 6.5 + 12;
  }
}

/** Draws the plot: grid and axes, the series with their peak labels, the cursor, the legend. */
export function drawPlot(ctx: DrawingContext, o: PlotOptions): void {
  const scales = plotScales(o);
  ctx.save();
  ctx.fillStyle = o.theme.background;
  ctx.fillRect(0, 0, o.width, o.height);
  ctx.font = "11px system-ui, sans-serif";
  drawGrid(ctx, o, scales);
  drawSeries(ctx, o, scales);
  if (o.cursor !== undefined) drawCursor(ctx, o, scales, o.cursor);
  if (o.legend) drawLegend(ctx, o);
  ctx.restore();
}

/** A plot canvas's CSS box as the observer last saw it, and what redraws the plot. */
interface WatchedCanvas {
  width: number;
  height: number;
  redraw: (() => void) | undefined;
}

const watched = new WeakMap<Element, WatchedCanvas>();
let sizeObserver: ResizeObserver | undefined;

/** Records the new boxes, then redraws each plot whose canvas changed size (once, if visible). */
function boxesChanged(entries: ResizeObserverEntry[]): void {
  const redraws = new Set<() => void>();
  for (const entry of entries) {
    const canvas = watched.get(entry.target);
    const { width, height } = entry.contentRect;
    if (!canvas || (width === canvas.width && height === canvas.height)) continue;
    canvas.width = width;
    canvas.height = height;
    if (canvas.redraw && width > 0) redraws.add(canvas.redraw);
  }
  for (const redraw of redraws) redraw();
}

function watch(canvas: HTMLCanvasElement): WatchedCanvas {
  let box = watched.get(canvas);
  if (!box) {
    box = { width: canvas.clientWidth, height: canvas.clientHeight, redraw: undefined };
    watched.set(canvas, box);
    sizeObserver ??= new ResizeObserver(boxesChanged);
    sizeObserver.observe(canvas);
  }
  return box;
}

/**
 * Keeps `canvas`'s CSS size with a ResizeObserver and calls `redraw` when it changes (not while
 * it is hidden). The panels draw their plots each frame while a point is dragged, right after
 * changing their text: reading `clientWidth` there would force a layout of the whole page every
 * frame, so {@link preparePlotCanvas} reads the size kept here instead.
 */
export function watchPlotSize(canvas: HTMLCanvasElement, redraw: () => void): void {
  watch(canvas).redraw = redraw;
}

/**
 * Sizes `canvas`'s bitmap to its CSS width (at least 200, 320 while it has none) and `height`
 * (default: its CSS height, 160 while it has none) at the device pixel ratio, and returns its
 * context scaled to CSS pixels with that size; undefined without a 2D context. The CSS size is
 * the one {@link watchPlotSize} keeps (read once, the first time, if nobody watches it yet).
 */
export function preparePlotCanvas(
  canvas: HTMLCanvasElement,
  height?: number,
): { ctx: CanvasRenderingContext2D; w: number; h: number } | undefined {
  const box = watch(canvas);
  const w = Math.max(200, Math.round(box.width || 320));
  const h = height ?? Math.round(box.height || 160);
  const dpr = globalThis.devicePixelRatio || 1;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext("2d");
  if (!ctx) return undefined;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { ctx, w, h };
}
