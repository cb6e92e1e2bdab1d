// Memory without free() (#8): curves dropped in one synchronous loop cost nothing in wasm memory
// and little in the process; absurdly large inputs and outputs are refused up front, before
// anything is allocated, and a refused call leaves no memory behind.
import { beforeAll, describe, expect, it } from "vitest";
import { core } from "../../src/core/raw.js";
import { BSplineCurve, init, MAX_POINT_COUNT, sampleBezierOfPolygon } from "../../src/node.js";

const MiB = 1024 * 1024;
const wasmBytes = () => core().memoryBytes();

beforeAll(async () => {
  await init();
});

function caught(fn: () => unknown): unknown {
  try {
    fn();
  } catch (error) {
    return error;
  }
  throw new Error("expected an error, none was thrown");
}

describe("curves dropped without free()", () => {
  it("100 000 curves of 200 points in one synchronous loop: wasm memory flat, process within 32 MiB", () => {
    const points = Float64Array.from({ length: 400 }, (_, i) => (i * 7919) % 1000);
    const warm = () => {
      for (let i = 0; i < 1000; i++) new BSplineCurve(points, { closed: i % 2 === 0 }).pointAt(1);
    };
    warm();
    const wasmBefore = wasmBytes();
    const rssBefore = process.memoryUsage().rss;
    let checksum = 0;
    for (let i = 0; i < 100_000; i++) {
      const curve = new BSplineCurve(points, { closed: i % 2 === 0 });
      checksum += curve.pointAt(i % curve.segmentCount)[0];
    }
    const rssGrowth = process.memoryUsage().rss - rssBefore;
    expect(Number.isFinite(checksum)).toBe(true);
    expect(wasmBytes(), "wasm memory grew").toBe(wasmBefore);
    console.log(`RSS growth over 100 000 dropped curves: ${(rssGrowth / MiB).toFixed(1)} MiB`);
    expect(
      rssGrowth,
      `the process grew by ${(rssGrowth / MiB).toFixed(1)} MiB`,
    ).toBeLessThanOrEqual(32 * MiB);
  }, 120_000);
});

describe("absurd sizes are refused up front", () => {
  const tooMany = MAX_POINT_COUNT + 1;

  it(`more than ${MAX_POINT_COUNT} points: a RangeError in every shape, before anything is copied`, () => {
    const before = wasmBytes();
    const flat = new Float64Array(2 * tooMany);
    const inputs: [string, () => unknown][] = [
      ["a Float64Array", () => flat],
      ["a Float32Array", () => new Float32Array(2 * tooMany)],
      ["a flat array", () => new Array<number>(2 * tooMany).fill(0)],
      ["an array of pairs", () => Array.from({ length: tooMany }, () => [0, 0])],
      ["an array of objects", () => Array.from({ length: tooMany }, () => ({ x: 0, y: 0 }))],
      [
        "a Proxy that claims 2³² − 1 entries",
        () =>
          new Proxy([0, 0], { get: (t, k) => (k === "length" ? 2 ** 32 - 1 : Reflect.get(t, k)) }),
      ],
    ];
    for (const [shape, input] of inputs) {
      const points = input();
      for (const call of [
        () => new BSplineCurve(points as number[]),
        () => new BSplineCurve(points as number[], { closed: true, degree: 2 }),
        () => BSplineCurve.interpolate(points as number[]),
        () => sampleBezierOfPolygon(points as number[], 1),
      ]) {
        const error = caught(call);
        expect(error, shape).toBeInstanceOf(RangeError);
        expect((error as Error).message, shape).toMatch(/at most 1000000 control points/);
      }
    }
    expect(wasmBytes(), "a refused call grew wasm memory").toBe(before);
  }, 60_000);

  it("knot and weight lists longer than any curve's: a RangeError before they are copied", () => {
    const huge = new Proxy([0], { get: (t, k) => (k === "length" ? 2 ** 31 : Reflect.get(t, k)) });
    for (const options of [{ degree: 2, knots: huge }, { weights: huge }]) {
      const error = caught(() => new BSplineCurve([0, 0, 1, 1, 2, 0, 3, 1], options));
      expect(error).toBeInstanceOf(RangeError);
      expect((error as Error).message).toMatch(/options\.(knots|weights) has 2147483648 entries/);
    }
  });

  it("outputs over 4 000 000 points: a RangeError before the output is allocated", () => {
    const curve = new BSplineCurve(Float64Array.from({ length: 2002 }, (_, i) => i % 97));
    const before = wasmBytes();
    for (const call of [
      () => curve.sample(5000),
      () => curve.sampleInto(new Float64Array(16), 5000),
      () => curve.curvatureComb(5000, 1),
      () => curve.basisFunction(0, 5000),
      () => sampleBezierOfPolygon([0, 0, 1, 1], 4_000_000),
    ]) {
      const error = caught(call);
      expect(error).toBeInstanceOf(RangeError);
      expect((error as Error).message).toMatch(/samplesPerSegment|samples/);
    }
    expect(wasmBytes()).toBe(before);
    curve.free();
  });

  it("the largest curve works, and refused calls of that size do not add up", () => {
    const largest = Float64Array.from({ length: 2 * MAX_POINT_COUNT }, (_, i) => i % 1000);
    const curve = new BSplineCurve(largest);
    expect(curve.segmentCount).toBe(MAX_POINT_COUNT - 3);
    expect(curve.sample(1).length).toBe(2 * (MAX_POINT_COUNT - 2));
    curve.free();
    const badKnots = { degree: 2, knots: new Float64Array(MAX_POINT_COUNT + 3).fill(1) };
    const refused = () => caught(() => new BSplineCurve(largest, badKnots));
    expect(refused()).toBeInstanceOf(RangeError);
    const settled = wasmBytes();
    for (let i = 0; i < 3; i++) expect(refused()).toBeInstanceOf(RangeError);
    expect(wasmBytes(), "each refused call left memory behind").toBe(settled);
  }, 60_000);
});
