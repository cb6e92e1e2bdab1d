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
  type PlotSeries,
  plotScales,
  preparePlotCanvas,
  watchPlotSize,
} from "../maths/plot.js";
import { isDark } from "../page/theme-choice.js";
import { BlendingPanel } from "../panels/blending-panel.js";
import { fmt } from "../panels/markup.js";
import { basisFunctions } from "./basis.js";

/** Height of the knot number line under the plot (CSS px). */
export const LINE_HEIGHT = 56;
export const PLOT_HEIGHT = 170;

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
  #basis: Float64Array[] = [];

  /** `redraw` draws the plot again with the current model (after the canvas changed size). */
  constructor(canvas: HTMLCanvasElement, redraw: () => void) {
    this.#canvas = canvas;
    watchPlotSize(canvas, redraw);
  }

  /** Draws `model` over the knot range `range` (the plot, then the number line). */
  draw(model: KnotModel, range: readonly [number, number]): void {
    const prepared = preparePlotCanvas(this.#canvas, PLOT_HEIGHT + LINE_HEIGHT);
    if (!prepared) return;
    const { ctx, w } = prepared;
    const { degree: p, knots } = model;
    const theme = BlendingPanel.theme(isDark());
    const series = this.#series(model);
    const [xMin, xMax] = range;
    const distinct = [...new Set(knots)];
    const step = Math.ceil(distinct.length / Math.max(2, Math.floor(w / 48)));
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
        knots: knots.map((k) => fmt(k, 2)).join(t("number.listSeparator")),
      }),
    );
  }

  #series(model: KnotModel): PlotSeries[] {
    const { degree: p, knots } = model;
    const key = `${p}|${knots.join(",")}`;
    if (key !== this.#basisKey) {
      try {
        this.#basis = basisFunctions(knots, p);
      } catch {
        this.#basis = [];
      }
      this.#basisKey = key;
    }
    const colours = palette();
    const series: PlotSeries[] = [];
    const spans: [number, number][] = [];
    for (let j = 0; j + 1 < knots.length; j++)
      if (knots[j] < knots[j + 1]) spans.push([knots[j], knots[j + 1]]);
    const per = (this.#basis[0]?.length ?? 0) / 2 - 1;
    const perSpan = spans.length ? per / spans.length : 0;
    this.#basis.forEach((samples, i) => {
      const strong = model.selected === undefined || model.selected === i;
      let peak = { value: -1, span: 0 };
      const own: PlotSeries[] = [];
      spans.forEach(([a, b], k) => {
        const values: number[] = [];
        for (let j = 0; j <= perSpan; j++) values.push(samples[2 * (k * perSpan + j) + 1]);
        const top = Math.max(...values);
        if (!(top > 1e-9)) return;
        if (top > peak.value) peak = { value: top, span: own.length };
        own.push({
          values,
          x0: a,
          x1: b,
          color: colours[i % colours.length],
          width: strong ? 2.5 : 1.25,
        });
      });
      if (own[peak.span]) own[peak.span].peakLabel = `N${subscript(i)}`;
      series.push(...own);
    });
    return series;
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
    for (const [first, last] of knotGroups(model.knots)) {
      const m = last - first + 1;
      const cx = x(model.knots[first]);
      for (let r = 0; r < m; r++) {
        ctx.beginPath();
        ctx.moveTo(cx, y - 3 - 7 * r);
        ctx.lineTo(cx - 5, y + 5 - 7 * r);
        ctx.lineTo(cx + 5, y + 5 - 7 * r);
        ctx.closePath();
        ctx.fill();
      }
      if (m > 1) ctx.fillText(`×${m}`, cx, y - 6 - 7 * (m - 1));
    }
  }
}
