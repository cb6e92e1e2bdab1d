// The npm contract of issue #2, this part: every method with wrong types and edge values, and
// use after free. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are the contract of #2 as an outside
// check would exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { BASIS_MATRIX, BSplineCurve, blendingFunctions, init } from "../../src/node.js";
import { expectError, type P, SQUARE, snapshot, ULP } from "./curve-checks.js";

beforeAll(async () => {
  await init();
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
