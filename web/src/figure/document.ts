/**
 * The point document of a figure: the control points, open or closed, the live curve built from
 * them, the undo history and the edits. No DOM: what changed is reported through
 * {@link DocumentEvents}, which the figure turns into redraws and events.
 *
 * Invariants: `curve` is the curve of `points` and `closed` whenever there are enough points and
 * the core is loaded (else undefined); the history's present is the last committed state; an
 * edit either applies completely or, on a library error, changes nothing and reports it.
 * @module
 */
import { BSplineCurve } from "../curve.js";
import { isReady } from "../loader.js";
import { type Affine, minimumPoints, type WorldPoint } from "../model.js";
import { toFlatCoordinates } from "../points.js";
import * as edits from "./edits.js";
import { History, type Snapshot } from "./history.js";

/** How indices of points moved in an edit: old index → new index, or undefined (deleted). */
export type Remap = (index: number) => number | undefined;

/** What the document tells its owner. */
export interface DocumentEvents {
  /** The state changed (points, closed, curve): redraw, re-check what refers to points. */
  applied(): void;
  /** An edit moved the indices of points (after `applied`, before the history and edit events). */
  remapped(remap: Remap): void;
  historyChanged(): void;
  /** `"edit"` after an undoable edit, `"input"` on every step of a drag (not recorded). */
  edited(type: "edit" | "input", kind: string): void;
  /** A library error while building the curve (the state did not change). */
  failed(error: unknown): void;
}

/** Points in either accepted shape, as the figure's constructor and `setPoints` take them. */
export type PointsArg =
  | WorldPoint[]
  | [number, number][]
  | readonly (WorldPoint | readonly [number, number])[];

/** Reads points in either accepted shape, validating them with the library's parser. */
export function readPoints(points: PointsArg, name = "points"): WorldPoint[] {
  if (!Array.isArray(points)) throw new TypeError(`${name} must be an array of {x, y} or [x, y]`);
  const flat = toFlatCoordinates(points, name);
  const out: WorldPoint[] = [];
  for (let i = 0; i < flat.length; i += 2) out.push({ x: flat[i], y: flat[i + 1] });
  return out;
}

/** One point, validated like a list of one. */
export function readPoint(p: WorldPoint, name: string): WorldPoint {
  return readPoints([p], name)[0];
}

export function copyPoints(points: readonly WorldPoint[]): WorldPoint[] {
  return points.map((p) => ({ x: p.x, y: p.y }));
}

/** An integer index in [0, n), else a TypeError / RangeError naming it. */
export function checkIndex(i: unknown, n: number, name: string): number {
  if (typeof i !== "number" || !Number.isInteger(i))
    throw new TypeError(`${name} must be an integer, got ${String(i)}`);
  if (i < 0 || i >= n)
    throw new RangeError(`${name} = ${i} is out of range: there are ${n} control points`);
  return i;
}

/** An open `batch`: its label and nesting depth. */
interface Batch {
  label: string;
  depth: number;
}

export class PointDocument {
  #points: WorldPoint[] = [];
  #closed: boolean;
  #curve: BSplineCurve | undefined;
  readonly #history: History;
  readonly #events: DocumentEvents;
  #batch: Batch | undefined;

  /** Starts with no points (call {@link load} for the first state). */
  constructor(closed: boolean, events: DocumentEvents) {
    this.#closed = closed;
    this.#events = events;
    this.#history = new History({ points: [], closed });
  }

  /** The points (the document's own array: read, do not change). */
  get points(): readonly WorldPoint[] {
    return this.#points;
  }
  get closed(): boolean {
    return this.#closed;
  }
  /** The live curve, or undefined while there are too few points or no core. */
  get curve(): BSplineCurve | undefined {
    return this.#curve;
  }
  get segmentCount(): number {
    return this.#curve ? this.#curve.segmentCount : 0;
  }
  get canUndo(): boolean {
    return this.#history.canUndo;
  }
  get canRedo(): boolean {
    return this.#history.canRedo;
  }
  get inBatch(): boolean {
    return this.#batch !== undefined;
  }

  /** Largest coordinate difference |direct − forward differences| over the samples (0 without a curve). */
  maxSampleDifference(samplesPerSegment: number): number {
    const curve = this.#curve;
    if (!curve) return 0;
    const a = curve.sample(samplesPerSegment, { method: "direct" });
    const b = curve.sample(samplesPerSegment, { method: "forward-differences" });
    let max = 0;
    for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i] - b[i]));
    return max;
  }

  /**
   * Makes (points, closed) the state: `setPoint` on the curve for a single moved point, otherwise
   * a new curve. On a library error reports it and changes nothing.
   */
  apply(next: WorldPoint[], closed: boolean, moved?: number): boolean {
    let curve = this.#curve;
    try {
      if (
        moved !== undefined &&
        curve &&
        closed === this.#closed &&
        next.length === this.#points.length
      ) {
        curve.setPoint(moved, next[moved].x, next[moved].y);
      } else if (next.length >= minimumPoints(closed) && isReady()) {
        curve = new BSplineCurve(next, { closed });
      } else {
        // Too few points, or the core is not loaded yet (a lazy <bspline-demo>): points,
        // polygon and handles work without it; attachCore() adds the curve later.
        curve = undefined;
      }
    } catch (e) {
      this.#events.failed(e);
      return false;
    }
    if (curve !== this.#curve) this.#curve?.free();
    this.#curve = curve;
    this.#points = copyPoints(next);
    this.#closed = closed;
    this.#events.applied();
    return true;
  }

  /** Builds the curve once the core has loaded (for a document made before it). */
  attachCore(): void {
    if (!this.#curve && isReady()) this.apply(this.#points, this.#closed);
  }

  /** Loads (points, closed) as a new document: no edit event, history cleared. */
  load(next: WorldPoint[], closed: boolean): boolean {
    if (!this.apply(next, closed)) return false;
    this.#history.reset(this.#snapshot());
    return true;
  }

  /** Like {@link load}, but silent: the figure's first state. */
  reset(next: WorldPoint[], closed: boolean): void {
    if (!this.apply(next, closed)) this.apply([], closed);
    this.#history.reset(this.#snapshot());
  }

  /** Forgets undo and redo (after a {@link load}), and says so. */
  resetHistory(): void {
    this.#history.reset(this.#snapshot());
    this.#events.historyChanged();
  }

  /** An undoable edit: apply, remap indices, record, announce (once per batch inside one). */
  edit(
    next: WorldPoint[],
    closed: boolean,
    kind: string,
    opts: { moved?: number; coalesce?: string; remap?: Remap } = {},
  ): boolean {
    if (!this.apply(next, closed, opts.moved)) return false;
    if (opts.remap) this.#events.remapped(opts.remap);
    if (this.#batch) return true;
    if (this.#history.commit(this.#snapshot(), opts.coalesce)) this.#events.historyChanged();
    this.#events.edited("edit", kind);
    return true;
  }

  /** Replaces the points: an edit "set", or with `record: false` a {@link load}. */
  setPoints(points: PointsArg, record: boolean): boolean {
    const next = readPoints(points);
    return record ? this.edit(next, this.#closed, "set") : this.load(next, this.#closed);
  }

  /** Opens or closes the curve: an edit "closed" (if it changes), or with `record: false` a load. */
  setClosed(closed: boolean, record: boolean): boolean {
    const points = copyPoints(this.#points);
    if (!record) return this.load(points, closed);
    return closed !== this.#closed && this.edit(points, closed, "closed");
  }

  append(p: WorldPoint): boolean {
    return this.edit([...this.#points, readPoint(p, "p")], this.#closed, "append");
  }

  insert(index: number, p: WorldPoint): boolean {
    checkIndex(index, this.#points.length + 1, "index");
    const { next, remap } = edits.insertPoint(this.#points, index, readPoint(p, "p"));
    return this.edit(next, this.#closed, "insert", { remap });
  }

  /** Moves P_i to p; edits with the same `coalesce` key in a row are one undo step. */
  move(i: number, p: WorldPoint, coalesce?: string): boolean {
    checkIndex(i, this.#points.length, "i");
    const { next } = edits.movePoint(this.#points, i, readPoint(p, "p"));
    return this.edit(next, this.#closed, "move", { moved: i, coalesce });
  }

  /** Removes P_i (an index in range). */
  remove(i: number): boolean {
    const { next, remap } = edits.deletePoint(this.#points, i);
    return this.edit(next, this.#closed, "delete", { remap });
  }

  triplicate(i: number): boolean {
    checkIndex(i, this.#points.length, "i");
    const { next, remap } = edits.triplicatePoint(this.#points, i);
    return this.edit(next, this.#closed, "triplicate", { remap });
  }

  /** Clamps the ends (see `edits.clampEnds`); returns why not (a message key), or undefined when done. */
  clampEnds(): edits.ClampRefusal | undefined {
    const result = edits.clampEnds(this.#points, this.#closed);
    if (typeof result === "string") return result;
    this.edit(result.next, this.#closed, "clamp", { remap: result.remap });
    return undefined;
  }

  transform(m: Affine): boolean {
    if (
      !Array.isArray(m) ||
      m.length !== 6 ||
      !m.every((v) => typeof v === "number" && Number.isFinite(v))
    ) {
      throw new TypeError("m must be 6 finite numbers [a, b, c, d, e, f]");
    }
    const { next } = edits.transformPoints(this.#points, m);
    readPoints(next, "transformed points");
    return this.edit(next, this.#closed, "transform");
  }

  /** One step of a drag of P_i to p: applied and announced as "input", recorded by {@link endDrag}. */
  drag(i: number, p: WorldPoint): void {
    const next = [...this.#points];
    next[i] = p;
    if (this.apply(next, this.#closed, i)) this.#events.edited("input", "drag");
  }

  /** Records a finished drag as one "move". */
  endDrag(): void {
    if (this.#history.commit(this.#snapshot())) this.#events.historyChanged();
    this.#events.edited("edit", "move");
  }

  /** Ends a run of coalescing edits (arrow-key moves of one point). */
  breakCoalescing(): void {
    this.#history.breakCoalescing();
  }

  /** Steps back or forward in the history; false if there is nothing there or `locked`. */
  travel(direction: "undo" | "redo", locked: boolean): boolean {
    const snapshot = direction === "undo" ? this.#history.undo() : this.#history.redo();
    const revert = () => (direction === "undo" ? this.#history.redo() : this.#history.undo());
    if (!snapshot || locked || this.#batch) {
      if (snapshot) revert();
      return false;
    }
    if (!this.apply(copyPoints(snapshot.points), snapshot.closed)) {
      revert();
      return false;
    }
    this.#events.historyChanged();
    this.#events.edited("edit", direction);
    return true;
  }

  /** Runs `fn`'s edits as one undo step and one edit event `label` (see `Figure.batch`). */
  batch(label: string, fn: () => void): void {
    if (typeof fn !== "function") throw new TypeError("batch(label, fn): fn must be a function");
    if (this.#batch) {
      this.#batch.depth += 1;
      try {
        fn();
      } finally {
        this.#batch.depth -= 1;
      }
      return;
    }
    this.#batch = { label: String(label), depth: 1 };
    try {
      fn();
    } catch (e) {
      this.#batch = undefined;
      // Back to the state the history holds (the one before the batch, or a load inside it).
      const present = this.#history.present;
      this.apply(copyPoints(present.points), present.closed);
      throw e;
    }
    const kind = this.#batch.label;
    this.#batch = undefined;
    if (this.#history.commit(this.#snapshot())) {
      this.#events.historyChanged();
      this.#events.edited("edit", kind);
    }
  }

  /** Frees the curve. */
  destroy(): void {
    this.#curve?.free();
    this.#curve = undefined;
  }

  #snapshot(): Snapshot {
    return { points: this.#points, closed: this.#closed };
  }
}
