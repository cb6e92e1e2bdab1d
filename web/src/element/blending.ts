/**
 * The small blending-function panel of `<bspline-demo blending>`: the four uniform cubic blending
 * functions B_{i−3}(t) … B_i(t) on t ∈ [0, 1], a cursor at the current t, and the weight each of
 * the segment's four control points gets there. (The demo has its own, bigger panel.)
 * @module
 */
import { blendingTable } from "../curve/blending-table.js";
import { blendingFunctions } from "../curve/bspline-curve.js";
import { pointLabel } from "../figure/index.js";
import { type Translator, translator } from "../i18n/index.js";
import { BLENDING_FUNCTIONS } from "../model/model.js";

const SAMPLES = 64;

/** Colours and font the panel draws with. */
export interface PanelTheme {
  text: string;
  axis: string;
  font: string;
  /** One colour per blending function, B_{i−3} first. */
  colours: [string, string, string, string];
}

/** Where the cursor is: local t and the indices of the four control points it weights. */
export interface PanelState {
  t: number;
  indices: [number, number, number, number] | null;
}

/** Where the plot goes in a panel of cssWidth × cssHeight, and its scales. */
interface PanelBox {
  left: number;
  right: number;
  top: number;
  bottom: number;
  px(t: number): number;
  py(b: number): number;
}

function panelBox(cssWidth: number, cssHeight: number): PanelBox {
  const legendWidth = Math.min(120, cssWidth * 0.35);
  const left = 30;
  const right = cssWidth - legendWidth - 8;
  const top = 10;
  const bottom = cssHeight - 18;
  const yMax = 0.72;
  return {
    left,
    right,
    top,
    bottom,
    px: (tt) => left + tt * (right - left),
    py: (b) => bottom - (b / yMax) * (bottom - top),
  };
}

/** Axes, with ticks at 1/6 and 2/3 (the values of the notes' "pulls 4 times as hard"). */
function drawAxes(ctx: CanvasRenderingContext2D, box: PanelBox, theme: PanelTheme): void {
  const { left, right, top, bottom, px, py } = box;
  ctx.strokeStyle = theme.axis;
  ctx.fillStyle = theme.text;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(left, top);
  ctx.lineTo(left, bottom);
  ctx.lineTo(right, bottom);
  ctx.stroke();
  ctx.textBaseline = "middle";
  ctx.textAlign = "right";
  for (const [value, label] of [
    [0, "0"],
    [1 / 6, "⅙"],
    [2 / 3, "⅔"],
  ] as const) {
    ctx.fillText(label, left - 5, py(value));
    if (value > 0) {
      ctx.globalAlpha = 0.25;
      ctx.beginPath();
      ctx.moveTo(left, py(value));
      ctx.lineTo(right, py(value));
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
  }
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  ctx.fillText("0", px(0), bottom + 3);
  ctx.fillText("1", px(1), bottom + 3);
  ctx.fillText("t", (px(0) + px(1)) / 2, bottom + 3);
}

/** The four functions. */
function drawFunctions(ctx: CanvasRenderingContext2D, box: PanelBox, theme: PanelTheme): void {
  const rows = blendingTable(SAMPLES);
  ctx.lineWidth = 2;
  for (let j = 0; j < 4; j++) {
    ctx.strokeStyle = theme.colours[j];
    ctx.beginPath();
    for (let s = 0; s <= SAMPLES; s++) {
      const x = box.px(s / SAMPLES);
      const y = box.py(rows[j][s]);
      if (s === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
}

/** The cursor at t and the four weights on it. */
function drawCursor(
  ctx: CanvasRenderingContext2D,
  box: PanelBox,
  theme: PanelTheme,
  t: number,
  weights: readonly number[],
): void {
  const { px, py } = box;
  ctx.strokeStyle = theme.text;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(px(t), box.top);
  ctx.lineTo(px(t), box.bottom);
  ctx.stroke();
  ctx.setLineDash([]);
  for (let j = 0; j < 4; j++) {
    ctx.fillStyle = theme.colours[j];
    ctx.beginPath();
    ctx.arc(px(t), py(weights[j]), 3.5, 0, Math.PI * 2);
    ctx.fill();
  }
}

/** Which control point each function weights, and by how much. */
function drawLegend(
  ctx: CanvasRenderingContext2D,
  box: PanelBox,
  theme: PanelTheme,
  indices: PanelState["indices"],
  weights: readonly number[],
  t: Translator,
): void {
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  const lineHeight = (box.bottom - box.top) / 4;
  for (let j = 0; j < 4; j++) {
    const y = box.top + lineHeight * (j + 0.5);
    const x = box.right + 14;
    ctx.fillStyle = theme.colours[j];
    ctx.fillRect(x, y - 1.5, 12, 3);
    ctx.fillStyle = theme.text;
    const who = indices ? pointLabel(indices[j]) : `P${BLENDING_FUNCTIONS[j].point}`;
    ctx.fillText(`${who}  ${t.num(weights[j], 2)}`, x + 17, y);
  }
}

/** Draws the panel onto a canvas, scaled for devicePixelRatio. */
export class BlendingPanel {
  readonly canvas: HTMLCanvasElement;
  #state: PanelState = { t: 0, indices: null };
  #theme: PanelTheme;
  #t: Translator;
  #frame = 0;
  #resize: ResizeObserver | undefined;
  /**
   * The canvas's CSS size as the observer last reported it: the panel draws whenever the cursor
   * moves, and reading `clientWidth` then would force a layout of the page each time.
   */
  #cssSize: { width: number; height: number } | undefined;

  constructor(canvas: HTMLCanvasElement, theme: PanelTheme, t: Translator = translator("en")) {
    this.canvas = canvas;
    this.#theme = theme;
    this.#t = t;
    canvas.setAttribute("role", "img");
    if (typeof ResizeObserver !== "undefined") {
      this.#resize = new ResizeObserver((entries) => {
        const { width, height } = entries[entries.length - 1].contentRect;
        this.#cssSize = { width, height };
        this.requestDraw();
      });
      this.#resize.observe(canvas);
    }
    this.requestDraw();
  }

  set theme(theme: PanelTheme) {
    this.#theme = theme;
    this.requestDraw();
  }

  /** The language of the legend's numbers and of the accessible name. */
  set t(t: Translator) {
    this.#t = t;
    this.requestDraw();
  }

  /** Moves the cursor. */
  update(state: PanelState): void {
    this.#state = { t: Math.min(1, Math.max(0, state.t)), indices: state.indices };
    this.requestDraw();
  }

  /** Schedules one draw in the next animation frame. */
  requestDraw(): void {
    if (this.#frame) return;
    this.#frame = requestAnimationFrame(() => {
      this.#frame = 0;
      this.draw();
    });
  }

  /** Draws now. */
  draw(): void {
    const { canvas } = this;
    const { width: cssWidth, height: cssHeight } = this.#cssSize ?? {
      width: canvas.clientWidth,
      height: canvas.clientHeight,
    };
    if (cssWidth === 0 || cssHeight === 0) return;
    const dpr = globalThis.devicePixelRatio || 1;
    const w = Math.round(cssWidth * dpr);
    const h = Math.round(cssHeight * dpr);
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    const ctx = canvas.getContext("2d");
    if (!ctx) return;
    const { t, indices } = this.#state;
    const weights = blendingFunctions(t);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssWidth, cssHeight); // transparent: the page shows through
    ctx.font = this.#theme.font;
    const box = panelBox(cssWidth, cssHeight);
    drawAxes(ctx, box, this.#theme);
    drawFunctions(ctx, box, this.#theme);
    drawCursor(ctx, box, this.#theme, t, weights);
    drawLegend(ctx, box, this.#theme, indices, weights, this.#t);
    canvas.setAttribute("aria-label", describeWeights(t, indices, weights, this.#t));
  }

  /** Stops observing the canvas. */
  destroy(): void {
    this.#resize?.disconnect();
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#frame = 0;
  }
}

/** The panel's accessible name: "Blending functions at t = 0.25: P1 0.42, P2 0.56, …". */
export function describeWeights(
  t: number,
  indices: readonly number[] | null,
  weights: readonly number[],
  say: Translator = translator("en"),
): string {
  const parts = weights.map((w, j) => `${indices ? `P${indices[j]}` : `B${j}`} ${say.num(w, 2)}`);
  return say("element.blendingWeights", { t: say.num(t, 2), weights: parts.join(", ") });
}
