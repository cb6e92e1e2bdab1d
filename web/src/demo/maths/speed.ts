/**
 * The in-page speed measurement: about a million points of one curve, by each method in the
 * WebAssembly core (`sampleInto`, Horner and forward differences) and in plain JavaScript
 * (evaluation.ts: brute force, Horner, forward differences, de Casteljau). Each method runs a
 * few times and its median counts; between runs the measurement yields to the page, so that it
 * never blocks it for longer than one run (a few milliseconds). No DOM.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import { type EvaluationMethod, sampleInJavaScript } from "./evaluation.js";

/** One bar of the chart. */
export interface SpeedCase {
  id: string;
  where: "wasm" | "js";
  method: EvaluationMethod;
}

/** The cases, in the order they run and are shown. */
export const SPEED_CASES: readonly SpeedCase[] = Object.freeze([
  { id: "wasm-horner", where: "wasm", method: "horner" },
  { id: "wasm-forward-differences", where: "wasm", method: "forward-differences" },
  { id: "js-brute-force", where: "js", method: "brute-force" },
  { id: "js-horner", where: "js", method: "horner" },
  { id: "js-forward-differences", where: "js", method: "forward-differences" },
  { id: "js-de-casteljau", where: "js", method: "de-casteljau" },
]);

/** About this many points per method. */
export const TARGET_POINTS = 1_000_000;
/** Timed runs per method (the median counts), after one untimed warm-up run. */
export const RUNS = 5;

export interface SpeedResult {
  case: SpeedCase;
  /** Median time of one run, ms. */
  milliseconds: number;
  /** Points per run. */
  points: number;
}

/** What the measurement needs from its surroundings (the page, or a test). */
export interface SpeedEnvironment {
  /** Milliseconds, monotonic (performance.now). */
  now(): number;
  /** Lets the page breathe (a macrotask: input, rendering). */
  yieldToPage(): Promise<void>;
  /** After each finished case. */
  progress?(done: number, total: number, result: SpeedResult): void;
  /** Stops at the next yield when it returns true. */
  cancelled?(): boolean;
}

/** Samples per segment so that the curve gives about `target` points. */
export function samplesPerSegmentFor(segmentCount: number, target = TARGET_POINTS): number {
  return Math.max(1, Math.ceil((target - 1) / Math.max(1, segmentCount)));
}

function median(values: number[]): number {
  const v = [...values].sort((a, b) => a - b);
  return v[Math.floor(v.length / 2)];
}

/** The yielding default for a browser page. */
export const pageYield = (): Promise<void> => new Promise((done) => setTimeout(done, 0));

/** Runs every case on `curve` and returns the results (fewer if cancelled). */
export async function measureSpeed(
  curve: BSplineCurve,
  env: SpeedEnvironment,
  cases: readonly SpeedCase[] = SPEED_CASES,
  target = TARGET_POINTS,
): Promise<SpeedResult[]> {
  const per = samplesPerSegmentFor(curve.segmentCount, target);
  const points = curve.segmentCount * per + 1;
  const out = new Float64Array(2 * points);
  const coefficients = curve.allCoefficients();
  const bezier = curve.toBezier();
  const run = (c: SpeedCase) => {
    if (c.where === "wasm") {
      curve.sampleInto(out, per, {
        method: c.method === "horner" ? "direct" : "forward-differences",
      });
    } else {
      sampleInJavaScript(c.method, coefficients, bezier, per, out);
    }
  };
  const results: SpeedResult[] = [];
  for (const c of cases) {
    const times: number[] = [];
    for (let r = 0; r <= RUNS; r++) {
      await env.yieldToPage();
      if (env.cancelled?.()) return results;
      const start = env.now();
      run(c);
      if (r > 0) times.push(env.now() - start); // run 0 warms up
    }
    const result = { case: c, milliseconds: median(times), points };
    results.push(result);
    env.progress?.(results.length, cases.length, result);
  }
  return results;
}
