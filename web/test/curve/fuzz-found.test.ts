// What the fuzz loop of fuzz.test.ts (#8) found, kept as named cases: proxies, lying lengths and
// typed arrays of other kinds handed to the public API.
import { beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve, init, sampleBezierOfPolygon } from "../../src/node.js";

beforeAll(async () => {
  await init();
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
