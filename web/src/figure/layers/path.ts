/**
 * The renderer's path helpers: every polyline and every dot goes through these, so that mapping
 * world → screen, culling and clipping happen in one place.
 *
 * World → screen is (p − origin) · scale: the viewport's window (Fit to view) moves the origin.
 *
 * Invariants: nothing farther than {@link SAFE_EXTENT} CSS px from the canvas is handed to the
 * drawing context (a line to a point near ±1e300 is clipped to the canvas first: huge canvas
 * coordinates can take the renderer process down); pieces wholly outside the canvas by more than
 * {@link CULL_MARGIN} are skipped. Everything on the canvas is drawn exactly as given.
 * @module
 */
import type { DrawingContext } from "../context.js";
import type { Viewport } from "../viewport.js";

/** Geometry this far (CSS px) outside the canvas is still drawn (line caps, joins, dots). */
export const CULL_MARGIN = 64;
/** Coordinates within this distance (CSS px) of the canvas go to the context unchanged. */
export const SAFE_EXTENT = 1e6;

/** The rectangle geometry is culled and clipped to, in CSS px. */
export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The canvas of `vp` grown by `margin` on every side. */
export function viewBox(vp: Viewport, margin = CULL_MARGIN): Box {
  return { x0: -margin, y0: -margin, x1: vp.cssWidth + margin, y1: vp.cssHeight + margin };
}

function inside(b: Box, x: number, y: number): boolean {
  return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1;
}

/**
 * The part of the line segment (ax, ay)–(bx, by) inside `b` as parameters [t0, t1] ⊆ [0, 1]
 * (Liang–Barsky), or undefined when it misses the box.
 */
export function clipSegment(
  b: Box,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): [number, number] | undefined {
  let t0 = 0;
  let t1 = 1;
  const dx = bx - ax;
  const dy = by - ay;
  for (const [p, q] of [
    [-dx, ax - b.x0],
    [dx, b.x1 - ax],
    [-dy, ay - b.y0],
    [dy, b.y1 - ay],
  ]) {
    if (p === 0) {
      if (q < 0) return undefined;
      continue;
    }
    const r = q / p;
    if (p < 0) {
      if (r > t1) return undefined;
      if (r > t0) t0 = r;
    } else {
      if (r < t0) return undefined;
      if (r < t1) t1 = r;
    }
  }
  return [t0, t1];
}

/**
 * A pen that draws line segments in screen coordinates onto a path: segments off the canvas are
 * skipped (lifting the pen), segments reaching far off it are clipped to it.
 */
export class Pen {
  readonly #ctx: DrawingContext;
  readonly #cull: Box;
  readonly #safe: Box;
  /** Whether the path's current point is the end of the last segment drawn. */
  down = false;
  /** Whether a segment was skipped or clipped since {@link reset}. */
  broken = false;

  constructor(ctx: DrawingContext, vp: Viewport) {
    this.#ctx = ctx;
    this.#cull = viewBox(vp);
    this.#safe = viewBox(vp, SAFE_EXTENT);
  }

  reset(): void {
    this.down = false;
    this.broken = false;
  }

  /** Whether the box of these screen coordinates `[x, y, …]` touches the canvas (with the margin). */
  touches(xs: readonly number[]): boolean {
    const c = this.#cull;
    let minX = Number.POSITIVE_INFINITY;
    let minY = Number.POSITIVE_INFINITY;
    let maxX = Number.NEGATIVE_INFINITY;
    let maxY = Number.NEGATIVE_INFINITY;
    for (let j = 0; j + 1 < xs.length; j += 2) {
      minX = Math.min(minX, xs[j]);
      maxX = Math.max(maxX, xs[j]);
      minY = Math.min(minY, xs[j + 1]);
      maxY = Math.max(maxY, xs[j + 1]);
    }
    return maxX >= c.x0 && minX <= c.x1 && maxY >= c.y0 && minY <= c.y1;
  }

  /** Whether these screen coordinates may go to the context as they are. */
  safe(xs: readonly number[]): boolean {
    for (let j = 0; j + 1 < xs.length; j += 2)
      if (!inside(this.#safe, xs[j], xs[j + 1])) return false;
    return true;
  }

  /** Starts a path at (x, y) if it is on the canvas (a lone point). */
  start(x: number, y: number): void {
    if (!inside(this.#cull, x, y)) return;
    this.#ctx.moveTo(x, y);
    this.down = true;
  }

  /** The segment (ax, ay)–(bx, by), continuing the path when the pen is down at (ax, ay). */
  segment(ax: number, ay: number, bx: number, by: number): void {
    const ctx = this.#ctx;
    const cull = this.#cull;
    if (inside(cull, ax, ay) && inside(cull, bx, by)) {
      if (!this.down) ctx.moveTo(ax, ay);
      ctx.lineTo(bx, by);
      this.down = true;
      return;
    }
    const t = clipSegment(cull, ax, ay, bx, by);
    if (!t) {
      this.down = false;
      this.broken = true;
      return;
    }
    if (this.safe([ax, ay, bx, by])) {
      if (!this.down) ctx.moveTo(ax, ay);
      ctx.lineTo(bx, by);
      this.down = true;
      return;
    }
    const [t0, t1] = t;
    const dx = bx - ax;
    const dy = by - ay;
    if (t0 > 0 || !this.down) ctx.moveTo(ax + t0 * dx, ay + t0 * dy);
    ctx.lineTo(ax + t1 * dx, ay + t1 * dy);
    this.down = t1 === 1;
    this.broken = true;
  }
}

/**
 * Adds the polyline through interleaved world coordinates `[x₀, y₀, x₁, y₁, …]` to the current
 * path, mapped to screen by `vp` (culled and clipped, see the module); `closed` joins the last
 * point to the first; edges j (from point j) for which `skip(j)` holds are left out. Does not
 * begin, stroke or fill the path.
 */
export function tracePolyline(
  ctx: DrawingContext,
  vp: Viewport,
  flat: ArrayLike<number>,
  closed = false,
  skip?: (edge: number) => boolean,
): void {
  const s = vp.scale;
  const ox = vp.originX;
  const oy = vp.originY;
  const x = (j: number) => (flat[2 * j] - ox) * s;
  const y = (j: number) => (flat[2 * j + 1] - oy) * s;
  const n = Math.floor(flat.length / 2);
  if (n === 0) return;
  const pen = new Pen(ctx, vp);
  if (n === 1) {
    pen.start(x(0), y(0));
    return;
  }
  for (let j = 0; j + 1 < n; j++) {
    if (skip?.(j)) {
      pen.down = false;
      pen.broken = true;
      continue;
    }
    pen.segment(x(j), y(j), x(j + 1), y(j + 1));
  }
  if (!closed || skip?.(n - 1)) return;
  if (!pen.broken) ctx.closePath();
  else pen.segment(x(n - 1), y(n - 1), x(0), y(0));
}

/**
 * Adds the closed polygon through interleaved world coordinates to the path, for filling: as it
 * is when it lies near the canvas, clipped to the canvas (Sutherland–Hodgman) when it reaches far
 * off it, nothing when it is wholly off the canvas.
 */
export function tracePolygon(ctx: DrawingContext, vp: Viewport, flat: ArrayLike<number>): void {
  const s = vp.scale;
  const origin = [vp.originX, vp.originY];
  let xs: number[] = Array.from(flat, (v, i) => (v - origin[i % 2]) * s);
  const pen = new Pen(ctx, vp);
  if (xs.length < 2 || !pen.touches(xs)) return;
  if (!pen.safe(xs)) xs = clipPolygon(xs, viewBox(vp));
  if (xs.length < 2) return;
  ctx.moveTo(xs[0], xs[1]);
  for (let j = 2; j + 1 < xs.length; j += 2) ctx.lineTo(xs[j], xs[j + 1]);
  ctx.closePath();
}

/** The polygon `[x, y, …]` clipped to the box (Sutherland–Hodgman, one edge of the box at a time). */
export function clipPolygon(xs: readonly number[], b: Box): number[] {
  const edges: [(x: number, y: number) => number][] = [
    [(x) => x - b.x0],
    [(x) => b.x1 - x],
    [(_, y) => y - b.y0],
    [(_, y) => b.y1 - y],
  ];
  let out = [...xs];
  for (const [d] of edges) {
    const input = out;
    out = [];
    const n = input.length / 2;
    for (let j = 0; j < n; j++) {
      const ax = input[2 * j];
      const ay = input[2 * j + 1];
      const bx = input[(2 * j + 2) % input.length];
      const by = input[(2 * j + 3) % input.length];
      const da = d(ax, ay);
      const db = d(bx, by);
      if (da >= 0) out.push(ax, ay);
      if (da >= 0 !== db >= 0) {
        const t = da / (da - db);
        out.push(ax + t * (bx - ax), ay + t * (by - ay));
      }
    }
    if (out.length === 0) break;
  }
  return out;
}

/** How a path is stroked. */
export interface StrokeStyle {
  color: string;
  width: number;
  /** Dash pattern in CSS px; solid if absent. */
  dash?: readonly number[];
  alpha?: number;
}

/** Strokes the current path; a dash or alpha is reset afterwards. */
export function strokePath(ctx: DrawingContext, style: StrokeStyle): void {
  if (style.dash) ctx.setLineDash([...style.dash]);
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width;
  if (style.alpha !== undefined) ctx.globalAlpha = style.alpha;
  ctx.stroke();
  if (style.dash) ctx.setLineDash([]);
  if (style.alpha !== undefined) ctx.globalAlpha = 1;
}

/** Strokes the current path solid, with butt caps and bevel joins (a 1-px line: fast to draw). */
export function strokeThin(ctx: DrawingContext, style: StrokeStyle): void {
  ctx.save();
  ctx.lineCap = "butt";
  ctx.lineJoin = "bevel";
  strokePath(ctx, { ...style, dash: undefined });
  ctx.restore();
}

/** A new path holding the polyline through interleaved world coordinates, stroked. */
export function strokePolyline(
  ctx: DrawingContext,
  vp: Viewport,
  flat: ArrayLike<number>,
  style: StrokeStyle,
  closed = false,
): void {
  ctx.beginPath();
  tracePolyline(ctx, vp, flat, closed);
  strokePath(ctx, style);
}

/** A disc of radius r around (x, y), filled with `fill` and outlined in `stroke`. */
export function outlinedDisc(
  ctx: DrawingContext,
  x: number,
  y: number,
  r: number,
  style: { fill: string; stroke: string; width: number },
): void {
  circle(ctx, x, y, r);
  ctx.fillStyle = style.fill;
  ctx.fill();
  ctx.strokeStyle = style.stroke;
  ctx.lineWidth = style.width;
  ctx.stroke();
}

/** A new path holding the circle of radius r around the screen point (x, y) (fill or stroke it). */
export function circle(ctx: DrawingContext, x: number, y: number, r: number): void {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
}

/**
 * Fills a disc of radius r at each screen point `at(j)`, j < count, a few dozen to a path: the discs off
 * the canvas, and those for which `at` gives undefined, are left out.
 */
export function fillDots(
  ctx: DrawingContext,
  vp: Viewport,
  count: number,
  at: (j: number) => { x: number; y: number } | undefined,
  r: number,
  color: string,
): void {
  ctx.fillStyle = color;
  // In paths of at most DOTS_PER_PATH dots: one path of thousands of overlapping circles costs
  // the rasterizer about twice as much as the same circles in small paths.
  let inPath = 0;
  for (let j = 0; j < count; j++) {
    const p = at(j);
    if (!p || !vp.showsScreenPoint(p, r)) continue;
    if (inPath === 0) ctx.beginPath();
    ctx.moveTo(p.x + r, p.y);
    ctx.arc(p.x, p.y, r, 0, 2 * Math.PI);
    if (++inPath === DOTS_PER_PATH) {
      ctx.fill();
      inPath = 0;
    }
  }
  if (inPath > 0) ctx.fill();
}

/** At most this many dots are filled as one path (see `fillDots`). */
export const DOTS_PER_PATH = 64;
