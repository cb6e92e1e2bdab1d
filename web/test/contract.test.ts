// The npm contract of issue #2 as an outside check would exercise it: every method with wrong
// types and edge values, every accepted input shape and its near misses, minimum-size curves,
// knots and domain ends, setPoint against freshly built curves, use after free, memory, init with
// each accepted input kind (in child processes: init is once per process), and independent
// references (de Boor, the hodograph) at awkward scales. curve.test.ts covers the basics.
import { execFileSync } from "node:child_process";
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { build } from "esbuild";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { deBoor, mulberry32 } from "../../tests/reference.js";
import { core } from "../src/core/raw.js";
import {
  BASIS_MATRIX,
  BSplineCurve,
  blendingFunctions,
  init,
  isReady,
  MAX_ABS_COORDINATE,
  sampleBezierOfPolygon,
} from "../src/node.js";

type P = [number, number];
const SQUARE: P[] = [
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
  [6, 1],
];
/** What must never reach a user: wasm traps, Rust panics, glue internals, Rust number syntax. */
const LEAK =
  /unreachable|RuntimeError|panick|\brust\b|null pointer|borrowed|wasm-bindgen|internal error|-?\binf\b/i;
const ULP = 2 ** -52;

beforeAll(async () => {
  await init();
});

function caught(fn: () => unknown): Error {
  try {
    fn();
  } catch (error) {
    return error as Error;
  }
  throw new Error("expected an error, none was thrown");
}

/** Asserts the error class (exactly, not a subclass of another), the message, and no leaks. */
function expectError(fn: () => unknown, type: ErrorConstructor, pattern?: RegExp): Error {
  const error = caught(fn);
  expect(error, String(error)).toBeInstanceOf(type);
  expect(error.constructor).toBe(type);
  expect(error.message).not.toMatch(LEAK);
  if (pattern) expect(error.message).toMatch(pattern);
  return error;
}

/** Everything observable about a curve, to check that a failed call changed nothing. */
function snapshot(curve: BSplineCurve): number[] {
  return [
    curve.pointCount,
    curve.segmentCount,
    Number(curve.closed),
    ...curve.getPoints(),
    ...curve.allCoefficients(),
    ...curve.toBezier(),
    ...curve.sample(3),
  ];
}

function expectSameBits(a: ArrayLike<number>, b: ArrayLike<number>, what: string): void {
  expect(a.length, what).toBe(b.length);
  for (let i = 0; i < a.length; i++) {
    if (!Object.is(a[i], b[i])) throw new Error(`${what}[${i}]: ${a[i]} !== ${b[i]}`);
  }
}

/**
 * An independent reference for derivatives: the hodograph. The derivative of a uniform cubic
 * B-spline is the quadratic B-spline of the differences P_{j+1} − P_j, the second derivative the
 * linear B-spline of the second differences, the third the third difference. Differences of
 * nearby points far from the origin are exact, so this stays accurate at huge offsets.
 */
function hodograph(points: readonly P[], closed: boolean, u: number, order: 1 | 2 | 3): P {
  const n = points.length;
  const segments = closed ? n : n - 3;
  const k = Math.min(Math.floor(u), segments - 1);
  const t = u - k;
  let d: P[] = [0, 1, 2, 3].map((j) => points[(k + j) % n]);
  for (let r = 0; r < order; r++) {
    d = d.slice(1).map((q, j): P => [q[0] - d[j][0], q[1] - d[j][1]]);
  }
  const w =
    order === 1
      ? [(1 - t) ** 2 / 2, (-2 * t * t + 2 * t + 1) / 2, (t * t) / 2]
      : order === 2
        ? [1 - t, t]
        : [1];
  return [0, 1].map((axis) => d.reduce((s, q, j) => s + w[j] * q[axis], 0)) as P;
}

/** The largest |difference of order `order`| among consecutive (cyclic when closed) points. */
function differenceScale(points: readonly P[], closed: boolean, order: number): number {
  let d: P[] = closed ? [...points, ...points.slice(0, 3)] : [...points];
  for (let r = 0; r < order; r++) d = d.slice(1).map((q, j): P => [q[0] - d[j][0], q[1] - d[j][1]]);
  return Math.max(...d.flat().map(Math.abs));
}

function magnitude(points: readonly P[]): number {
  return Math.max(...points.flat().map(Math.abs));
}

/** Random polygons around `offset` with spread `spread` (snapped to what doubles can hold). */
function awkwardCurve(random: () => number, offset: number, spread: number, n: number): P[] {
  return Array.from(
    { length: n },
    (): P => [offset + (random() - 0.5) * spread, offset + (random() - 0.5) * spread],
  );
}

describe("init", () => {
  it("concurrent calls share one promise and every later call resolves at once", async () => {
    const calls = [init(), init(), init(undefined)];
    expect(new Set(calls).size).toBe(1);
    await Promise.all(calls);
    expect(isReady()).toBe(true);
    // Idempotent whatever the argument once loaded: nothing is fetched or compiled again.
    await init(new URL("file:///does/not/exist.wasm"));
    await init(new Uint8Array([1, 2, 3]));
  });

  describe("in a fresh Node process, with each accepted input kind", () => {
    let dir: string;
    beforeAll(async () => {
      // Bundle the Node entry with its glue so that a plain `node` child can import web/src as it
      // is now, with the .wasm next to it where node.ts looks by default.
      dir = mkdtempSync(join(tmpdir(), "bspline-contract-"));
      await build({
        entryPoints: [fileURLToPath(new URL("../src/node.ts", import.meta.url))],
        bundle: true,
        platform: "node",
        format: "esm",
        outfile: join(dir, "node.js"),
        logLevel: "silent",
      });
      mkdirSync(join(dir, "wasm"));
      copyFileSync(
        fileURLToPath(new URL("../src/wasm/bspline_wasm_bg.wasm", import.meta.url)),
        join(dir, "wasm", "bspline_wasm_bg.wasm"),
      );
    }, 60_000);
    afterAll(() => {
      if (dir) rmSync(dir, { recursive: true, force: true });
    });

    /** Runs `init(<input>)` in a new process; returns what happened and anything printed to stderr. */
    function child(input: string, before = "") {
      const script = `
        import { readFile } from "node:fs/promises";
        import { init, BSplineCurve, blendingFunctions, isReady } from "./node.js";
        const bytes = () => readFile(new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url));
        const out = {};
        ${before}
        try {
          const input = ${input};
          const a = init(input), b = init(input);
          out.same = a === b;
          await a;
          out.point = new BSplineCurve([0, 0, 6, 0, 6, 6, 0, 6]).pointAt(0);
        } catch (e) {
          out.error = e.constructor.name + ": " + e.message;
        }
        out.ready = isReady();
        try { await init(); out.retry = new BSplineCurve([0, 0, 6, 0, 6, 6, 0, 6]).pointAt(1); }
        catch (e) { out.retry = "failed: " + e.message; }
        console.log(JSON.stringify(out));`;
      const file = join(dir, `child-${Math.random().toString(36).slice(2)}.mjs`);
      writeFileSync(file, script);
      const stderrFile = `${file}.err`;
      const stdout = execFileSync("sh", ["-c", `node "${file}" 2>"${stderrFile}"`], {
        cwd: dir,
        encoding: "utf8",
      });
      const stderr = execFileSync("cat", [stderrFile], { encoding: "utf8" });
      return { ...JSON.parse(stdout.trim().split("\n").at(-1) ?? "{}"), stderr };
    }

    const accepted: [string, string][] = [
      ["no argument", "undefined"],
      ["null (as no argument)", "null"],
      ["a file: URL", `new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url)`],
      ["a file: URL string", `new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url).href`],
      ["a path string", `"wasm/bspline_wasm_bg.wasm"`],
      ["a Buffer from readFile", "await bytes()"],
      [
        "an ArrayBuffer",
        "(b => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength))(await bytes())",
      ],
      ["a Uint8Array", "new Uint8Array(await bytes())"],
      ["a DataView", "(b => new DataView(b.buffer, b.byteOffset, b.byteLength))(await bytes())"],
      ["a WebAssembly.Module", "await WebAssembly.compile(await bytes())"],
      ["a Response built from the bytes", "new Response(await bytes())"],
      [
        "a Response with the wasm MIME type",
        `new Response(await bytes(), { headers: { "Content-Type": "application/wasm" } })`,
      ],
      ["a Promise of a Response", "Promise.resolve(new Response(await bytes()))"],
    ];
    for (const [name, input] of accepted) {
      it(`accepts ${name}`, () => {
        const out = child(input);
        expect(out.error).toBeUndefined();
        expect(out.same).toBe(true);
        expect(out.point).toEqual([5, 1]); // (P0 + 4P1 + P2) / 6
        expect(out.retry).toEqual([5, 5]);
        expect(out.stderr).toBe(""); // no warnings either (e.g. about the MIME type)
      }, 20_000);
    }

    const refused: [string, string, RegExp][] = [
      ["a number", "42", /^TypeError: init\(input\)/],
      ["a plain object", "({})", /^TypeError: init\(input\)/],
      ["a Promise of a number", "Promise.resolve(42)", /^TypeError: init\(input\)/],
      ["bytes that are not wasm", "new Uint8Array([0, 97, 115, 109, 9])", /CompileError/],
      ["a missing file", `"no/such/file.wasm"`, /ENOENT/],
      ["a 404 Response", `new Response("missing", { status: 404 })`, /404/],
    ];
    for (const [name, input, pattern] of refused) {
      it(`rejects ${name}, then init() retries and works`, () => {
        const out = child(input);
        expect(out.error).toMatch(pattern);
        expect(out.error).not.toMatch(LEAK);
        expect(out.ready).toBe(false);
        expect(out.retry).toEqual([5, 5]);
      }, 20_000);
    }

    it("before init, curves and blendingFunctions throw a clear Error that says to call init()", () => {
      const out = child(
        "undefined",
        `out.before = [];
         for (const f of [() => new BSplineCurve([0, 0, 1, 1, 2, 0, 3, 1]), () => blendingFunctions(0.5)]) {
           try { f(); out.before.push("no error"); } catch (e) { out.before.push(e.constructor.name + ": " + e.message); }
         }`,
      );
      expect(out.before).toHaveLength(2);
      for (const message of out.before) expect(message).toMatch(/^Error: .*init\(\)/);
      expect(out.point).toEqual([5, 1]);
    }, 20_000);
  });
});

describe("control points: every shape, and near misses", () => {
  const flat = SQUARE.flat();
  const reference = () => Array.from(new BSplineCurve(SQUARE).sample(4));

  it("ignores extra array properties and extra object fields; reads getters once", () => {
    const withProps = Object.assign([...flat], { foo: 1, "-1": 7 });
    expect(Array.from(new BSplineCurve(withProps).sample(4))).toEqual(reference());
    let reads = 0;
    const getters = SQUARE.map(([x, y]) => ({
      get x() {
        reads++;
        return x;
      },
      y,
      z: "ignored",
      0: "ignored",
    }));
    expect(Array.from(new BSplineCurve(getters).sample(4))).toEqual(reference());
    expect(reads).toBe(SQUARE.length);
    class Pt {
      readonly #p: P;
      constructor(p: P) {
        this.#p = p;
      }
      get x() {
        return this.#p[0];
      }
      get y() {
        return this.#p[1];
      }
    }
    expect(Array.from(new BSplineCurve(SQUARE.map((p) => new Pt(p))).sample(4))).toEqual(
      reference(),
    );
    const frozen = Object.freeze(SQUARE.map((p) => Object.freeze([...p]) as unknown as P));
    expect(Array.from(new BSplineCurve(frozen).sample(4))).toEqual(reference());
    const mixed = SQUARE.map(([x, y], i) => (i % 2 ? { x, y } : [x, y])) as P[];
    expect(Array.from(new BSplineCurve(mixed).sample(4))).toEqual(reference());
    expect(Array.from(new BSplineCurve(Float32Array.from(flat)).sample(4))).toEqual(reference());
  });

  it("does not keep a reference to the caller's array", () => {
    const points = SQUARE.map((p) => [...p] as P);
    const curve = new BSplineCurve(points);
    const before = snapshot(curve);
    points[1][0] = 1e6;
    points.push([9, 9]);
    expect(snapshot(curve)).toEqual(before);
    const out = curve.getPoints();
    out[0] = 42;
    expect(snapshot(curve)).toEqual(before);
  });

  it("holes in sparse arrays are TypeErrors naming the index", () => {
    const hole = <T>(array: T[], index: number): T[] => {
      delete array[index];
      return array;
    };
    expectError(() => new BSplineCurve(hole([...flat], 2)), TypeError, /points\[2\]/);
    expectError(
      () =>
        new BSplineCurve(
          hole(
            SQUARE.map((p) => [...p] as P),
            1,
          ),
        ),
      TypeError,
      /points\[1\]/,
    );
    const pairs = SQUARE.map((p) => [...p] as P);
    hole(pairs[1], 0);
    expectError(() => new BSplineCurve(pairs), TypeError, /points\[1\]\[0\]/);
    const long = new Array(8);
    expectError(() => new BSplineCurve(long), TypeError, /points\[0\]/);
  });

  it("every bad coordinate value is a TypeError naming its index, in every shape", () => {
    const bad: unknown[] = [
      "1",
      "",
      null,
      undefined,
      {},
      [],
      [1],
      1n,
      true,
      false,
      Symbol("s"),
      () => 1,
      Number.NaN,
      Number.POSITIVE_INFINITY,
      Number.NEGATIVE_INFINITY,
      1e301,
      -1e301,
      Number.MAX_VALUE,
      new Number(1),
    ];
    for (const value of bad) {
      const f = [...flat] as unknown[];
      f[7] = value;
      expectError(() => new BSplineCurve(f as never), TypeError, /points\[7\]/);
      const pairs = SQUARE.map((p) => [...p]) as unknown[][];
      pairs[2][1] = value;
      expectError(() => new BSplineCurve(pairs as never), TypeError, /points\[2\]\[1\]/);
      const objects = SQUARE.map(([x, y]) => ({ x, y })) as Record<string, unknown>[];
      objects[3].x = value;
      expectError(() => new BSplineCurve(objects as never), TypeError, /points\[3\]\.x/);
    }
    for (const value of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      const typed = Float64Array.from(flat);
      typed[5] = value;
      expectError(() => new BSplineCurve(typed), TypeError, /points\[5\]/);
      expectError(() => new BSplineCurve(Float32Array.from(typed)), TypeError, /points\[5\]/);
      typed[5] = 1e301;
      expectError(() => new BSplineCurve(typed), TypeError, /points\[5\]/);
    }
  });

  it("accepts the extremes that are still finite: ±1e300, -0, 2**53, subnormals", () => {
    for (const value of [
      MAX_ABS_COORDINATE,
      -MAX_ABS_COORDINATE,
      -0,
      2 ** 53,
      Number.MIN_VALUE,
      -5e-324,
    ]) {
      const f = [...flat];
      f[3] = value;
      const curve = new BSplineCurve(f);
      const outputs = [
        ...curve.sample(5),
        ...curve.sample(5, { method: "forward-differences" }),
        ...curve.toBezier(),
        ...curve.allCoefficients(),
        ...[0, 0.5, 1, 1.5, 2].flatMap((u) => [1, 2, 3].flatMap((o) => curve.derivativeAt(u, o))),
      ];
      expect(outputs.every(Number.isFinite), String(value)).toBe(true);
    }
  });

  it("malformed points are TypeErrors naming the index", () => {
    const cases: [unknown[], RegExp][] = [
      [
        [
          [0, 0],
          [1, 2, 3],
          [3, 2],
          [4, 0],
        ],
        /points\[1\]/,
      ],
      [[[0, 0], [], [3, 2], [4, 0]], /points\[1\]/],
      [[[0, 0], { x: 1 }, [3, 2], [4, 0]], /points\[1\]/],
      [[[0, 0], { y: 1 }, [3, 2], [4, 0]], /points\[1\]/],
      [[[0, 0], { x: "1", y: 2 }, [3, 2], [4, 0]], /points\[1\]\.x/],
      [[[0, 0], null, [3, 2], [4, 0]], /points\[1\]/],
      [[[0, 0], 1, [3, 2], [4, 0]], /points\[1\]/],
      [[{ x: 0, y: 0 }, { x: 1, y: 1 }, "2,2", { x: 3, y: 3 }], /points\[2\]/],
      [[[0, 0], [1, 1], Float64Array.of(2, 2), [3, 3]], /points\[2\].*Float64Array/],
      [[0, 0, 1, 1, [2, 2], 3, 3, 4], /points\[4\]/],
      [[0, 0, 1, 1, { x: 2, y: 2 }, 3, 3, 4], /points\[4\]/],
    ];
    for (const [points, pattern] of cases)
      expectError(() => new BSplineCurve(points as never), TypeError, pattern);
  });

  it("odd-length flat lists and non-lists are TypeErrors", () => {
    expectError(() => new BSplineCurve([...flat, 1]), TypeError, /odd.*11/);
    expectError(() => new BSplineCurve(new Float64Array(9)), TypeError, /odd.*9/);
    expectError(() => new BSplineCurve(new Float32Array(7)), TypeError, /odd.*7/);
    for (const points of [
      null,
      undefined,
      "0,0,1,1,2,2,3,3",
      42,
      { length: 8 },
      new Set(flat),
      new Map(),
      Int32Array.from(flat),
      new Uint8Array(8),
      new BigInt64Array(8),
      new ArrayBuffer(64),
    ]) {
      expectError(() => new BSplineCurve(points as never), TypeError, /points/);
    }
  });

  it("too few points: a RangeError naming the count and the minimum", () => {
    for (let n = 0; n < 4; n++) {
      const points = SQUARE.slice(0, n);
      for (const shape of [
        points,
        points.flat(),
        Float64Array.from(points.flat()),
        points.map(([x, y]) => ({ x, y })),
      ]) {
        const error = expectError(() => new BSplineCurve(shape as never), RangeError);
        expect(error.message).toMatch(new RegExp(`\\b4\\b.*\\b${n}\\b|\\b${n}\\b.*\\b4\\b`));
      }
      if (n < 3) {
        const error = expectError(() => new BSplineCurve(points, { closed: true }), RangeError);
        expect(error.message).toMatch(new RegExp(`\\b3\\b.*\\b${n}\\b|\\b${n}\\b.*\\b3\\b`));
      }
    }
  });

  it("options: anything but an object with a boolean closed is a TypeError", () => {
    for (const options of [null, "closed", 1, true]) {
      expectError(() => new BSplineCurve(SQUARE, options as never), TypeError, /options/);
    }
    for (const closed of [1, 0, "true", {}]) {
      expectError(() => new BSplineCurve(SQUARE, { closed } as never), TypeError, /closed/);
    }
    expect(new BSplineCurve(SQUARE, {}).closed).toBe(false);
    expect(new BSplineCurve(SQUARE, { closed: undefined }).closed).toBe(false);
    expect(new BSplineCurve(SQUARE, { closed: null } as never).closed).toBe(false); // like undefined
    expect(new BSplineCurve(SQUARE, undefined).closed).toBe(false);
  });
});

describe("every method with wrong types and edge values", () => {
  const nonNumbers: unknown[] = ["1", "", null, {}, [1], 1n, true, Symbol("s"), new Number(1)];
  const nonFinite = [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY];
  const badIndices = [
    -1,
    0.5,
    1 - 2 ** -53,
    2 ** 32,
    2 ** 53,
    Number.MAX_VALUE,
    -Number.MIN_VALUE,
    ...nonFinite,
  ];

  function everyCall(
    curve: BSplineCurve,
  ): [string, (v: unknown) => unknown, "u" | "index" | "order" | "count"][] {
    const any = (f: (v: never) => unknown) => f as (v: unknown) => unknown;
    return [
      ["pointAt(u)", any((v) => curve.pointAt(v)), "u"],
      ["derivativeAt(u)", any((v) => curve.derivativeAt(v)), "u"],
      ["derivativeAt(0.5, order)", any((v) => curve.derivativeAt(0.5, v)), "order"],
      ["segmentCoefficients(k)", any((v) => curve.segmentCoefficients(v)), "index"],
      ["sample(n)", any((v) => curve.sample(v)), "count"],
      [
        "sample(n, forward-differences)",
        any((v) => curve.sample(v, { method: "forward-differences" })),
        "count",
      ],
      ["segmentsAffectedBy(i)", any((v) => curve.segmentsAffectedBy(v)), "index"],
      ["setPoint(i, 1, 1)", any((v) => curve.setPoint(v, 1, 1)), "index"],
    ];
  }

  for (const closed of [false, true]) {
    it(`non-numbers are TypeErrors, out-of-range numbers RangeErrors; nothing changes (${closed ? "closed" : "open"})`, () => {
      const curve = new BSplineCurve(SQUARE, { closed });
      const before = snapshot(curve);
      const end = curve.segmentCount;
      for (const [name, call, kind] of everyCall(curve)) {
        for (const v of nonNumbers) expectError(() => call(v), TypeError);
        for (const v of nonFinite) {
          const error = expectError(() => call(v), RangeError);
          expect(error.message, name).toMatch(/NaN|Infinity/);
        }
        const outOfRange =
          kind === "u"
            ? [-1e-300, -Number.MIN_VALUE, end + 2 ** -40, end + 1, 2 ** 53, -Number.MAX_VALUE]
            : kind === "order"
              ? [0, -0, 4, -1, 1.5, 1 + 2 ** -52, 2 ** 32 + 1, 2 ** 53]
              : kind === "count"
                ? [0, -0, -1, 0.5, 1.5, 2 ** 53, 1e300]
                : [...badIndices, name.startsWith("segmentCoefficients") ? end : curve.pointCount];
        for (const v of outOfRange) expectError(() => call(v), RangeError);
        expect(snapshot(curve), name).toEqual(before);
      }
      curve.free();
    });
  }

  it("-0 and integral floats are accepted like 0 and integers", () => {
    const curve = new BSplineCurve(SQUARE);
    expect(curve.pointAt(-0)).toEqual(curve.pointAt(0));
    expect(curve.derivativeAt(-0)).toEqual(curve.derivativeAt(0));
    expect(curve.segmentCoefficients(-0)).toEqual(curve.segmentCoefficients(0));
    expect(curve.segmentsAffectedBy(-0)).toEqual([0]);
    expect(curve.derivativeAt(0.5, 1.0)).toEqual(curve.derivativeAt(0.5));
    expect(curve.derivativeAt(0.5, undefined)).toEqual(curve.derivativeAt(0.5, 1));
    expect(curve.derivativeAt(0.5, 3.0)).toEqual(curve.derivativeAt(0.5, 3));
    expect(curve.sample(2.0)).toEqual(curve.sample(2));
    expect(curve.pointAt(Number.MIN_VALUE)).toEqual(curve.pointAt(Number.MIN_VALUE));
    // order as a string or a non-integer:
    expectError(() => curve.derivativeAt(0.5, "1" as never), TypeError, /order/);
    expectError(() => curve.derivativeAt(0.5, 1.5), RangeError, /order/);
  });

  it("sample options: an unknown method is a RangeError, a non-object a TypeError", () => {
    const curve = new BSplineCurve(SQUARE);
    for (const method of ["Direct", "forward", "", 1, null]) {
      if (method === null) continue; // null means the default, like undefined
      expectError(() => curve.sample(4, { method } as never), RangeError, /method/);
    }
    for (const options of ["forward-differences", null, 1, true]) {
      expectError(() => curve.sample(4, options as never), TypeError, /options/);
    }
    expect(curve.sample(4, {})).toEqual(curve.sample(4));
    expect(curve.sample(4, undefined)).toEqual(curve.sample(4));
  });

  it("blendingFunctions: wrong types TypeError, outside [0, 1] RangeError; -0, 0 and 1 fine", () => {
    for (const v of nonNumbers) expectError(() => blendingFunctions(v as never), TypeError, /t/);
    for (const v of [...nonFinite, -Number.MIN_VALUE, 1 + 2 ** -52, -1, 2]) {
      expectError(() => blendingFunctions(v), RangeError, /t/);
    }
    expect(blendingFunctions(-0).map((w) => w + 0)).toEqual(blendingFunctions(0)); // B_i(−0) = −0
    expect(blendingFunctions(0)).toEqual([1 / 6, 4 / 6, 1 / 6, 0]);
    expect(blendingFunctions(1)).toEqual([0, 1 / 6, 4 / 6, 1 / 6]);
    for (let j = 0; j <= 64; j++) {
      const t = j / 64;
      const w = blendingFunctions(t);
      expect(Array.isArray(w) && w.length === 4).toBe(true);
      expect(w.every((b) => b >= 0)).toBe(true);
      expect(Math.abs(w[0] + w[1] + w[2] + w[3] - 1)).toBeLessThanOrEqual(4 * ULP);
      // Symmetry of the uniform basis: B(1 − t) is B(t) reversed.
      const r = blendingFunctions(1 - t);
      for (let i = 0; i < 4; i++) expect(Math.abs(r[i] - w[3 - i])).toBeLessThanOrEqual(2 * ULP);
    }
  });

  it("BASIS_MATRIX cannot be changed", () => {
    const copy = BASIS_MATRIX.map((row) => [...row]);
    expect(() => {
      (BASIS_MATRIX as unknown as number[][])[0][0] = 5;
    }).toThrow(TypeError);
    expect(() => {
      (BASIS_MATRIX as unknown as number[][]).push([1, 2, 3, 4]);
    }).toThrow(TypeError);
    expect(BASIS_MATRIX.map((row) => [...row])).toEqual(copy);
    BASIS_MATRIX.forEach((row, r) => {
      expect(row.reduce((s, v) => s + v, 0)).toBeCloseTo(r === 3 ? 1 : 0, 15);
    });
  });

  it("huge outputs are refused with a RangeError, not a trap (curvatureComb, basisFunction)", () => {
    const curve = new BSplineCurve(Array.from({ length: 100 }, (_, i): P => [i, i % 3]));
    expectError(() => curve.curvatureComb(4_000_000, 1), RangeError, /samplesPerSegment/);
    expectError(() => curve.basisFunction(0, 4_000_000), RangeError, /samplesPerSegment/);
    expectError(() => curve.sample(4_000_000 / 97 + 1), RangeError, /samplesPerSegment/);
    // The curve (and the wasm instance) are fine afterwards.
    expect(curve.pointAt(1)).toEqual(
      new BSplineCurve(Array.from({ length: 100 }, (_, i): P => [i, i % 3])).pointAt(1),
    );
    curve.free();
  });
});

describe("minimum-size curves", () => {
  it("open, 4 points: one segment, every point affects it, Bézier points by formula", () => {
    const pts: P[] = [
      [0, 0],
      [1, 3],
      [4, 3],
      [5, -1],
    ];
    const curve = new BSplineCurve(pts);
    expect([curve.pointCount, curve.segmentCount, curve.closed, curve.domain]).toEqual([
      4,
      1,
      false,
      [0, 1],
    ]);
    for (let i = 0; i < 4; i++) expect(curve.segmentsAffectedBy(i)).toEqual([0]);
    expectError(() => curve.segmentsAffectedBy(4), RangeError);
    const bez = curve.toBezier();
    expect(bez.length).toBe(8);
    const want = [
      [(0 + 4 + 4) / 6, (0 + 12 + 3) / 6],
      [(2 + 4) / 3, (6 + 3) / 3],
      [(1 + 8) / 3, (3 + 6) / 3],
      [(1 + 16 + 5) / 6, (3 + 12 - 1) / 6],
    ].flat();
    want.forEach((v, i) => {
      expect(bez[i]).toBeCloseTo(v, 14);
    });
    for (const method of ["direct", "forward-differences"] as const) {
      const s = curve.sample(1, { method });
      expect(Array.from(s)).toEqual([...curve.pointAt(0), ...curve.pointAt(1)]);
    }
  });

  it("closed, 3 points: 3 segments, each point affects all of them, Bézier closes exactly", () => {
    const pts: P[] = [
      [0, 0],
      [6, 0],
      [0, 6],
    ];
    const curve = new BSplineCurve(pts, { closed: true });
    expect([curve.pointCount, curve.segmentCount, curve.closed, curve.domain]).toEqual([
      3,
      3,
      true,
      [0, 3],
    ]);
    for (let i = 0; i < 3; i++) expect(curve.segmentsAffectedBy(i)).toEqual([0, 1, 2]);
    expect(curve.segmentPointIndices(1)).toEqual([1, 2, 0, 1]);
    const bez = curve.toBezier();
    expect(bez.length).toBe(2 * 10);
    expect([bez[18], bez[19]]).toEqual([bez[0], bez[1]]);
    for (let k = 0; k < 3; k++) {
      const [p0, p1, p2, p3] = [0, 1, 2, 3].map((j) => pts[(k + j) % 3]);
      const want = [0, 1].map((a) => [
        (p0[a] + 4 * p1[a] + p2[a]) / 6,
        (2 * p1[a] + p2[a]) / 3,
        (p1[a] + 2 * p2[a]) / 3,
        (p1[a] + 4 * p2[a] + p3[a]) / 6,
      ]);
      for (let j = 0; j < 4; j++) {
        expect(bez[2 * (3 * k + j)]).toBeCloseTo(want[0][j], 13);
        expect(bez[2 * (3 * k + j) + 1]).toBeCloseTo(want[1][j], 13);
      }
    }
    // The centroid is (2, 2); the curve is symmetric under the cyclic shift.
    for (const method of ["direct", "forward-differences"] as const) {
      for (const per of [1, 2, 7]) {
        const s = curve.sample(per, { method });
        expect(s.length).toBe(2 * (3 * per + 1));
        expect(Object.is(s.at(-2), s[0]) && Object.is(s.at(-1), s[1])).toBe(true);
      }
    }
    // setPoint on a point that appears twice in every segment.
    curve.setPoint(0, 1, 1);
    const fresh = new BSplineCurve(
      [
        [1, 1],
        [6, 0],
        [0, 6],
      ],
      { closed: true },
    );
    expectSameBits(curve.allCoefficients(), fresh.allCoefficients(), "coefficients");
    expectSameBits(curve.toBezier(), fresh.toBezier(), "toBezier");
  });

  it("segmentsAffectedBy near the ends of open and closed curves", () => {
    const pts = Array.from({ length: 7 }, (_, i): P => [i, i * i]);
    const open = new BSplineCurve(pts);
    expect(pts.map((_, i) => open.segmentsAffectedBy(i))).toEqual([
      [0],
      [0, 1],
      [0, 1, 2],
      [0, 1, 2, 3],
      [1, 2, 3],
      [2, 3],
      [3],
    ]);
    const closed = new BSplineCurve(pts, { closed: true });
    expect(closed.segmentsAffectedBy(0)).toEqual([0, 4, 5, 6]);
    expect(closed.segmentsAffectedBy(2)).toEqual([0, 1, 2, 6]);
    expect(closed.segmentsAffectedBy(6)).toEqual([3, 4, 5, 6]);
    const four = new BSplineCurve(pts.slice(0, 4), { closed: true });
    expect([0, 1, 2, 3].map((i) => four.segmentsAffectedBy(i))).toEqual([
      [0, 1, 2, 3],
      [0, 1, 2, 3],
      [0, 1, 2, 3],
      [0, 1, 2, 3],
    ]);
    // Consistent with segmentPointIndices everywhere.
    for (const curve of [open, closed, four]) {
      for (let i = 0; i < curve.pointCount; i++) {
        const uses = Array.from({ length: curve.segmentCount }, (_, k) => k).filter((k) =>
          curve.segmentPointIndices(k).includes(i),
        );
        expect(curve.segmentsAffectedBy(i)).toEqual(uses);
      }
    }
  });
});

describe("knots and the end of the domain", () => {
  for (const closed of [false, true]) {
    it(`u at every knot uses segment min(u, segmentCount − 1) (${closed ? "closed" : "open"})`, () => {
      const random = mulberry32(31 + Number(closed));
      for (let c = 0; c < 10; c++) {
        const pts = awkwardCurve(random, 0, 100, 4 + c);
        const curve = new BSplineCurve(pts, { closed });
        const m = magnitude(pts);
        const last = curve.segmentCount;
        for (let k = 0; k <= last; k++) {
          const seg = Math.min(k, last - 1);
          const co = curve.segmentCoefficients(seg);
          const t = k - seg; // 0, or 1 at the end
          const got = curve.pointAt(k);
          if (t === 0) {
            expect(got).toEqual([co[3], co[7]]); // Q_k(0) = d, exactly
            expect(curve.derivativeAt(k, 1)).toEqual([co[2], co[6]]);
            expect(curve.derivativeAt(k, 2)).toEqual([2 * co[1], 2 * co[5]]);
          }
          expect(curve.derivativeAt(k, 3)).toEqual([6 * co[0], 6 * co[4]]);
          const want = deBoor(pts, closed, k);
          expect(Math.abs(got[0] - want[0])).toBeLessThanOrEqual(1e-13 * m);
          expect(Math.abs(got[1] - want[1])).toBeLessThanOrEqual(1e-13 * m);
          // C² at interior joins: left and right limits agree.
          if (k > 0 && k < last) {
            const left = curve.segmentCoefficients(k - 1);
            for (const axis of [0, 4]) {
              const [a, b, cc, d] = left.slice(axis, axis + 4);
              const [, b2, c2, d2] = co.slice(axis, axis + 4);
              expect(Math.abs(a + b + cc + d - d2)).toBeLessThanOrEqual(1e-13 * m);
              expect(Math.abs(3 * a + 2 * b + cc - c2)).toBeLessThanOrEqual(1e-13 * m);
              expect(Math.abs(6 * a + 2 * b - 2 * b2)).toBeLessThanOrEqual(1e-13 * m);
            }
          }
        }
        // Just inside and just outside the end.
        const inside = last - last * ULP;
        expect(curve.pointAt(inside)[0]).toBeCloseTo(curve.pointAt(last)[0], 10);
        expectError(() => curve.pointAt(last + last * 2 * ULP), RangeError, /u/);
        if (closed) {
          // Closed: the end of the domain is the start of the curve (to rounding).
          const [x0, y0] = curve.pointAt(0);
          const [x1, y1] = curve.pointAt(last);
          expect(Math.abs(x0 - x1) + Math.abs(y0 - y1)).toBeLessThanOrEqual(1e-13 * m);
        }
        curve.free();
      }
    });
  }
});

describe("sample", () => {
  it("one sample per segment gives the joins, for both methods; closed ends exactly where it starts", () => {
    const random = mulberry32(5);
    for (let c = 0; c < 20; c++) {
      const closed = c % 2 === 1;
      const pts = awkwardCurve(random, c % 4 === 0 ? 1e9 : 0, 50, closed ? 3 + c : 4 + c);
      const curve = new BSplineCurve(pts, { closed });
      const joins = Array.from({ length: curve.segmentCount + 1 }, (_, k) =>
        curve.pointAt(k),
      ).flat();
      for (const method of ["direct", "forward-differences"] as const) {
        const s = curve.sample(1, { method });
        expect(s.length).toBe(2 * (curve.segmentCount + 1));
        if (!closed) {
          expectSameBits(s, joins, method);
        } else {
          expectSameBits(s.subarray(0, s.length - 2), joins.slice(0, -2), method);
          expect(Object.is(s.at(-2), s[0]) && Object.is(s.at(-1), s[1])).toBe(true);
        }
      }
      curve.free();
    }
  });

  it("samples are the curve at u = j / samplesPerSegment", () => {
    const curve = new BSplineCurve(SQUARE, { closed: true });
    for (const per of [1, 3, 10]) {
      for (const method of ["direct", "forward-differences"] as const) {
        const s = curve.sample(per, { method });
        for (let j = 0; j <= curve.segmentCount * per; j++) {
          const [x, y] = curve.pointAt(j / per);
          expect(Math.abs(s[2 * j] - x)).toBeLessThanOrEqual(1e-13);
          expect(Math.abs(s[2 * j + 1] - y)).toBeLessThanOrEqual(1e-13);
        }
      }
    }
  });

  // Millions of samples: about 1 s alone, ten on a loaded shared machine (no timing is asserted).
  it("forward differences stay exact to rounding with many steps far from the origin", () => {
    for (const [offset, spread] of [
      [1e12, 1e3],
      [1e9, 1e3],
      [1e15, 1e6],
      [0, 1e3],
      [0, 1e-12],
    ]) {
      const pts: P[] = [
        [0, 0],
        [1, 0.3],
        [0.2, 1],
        [1, 1],
      ].map(([x, y]): P => [offset + spread * x, offset + spread * y]);
      const curve = new BSplineCurve(pts);
      const per = 3_999_999; // the most points allowed: 4 000 000
      const direct = curve.sample(per);
      const forward = curve.sample(per, { method: "forward-differences" });
      let worst = 0;
      for (let i = 0; i < direct.length; i++)
        worst = Math.max(worst, Math.abs(direct[i] - forward[i]));
      // A few ulps of the coordinates plus rounding relative to the curve's own size.
      expect(worst, `offset ${offset}`).toBeLessThanOrEqual(
        4 * ULP * Math.abs(offset) + 1e-9 * spread,
      );
      expectError(() => curve.sample(per + 1), RangeError, /samplesPerSegment/);
      curve.free();
    }
  }, 60_000);
});

describe("setPoint", () => {
  it("equals a freshly built curve, bit for bit, after random moves (open, closed, awkward)", () => {
    const random = mulberry32(77);
    for (let c = 0; c < 24; c++) {
      const closed = c % 2 === 0;
      const offset = [0, 1e9, 1e12, 0][c % 4];
      const spread = [100, 1e3, 1, 1e-12][c % 4];
      const pts = awkwardCurve(random, offset, spread, (closed ? 3 : 4) + (c % 7));
      const curve = new BSplineCurve(pts, { closed });
      for (let move = 0; move < 12; move++) {
        const i = Math.floor(random() * pts.length);
        const p: P =
          random() < 0.2
            ? [...pts[(i + 1) % pts.length]]
            : awkwardCurve(random, offset, spread, 1)[0];
        const before = Array.from({ length: curve.segmentCount }, (_, k) =>
          Array.from(curve.segmentCoefficients(k)),
        );
        curve.setPoint(i, p[0], p[1]);
        pts[i] = p;
        const fresh = new BSplineCurve(pts, { closed });
        expectSameBits(curve.getPoints(), fresh.getPoints(), "points");
        expectSameBits(curve.allCoefficients(), fresh.allCoefficients(), "coefficients");
        expectSameBits(curve.toBezier(), fresh.toBezier(), "toBezier");
        expectSameBits(curve.sample(3), fresh.sample(3), "sample");
        expectSameBits(
          curve.sample(3, { method: "forward-differences" }),
          fresh.sample(3, { method: "forward-differences" }),
          "fd",
        );
        // Only the segments that P_i influences may have changed.
        const affected = curve.segmentsAffectedBy(i);
        before.forEach((coeffs, k) => {
          if (!affected.includes(k))
            expectSameBits(curve.segmentCoefficients(k), coeffs, `segment ${k}`);
        });
        fresh.free();
      }
      curve.free();
    }
  });

  it("leaves the curve unchanged on every kind of error", () => {
    const curve = new BSplineCurve(SQUARE, { closed: true });
    const before = snapshot(curve);
    const cases: [unknown, unknown, unknown, ErrorConstructor, RegExp][] = [
      [5, 0, 0, RangeError, /\b5\b/],
      [-1, 0, 0, RangeError, /i/],
      [0.5, 0, 0, RangeError, /i/],
      [2 ** 53, 0, 0, RangeError, /i/],
      [Number.NaN, 0, 0, RangeError, /i/],
      ["1", 0, 0, TypeError, /i/],
      [null, 0, 0, TypeError, /i/],
      [1n, 0, 0, TypeError, /i/],
      [undefined, 0, 0, TypeError, /i/],
      [1, Number.NaN, 0, TypeError, /points\[1\]/],
      [1, 0, Number.NaN, TypeError, /points\[1\]/],
      [1, Number.POSITIVE_INFINITY, 0, TypeError, /points\[1\]/],
      [1, 0, Number.NEGATIVE_INFINITY, TypeError, /points\[1\]/],
      [1, 1e301, 0, TypeError, /points\[1\]/],
      [1, 0, -Number.MAX_VALUE, TypeError, /points\[1\]/],
      [1, "3", 0, TypeError, /x/],
      [1, 0, null, TypeError, /y/],
      [1, undefined, 0, TypeError, /x/],
      [1, 0, undefined, TypeError, /y/],
      [1, 2n, 0, TypeError, /x/],
      [1, true, 0, TypeError, /x/],
      [1, [3], 0, TypeError, /x/],
    ];
    for (const [i, x, y, type, pattern] of cases) {
      expectError(() => curve.setPoint(i as number, x as number, y as number), type, pattern);
      expect(snapshot(curve), `setPoint(${String(i)}, ${String(x)}, ${String(y)})`).toEqual(before);
    }
    curve.setPoint(1, -0, MAX_ABS_COORDINATE);
    expect(curve.getPoints()[2]).toBe(-0);
    expect([...curve.sample(4), ...curve.derivativeAt(2.5, 3)].every(Number.isFinite)).toBe(true);
  });
});

describe("independent references at awkward scales", () => {
  const cases: [string, number, number][] = [
    ["plain", 0, 100],
    ["offset 1e9", 1e9, 1e3],
    ["offset -1e12", -1e12, 1e3],
    ["offset 1e12, spread 1", 1e12, 1],
    ["tiny 1e-12", 0, 1e-12],
    ["tiny 1e-12 at offset 1", 1, 1e-12],
  ];
  for (const [name, offset, spread] of cases) {
    for (const closed of [false, true]) {
      it(`points (de Boor) and derivatives (hodograph) at 1e-12 relative: ${name}, ${closed ? "closed" : "open"}`, () => {
        const random = mulberry32(
          Math.round(Math.log2(Math.abs(offset) + 2) * 1000 + spread * 7) + Number(closed),
        );
        for (let c = 0; c < 12; c++) {
          let pts = awkwardCurve(
            random,
            offset,
            spread,
            (closed ? 3 : 4) + Math.floor(random() * 9),
          );
          if (c % 3 === 1) pts = pts.map((p, i) => (i > 0 && random() < 0.4 ? pts[i - 1] : p)); // repeats
          if (c % 3 === 2) pts = pts.map(([x]): P => [x, 3 * (x - offset) + offset]); // collinear
          const curve = new BSplineCurve(pts, { closed });
          const m = magnitude(pts);
          // A reference origin inside the cloud: de Boor's convex combinations then round
          // relative to the spread, not to the offset.
          const o = pts[0];
          const local = pts.map((p): P => [p[0] - o[0], p[1] - o[1]]);
          const scales = [1, 2, 3].map((r) => differenceScale(pts, closed, r));
          for (let j = 0; j <= 8 * curve.segmentCount; j++) {
            const u = j / 8;
            const got = curve.pointAt(u);
            const ref = deBoor(local, closed, u);
            for (const axis of [0, 1]) {
              const want = ref[axis] + o[axis];
              const tol = 4 * ULP * m + 1e-12 * spread;
              if (!(Math.abs(got[axis] - want) <= tol)) {
                throw new Error(
                  `pointAt(${u})[${axis}] = ${got[axis]}, de Boor ${want}: ${JSON.stringify(pts)}`,
                );
              }
            }
            for (const order of [1, 2, 3] as const) {
              const d = curve.derivativeAt(u, order);
              const want = hodograph(pts, closed, u, order);
              for (const axis of [0, 1]) {
                const tol = 1e-12 * scales[order - 1];
                if (!(Math.abs(d[axis] - want[axis]) <= tol)) {
                  throw new Error(
                    `derivativeAt(${u}, ${order})[${axis}] = ${d[axis]}, hodograph ${want[axis]} (tol ${tol}): ${JSON.stringify(pts)}`,
                  );
                }
              }
            }
          }
          if (c % 3 === 2) {
            // Collinear control points give a curve on the same line.
            const s = curve.sample(5);
            for (let i = 0; i < s.length; i += 2) {
              expect(Math.abs(s[i + 1] - offset - 3 * (s[i] - offset))).toBeLessThanOrEqual(
                8 * ULP * m + 1e-12 * spread,
              );
            }
          }
          curve.free();
        }
      });
    }
  }

  it("four coincident points: the curve is that point exactly, every derivative exactly 0", () => {
    for (const p of [
      [3, -7],
      [1e12 + 0.5, -1e9],
      [1e-12, 5e-324],
      [1e300, -1e300],
      [-0, 0],
    ] as P[]) {
      for (const closed of [false, true]) {
        const curve = new BSplineCurve([p, p, p, p], { closed });
        for (let j = 0; j <= 4 * curve.segmentCount; j++) {
          const u = j / 4;
          const [x, y] = curve.pointAt(u);
          expect(x === p[0] && y === p[1], `pointAt(${u}) of ${p}`).toBe(true);
          for (const order of [1, 2, 3]) {
            const [dx, dy] = curve.derivativeAt(u, order);
            expect(dx === 0 && dy === 0, `derivativeAt(${u}, ${order}) of ${p}: ${dx}, ${dy}`).toBe(
              true,
            );
          }
        }
        const s = curve.sample(5, { method: "forward-differences" });
        for (let i = 0; i < s.length; i += 2) expect(s[i] === p[0] && s[i + 1] === p[1]).toBe(true);
        const bez = curve.toBezier();
        for (let i = 0; i < bez.length; i++)
          expect(Math.abs(bez[i] - p[i % 2])).toBeLessThanOrEqual(2 * ULP * Math.abs(p[i % 2]));
        expect(curve.curvatureAt(0.5)).toBe(0);
        curve.free();
      }
    }
  });
});

describe("large curves", () => {
  it("a 100 000-point curve works end to end", () => {
    const n = 100_000;
    const flat = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) {
      flat[2 * i] = i + Math.sin(i);
      flat[2 * i + 1] = 1e3 * Math.cos(i / 7);
    }
    const curve = new BSplineCurve(flat);
    expect([curve.pointCount, curve.segmentCount, curve.domain[1]]).toEqual([n, n - 3, n - 3]);
    expect(curve.sample(1).length).toBe(2 * (n - 2));
    expect(curve.sample(40).length).toBe(2 * (40 * (n - 3) + 1));
    expectError(() => curve.sample(41), RangeError, /samplesPerSegment/);
    expect(curve.toBezier().length).toBe(2 * (3 * (n - 3) + 1));
    expect(curve.segmentsAffectedBy(n - 1)).toEqual([n - 4]);
    expect(curve.segmentsAffectedBy(50_000)).toEqual([49_997, 49_998, 49_999, 50_000]);
    const pts = Array.from({ length: n }, (_, i): P => [flat[2 * i], flat[2 * i + 1]]);
    for (const u of [0, 1, 12_345.678, 50_000, n - 3.5, n - 3]) {
      const got = curve.pointAt(u);
      const want = deBoor(pts, false, u);
      expect(Math.abs(got[0] - want[0]) + Math.abs(got[1] - want[1])).toBeLessThanOrEqual(1e-9);
    }
    curve.setPoint(50_000, 0, 0);
    pts[50_000] = [0, 0];
    expect(curve.pointAt(49_998.5)[0]).toBeCloseTo(deBoor(pts, false, 49_998.5)[0], 9);
    curve.free();
  });
});

describe("use after free", () => {
  it("every member throws a clear Error; free() is idempotent; other curves are unaffected", () => {
    const other = new BSplineCurve(SQUARE);
    const before = snapshot(other);
    const curve = new BSplineCurve(SQUARE, { closed: true });
    curve.free();
    curve.free();
    const calls: [string, () => unknown][] = [
      ["pointCount", () => curve.pointCount],
      ["segmentCount", () => curve.segmentCount],
      ["closed", () => curve.closed],
      ["domain", () => curve.domain],
      ["pointAt", () => curve.pointAt(0)],
      ["derivativeAt", () => curve.derivativeAt(0, 2)],
      ["joinDerivatives", () => curve.joinDerivatives(0)],
      ["segmentCoefficients", () => curve.segmentCoefficients(0)],
      ["sample", () => curve.sample(2)],
      ["sample fd", () => curve.sample(2, { method: "forward-differences" })],
      ["toBezier", () => curve.toBezier()],
      ["segmentsAffectedBy", () => curve.segmentsAffectedBy(0)],
      ["setPoint", () => curve.setPoint(0, 1, 1)],
      ["getPoints", () => curve.getPoints()],
      ["allCoefficients", () => curve.allCoefficients()],
      ["segmentPointIndices", () => curve.segmentPointIndices(0)],
      ["curvatureAt", () => curve.curvatureAt(0)],
      ["weightsAt", () => curve.weightsAt(0)],
      ["segmentHull", () => curve.segmentHull(0)],
      ["basisFunction", () => curve.basisFunction(0, 2)],
      ["curvatureComb", () => curve.curvatureComb(2, 1)],
    ];
    for (const [name, call] of calls) {
      const error = expectError(call, Error, /freed/);
      expect(error.constructor, name).toBe(Error);
    }
    expect(snapshot(other)).toEqual(before);
  });
});

describe("memory", () => {
  it("creating, using, failing and freeing many curves does not grow wasm memory", async () => {
    const bytes = () => core().memoryBytes();
    const pts = Array.from({ length: 500 }, (_, i): P => [i, (i * 7919) % 13]);
    const round = () => {
      for (let i = 0; i < 300; i++) {
        const curve = new BSplineCurve(pts, { closed: i % 2 === 0 });
        curve.sample(4, { method: i % 3 ? "direct" : "forward-differences" });
        curve.toBezier();
        curve.setPoint(i % 500, i, -i);
        for (const bad of [
          () => curve.pointAt(1e9),
          () => curve.setPoint(0, Number.NaN, 0),
          () => curve.sample(0),
          () => curve.derivativeAt(0.5, 7),
          () => new BSplineCurve([0, 0, 1, 1, 2, 2]),
          () => new BSplineCurve([0, 0, 1, 1, 2, 2, 3, Number.NaN]),
        ]) {
          caught(bad);
        }
        curve.free();
      }
    };
    round();
    round();
    const settled = bytes();
    for (let r = 0; r < 4; r++) round();
    expect(bytes()).toBe(settled);
  }, 30_000);
});

describe("extras outside the contract are bounded too", () => {
  it("curvatureComb never returns an infinite tooth, even for an enormous scale", () => {
    const curve = new BSplineCurve([
      [0, 0],
      [100, 0],
      [100, 100],
      [0, 100],
    ]);
    const comb = curve.curvatureComb(16, 1e308);
    expect(comb.length).toBe(4 * (16 + 1));
    expect(Array.from(comb).every(Number.isFinite)).toBe(true);
    curve.free();
  });

  it("sampleBezierOfPolygon refuses work that would freeze the page, quickly", () => {
    const huge = Array.from({ length: 40_000 }, (_, i) => [i, i % 7] as [number, number]);
    // Doing the work would take hours (and time the test out): it must be refused up front.
    expect(() => sampleBezierOfPolygon(huge, 1000)).toThrow(RangeError);
    expect(() => sampleBezierOfPolygon(huge, 1000)).toThrow(/O\(n²\)/);
    expect(sampleBezierOfPolygon(huge.slice(0, 50), 100).length).toBe(2 * 101);
  });
});
