/**
 * A tiny greedy label placer: labels are placed in priority order at the first candidate position
 * whose (estimated) box does not collide with anything placed or blocked before; low-priority
 * labels that fit nowhere are skipped, "forced" ones take the least-overlapping candidate.
 *
 * Text widths are *estimated* from the font size (the drawing contexts have no `measureText`, and
 * the canvas and the SVG export must make the same choices), generously, so that a real font
 * rarely exceeds the box.
 * @module
 */

/** An axis-aligned rectangle in screen (CSS px) coordinates. */
export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** A candidate position: the box is centred at (x, y). */
export interface Candidate {
  x: number;
  y: number;
}

/** A placed label: draw it with `textAlign = "center"`, `textBaseline = "middle"` at (x, y). */
export interface PlacedLabel {
  text: string;
  x: number;
  y: number;
  box: Rect;
}

/** Estimated width of `text` at `fontSize` px: ≈ 0.6 em per character (subscripts included). */
export function textWidth(text: string, fontSize: number): number {
  let w = 0;
  for (const c of text) w += c === " " ? 0.3 : c === "." || c === "," ? 0.32 : 0.6;
  return w * fontSize;
}

/** Estimated height of a line of text at `fontSize` px. */
export function textHeight(fontSize: number): number {
  return Math.ceil(fontSize * 1.2);
}

/** The font size in px of a CSS font shorthand ("600 13px system-ui" → 13); 13 if none. */
export function fontSizeOf(font: string): number {
  const m = /(\d+(?:\.\d+)?)px/.exec(font);
  return m ? Number(m[1]) : 13;
}

/** Overlaps up to this area (px²) count as none: touching boxes and rounding errors. */
const TOLERANCE = 0.5;

/** Area of the intersection of a and b (0 if they do not overlap). */
export function overlapArea(a: Rect, b: Rect): number {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

/** The box of `text` centred at (x, y). */
export function boxAt(text: string, x: number, y: number, fontSize: number): Rect {
  const w = textWidth(text, fontSize);
  const h = textHeight(fontSize);
  return { x: x - w / 2, y: y - h / 2, w, h };
}

/**
 * Candidate centres for a label of size w × h next to an anchor at distance `gap`, in direction
 * (dx, dy) first and then turning away from it in steps of 45° (8 candidates in all). The box is
 * pushed out along the direction by its own half extent, so it never covers the anchor.
 */
export function candidatesAround(
  anchor: Candidate,
  dx: number,
  dy: number,
  w: number,
  h: number,
  gap: number,
): Candidate[] {
  const len = Math.hypot(dx, dy);
  const base = len > 1e-9 ? Math.atan2(dy, dx) : -Math.PI / 4; // default: up and to the right
  const out: Candidate[] = [];
  for (const step of [0, 1, -1, 2, -2, 3, -3, 4]) {
    const a = base + (step * Math.PI) / 4;
    const ux = Math.cos(a);
    const uy = Math.sin(a);
    // Distance from the centre of a w × h box to its edge along (ux, uy).
    const half = Math.min(
      Math.abs(ux) > 1e-9 ? w / 2 / Math.abs(ux) : Number.POSITIVE_INFINITY,
      Math.abs(uy) > 1e-9 ? h / 2 / Math.abs(uy) : Number.POSITIVE_INFINITY,
    );
    out.push({ x: anchor.x + ux * (gap + half), y: anchor.y + uy * (gap + half) });
  }
  return out;
}

/** How much worse covering a placed label is than covering a blocked shape (forced labels' choice). */
export const LABEL_WEIGHT = 1000;

/** Side of a cell of the placer's spatial grid, in CSS px. */
const CELL = 32;
/** Rectangles spanning more cells than this are kept in one list that every query checks. */
const MAX_CELLS = 64;

/**
 * Greedy placement with collision rectangles. The reserved rectangles are kept in a uniform grid
 * of {@link CELL}-px cells, so that a query looks only at the rectangles near it: placing n labels
 * among m reserved shapes costs O(n + m) for evenly spread figures, not O(n·m).
 */
export class LabelPlacer {
  readonly #occupied: Rect[] = [];
  readonly #weights: number[] = [];
  readonly #cells = new Map<number, number[]>();
  readonly #large: number[] = [];
  /** Per rectangle, the query that last counted it (so a rectangle in several cells counts once). */
  readonly #seen: number[] = [];
  #query = 0;
  readonly #bounds: Rect | undefined;
  readonly fontSize: number;

  /** @param bounds labels must lie inside (the canvas); `undefined`: anywhere. */
  constructor(fontSize: number, bounds?: Rect) {
    this.fontSize = fontSize;
    this.#bounds = bounds;
  }

  /** Everything blocked or placed so far. */
  get occupied(): readonly Rect[] {
    return this.#occupied;
  }

  /**
   * Reserves a rectangle (a point marker, a caption…): later labels avoid it. `weight` scales
   * what covering it costs a forced label (placed labels weigh {@link LABEL_WEIGHT}).
   */
  block(rect: Rect, weight = 1): void {
    const id = this.#occupied.length;
    this.#occupied.push(rect);
    this.#weights.push(weight);
    this.#seen.push(0);
    const range = cellRange(rect);
    if (!range || range.count > MAX_CELLS) {
      this.#large.push(id);
      return;
    }
    for (let cy = range.y0; cy <= range.y1; cy++) {
      for (let cx = range.x0; cx <= range.x1; cx++) {
        const key = cellKey(cx, cy);
        const list = this.#cells.get(key);
        if (list) list.push(id);
        else this.#cells.set(key, [id]);
      }
    }
  }

  /** Reserves a disc of radius r around (x, y), as its bounding square. */
  blockDisc(x: number, y: number, r: number): void {
    this.block({ x: x - r, y: y - r, w: 2 * r, h: 2 * r });
  }

  /** Weighted overlap of `rect` with what is reserved (and its area outside the bounds, ×{@link LABEL_WEIGHT}). */
  cost(rect: Rect): number {
    const query = ++this.#query;
    let c = 0;
    const count = (id: number) => {
      if (this.#seen[id] === query) return;
      this.#seen[id] = query;
      c += overlapArea(rect, this.#occupied[id]) * this.#weights[id];
    };
    for (const id of this.#large) count(id);
    const range = cellRange(rect);
    if (range && range.count <= MAX_CELLS) {
      for (let cy = range.y0; cy <= range.y1; cy++) {
        for (let cx = range.x0; cx <= range.x1; cx++) {
          const list = this.#cells.get(cellKey(cx, cy));
          if (list) for (const id of list) count(id);
        }
      }
    } else {
      for (let id = 0; id < this.#occupied.length; id++) count(id);
    }
    const b = this.#bounds;
    if (b) c += Math.max(0, rect.w * rect.h - overlapArea(rect, b)) * LABEL_WEIGHT;
    return c;
  }

  /** Whether `rect` is free (inside the bounds, overlapping nothing reserved). */
  fits(rect: Rect): boolean {
    return this.cost(rect) <= TOLERANCE;
  }

  /**
   * Places `text` at the first free candidate and reserves its box. If none is free: returns
   * undefined, or with `force` takes the candidate of least overlap (still reserving it).
   */
  place(text: string, candidates: readonly Candidate[], force = false): PlacedLabel | undefined {
    let best: PlacedLabel | undefined;
    let bestCost = Number.POSITIVE_INFINITY;
    for (const c of candidates) {
      const box = boxAt(text, c.x, c.y, this.fontSize);
      const cost = this.cost(box);
      if (cost <= TOLERANCE) {
        best = { text, x: c.x, y: c.y, box };
        bestCost = 0;
        break;
      }
      if (force && cost < bestCost) {
        best = { text, x: c.x, y: c.y, box };
        bestCost = cost;
      }
    }
    if (!best || (bestCost > TOLERANCE && !force)) return undefined;
    this.block(best.box, LABEL_WEIGHT);
    return best;
  }
}

/** Cells are numbered within ±2²⁰ of the origin (±33 million px); rectangles beyond have none. */
const MAX_CELL = 0x100000;

/** The cells a rectangle covers, or undefined for one that reaches beyond the numbered cells. */
function cellRange(
  r: Rect,
): { x0: number; y0: number; x1: number; y1: number; count: number } | undefined {
  const x0 = Math.floor(r.x / CELL);
  const y0 = Math.floor(r.y / CELL);
  const x1 = Math.floor((r.x + r.w) / CELL);
  const y1 = Math.floor((r.y + r.h) / CELL);
  if (![x0, y0, x1, y1].every((c) => Math.abs(c) < MAX_CELL)) return undefined;
  return { x0, y0, x1, y1, count: (x1 - x0 + 1) * (y1 - y0 + 1) };
}

/** One number per cell. */
function cellKey(cx: number, cy: number): number {
  return (cx + MAX_CELL) * 2 * MAX_CELL + (cy + MAX_CELL);
}
