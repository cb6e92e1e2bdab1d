// The hostile inputs of the fuzz loop in fuzz.test.ts (#8): the seeded random stream, values of
// every type, points, options and output arrays, getters that throw or call back into the library,
// and the pool of curves those callbacks use and free.
import { mulberry32 } from "../../../tests/reference.js";
import { BSplineCurve, blendingFunctions, MAX_ABS_COORDINATE } from "../../src/node.js";

export const SEED = Number(process.env.FUZZ_SEED ?? 0x8a5eed);
export const random = mulberry32(SEED);
export const pick = <T>(items: readonly T[]): T => items[Math.floor(random() * items.length)];
export const chance = (p: number): boolean => random() < p;

/** Everything the caller's own code throws, so that its passing through can be recognised. */
export const thrown = new Set<unknown>();
export function callerError(): unknown {
  const value = pick([
    () => new Error("the caller's own error"),
    () => "a thrown string",
    () => Symbol("thrown"),
    () => ({ own: true }),
  ])();
  thrown.add(value);
  return value;
}

/** The curves the loop works on; reentrant getters call and free them too. */
export const pool: BSplineCurve[] = [];
export const freed = new WeakSet<BSplineCurve>();

export function freeCurve(curve: BSplineCurve): void {
  curve.free();
  freed.add(curve);
}

/** How often the caller's code called back into the library (it may change a curve itself). */
let reentries = 0;
export const reentryCount = (): number => reentries;

/** A call into the library from inside the caller's code (a getter, valueOf, a trap). */
export function reenter(): void {
  reentries++;
  const curve = pool.length > 0 ? pick(pool) : undefined;
  const call = pick([
    () => curve?.sample(2),
    () => curve?.pointAt(curve.domain[0]),
    () => curve && freeCurve(curve),
    () => new BSplineCurve([0, 0, 1, 1, 2, 0, 3, 1]).free(),
    () => blendingFunctions(0.5),
    () => curve?.setPoint(0, 1, 1),
  ]);
  try {
    call();
  } catch (error) {
    thrown.add(error); // what the caller's own code throws passes through unchanged
    throw error;
  }
}

export const NUMBERS = [
  Number.NaN,
  Number.POSITIVE_INFINITY,
  Number.NEGATIVE_INFINITY,
  1e308,
  -1e308,
  MAX_ABS_COORDINATE,
  -MAX_ABS_COORDINATE,
  1.0000000000000002e300,
  -0,
  0,
  0.5,
  1,
  2,
  3,
  -1,
  1.5,
  2 ** 32,
  2 ** 53 + 2,
  Number.MAX_SAFE_INTEGER,
  Number.MIN_VALUE,
  4_000_001,
  1e9,
];

/** A value of any type the API might be handed instead of the one it wants. */
export function hostile(): unknown {
  return pick([
    () => pick(NUMBERS),
    () => pick(["", "1", "abc", "NaN", "0x10"]),
    () => pick([null, undefined, true, false]),
    () => pick([1n, -1n, 2n ** 64n]),
    () => Symbol("argument"),
    () => ({
      valueOf() {
        throw callerError();
      },
      toString() {
        throw callerError();
      },
    }),
    () =>
      new Proxy(
        {},
        {
          get() {
            throw callerError();
          },
        },
      ),
    () => [1, 2],
    () => () => 1,
    () => new Date(0),
    () => new Float64Array(2),
  ])();
}

/** A number most of the time (so that calls get past the type checks), sometimes anything. */
export function numberish(): unknown {
  if (chance(0.7))
    return chance(0.5) ? pick(NUMBERS) : Math.floor(random() * 12) * (chance(0.3) ? 0.5 : 1);
  return hostile();
}

/** A coordinate: accepted values mostly, hostile ones sometimes. */
export function coordinate(): unknown {
  return chance(0.95) ? (random() - 0.5) * pick([1, 100, 1e6, 1e300]) : hostile();
}

/** A getter-bearing point or entry: throws, calls back into the library, or changes its value. */
export function trickyEntry(value: () => unknown): unknown {
  let reads = 0;
  return pick([
    () => ({
      get x() {
        throw callerError();
      },
      y: 0,
    }),
    () => ({
      get x() {
        reenter();
        return value();
      },
      get y() {
        reads++;
        return reads % 2 === 0 ? value() : "changed";
      },
    }),
  ])();
}

/** A list of control points in any accepted shape, or a hostile container or entry. */
export function pointsInput(count = 4 + Math.floor(random() * 9)): unknown {
  const flat = (): unknown[] => Array.from({ length: 2 * count }, coordinate);
  return pick([
    () => flat(),
    () => Array.from({ length: count }, () => [coordinate(), coordinate()]),
    () => Array.from({ length: count }, () => ({ x: coordinate(), y: coordinate() })),
    () => Float64Array.from({ length: 2 * count }, () => (random() - 0.5) * 100),
    () => Float32Array.from({ length: 2 * count }, () => random()),
    () => {
      const sparse = flat();
      delete sparse[Math.floor(random() * sparse.length)];
      return sparse;
    },
    () => [
      [0, 0],
      [1, 2, 3],
      [4, 5],
      [6, 7],
    ],
    () => [[0, 0], [1], [2, 2], [3, 3]],
    () => {
      const pairs: unknown[] = Array.from({ length: count }, () => [coordinate(), coordinate()]);
      pairs[Math.floor(random() * count)] = trickyEntry(coordinate);
      return pairs;
    },
    () => ({ length: 2 ** 32 - 1, 0: 0, 1: 0 }),
    () => new Proxy(flat(), { get: (t, k) => (k === "length" ? 2 ** 31 : Reflect.get(t, k)) }),
    () => {
      let length = 8;
      const growing = (): number => {
        length *= 1000;
        return length;
      };
      return new Proxy(flat(), {
        get: (t, k) => (k === "length" ? growing() : k === "0" ? 0 : Reflect.get(t, k)),
      });
    },
    () => new Proxy(new Float64Array(8), {}),
    () => new Int32Array(2 * count),
    () => new BigInt64Array(2 * count),
    () => new Uint8ClampedArray(2 * count),
    () => new DataView(new ArrayBuffer(16)),
    () =>
      new Proxy(flat(), {
        get(t, k) {
          if (k === "1") throw callerError();
          return Reflect.get(t, k);
        },
      }),
    () => hostile(),
  ])();
}

/** Constructor options: valid, degree/knots/weights, or hostile. */
export function curveOptions(points: number): unknown {
  const list = (n: number): unknown =>
    pick([
      () => Array.from({ length: n }, (_, i) => i),
      () => Float64Array.from({ length: n }, (_, i) => i),
      () => Array.from({ length: n }, () => numberish()),
      () => new BigInt64Array(n),
      () => new Proxy([], { get: (t, k) => (k === "length" ? 2 ** 32 - 1 : Reflect.get(t, k)) }),
      () => hostile(),
    ])();
  return pick([
    () => ({}),
    () => ({ closed: chance(0.5) }),
    () => ({ closed: hostile() }),
    () => ({ degree: pick([1, 2, 3, 4, 5]) }),
    () => ({ degree: numberish() }),
    () => ({ degree: 2, knots: list(points + 3) }),
    () => ({ weights: list(points) }),
    () => ({
      degree: 2,
      closed: true,
      weights: Array.from({ length: points }, () => 1 + random()),
    }),
    () => ({
      get closed() {
        reenter();
        return false;
      },
    }),
    () => ({
      get degree() {
        throw callerError();
      },
    }),
    () => hostile(),
  ])();
}

/** Sample options: valid, hostile, or reentrant. */
export function sampleOptions(curve: BSplineCurve): unknown {
  return pick([
    () => ({}),
    () => ({ method: pick(["direct", "forward-differences"]) }),
    () => ({ method: hostile() }),
    () => ({
      get method() {
        reentries++;
        if (chance(0.5)) freeCurve(curve);
        else curve.setPoint(0, 2, 2);
        return "direct";
      },
    }),
    () => hostile(),
  ])();
}

/** A subclass of Float64Array whose own `set` and `length` lie and call back into the library. */
export class LyingArray extends Float64Array {
  override get length(): number {
    reenter();
    return 1;
  }
  override set(): void {
    reenter();
    throw callerError();
  }
}

export function outArray(needed: number): unknown {
  return pick([
    () => new Float64Array(needed),
    () => new Float64Array(Math.max(0, needed - 1)),
    () => new LyingArray(needed),
    () => new Float64Array(new SharedArrayBuffer(8 * needed)),
    () => {
      const detached = new Float64Array(needed);
      structuredClone(detached.buffer, { transfer: [detached.buffer] });
      return detached;
    },
    () => new Float32Array(needed),
    () => new Proxy(new Float64Array(needed), {}),
    () => hostile(),
  ])();
}
