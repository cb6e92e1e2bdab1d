/**
 * A small function plotter for the blending-function panel. It draws onto an injected context (a
 * canvas 2D context in the page, a recording context in unit tests) and computes nothing about
 * B-splines: the values come from `blendingFunctions` / `curve.basisFunction` (wasm).
 * @module
 */

/** The part of CanvasRenderingContext2D the plotter uses. */
export interface PlotContext {
  strokeStyle: string | CanvasGradient | CanvasPattern;
  fillStyle: string | CanvasGradient | CanvasPattern;
  lineWidth: number;
  font: string;
  textAlign: CanvasTextAlign;
  textBaseline: CanvasTextBaseline;
  save(): void;
  restore(): void;
  fillRect(x: number, y: number, w: number, h: number): void;
  beginPath(): void;
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  arc(x: number, y: number, r: number, a0: number, a1: number): void;
  fill(): void;
  stroke(): void;
  setLineDash(segments: number[]): void;
  fillText(text: string, x: number, y: number): void;
}

export interface PlotSeries {
  /** Values at x = x0 + j·(x1 − x0)/(values.length − 1). */
  values: ArrayLike<number>;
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

export function drawPlot(ctx: PlotContext, o: PlotOptions): void {
  const { x, y } = plotScales(o);
  ctx.save();
  ctx.fillStyle = o.theme.background;
  ctx.fillRect(0, 0, o.width, o.height);
  ctx.font = "11px system-ui, sans-serif";

  // Grid and axes.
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
    ctx.fillText(String(v), PLOT_MARGIN.left - 4, y(v));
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

  // Curves.
  for (const s of o.series) {
    const n = s.values.length;
    if (n === 0) continue;
    ctx.strokeStyle = s.color;
    ctx.lineWidth = s.width ?? 2;
    ctx.setLineDash(s.dash ?? []);
    ctx.beginPath();
    for (let j = 0; j < n; j++) {
      const xv = n === 1 ? s.x0 : s.x0 + ((s.x1 - s.x0) * j) / (n - 1);
      if (j === 0) ctx.moveTo(x(xv), y(s.values[j]));
      else ctx.lineTo(x(xv), y(s.values[j]));
    }
    ctx.stroke();
  }
  ctx.setLineDash([]);

  // Peak labels.
  ctx.textAlign = "center";
  ctx.textBaseline = "bottom";
  for (const s of o.series) {
    const n = s.values.length;
    if (!s.peakLabel || n === 0) continue;
    let best = 0;
    for (let j = 1; j < n; j++) if (s.values[j] > s.values[best]) best = j;
    const xv = n === 1 ? s.x0 : s.x0 + ((s.x1 - s.x0) * best) / (n - 1);
    ctx.fillStyle = s.color;
    ctx.fillText(s.peakLabel, x(xv), y(s.values[best]) - 3);
  }

  // Cursor with a dot on every series that has a value there.
  if (o.cursor !== undefined) {
    ctx.strokeStyle = o.theme.cursor;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x(o.cursor), y(0));
    ctx.lineTo(x(o.cursor), y(o.yMax));
    ctx.stroke();
    for (const s of o.series) {
      if (s.cursorValue === undefined) continue;
      ctx.fillStyle = s.color;
      ctx.beginPath();
      ctx.arc(x(o.cursor), y(s.cursorValue), 4, 0, 2 * Math.PI);
      ctx.fill();
    }
  }

  if (o.legend) {
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    let lx = PLOT_MARGIN.left + 6;
    for (const s of o.series) {
      if (!s.label) continue;
      ctx.strokeStyle = s.color;
      ctx.lineWidth = s.width ?? 2;
      ctx.setLineDash(s.dash ?? []);
      ctx.beginPath();
      ctx.moveTo(lx, 6 + LEGEND_HEIGHT / 2);
      ctx.lineTo(lx + 16, 6 + LEGEND_HEIGHT / 2);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = o.theme.text;
      ctx.fillText(s.label, lx + 20, 6 + LEGEND_HEIGHT / 2);
      lx += 20 + s.label.length * 6.5 + 12;
    }
  }
  ctx.restore();
}
