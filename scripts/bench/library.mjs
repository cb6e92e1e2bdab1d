// The library's own goals that are not throughput: setPoint is O(1), and sampling does not grow
// wasm memory with the size of its output.
import { sampleCount } from "./peers.mjs";
import { median, runRounds, seededRandom } from "./timing.mjs";
import { randomCoords } from "./workloads.mjs";

/**
 * Times `setPoint` on a curve of `small` and of `large` points in the same rounds (a batch of
 * `batch` moves of points spread over each curve per timing), and returns the medians per call.
 */
export function measureSetPoint(
  lib,
  { small = 200, large = 100_000, batch = 2000, rounds, warmup },
) {
  const curves = [small, large].map((n) => {
    const curve = new lib.BSplineCurve(randomCoords(n, n + 1));
    const random = seededRandom(n);
    const moves = Float64Array.from({ length: 3 * batch }, (_, i) =>
      i % 3 === 0 ? Math.floor(random() * n) : random() * 1000,
    );
    return { n, curve, moves };
  });
  const cases = curves.map(({ n, curve, moves }) => ({
    id: n,
    run: () => {
      for (let i = 0; i < moves.length; i += 3)
        curve.setPoint(moves[i], moves[i + 1], moves[i + 2]);
    },
  }));
  const times = runRounds(cases, { rounds, warmup });
  const perCall = (n) => (median(times.get(n)) / batch) * 1000; // µs
  for (const { curve } of curves) curve.free();
  const smallUs = perCall(small);
  const largeUs = perCall(large);
  return { small, large, smallUs, largeUs, ratio: largeUs / smallUs };
}

/**
 * wasm memory (`core().memoryBytes()`) with a curve of `points` points loaded, before and after
 * sampling it at `per` points per segment (into a caller's array and into a new one).
 */
export function measureMemory(lib, { points = 1_000_000, per = 4 } = {}) {
  const { BSplineCurve, core } = lib;
  const curve = new BSplineCurve(randomCoords(points, 7));
  curve.pointAt(0); // loaded and bound: what a curve of this size needs in any case
  const before = core().memoryBytes();
  const samples = sampleCount(points, per);
  const out = new Float64Array(2 * samples);
  curve.sampleInto(out, per);
  curve.sampleInto(out, per, { method: "forward-differences" });
  curve.sample(per);
  const after = core().memoryBytes();
  curve.free();
  return { points, per, samples, before, after, grew: after - before };
}
