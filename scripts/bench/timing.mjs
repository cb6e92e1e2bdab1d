// Timing in rounds: every case is timed once per round, the cases in an order rotated by one
// each round, so that slow phases of a shared machine hit every case alike; warm-up rounds are
// dropped. Ratios are taken round by round (both cases of a ratio ran in the same round) and
// their median reported.
import { performance } from "node:perf_hooks";
import v8 from "node:v8";
import vm from "node:vm";

v8.setFlagsFromString("--expose-gc");
const gc = vm.runInNewContext("gc");

/** Keeps results alive so that no engine can drop the work that made them. */
export const sink = { value: undefined };

/**
 * Runs `cases` (`{ id, run }`, `run()` doing the work once) for `warmup + rounds` rounds. A case
 * that takes less than `minMs` is repeated within its timing (the count is fixed at the end of
 * the warm-up, from the case's own speed), and the time per call recorded.
 * @returns `Map<id, number[]>`: milliseconds per call, one entry per timed round, in round order.
 */
export function runRounds(cases, { rounds, warmup, minMs = 0 }) {
  gc(); // start from a collected heap: no garbage of earlier cases collected during these
  const reps = new Map(cases.map((c) => [c.id, 1]));
  const times = new Map(cases.map((c) => [c.id, []]));
  for (let r = 0; r < warmup + rounds; r++) {
    for (let q = 0; q < cases.length; q++) {
      const c = cases[(q + r) % cases.length];
      const n = reps.get(c.id);
      const start = performance.now();
      for (let i = 0; i < n; i++) sink.value = c.run();
      const perCall = (performance.now() - start) / n;
      if (r < warmup) {
        if (minMs > 0) reps.set(c.id, Math.max(1, Math.min(10_000, Math.ceil(minMs / perCall))));
      } else {
        times.get(c.id).push(perCall);
      }
    }
  }
  sink.value = undefined;
  return times;
}

/** The median of a list of numbers. */
export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/** The p-th percentile (0–100), nearest rank. */
export function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  const rank = Math.ceil((p / 100) * sorted.length);
  return sorted[Math.min(sorted.length - 1, Math.max(0, rank - 1))];
}

/** The median over rounds of `f(a[r], b[r])` (two series timed in the same rounds). */
export function pairedMedian(a, b, f) {
  return median(a.map((x, r) => f(x, b[r])));
}

/** A small seeded generator (mulberry32), so that every run samples the same curves. */
export function seededRandom(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
