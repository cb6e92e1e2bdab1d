/**
 * A {@link DrawingContext} that builds SVG markup, so the vector export uses the very renderer
 * that draws the canvas. Only string colours are supported (the renderer uses nothing else).
 * @module
 */
import type { DrawingContext, DrawingStyle } from "./context.js";

/** The context's state: its style properties (colours as strings only) and the dash pattern. */
type GraphicsState = Omit<DrawingStyle, "strokeStyle" | "fillStyle"> & {
  strokeStyle: string;
  fillStyle: string;
  dash: number[];
};

/** Rounds to 2 decimals for compact markup. */
function n(v: number): string {
  const r = Math.round(v * 100) / 100;
  return Object.is(r, -0) ? "0" : String(r);
}

/**
 * Characters XML 1.0 forbids (#20: a caption with \u000B pasted from a word processor made the
 * print copy unparsable): C0 controls but tab, line feed and carriage return; U+FFFE, U+FFFF;
 * lone surrogates.
 */
// biome-ignore lint/suspicious/noControlCharactersInRegex: these are the characters XML forbids.
const NOT_XML = /[\u0000-\u0008\u000B\u000C\u000E-\u001F]|[\uFFFE\uFFFF]|\p{Cs}/gu;

/**
 * Escapes text for an XML text node or attribute value. A character XML cannot hold becomes a
 * space (a control character) or U+FFFD (a lone surrogate, U+FFFE, U+FFFF); U+0000 is dropped.
 */
export function escapeXml(text: string): string {
  return text
    .replace(NOT_XML, (c) => (c === "\u0000" ? "" : c.charCodeAt(0) < 0x20 ? " " : "\uFFFD"))
    .replace(
      /[&<>"']/g,
      (c) => `&${{ "&": "amp", "<": "lt", ">": "gt", '"': "quot", "'": "apos" }[c]};`,
    );
}

/** Splits a CSS font shorthand ("600 13px system-ui") into SVG attributes, best effort. */
function fontAttributes(font: string): string {
  const m =
    /^\s*(?:(italic|oblique)\s+)?(?:(bold|bolder|lighter|[1-9]00|normal)\s+)?(\d+(?:\.\d+)?)px\s*(?:\/\S+\s+)?(.+)$/.exec(
      font,
    );
  if (!m) return ` font-family="sans-serif" font-size="12"`;
  let out = ` font-family="${escapeXml(m[4].trim())}" font-size="${m[3]}"`;
  if (m[1]) out += ` font-style="${m[1]}"`;
  if (m[2] && m[2] !== "normal") out += ` font-weight="${m[2]}"`;
  return out;
}

/** Builds an SVG document from canvas-style drawing calls. */
export class SvgContext implements DrawingContext {
  #state: GraphicsState = {
    strokeStyle: "#000",
    fillStyle: "#000",
    lineWidth: 1,
    lineCap: "butt",
    lineJoin: "miter",
    globalAlpha: 1,
    font: "10px sans-serif",
    textAlign: "start",
    textBaseline: "alphabetic",
    dash: [],
  };
  #stack: GraphicsState[] = [];
  #path = "";
  #elements: string[] = [];
  readonly width: number;
  readonly height: number;

  constructor(width: number, height: number) {
    this.width = width;
    this.height = height;
  }

  get strokeStyle(): string {
    return this.#state.strokeStyle;
  }
  set strokeStyle(v: string | CanvasGradient | CanvasPattern) {
    if (typeof v === "string") this.#state.strokeStyle = v;
  }
  get fillStyle(): string {
    return this.#state.fillStyle;
  }
  set fillStyle(v: string | CanvasGradient | CanvasPattern) {
    if (typeof v === "string") this.#state.fillStyle = v;
  }
  get lineWidth(): number {
    return this.#state.lineWidth;
  }
  set lineWidth(v: number) {
    if (Number.isFinite(v) && v > 0) this.#state.lineWidth = v;
  }
  get lineCap(): CanvasLineCap {
    return this.#state.lineCap;
  }
  set lineCap(v: CanvasLineCap) {
    this.#state.lineCap = v;
  }
  get lineJoin(): CanvasLineJoin {
    return this.#state.lineJoin;
  }
  set lineJoin(v: CanvasLineJoin) {
    this.#state.lineJoin = v;
  }
  get globalAlpha(): number {
    return this.#state.globalAlpha;
  }
  set globalAlpha(v: number) {
    if (Number.isFinite(v) && v >= 0 && v <= 1) this.#state.globalAlpha = v;
  }
  get font(): string {
    return this.#state.font;
  }
  set font(v: string) {
    this.#state.font = v;
  }
  get textAlign(): CanvasTextAlign {
    return this.#state.textAlign;
  }
  set textAlign(v: CanvasTextAlign) {
    this.#state.textAlign = v;
  }
  get textBaseline(): CanvasTextBaseline {
    return this.#state.textBaseline;
  }
  set textBaseline(v: CanvasTextBaseline) {
    this.#state.textBaseline = v;
  }

  save(): void {
    this.#stack.push({ ...this.#state, dash: [...this.#state.dash] });
  }
  restore(): void {
    const s = this.#stack.pop();
    if (s) this.#state = s;
  }
  setLineDash(segments: number[]): void {
    this.#state.dash = segments.filter((v) => Number.isFinite(v) && v >= 0);
  }
  beginPath(): void {
    this.#path = "";
  }
  closePath(): void {
    this.#path += "Z";
  }
  moveTo(x: number, y: number): void {
    this.#path += `M${n(x)} ${n(y)}`;
  }
  lineTo(x: number, y: number): void {
    this.#path += `L${n(x)} ${n(y)}`;
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.#path += `C${n(c1x)} ${n(c1y)} ${n(c2x)} ${n(c2y)} ${n(x)} ${n(y)}`;
  }
  arc(x: number, y: number, r: number, start: number, end: number, ccw = false): void {
    let sweep = ccw ? start - end : end - start;
    const full = sweep >= 2 * Math.PI - 1e-9;
    if (!full) sweep = ((sweep % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    const sx = x + r * Math.cos(start);
    const sy = y + r * Math.sin(start);
    this.#path += `${this.#path ? "L" : "M"}${n(sx)} ${n(sy)}`;
    const flag = ccw ? 0 : 1;
    if (full) {
      const mx = x + r * Math.cos(start + Math.PI);
      const my = y + r * Math.sin(start + Math.PI);
      this.#path += `A${n(r)} ${n(r)} 0 1 ${flag} ${n(mx)} ${n(my)}A${n(r)} ${n(r)} 0 1 ${flag} ${n(sx)} ${n(sy)}`;
    } else {
      const e = ccw ? start - sweep : start + sweep;
      const large = sweep > Math.PI ? 1 : 0;
      this.#path += `A${n(r)} ${n(r)} 0 ${large} ${flag} ${n(x + r * Math.cos(e))} ${n(y + r * Math.sin(e))}`;
    }
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.#path += `M${n(x)} ${n(y)}h${n(w)}v${n(h)}h${n(-w)}Z`;
  }
  #alpha(): string {
    return this.#state.globalAlpha < 1 ? ` opacity="${n(this.#state.globalAlpha)}"` : "";
  }
  stroke(): void {
    if (!this.#path) return;
    const s = this.#state;
    let attrs = ` fill="none" stroke="${escapeXml(s.strokeStyle)}" stroke-width="${n(s.lineWidth)}"`;
    if (s.lineCap !== "butt") attrs += ` stroke-linecap="${s.lineCap}"`;
    if (s.lineJoin !== "miter") attrs += ` stroke-linejoin="${s.lineJoin}"`;
    if (s.dash.length) attrs += ` stroke-dasharray="${s.dash.map(n).join(" ")}"`;
    this.#elements.push(`<path d="${this.#path}"${attrs}${this.#alpha()}/>`);
  }
  fill(): void {
    if (!this.#path) return;
    this.#elements.push(
      `<path d="${this.#path}" fill="${escapeXml(this.#state.fillStyle)}"${this.#alpha()}/>`,
    );
  }
  fillRect(x: number, y: number, w: number, h: number): void {
    this.#elements.push(
      `<rect x="${n(x)}" y="${n(y)}" width="${n(w)}" height="${n(h)}" fill="${escapeXml(this.#state.fillStyle)}"${this.#alpha()}/>`,
    );
  }
  fillText(text: string, x: number, y: number): void {
    const s = this.#state;
    const anchor =
      s.textAlign === "center"
        ? "middle"
        : s.textAlign === "right" || s.textAlign === "end"
          ? "end"
          : "start";
    const baseline =
      s.textBaseline === "middle"
        ? "central"
        : s.textBaseline === "top" || s.textBaseline === "hanging"
          ? "hanging"
          : s.textBaseline === "bottom" || s.textBaseline === "ideographic"
            ? "text-after-edge"
            : "alphabetic";
    this.#elements.push(
      `<text x="${n(x)}" y="${n(y)}" fill="${escapeXml(s.fillStyle)}"${fontAttributes(s.font)} text-anchor="${anchor}" dominant-baseline="${baseline}"${this.#alpha()}>${escapeXml(text)}</text>`,
    );
  }

  /** The SVG document drawn so far. `title` becomes the accessible `<title>`. */
  toString(title?: string): string {
    const head = `<svg xmlns="http://www.w3.org/2000/svg" width="${n(this.width)}" height="${n(this.height)}" viewBox="0 0 ${n(this.width)} ${n(this.height)}"${title ? ' role="img"' : ""}>`;
    const t = title ? `<title>${escapeXml(title)}</title>` : "";
    return `${head}${t}${this.#elements.join("")}</svg>\n`;
  }
}
