/**
 * Undo/redo of figure snapshots `{ points, closed, spline }`.
 *
 * The history holds the *present* state plus the states before (undo) and after (redo) it. An edit
 * calls {@link History.commit} with the state after it; a drag commits once, at its end. Commits
 * with the same `coalesceKey` in a row (e.g. `"key-move:3"` for arrow-key moves of P₃) replace the
 * present entry instead of adding one, until {@link History.breakCoalescing} or another commit.
 * @module
 */
import type { WorldPoint } from "../model/model.js";
import { type SplineSettings, sameSpline, UNIFORM_CUBIC } from "./spline.js";

/** One undoable state. */
export interface Snapshot {
  readonly points: readonly WorldPoint[];
  readonly closed: boolean;
  /** Degree, knots, weights, interpolation (immutable; absent: the notes' uniform cubic curve). */
  readonly spline?: SplineSettings;
}

function copy(s: Snapshot): Snapshot {
  const points = s.points.map((p) => ({ x: p.x, y: p.y }));
  return s.spline ? { points, closed: s.closed, spline: s.spline } : { points, closed: s.closed };
}

/** Snapshot equality (exact coordinates). */
export function sameSnapshot(a: Snapshot, b: Snapshot): boolean {
  if (a.closed !== b.closed || a.points.length !== b.points.length) return false;
  if (!sameSpline(a.spline ?? UNIFORM_CUBIC, b.spline ?? UNIFORM_CUBIC)) return false;
  return a.points.every((p, i) => p.x === b.points[i].x && p.y === b.points[i].y);
}

/** Undo/redo stack of snapshots. */
export class History {
  #past: Snapshot[] = [];
  #future: Snapshot[] = [];
  #present: Snapshot;
  #lastKey: string | undefined;
  readonly limit: number;

  /** @param limit most undo steps kept (default 200; older ones are dropped). */
  constructor(initial: Snapshot, limit = 200) {
    this.#present = copy(initial);
    this.limit = Math.max(1, Math.floor(limit));
  }

  /** The current state (a copy). */
  get present(): Snapshot {
    return copy(this.#present);
  }
  get canUndo(): boolean {
    return this.#past.length > 0;
  }
  get canRedo(): boolean {
    return this.#future.length > 0;
  }
  get undoDepth(): number {
    return this.#past.length;
  }
  get redoDepth(): number {
    return this.#future.length;
  }

  /**
   * Records `next` as the new present. Returns false (and records nothing) if it equals the present.
   * With a `coalesceKey` equal to the previous commit's, the present entry is replaced.
   */
  commit(next: Snapshot, coalesceKey?: string): boolean {
    if (sameSnapshot(next, this.#present)) return false;
    const coalesce =
      coalesceKey !== undefined && coalesceKey === this.#lastKey && this.#past.length > 0;
    if (!coalesce) {
      this.#past.push(this.#present);
      if (this.#past.length > this.limit) this.#past.shift();
    }
    this.#present = copy(next);
    this.#future = [];
    this.#lastKey = coalesceKey;
    return true;
  }

  /** Ends a run of coalescing commits (e.g. when the focused handle loses focus). */
  breakCoalescing(): void {
    this.#lastKey = undefined;
  }

  /** Steps back; returns the state to show, or undefined if there is nothing to undo. */
  undo(): Snapshot | undefined {
    const previous = this.#past.pop();
    if (!previous) return undefined;
    this.#future.push(this.#present);
    this.#present = previous;
    this.#lastKey = undefined;
    return copy(previous);
  }

  /** Steps forward; returns the state to show, or undefined if there is nothing to redo. */
  redo(): Snapshot | undefined {
    const next = this.#future.pop();
    if (!next) return undefined;
    this.#past.push(this.#present);
    this.#present = next;
    this.#lastKey = undefined;
    return copy(next);
  }

  /** Forgets every undo and redo step and makes `state` the present. */
  reset(state: Snapshot): void {
    this.#past = [];
    this.#future = [];
    this.#present = copy(state);
    this.#lastKey = undefined;
  }
}
