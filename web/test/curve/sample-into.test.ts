// sampleInto (#7): the same points as sample() into the caller's array, no allocation; the
// argument errors of the contract; nothing written on error; the caller's code never runs.
import { beforeAll, describe, expect, it } from "vitest";
import { mulberry32 } from "../../../tests/reference.js";
import { core } from "../../src/core/raw.js";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

function randomCurve(seed: number, n: number, closed = false): BSplineCurve {
  const random = mulberry32(seed);
  return new BSplineCurve(
    Array.from({ length: 2 * n }, () => (random() - 0.5) * 1e3),
    { closed },
  );
}

describe("sampleInto", () => {
  it("writes exactly what sample() returns, for both methods, open and closed, any size", () => {
    for (const [n, per, closed] of [
      [4, 1, false],
      [7, 3, true],
      [300, 64, false],
      [2000, 5, true],
      [5, 5000, false], // a segment longer than the staging window
    ] as const) {
      const curve = randomCurve(n * per, n, closed);
      for (const method of ["direct", "forward-differences"] as const) {
        const expected = curve.sample(per, { method });
        const out = new Float64Array(expected.length + 3).fill(Number.NaN);
        const returned = curve.sampleInto(out, per, { method });
        expect(returned).toBe(out);
        expect(Array.from(out.subarray(0, expected.length))).toEqual(Array.from(expected));
        expect(out.subarray(expected.length).every(Number.isNaN)).toBe(true); // beyond: untouched
      }
    }
  });

  it("writes into a view at an offset of a larger buffer", () => {
    const curve = randomCurve(1, 6);
    const expected = curve.sample(4);
    const buffer = new Float64Array(expected.length + 10);
    const view = buffer.subarray(5, 5 + expected.length);
    curve.sampleInto(view, 4);
    expect(Array.from(buffer.subarray(5, 5 + expected.length))).toEqual(Array.from(expected));
    expect(buffer[4]).toBe(0);
  });

  it("TypeError unless out is a Float64Array; RangeError if it is too short; nothing written", () => {
    const curve = randomCurve(2, 6);
    const needed = 2 * (curve.segmentCount * 4 + 1);
    for (const bad of [
      null,
      undefined,
      [],
      new Array(needed).fill(0),
      new Float32Array(needed),
      new Uint8Array(needed),
      { length: needed },
      new Proxy(new Float64Array(needed), {}),
    ]) {
      expect(() => curve.sampleInto(bad as never, 4)).toThrow(TypeError);
    }
    const short = new Float64Array(needed - 1).fill(7);
    expect(() => curve.sampleInto(short, 4)).toThrow(RangeError);
    expect(() => curve.sampleInto(short, 4)).toThrow(new RegExp(`${needed}`));
    expect(short.every((v) => v === 7)).toBe(true);
    expect(() => curve.sampleInto(new Float64Array(needed), 0)).toThrow(RangeError);
    expect(() => curve.sampleInto(new Float64Array(needed), 4, { method: "x" } as never)).toThrow(
      RangeError,
    );
  });

  it("never runs the caller's overrides (a subclass with its own set and length)", () => {
    const curve = randomCurve(3, 8);
    const expected = curve.sample(6);
    let calls = 0;
    class Sneaky extends Float64Array {
      override set(): void {
        calls++;
        curve.free(); // re-entrant: would pull the curve out from under the stream
      }
      override get length(): number {
        calls++;
        return 1e9;
      }
    }
    const out = new Sneaky(expected.length);
    curve.sampleInto(out, 6);
    expect(calls).toBe(0);
    expect(Array.from(new Float64Array(out.buffer))).toEqual(Array.from(expected));
  });

  it("allocates nothing in wasm memory per call: a loop of frames leaves it flat", () => {
    const curve = randomCurve(4, 1000);
    const out = new Float64Array(2 * (curve.segmentCount * 32 + 1));
    curve.sampleInto(out, 32);
    const before = core().memoryBytes();
    for (let frame = 0; frame < 200; frame++) {
      curve.setPoint(frame % 1000, frame, -frame);
      curve.sampleInto(out, 32, { method: frame % 2 ? "direct" : "forward-differences" });
    }
    expect(core().memoryBytes()).toBe(before);
  });

  it("peak wasm memory does not grow with the output: 4 000 000 points through a 32 KiB window", () => {
    const curve = randomCurve(5, 1001); // 998 segments
    curve.sample(2);
    const before = core().memoryBytes();
    const out = curve.sample(4008, { method: "forward-differences" }); // 3 999 985 points
    expect(out.length).toBe(2 * (998 * 4008 + 1));
    expect(core().memoryBytes()).toBe(before);
  });
});
