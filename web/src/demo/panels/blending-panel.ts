/**
 * The blending-function panel: B_{i−3}…B_i over t ∈ [0, 1] (values from `blendingFunctions`) and every
 * control point's basis function over the whole curve (`curve.basisFunction`), with a cursor at the
 * current parameter. Drawing goes through {@link drawPlot}.
 * @module
 */

import { blendingTable } from "../../curve/blending-table.js";
import { t } from "../../i18n/demo-translator.js";
import type { BSplineCurve } from "../../index.js";
import { BLENDING_FUNCTIONS, subscript } from "../../model/model.js";
import {
  drawPlot,
  type PlotSeries,
  type PlotTheme,
  preparePlotCanvas,
  watchPlotSize,
} from "../maths/plot.js";

export const LOCAL_SAMPLES = 100;
export const BASIS_SAMPLES_PER_SEGMENT = 24;
/** Curves with more points show the four basis functions at the cursor only. */
export const BASIS_PLOT_POINTS = 64;

export interface BlendingView {
  /** Current global parameter u. */
  u: number;
  /** Segment, local t, point indices and weights at u (from curve.weightsAt). */
  at?: { segment: number; t: number; indices: number[]; weights: number[] };
}

export class BlendingPanel {
  readonly #local: HTMLCanvasElement;
  readonly #global: HTMLCanvasElement;
  #basisKey = "";
  /** Basis functions by point index, for the current curve's point count and closedness. */
  #basis = new Map<number, Float64Array>();

  /** `redraw` draws the panel again with the current curve (after a canvas changed size). */
  constructor(local: HTMLCanvasElement, global: HTMLCanvasElement, redraw: () => void) {
    this.#local = local;
    this.#global = global;
    watchPlotSize(local, redraw);
    watchPlotSize(global, redraw);
  }

  static theme(dark: boolean): PlotTheme {
    return dark
      ? {
          background: "#1b1e24",
          axis: "#9aa4af",
          grid: "#2f343c",
          text: "#e6edf3",
          cursor: "#f0f0f0",
        }
      : {
          background: "#ffffff",
          axis: "#57606a",
          grid: "#e4e7eb",
          text: "#1f2328",
          cursor: "#1f2328",
        };
  }

  draw(curve: BSplineCurve | undefined, view: BlendingView, dark: boolean): void {
    const theme = BlendingPanel.theme(dark);
    const colour = (r: number) => (dark ? BLENDING_FUNCTIONS[r].dark : BLENDING_FUNCTIONS[r].light);

    // Local plot.
    const local = preparePlotCanvas(this.#local);
    if (local) {
      const values = blendingTable(LOCAL_SAMPLES);
      const series: PlotSeries[] = values.map((v, r) => ({
        values: v,
        x0: 0,
        x1: 1,
        color: colour(r),
        dash: [...BLENDING_FUNCTIONS[r].dash],
        width: 2.5,
        label: BLENDING_FUNCTIONS[r].name,
        cursorValue: view.at ? view.at.weights[r] : undefined,
      }));
      drawPlot(local.ctx, {
        width: local.w,
        height: local.h,
        xMin: 0,
        xMax: 1,
        yMax: 1,
        yTicks: [0, 1 / 6, 2 / 3, 1].map((v) => Math.round(v * 1000) / 1000),
        xTicks: [0, 0.25, 0.5, 0.75, 1].map((v) => ({ value: v, label: t.short(v) })),
        formatY: (v) => t.short(v, 3),
        series,
        cursor: view.at?.t,
        theme,
        legend: true,
      });
    }

    // Whole-curve plot: one bump per control point.
    const global = preparePlotCanvas(this.#global);
    if (!global) return;
    const segs = curve?.segmentCount ?? 0;
    const series = curve && segs > 0 ? this.#basisSeries(curve, view, colour, theme) : [];
    const ticks = [];
    const every = segs > 12 ? Math.ceil(segs / 12) : 1;
    for (let k = 0; k <= segs; k += every) ticks.push({ value: k, label: `t${subscript(k + 3)}` });
    drawPlot(global.ctx, {
      width: global.w,
      height: global.h,
      xMin: 0,
      xMax: Math.max(1, segs),
      yMax: 0.85,
      yTicks: [0, 2 / 3].map((v) => Math.round(v * 1000) / 1000),
      xTicks: ticks,
      series,
      cursor: segs > 0 ? view.u : undefined,
      theme,
      formatY: (v) => t.short(v, 3),
    });
  }

  /** B_i over the whole curve (computed once per point count and closedness). */
  #basisOf(curve: BSplineCurve, i: number): Float64Array {
    const key = `${curve.pointCount}/${curve.closed}`;
    if (key !== this.#basisKey) {
      this.#basis.clear();
      this.#basisKey = key;
    }
    let values = this.#basis.get(i);
    if (!values) {
      values = curve.basisFunction(i, BASIS_SAMPLES_PER_SEGMENT);
      this.#basis.set(i, values);
    }
    return values;
  }

  /**
   * The whole-curve plot's series: every control point's bump, the four at the cursor in colour
   * (drawn last, on top). A curve of more than {@link BASIS_PLOT_POINTS} points shows only the
   * four, each over the four segments where it is not zero.
   */
  #basisSeries(
    curve: BSplineCurve,
    view: BlendingView,
    colour: (r: number) => string,
    theme: PlotTheme,
  ): PlotSeries[] {
    const segs = curve.segmentCount;
    const active = view.at?.indices ?? [];
    const all = curve.pointCount <= BASIS_PLOT_POINTS;
    const indices = all ? Array.from({ length: curve.pointCount }, (_, i) => i) : [...active];
    const series = indices.map((i): PlotSeries => {
      const r = active.indexOf(i);
      const shown = all
        ? { values: this.#basisOf(curve, i), x0: 0, x1: segs }
        : support(curve, i, this.#basisOf(curve, i));
      return {
        ...shown,
        color: r >= 0 ? colour(r) : theme.axis,
        dash: r >= 0 ? [...BLENDING_FUNCTIONS[r].dash] : [],
        width: r >= 0 ? 2.5 : 1,
        cursorValue: r >= 0 ? view.at?.weights[r] : undefined,
        peakLabel: r >= 0 ? `P${subscript(i)}` : undefined,
      };
    });
    return series.sort((a, b) => (a.width ?? 0) - (b.width ?? 0));
  }
}

/** The samples of B_i where it can be non-zero (segments i − 3 … i of an open curve), or all of them. */
function support(
  curve: BSplineCurve,
  i: number,
  values: Float64Array,
): { values: Float64Array; x0: number; x1: number } {
  const segs = curve.segmentCount;
  const k0 = i - 3;
  const k1 = i;
  if (curve.closed && (k0 < 0 || k1 >= segs)) return { values, x0: 0, x1: segs };
  const from = Math.max(0, k0);
  const to = Math.min(segs - 1, k1) + 1;
  const spp = BASIS_SAMPLES_PER_SEGMENT;
  return { values: values.subarray(from * spp, to * spp + 1), x0: from, x1: to };
}
