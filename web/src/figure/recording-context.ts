/**
 * A {@link DrawingContext} that records every call, with the style in effect, for unit tests
 * (and for hosts' own tests).
 * @module
 */
import type { DrawingContext } from "./context.js";

/** One recorded call, with the drawing state in effect when it was made. */
export interface RecordedCall {
  op: string;
  args: (number | string | boolean | number[])[];
  style: {
    strokeStyle: string;
    fillStyle: string;
    lineWidth: number;
    globalAlpha: number;
    dash: number[];
    font: string;
    textAlign: CanvasTextAlign;
    textBaseline: CanvasTextBaseline;
  };
}

/** Records drawing calls; property assignments are tracked as state (save/restore aware). */
export class RecordingContext implements DrawingContext {
  readonly calls: RecordedCall[] = [];
  strokeStyle: string | CanvasGradient | CanvasPattern = "#000";
  fillStyle: string | CanvasGradient | CanvasPattern = "#000";
  lineWidth = 1;
  lineCap: CanvasLineCap = "butt";
  lineJoin: CanvasLineJoin = "miter";
  globalAlpha = 1;
  font = "10px sans-serif";
  textAlign: CanvasTextAlign = "start";
  textBaseline: CanvasTextBaseline = "alphabetic";
  #dash: number[] = [];
  #saved: Array<Record<string, unknown>> = [];

  #rec(op: string, args: RecordedCall["args"]): void {
    const call: RecordedCall = {
      op,
      args,
      style: {
        strokeStyle: String(this.strokeStyle),
        fillStyle: String(this.fillStyle),
        lineWidth: this.lineWidth,
        globalAlpha: this.globalAlpha,
        dash: [...this.#dash],
        font: this.font,
        textAlign: this.textAlign,
        textBaseline: this.textBaseline,
      },
    };
    this.calls.push(call);
  }
  save(): void {
    this.#saved.push({
      strokeStyle: this.strokeStyle,
      fillStyle: this.fillStyle,
      lineWidth: this.lineWidth,
      lineCap: this.lineCap,
      lineJoin: this.lineJoin,
      globalAlpha: this.globalAlpha,
      font: this.font,
      textAlign: this.textAlign,
      textBaseline: this.textBaseline,
      dash: [...this.#dash],
    });
    this.#rec("save", []);
  }
  restore(): void {
    const s = this.#saved.pop();
    if (s) {
      const { dash, ...rest } = s;
      Object.assign(this, rest);
      this.#dash = dash as number[];
    }
    this.#rec("restore", []);
  }
  setLineDash(segments: number[]): void {
    this.#dash = [...segments];
    this.#rec("setLineDash", [[...segments]]);
  }
  beginPath(): void {
    this.#rec("beginPath", []);
  }
  closePath(): void {
    this.#rec("closePath", []);
  }
  moveTo(x: number, y: number): void {
    this.#rec("moveTo", [x, y]);
  }
  lineTo(x: number, y: number): void {
    this.#rec("lineTo", [x, y]);
  }
  bezierCurveTo(a: number, b: number, c: number, d: number, x: number, y: number): void {
    this.#rec("bezierCurveTo", [a, b, c, d, x, y]);
  }
  arc(x: number, y: number, r: number, s: number, e: number, ccw = false): void {
    this.#rec("arc", [x, y, r, s, e, ccw]);
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.#rec("rect", [x, y, w, h]);
  }
  stroke(): void {
    this.#rec("stroke", []);
  }
  fill(): void {
    this.#rec("fill", []);
  }
  fillRect(x: number, y: number, w: number, h: number): void {
    this.#rec("fillRect", [x, y, w, h]);
  }
  fillText(text: string, x: number, y: number): void {
    this.#rec("fillText", [text, x, y]);
  }

  /** Calls with the given op. */
  ops(op: string): RecordedCall[] {
    return this.calls.filter((c) => c.op === op);
  }
  /** Every text drawn, in order. */
  texts(): string[] {
    return this.ops("fillText").map((c) => String(c.args[0]));
  }
}
