/**
 * The knot editor's picture: the basis functions N_{i,p} over the whole knot range (the domain
 * [t_p, t_n] shaded, the cursor at the current u, the selected point's function strong) and,
 * under them, the knots on a number line with their multiplicities. Drawing only: the editor
 * (knot-editor.ts) owns the handles, the keyboard and the pointer.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { subscript } from "../../model/model.js";
import {
  drawPlot,
  PLOT_MARGIN,
  type PlotSeries,
  plotScales,
  preparePlotCanvas,
  watchPlotSize,
} from "../maths/plot.js";
import { isDark } from "../page/theme-choice.js";
import { BlendingPanel } from "../panels/blending-panel.js";
import { fmt } from "../panels/markup.js";
import { type BasisPiece, basisPieces, nonEmptySpans } from "./basis.js";

/** Height of the knot number line under the plot (CSS px). */
export const LINE_HEIGHT = 56;
export const PLOT_HEIGHT = 170;
/** Each function gets its own path and its name (N₃) while there are this many px per function. */
const LABEL_PX = 24;
/** Every function is drawn while each has this many px of the plot's width (else every k-th). */
const PX_PER_FUNCTION = 2;
const MIN_DRAWN = 64;
/** The knots the plot's description and the vector readout list, at most (then "…"). */
const LISTED_KNOTS = 40;

/** The knots as a list, the first and last few of a long vector with "…" between. */
export function knotList(knots: readonly number[], separator: string): string {
  const show = (v: readonly number[]) => v.map((k) => fmt(k, 2)).join(separator);
  if (knots.length <= LISTED_KNOTS) return show(knots);
  const head = knots.slice(0, LISTED_KNOTS - 8);
  const tail = knots.slice(knots.length - 8);
  return `${show(head)}${separator}…${separator}${show(tail)}`;
}

/** What the editor shows and edits. */
export interface KnotModel {
  degree: number;
  /** The full knot vector (explicit, or the default one). */
  knots: readonly number[];
  /** Whether the knots can be changed (open curves of control points). */
  editable: boolean;
  /** The curve's u at the cursor, or undefined. */
  u?: number;
  /** The selected point, whose basis function is drawn strongly. */
  selected?: number;
}

/** Groups of equal knots: [first index, last index]. */
export function knotGroups(knots: readonly number[]): [number, number][] {
  const groups: [number, number][] = [];
  knots.forEach((t, j) => {
    const last = groups[groups.length - 1];
    if (last && knots[last[1]] === t) last[1] = j;
    else groups.push([j, j]);
  });
  return groups;
}

/** The palette of the figure (CSS `--bspline-palette`). */
function palette(): string[] {
  const text = getComputedStyle(document.documentElement).getPropertyValue("--bspline-palette");
  const list = text
    .split(",")
    .map((c) => c.trim())
    .filter(Boolean);
  return list.length ? list : ["#0072b2", "#d55e00", "#009e73", "#cc79a7"];
}

/** Draws the basis functions and the knot line of a {@link KnotModel} on one canvas. */
export class KnotPlot {
  readonly #canvas: HTMLCanvasElement;
  /** The basis functions of the last degree and knots drawn (recomputed when they change). */
  #basisKey = "";
  #basisFull = "";
  #basisKnots: readonly number[] | undefined;
  #basis: BasisPiece[] = [];

  /** `redraw` draws the plot again with the current model (after the canvas changed size). */
  constructor(canvas: HTMLCanvasElement, redraw: () => void) {
    this.#canvas = canvas;
    watchPlotSize(canvas, redraw);
  }

  /**
   * Draws `model` over the knot range `range` (the plot, then the number line); returns the note
   * to show under it ("" or which functions are drawn, when not all of them).
   */
  draw(model: KnotModel, range: readonly [number, number]): string {
    const prepared = preparePlotCanvas(this.#canvas, PLOT_HEIGHT + LINE_HEIGHT);
    if (!prepared) return "";
    const { ctx, w } = prepared;
    const { degree: p, knots } = model;
    const theme = BlendingPanel.theme(isDark());
    const series = this.#series(model, w);
    const [xMin, xMax] = range;
    const distinct = [...new Set(knots)];
    // Room for each tick's label (big knot values are wide).
    const widest = distinct.reduce((m, v) => Math.max(m, fmt(v, 2).length), 1);
    const tickPx = Math.max(48, 7 * widest + 16);
    const step = Math.ceil(distinct.length / Math.max(2, Math.floor(w / tickPx)));
    drawPlot(ctx, {
      width: w,
      height: PLOT_HEIGHT,
      xMin,
      xMax,
      yMax: 1,
      series,
      xTicks: distinct
        .filter((_, j) => j % step === 0)
        .map((v) => ({ value: v, label: fmt(v, 2) })),
      yTicks: [0, 0.5, 1],
      cursor: model.u,
      theme,
    });
    const s = plotScales({ width: w, height: PLOT_HEIGHT, xMin, xMax, yMax: 1 });
    // The domain [t_p, t_n]: where the curve lives.
    const n = knots.length - p - 1;
    ctx.globalAlpha = isDark() ? 0.12 : 0.08;
    ctx.fillStyle = theme.text;
    ctx.fillRect(s.x(knots[p]), s.y(1), s.x(knots[n]) - s.x(knots[p]), s.y(0) - s.y(1));
    ctx.globalAlpha = 1;
    this.#drawLine(ctx, model, range, w, s.x, theme.text, theme.background);
    this.#canvas.setAttribute(
      "aria-label",
      t("advanced.knots.plot", {
        degree: String(p),
        knots: knotList(knots, t("number.listSeparator")),
      }),
    );
    return this.note(model, w);
  }

  /** Which functions are drawn: all, or every `stride`-th and the selected one (#20). */
  static drawn(model: KnotModel, w: number): { stride: number; indices: number[] } {
    const p = model.degree;
    const n = model.knots.length - p - 1;
    const plotWidth = Math.max(1, w - PLOT_MARGIN.left - PLOT_MARGIN.right);
    const most = Math.max(MIN_DRAWN, Math.floor(plotWidth / PX_PER_FUNCTION));
    if (n <= most)
      return { stride: 1, indices: Array.from({ length: Math.max(0, n) }, (_, i) => i) };
    // A multiple of p + 1: the drawn functions never overlap, one curve of the core gives them.
    const stride = (p + 1) * Math.ceil(Math.ceil(n / most) / (p + 1));
    const indices: number[] = [];
    for (let i = 0; i < n; i += stride) indices.push(i);
    const sel = model.selected;
    if (sel !== undefined && sel >= 0 && sel < n && sel % stride !== 0) indices.push(sel);
    return { stride, indices };
  }

  /** The note under the plot when not every function is drawn, else "". */
  note(model: KnotModel, w: number): string {
    const { stride } = KnotPlot.drawn(model, w);
    if (stride === 1) return "";
    const n = model.knots.length - model.degree - 1;
    return t("advanced.knots.some", {
      stride: String(stride),
      count: String(n),
      last: `N${subscript(stride)}`,
    });
  }

  #series(model: KnotModel, w: number): PlotSeries[] {
    const { degree: p, knots } = model;
    const spanCount = nonEmptySpans(knots).length;
    // A few samples per pixel column over the whole plot, 2 … 24 per span: O(n · p) numbers.
    const plotWidth = Math.max(1, w - PLOT_MARGIN.left - PLOT_MARGIN.right);
    const perSpan = Math.max(2, Math.min(24, Math.ceil((3 * plotWidth) / Math.max(1, spanCount))));
    const { stride, indices } = KnotPlot.drawn(model, w);
    const key = `${p}|${perSpan}|${stride}|${indices.length}|${indices[indices.length - 1]}`;
    if (knots !== this.#basisKnots || key !== this.#basisKey) {
      const full = `${key}|${knots.join(",")}`;
      if (full !== this.#basisFull) {
        try {
          this.#basis = basisPieces(knots, p, perSpan, indices);
        } catch {
          this.#basis = [];
        }
        this.#basisFull = full;
      }
      this.#basisKnots = knots;
      this.#basisKey = key;
    }
    const colours = palette();
    // Each function as one polyline over its support (its pieces are in span order).
    const xs = new Map<number, number[]>();
    const ys = new Map<number, number[]>();
    for (const piece of this.#basis) {
      let top = 0;
      for (const v of piece.values) if (v > top) top = v;
      if (!(top > 1e-9)) continue;
      let fx = xs.get(piece.index);
      let fy = ys.get(piece.index);
      if (!fx || !fy) {
        fx = [];
        fy = [];
        xs.set(piece.index, fx);
        ys.set(piece.index, fy);
      }
      const m = piece.values.length - 1;
      for (let k = fx.length ? 1 : 0; k <= m; k++) {
        fx.push(piece.a + ((piece.b - piece.a) * k) / m);
        fy.push(piece.values[k]);
      }
    }
    const labelled = xs.size <= plotWidth / LABEL_PX;
    const series: PlotSeries[] = [];
    // Many functions: one path per colour and width (NaN between functions), not one each.
    const merged = new Map<string, PlotSeries & { xs: number[]; values: number[] }>();
    for (const [i, fx] of xs) {
      const fy = ys.get(i) as number[];
      const strong = model.selected === undefined || model.selected === i;
      const color = colours[Math.floor(i / stride) % colours.length];
      const width = strong ? 2.5 : 1.25;
      if (labelled || model.selected === i) {
        series.push({
          values: fy,
          xs: fx,
          x0: fx[0],
          x1: fx[fx.length - 1],
          color,
          width,
          peakLabel: `N${subscript(i)}`,
        });
        continue;
      }
      const id = `${color}|${width}`;
      let s = merged.get(id);
      if (!s) {
        s = { values: [], xs: [], x0: 0, x1: 1, color, width };
        merged.set(id, s);
      }
      if (s.values.length) {
        s.values.push(Number.NaN);
        s.xs.push(Number.NaN);
      }
      for (let k = 0; k < fx.length; k++) {
        s.xs.push(fx[k]);
        s.values.push(fy[k]);
      }
    }
    // The weak ones under the strong ones, the selected function last (on top).
    return [...[...merged.values()].sort((a, b) => (a.width ?? 0) - (b.width ?? 0)), ...series];
  }

  #drawLine(
    ctx: CanvasRenderingContext2D,
    model: KnotModel,
    range: readonly [number, number],
    w: number,
    x: (v: number) => number,
    text: string,
    background: string,
  ): void {
    const y = PLOT_HEIGHT + 30;
    ctx.fillStyle = background;
    ctx.fillRect(0, PLOT_HEIGHT, w, LINE_HEIGHT);
    ctx.strokeStyle = text;
    ctx.fillStyle = text;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x(range[0]), y);
    ctx.lineTo(x(range[1]), y);
    ctx.stroke();
    ctx.font = "11px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "bottom";
    // The triangles as one path (10,000 knots: one fill, not 10,000).
    const groups = knotGroups(model.knots);
    ctx.beginPath();
    let lastX = Number.NaN;
    let lastM = 0;
    for (const [first, last] of groups) {
      const m = last - first + 1;
      const cx = x(model.knots[first]);
      // Several knots in one pixel column: one triangle stands for them.
      if (Math.abs(cx - lastX) < 0.5 && m <= lastM) continue;
      lastX = cx;
      lastM = m;
      for (let r = 0; r < m; r++) {
        ctx.moveTo(cx, y - 3 - 7 * r);
        ctx.lineTo(cx - 5, y + 5 - 7 * r);
        ctx.lineTo(cx + 5, y + 5 - 7 * r);
        ctx.closePath();
      }
    }
    ctx.fill();
    for (const [first, last] of groups) {
      const m = last - first + 1;
      const cx = x(model.knots[first]);
      if (m > 1) ctx.fillText(`×${m}`, cx, y - 6 - 7 * (m - 1));
    }
  }
}
