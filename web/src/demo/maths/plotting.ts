/**
 * The numbers behind the notes' "Plotting" section, computed from what the library gives (a
 * segment's coefficients a, b, c, d): the notes' brute-force loop `for (t = 0; t <= 1; t += δ)`
 * as floating point runs it, the robust loop t = j / n that `BSplineCurve.sample` uses, and the
 * forward-difference start values and steps. Pure functions, no DOM, no WebAssembly.
 *
 * Forward differences of f(t) = a t³ + b t² + c t + d at step δ (derived in the demo's panel):
 *
 *   Δf(t)  = f(t + δ) − f(t)   = 3aδ t² + (3aδ² + 2bδ) t + aδ³ + bδ² + cδ
 *   Δ²f(t) = Δf(t + δ) − Δf(t) = 6aδ² t + 6aδ³ + 2bδ²
 *   Δ³f    = Δ²f(t + δ) − Δ²f(t) = 6aδ³ (a constant)
 *
 * so at t = 0: f₀ = d, Δf₀ = aδ³ + bδ² + cδ, Δ²f₀ = 6aδ³ + 2bδ², Δ³f = 6aδ³.
 * @module
 */

/** The cubic's coefficients on one axis: f(t) = a t³ + b t² + c t + d. */
export type Cubic = readonly [a: number, b: number, c: number, d: number];

/** The x and y cubics of segment k from `BSplineCurve.segmentCoefficients(k)` = [ax, bx, cx, dx, ay, by, cy, dy]. */
export function axisCubics(coefficients: ArrayLike<number>): { x: Cubic; y: Cubic } {
  const c = coefficients;
  return { x: [c[0], c[1], c[2], c[3]], y: [c[4], c[5], c[6], c[7]] };
}

/** f(t) by the notes' brute force, term by term: a·t·t·t + b·t·t + c·t + d. */
export function bruteForce([a, b, c, d]: Cubic, t: number): number {
  return a * t * t * t + b * t * t + c * t + d;
}

/** f(t) by Horner's rule: ((a·t + b)·t + c)·t + d. */
export function horner([a, b, c, d]: Cubic, t: number): number {
  return ((a * t + b) * t + c) * t + d;
}

/** Most iterations {@link notesLoop} runs (a guard for a tiny δ). */
export const NOTES_LOOP_LIMIT = 100_000;

/** What the notes' loop `for (t = 0; t <= 1; t += δ)` does in floating point. */
export interface NotesLoop {
  /** The t of every iteration, in order. */
  values: number[];
  /** How many times the body runs. */
  runs: number;
  /** The t of the last iteration. */
  last: number;
  /** The t that ended the loop (the first t > 1). */
  exit: number;
  /** Whether the last iteration is exactly t = 1: the segment's end point (the knot) is drawn. */
  reachesOne: boolean;
  /** Iterations in exact arithmetic, 1/δ + 1, when 1/δ is a whole number; else undefined. */
  intended: number | undefined;
}

/** Runs the notes' loop with step δ (δ > 0) exactly as a C or JavaScript program would. */
export function notesLoop(delta: number): NotesLoop {
  if (!(delta > 0) || !Number.isFinite(delta))
    throw new RangeError(`δ must be a positive number, got ${String(delta)}`);
  const values: number[] = [];
  let t = 0;
  for (; t <= 1 && values.length < NOTES_LOOP_LIMIT; t += delta) values.push(t);
  const n = 1 / delta;
  const whole = Math.abs(n - Math.round(n)) < 1e-9;
  const last = values[values.length - 1];
  return {
    values,
    runs: values.length,
    last,
    exit: t,
    reachesOne: last === 1,
    intended: whole ? Math.round(n) + 1 : undefined,
  };
}

/** The robust loop: t_j = j / n for j = 0 … n (n + 1 values, the last exactly 1). */
export function robustLoop(n: number): number[] {
  if (!Number.isInteger(n) || n < 1) throw new RangeError(`n must be a positive integer, got ${n}`);
  return Array.from({ length: n + 1 }, (_, j) => j / n);
}

/** The forward-difference start values of one cubic at step δ. */
export interface DifferenceStart {
  /** f₀ = d */
  f: number;
  /** Δf₀ = aδ³ + bδ² + cδ */
  d1: number;
  /** Δ²f₀ = 6aδ³ + 2bδ² */
  d2: number;
  /** Δ³f = 6aδ³ (constant) */
  d3: number;
}

/** f₀, Δf₀, Δ²f₀ and Δ³f of f(t) = a t³ + b t² + c t + d at step δ. */
export function differenceStart([a, b, c, d]: Cubic, delta: number): DifferenceStart {
  const d2 = delta * delta;
  const d3 = d2 * delta;
  return { f: d, d1: a * d3 + b * d2 + c * delta, d2: 6 * a * d3 + 2 * b * d2, d3: 6 * a * d3 };
}

/** One row of the step-by-step table: the values at sample j, before step j is taken. */
export interface DifferenceRow {
  j: number;
  /** t = j·δ */
  t: number;
  f: number;
  d1: number;
  d2: number;
}

/**
 * The first `rows` rows of the forward-difference table: row 0 holds the start values; each next
 * row is f += Δf, Δf += Δ²f, Δ²f += Δ³f (three additions, no multiplication).
 */
export function differenceTable(
  start: DifferenceStart,
  delta: number,
  rows: number,
): DifferenceRow[] {
  const out: DifferenceRow[] = [];
  let { f, d1, d2 } = start;
  for (let j = 0; j < rows; j++) {
    out.push({ j, t: j * delta, f, d1, d2 });
    f += d1;
    d1 += d2;
    d2 += start.d3;
  }
  return out;
}
