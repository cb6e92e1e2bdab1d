// The npm contract of issue #2, this part: every accepted control-point shape and its near
// misses, and the constructor's options. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are the contract
// of #2 as an outside check would exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve, init, MAX_ABS_COORDINATE } from "../../src/node.js";
import { expectError, type P, SQUARE, snapshot } from "./curve-checks.js";

beforeAll(async () => {
  await init();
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
