/**
 * The drawing interface the renderer draws onto: the subset of `CanvasRenderingContext2D` it uses,
 * so a real canvas context, the {@link SvgContext} (vector export) and a recording context (unit
 * tests) are interchangeable (d3-shape's idea of an injected context).
 * @module
 */

/** The style properties of a {@link DrawingContext}. */
export interface DrawingStyle {
  strokeStyle: string | CanvasGradient | CanvasPattern;
  fillStyle: string | CanvasGradient | CanvasPattern;
  lineWidth: number;
  lineCap: CanvasLineCap;
  lineJoin: CanvasLineJoin;
  globalAlpha: number;
  font: string;
  textAlign: CanvasTextAlign;
  textBaseline: CanvasTextBaseline;
}

/** The subset of `CanvasRenderingContext2D` used by `renderFigure`. A canvas context satisfies it. */
export interface DrawingContext extends DrawingStyle {
  save(): void;
  restore(): void;
  beginPath(): void;
  closePath(): void;
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  arc(
    x: number,
    y: number,
    radius: number,
    startAngle: number,
    endAngle: number,
    counterclockwise?: boolean,
  ): void;
  rect(x: number, y: number, w: number, h: number): void;
  stroke(): void;
  fill(): void;
  fillRect(x: number, y: number, w: number, h: number): void;
  fillText(text: string, x: number, y: number): void;
  setLineDash(segments: number[]): void;
}
