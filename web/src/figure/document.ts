/**
 * The point document of a figure: the control points, open or closed, the curve's settings
 * (degree, knots, weights or interpolation: `spline.ts`), the live curve built from them, the
 * undo history and the edits. No DOM: what changed is reported through
 * {@link DocumentEvents}, which the figure turns into redraws and events.
 *
 * Invariants: `curve` is the curve of `points` and `closed` whenever there are enough points and
 * the core is loaded (else undefined); the history's present is the last committed state; an
 * edit either applies completely or, on a library error, changes nothing and reports it.
 * @module
 */

import { isReady } from "../core/loader.js";
import type { BSplineCurve } from "../curve/bspline-curve.js";
import type { Affine, WorldPoint } from "../model/model.js";
import {
  checkIndex,
  copyPoints,
  type PointsArg,
  readAffine,
  readPoint,
  readPoints,
} from "./arguments.js";
import { type EditLimits, pastLimit } from "./edit-limits.js";
import type { Remap } from "./edits.js";
import * as edits from "./edits.js";
import { History, type Snapshot } from "./history.js";
import {
  adaptSpline,
  buildCurve,
  minimumPointsFor,
  type SplineSettings,
  UNIFORM_CUBIC,
} from "./spline.js";

/** What the document tells its owner. */
export interface DocumentEvents {
  /**
   * The state changed (points, closed, curve): redraw, re-check what refers to points.
   * `moved`: only that point moved (same count, same closed).
   */
  applied(moved?: number): void;
  /** An edit moved the indices of points (after `applied`, before the history and edit events). */
  remapped(remap: Remap): void;
  historyChanged(): void;
  /** `"edit"` after an undoable edit, `"input"` on every step of a drag (not recorded). */
  edited(type: "edit" | "input", kind: string): void;
  /** A library error while building the curve (the state did not change). */
  failed(error: unknown): void;
  /** An edit went past a limit of {@link EditLimits} and was refused (the state did not change). */
  refused(limit: keyof EditLimits, max: number): void;
}

/** An open `batch`: its label and nesting depth. */
interface Batch {
  label: string;
  depth: number;
}

export class PointDocument {
  #points: WorldPoint[] = [];
  #closed: boolean;
  #spline: SplineSettings = UNIFORM_CUBIC;
  #curve: BSplineCurve | undefined;
  readonly #history: History;
  readonly #events: DocumentEvents;
  #batch: Batch | undefined;
  readonly #limits: EditLimits;

  /** Starts with no points (call {@link load} for the first state). */
  constructor(
    closed: boolean,
    events: DocumentEvents,
    limits: EditLimits = { points: Number.POSITIVE_INFINITY, coordinate: Number.POSITIVE_INFINITY },
  ) {
    this.#closed = closed;
    this.#events = events;
    this.#limits = limits;
    this.#history = new History({ points: [], closed });
  }

  /** The points (the document's own array: read, do not change). */
  get points(): readonly WorldPoint[] {
    return this.#points;
  }
  get closed(): boolean {
    return this.#closed;
  }
  /** Degree, knots, weights, interpolation (immutable). */
  get spline(): SplineSettings {
    return this.#spline;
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
  /** How many undo steps there are (the position in the history). */
  get undoDepth(): number {
    return this.#history.undoDepth;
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
   * Makes (points, closed, spline) the state: `setPoint` on the curve for a single moved point,
   * otherwise a new curve. On a library error reports it and changes nothing.
   */
  apply(
    next: WorldPoint[],
    closed: boolean,
    moved?: number,
    spline: SplineSettings = this.#spline,
  ): boolean {
    let curve = this.#curve;
    try {
      if (
        moved !== undefined &&
        curve &&
        closed === this.#closed &&
        next.length === this.#points.length &&
        spline === this.#spline &&
        !spline.interpolate
      ) {
        curve.setPoint(moved, next[moved].x, next[moved].y);
      } else if (next.length >= minimumPointsFor(closed, spline) && isReady()) {
        curve = buildCurve(next, closed, spline);
      } else {
        // Too few points, or the core is not loaded yet (a lazy <bspline-demo>): points,
        // polygon and handles work without it; attachCore() adds the curve later.
        curve = undefined;
      }
    } catch (e) {
      this.#events.failed(e);
      return false;
    }
    const onlyMoved =
      moved !== undefined &&
      closed === this.#closed &&
      next.length === this.#points.length &&
      spline === this.#spline;
    if (curve !== this.#curve) this.#curve?.free();
    this.#curve = curve;
    if (onlyMoved) this.#points[moved] = { x: next[moved].x, y: next[moved].y };
    else this.#points = copyPoints(next);
    this.#closed = closed;
    this.#spline = spline;
    this.#events.applied(onlyMoved ? moved : undefined);
    return true;
  }

  /** Builds the curve once the core has loaded (for a document made before it). */
  attachCore(): void {
    if (!this.#curve && isReady()) this.apply(this.#points, this.#closed);
  }

  /** Loads (points, closed, spline) as a new document: no edit event, history cleared (and
   * reported). */
  load(next: WorldPoint[], closed: boolean, spline = this.#adapt(next.length, closed)): boolean {
    if (!this.apply(next, closed, undefined, spline)) return false;
    this.#history.reset(this.#snapshot());
    this.#events.historyChanged();
    return true;
  }

  /** Like {@link load}, but silent: the figure's first state (settings the core rejects fall
   * back to the uniform cubic curve, which was reported). */
  reset(next: WorldPoint[], closed: boolean, spline: SplineSettings = UNIFORM_CUBIC): void {
    if (
      !this.apply(next, closed, undefined, spline) &&
      !this.apply(next, closed, undefined, UNIFORM_CUBIC)
    )
      this.apply([], closed, undefined, UNIFORM_CUBIC);
    this.#history.reset(this.#snapshot());
  }

  /** An undoable edit: apply, remap indices, record, announce (once per batch inside one).
   * Without `spline` the settings follow the points (see `adaptSpline`). */
  edit(
    next: WorldPoint[],
    closed: boolean,
    kind: string,
    opts: { moved?: number; coalesce?: string; remap?: Remap; spline?: SplineSettings } = {},
  ): boolean {
    const limit = pastLimit(next, this.#points, this.#limits);
    if (limit) {
      this.#events.refused(limit, this.#limits[limit]);
      return false;
    }
    const spline = opts.spline ?? this.#adapt(next.length, closed, opts.remap);
    if (!this.apply(next, closed, opts.moved, spline)) return false;
    if (opts.remap) this.#events.remapped(opts.remap);
    if (this.#batch) return true;
    if (this.#history.commit(this.#snapshot(), opts.coalesce)) this.#events.historyChanged();
    this.#events.edited("edit", kind);
    return true;
  }

  /**
   * Replaces the curve's settings (and, with `points`, the points with them): an edit "spline"
   * (edits with the same `coalesce` key in a row are one undo step), or with `record: false` a
   * {@link load}. False if the core rejected them (reported; nothing changed).
   */
  setSpline(
    spline: SplineSettings,
    opts: { record: boolean; coalesce?: string; points?: PointsArg; kind?: string },
  ): boolean {
    const next = opts.points ? readPoints(opts.points) : copyPoints(this.#points);
    if (!opts.record) return this.load(next, this.#closed, spline);
    return this.edit(next, this.#closed, opts.kind ?? "spline", {
      spline,
      coalesce: opts.coalesce,
    });
  }

  /**
   * Inserts the knot u (Boehm's algorithm, `BSplineCurve.withKnotInserted`): one more control
   * point around the same curve, as the edit "insert-knot". Open curves of control points only.
   * @throws RangeError from the core (u outside the domain, a knot already of multiplicity p).
   */
  insertKnot(u: number): boolean {
    const curve = this.#curve;
    if (!curve || this.#closed || this.#spline.interpolate) return false;
    const { next, remap, spline } = edits.insertKnot(curve, u, this.#points);
    return this.edit(next, false, "insert-knot", { spline, remap });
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
    const { next } = edits.transformPoints(this.#points, readAffine(m));
    readPoints(next, "transformed points");
    return this.edit(next, this.#closed, "transform");
  }

  /** One step of a drag of P_i to p: applied and announced as "input", recorded by {@link endDrag}. */
  drag(i: number, p: WorldPoint): void {
    const next = [...this.#points];
    const c = this.#limits.coordinate;
    next[i] = { x: Math.max(-c, Math.min(c, p.x)), y: Math.max(-c, Math.min(c, p.y)) };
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
    const spline = snapshot.spline ?? UNIFORM_CUBIC;
    if (!this.apply(copyPoints(snapshot.points), snapshot.closed, undefined, spline)) {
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
      this.apply(
        copyPoints(present.points),
        present.closed,
        undefined,
        present.spline ?? UNIFORM_CUBIC,
      );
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
    return { points: this.#points, closed: this.#closed, spline: this.#spline };
  }

  /** The settings for `count` points (closed or not) after an edit; see `adaptSpline`. */
  #adapt(count: number, closed: boolean, remap?: Remap): SplineSettings {
    return adaptSpline(this.#spline, this.#points.length, count, closed, remap);
  }
}
