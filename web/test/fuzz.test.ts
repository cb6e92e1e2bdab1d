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
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { mulberry32 } from "../../tests/reference.js";
import { core } from "../src/core/raw.js";
import {
  BASIS_MATRIX,
  BSplineCurve,
  blendingDerivatives,
  blendingFunctions,
  clampedKnots,
  init,
  isReady,
  MAX_ABS_COORDINATE,
  MAX_POINT_COUNT,
  periodicKnots,
  sampleBezierOfPolygon,
  uniformKnots,
} from "../src/node.js";

/** `FUZZ_SEED=… FUZZ_CALLS=… npx vitest run web/test/fuzz.test.ts` explores further. */
const SEED = Number(process.env.FUZZ_SEED ?? 0x8a5eed);
const CALLS = Number(process.env.FUZZ_CALLS ?? 4000);
const BUDGET_MS = 25_000;
/** What must never reach a caller. */
const LEAK =
  /unreachable|RuntimeError|recursive use|already borrowed|panick|wasm|internal error|Invalid typed array length|Array buffer allocation|is not a typed array|Cannot convert|is not iterable|Maximum call stack/i;

const random = mulberry32(SEED);
const pick = <T>(items: readonly T[]): T => items[Math.floor(random() * items.length)];
const chance = (p: number): boolean => random() < p;

/** Everything the caller's own code throws, so that its passing through can be recognised. */
const thrown = new Set<unknown>();
function callerError(): unknown {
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
const pool: BSplineCurve[] = [];
const freed = new WeakSet<BSplineCurve>();

function freeCurve(curve: BSplineCurve): void {
  curve.free();
  freed.add(curve);
}

/** How often the caller's code called back into the library (it may change a curve itself). */
let reentries = 0;

/** A call into the library from inside the caller's code (a getter, valueOf, a trap). */
function reenter(): void {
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

const NUMBERS = [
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
function hostile(): unknown {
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
function numberish(): unknown {
  if (chance(0.7))
    return chance(0.5) ? pick(NUMBERS) : Math.floor(random() * 12) * (chance(0.3) ? 0.5 : 1);
  return hostile();
}

/** A coordinate: accepted values mostly, hostile ones sometimes. */
function coordinate(): unknown {
  return chance(0.95) ? (random() - 0.5) * pick([1, 100, 1e6, 1e300]) : hostile();
}

/** A getter-bearing point or entry: throws, calls back into the library, or changes its value. */
function trickyEntry(value: () => unknown): unknown {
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
function pointsInput(count = 4 + Math.floor(random() * 9)): unknown {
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
function curveOptions(points: number): unknown {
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
function sampleOptions(curve: BSplineCurve): unknown {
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
class LyingArray extends Float64Array {
  override get length(): number {
    reenter();
    return 1;
  }
  override set(): void {
    reenter();
    throw callerError();
  }
}

function outArray(needed: number): unknown {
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

/** A call of the API: what it does, and the words one of which its error messages must contain. */
interface Call {
  name: string;
  names: RegExp;
  curve?: BSplineCurve;
  run: () => unknown;
}

const SAMPLE_NAMES = /samplesPerSegment|options|method/;

function curveCall(curve: BSplineCurve): Call {
  const u = numberish();
  const calls: [string, RegExp, () => unknown][] = [
    ["pointAt", /\bu\b/, () => curve.pointAt(u as number)],
    ["derivativeAt", /\bu\b|order/, () => curve.derivativeAt(u as number, numberish() as number)],
    ["curvatureAt", /\bu\b/, () => curve.curvatureAt(u as number)],
    ["weightsAt", /\bu\b/, () => curve.weightsAt(u as number)],
    ["deBoorPoints", /\bu\b/, () => curve.deBoorPoints(u as number)],
    ["withKnotInserted", /\bu\b|insert/, () => curve.withKnotInserted(u as number).free()],
    ["joinDerivatives", /\bj\b/, () => curve.joinDerivatives(u as number)],
    ["segmentCoefficients", /\bk\b/, () => curve.segmentCoefficients(u as number)],
    ["segmentPointIndices", /\bk\b/, () => curve.segmentPointIndices(u as number)],
    ["segmentHull", /\bk\b/, () => curve.segmentHull(u as number)],
    ["segmentsAffectedBy", /\bi\b/, () => curve.segmentsAffectedBy(u as number)],
    [
      "basisFunction",
      /\bi\b|samplesPerSegment/,
      () => curve.basisFunction(u as number, numberish() as number),
    ],
    [
      "curvatureComb",
      /samplesPerSegment|scale/,
      () => curve.curvatureComb(numberish() as number, numberish() as number),
    ],
    [
      "sample",
      SAMPLE_NAMES,
      () => curve.sample(numberish() as number, sampleOptions(curve) as object),
    ],
    ["sampleInto", /\bout\b|samplesPerSegment|options|method/, () => sampleInto(curve)],
    [
      "setPoint",
      /\bi\b|\bx\b|\by\b|points\[/,
      () => curve.setPoint(u as number, coordinate() as number, coordinate() as number),
    ],
    ["toBezier", /toBezier/, () => curve.toBezier()],
    ["toBezierSegments", /toBezierSegments/, () => curve.toBezierSegments()],
    ["allCoefficients", /allCoefficients/, () => curve.allCoefficients()],
    ["getPoints", /^$/, () => curve.getPoints()],
    [
      "properties",
      /^$/,
      () => [
        curve.pointCount,
        curve.segmentCount,
        curve.domain,
        curve.degree,
        curve.knots,
        curve.weights,
        curve.closed,
      ],
    ],
  ];
  const [name, names, run] = pick(calls);
  return { name, names: new RegExp(`${names.source}|${name}`), curve, run };
}

function sampleInto(curve: BSplineCurve): unknown {
  const per = chance(0.8) ? 1 + Math.floor(random() * 8) : numberish();
  const needed =
    typeof per === "number" && Number.isInteger(per) && per > 0 && per < 100
      ? 2 * (curve.segmentCount * per + 1)
      : 16;
  return curve.sampleInto(
    outArray(needed) as Float64Array,
    per as number,
    sampleOptions(curve) as object,
  );
}

function freeCall(): Call {
  const calls: [string, RegExp, () => unknown][] = [
    [
      "new BSplineCurve",
      /points|options|closed|degree|knots|weights|control point/,
      () => {
        const count = 4 + Math.floor(random() * 9);
        pool.push(new BSplineCurve(pointsInput(count) as number[], curveOptions(count) as object));
      },
    ],
    [
      "BSplineCurve.interpolate",
      /data|options|closed|points/,
      () => {
        pool.push(
          BSplineCurve.interpolate(
            pointsInput() as number[],
            pick([{}, { closed: true }, hostile()]) as object,
          ),
        );
      },
    ],
    ["blendingFunctions", /\bt\b/, () => blendingFunctions(numberish() as number)],
    [
      "blendingDerivatives",
      /\bt\b|order/,
      () => blendingDerivatives(numberish() as number, numberish() as number),
    ],
    [
      "sampleBezierOfPolygon",
      /points|samples/,
      () => sampleBezierOfPolygon(pointsInput() as number[], numberish() as number),
    ],
    [
      "uniformKnots",
      /\bn\b|degree|control points/,
      () => uniformKnots(numberish() as number, numberish() as number),
    ],
    [
      "clampedKnots",
      /\bn\b|degree|control points/,
      () => clampedKnots(numberish() as number, numberish() as number),
    ],
    [
      "periodicKnots",
      /\bn\b|degree|control points/,
      () => periodicKnots(numberish() as number, numberish() as number),
    ],
  ];
  const [name, names, run] = pick(calls);
  return { name, names, run };
}

/** Every number of a result, however nested. */
function numbersOf(value: unknown, out: number[] = []): number[] {
  if (typeof value === "number") out.push(value);
  else if (ArrayBuffer.isView(value) && !(value instanceof DataView))
    out.push(...(value as Float64Array));
  else if (Array.isArray(value)) for (const v of value) numbersOf(v, out);
  else if (value && typeof value === "object")
    for (const v of Object.values(value)) numbersOf(v, out);
  return out;
}

/** Everything observable about a live curve. */
function snapshot(curve: BSplineCurve): string {
  return JSON.stringify([
    curve.pointCount,
    curve.domain,
    Array.from(curve.getPoints()),
    Array.from(curve.sample(2)),
  ]);
}

function checkError(
  error: unknown,
  call: Call,
  before: string | undefined,
  reentered: boolean,
): void {
  if (thrown.has(error)) return;
  const where = `${call.name}: ${String(error)}`;
  if (error instanceof Error && error.constructor === Error && /freed/.test(error.message)) {
    expect(call.curve && freed.has(call.curve), where).toBe(true);
    return;
  }
  expect(error instanceof TypeError || error instanceof RangeError, where).toBe(true);
  const message = (error as Error).message;
  expect(message, where).not.toMatch(LEAK);
  expect(message, where).toMatch(call.names);
  if (call.curve && before !== undefined && !freed.has(call.curve) && !reentered) {
    expect(snapshot(call.curve), `${where}: the curve changed`).toBe(before);
  }
}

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
      const reentriesBefore = reentries;
      try {
        const result = call.run();
        const bad = numbersOf(result).find((v) => !Number.isFinite(v));
        expect(bad, `${call.name} returned a non-finite number`).toBeUndefined();
      } catch (error) {
        checkError(error, call, before, reentries !== reentriesBefore);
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

describe("what the fuzz loop found, kept as named cases", () => {
  const bits = [0, 0, 1, 2, 3, 2, 4, 0];

  function refusal(fn: () => unknown): Error {
    try {
      fn();
    } catch (error) {
      return error as Error;
    }
    throw new Error("expected an error, none was thrown");
  }

  it("a Proxy of a Float64Array is not a Float64Array: TypeError naming points (was the engine's 'incompatible receiver')", () => {
    const proxy = new Proxy(new Float64Array(bits), {});
    for (const call of [
      () => new BSplineCurve(proxy),
      () => BSplineCurve.interpolate(proxy),
      () => sampleBezierOfPolygon(proxy, 4),
    ]) {
      const error = refusal(call);
      expect(error).toBeInstanceOf(TypeError);
      expect(error.message).toMatch(/^(points|data) must be an array/);
    }
  });

  it("an array whose length claims 2³¹ entries: RangeError before anything is allocated (was 'Invalid typed array length')", () => {
    const claims = new Proxy([0, 0], {
      get: (t, k) => (k === "length" ? 2 ** 31 : Reflect.get(t, k)),
    });
    const error = refusal(() => new BSplineCurve(claims));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toBe(
      "points has 1073741824 points; a curve accepts at most 1000000 control points",
    );
  });

  it("a length that changes while the entries are read is read once", () => {
    let reads = 0;
    const growing = new Proxy(bits, {
      get: (t, k) => (k === "length" ? (reads++ === 0 ? 8 : 8e9) : Reflect.get(t, k)),
    });
    const curve = new BSplineCurve(growing);
    expect(reads).toBe(1);
    expect(Array.from(curve.getPoints())).toEqual(bits);
    curve.free();
  });

  it("a length that is not a count: TypeError naming it", () => {
    for (const length of [-1, 1.5, "8", Number.NaN]) {
      const odd = new Proxy([0, 0], {
        get: (t, k) => (k === "length" ? length : Reflect.get(t, k)),
      });
      const error = refusal(() => new BSplineCurve(odd));
      expect(error).toBeInstanceOf(TypeError);
      expect(error.message).toMatch(/^points\.length must be a non-negative integer/);
    }
  });

  it("BigInt64Array knots or weights: TypeError naming the option (was 'Cannot convert a BigInt value to a number')", () => {
    for (const options of [
      { degree: 2, knots: new BigInt64Array(7) },
      { weights: new BigUint64Array(4) },
    ]) {
      const error = refusal(() => new BSplineCurve(bits, options as object));
      expect(error).toBeInstanceOf(TypeError);
      expect(error.message).toMatch(/^options\.(knots|weights) must hold numbers/);
    }
  });

  it("a typed array's own iterator and length are not run when its knots are read", () => {
    const knots = Float64Array.from([-2, -1, 0, 1, 2, 3, 4]);
    Object.defineProperty(knots, "length", {
      get() {
        throw new Error("length ran");
      },
    });
    Object.defineProperty(knots, Symbol.iterator, {
      value: () => {
        throw new Error("iterator ran");
      },
    });
    const curve = new BSplineCurve(bits, { degree: 2, knots });
    expect(Array.from(curve.knots ?? [])).toEqual([-2, -1, 0, 1, 2, 3, 4]);
    curve.free();
  });
});
