// A seeded fuzz loop over the whole public API (#8) with hostile values: NaN, ±Infinity, ±1e308,
// -0, strings, null, undefined, BigInt, symbols, Proxies, getters that throw or change their
// value, sparse and ragged arrays, array-likes with huge lengths, typed arrays of other kinds,
// objects whose valueOf/toString throw, reentrant getters that call or free the same curve, and a
// Float64Array subclass with its own `set` and `length` passed to sampleInto.
//
// Invariants: every error is a TypeError or RangeError whose message names the argument, or the
// caller's own exception unchanged, or the use-after-free Error of a freed curve; never a wasm
// trap, an engine message, a hang or a non-finite result; after an error the curve is unchanged
// and usable; wasm memory stays flat across the loop.
//
// The loop's inputs are in fuzz-inputs.ts, its calls and checks in fuzz-calls.ts; what it found is
// kept as named cases in fuzz-found.test.ts.
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { core } from "../../src/core/raw.js";
import { BASIS_MATRIX, BSplineCurve, init, isReady, MAX_POINT_COUNT } from "../../src/node.js";
import { checkError, curveCall, freeCall, numbersOf, snapshot } from "./fuzz-calls.js";
import { chance, freed, pick, pool, reentryCount } from "./fuzz-inputs.js";

/** `FUZZ_SEED=… FUZZ_CALLS=… npx vitest run web/test/fuzz.test.ts` explores further. */
const CALLS = Number(process.env.FUZZ_CALLS ?? 4000);
const BUDGET_MS = 25_000;

beforeAll(async () => {
  await init();
});

afterAll(() => {
  for (const curve of pool) curve.free();
});

describe("fuzzing the public API with hostile values", () => {
  it("throws only TypeError/RangeError naming the argument (or the caller's own error), never a trap; results finite; memory flat", () => {
    expect(isReady()).toBe(true);
    expect(BASIS_MATRIX.length).toBe(4);
    expect(MAX_POINT_COUNT).toBe(1_000_000);
    const started = Date.now();
    let settled = 0;
    const seen = new Map<string, number>();
    for (let n = 0; n < CALLS && Date.now() - started < BUDGET_MS; n++) {
      if (n === Math.floor(CALLS / 4)) settled = core().memoryBytes();
      while (pool.length > 6) pool.shift()?.free();
      if (pool.length < 2)
        pool.push(new BSplineCurve([0, 0, 1, 2, 3, 2, 4, 0, 6, 1], { closed: chance(0.5) }));
      const live = pool.filter((c) => !freed.has(c));
      const call = chance(0.6) && live.length > 0 ? curveCall(pick(live)) : freeCall();
      const before = call.curve && !freed.has(call.curve) ? snapshot(call.curve) : undefined;
      const t0 = Date.now();
      const reentriesBefore = reentryCount();
      try {
        const result = call.run();
        const bad = numbersOf(result).find((v) => !Number.isFinite(v));
        expect(bad, `${call.name} returned a non-finite number`).toBeUndefined();
      } catch (error) {
        checkError(error, call, before, reentryCount() !== reentriesBefore);
        seen.set(call.name, (seen.get(call.name) ?? 0) + 1);
      }
      expect(Date.now() - t0, `${call.name} took too long`).toBeLessThan(2000);
      for (const curve of pool) if (!freed.has(curve)) curve.pointAt(curve.domain[0]);
      for (let i = pool.length - 1; i >= 0; i--) if (freed.has(pool[i])) pool.splice(i, 1);
    }
    expect(core().memoryBytes(), "wasm memory grew during the loop").toBe(settled);
    expect(seen.size, "the loop reached the error paths of many calls").toBeGreaterThan(15);
  }, 60_000);
});
