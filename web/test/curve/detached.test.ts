// A detached typed array is a TypeError that names the argument (issue #20, item 13), not the
// engine's "Cannot perform Construct on a detached ArrayBuffer".
import { beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

function detached<T extends Float64Array | Float32Array>(array: T): T {
  structuredClone(array.buffer, { transfer: [array.buffer as ArrayBuffer] });
  return array;
}

describe("a detached typed array", () => {
  it("as points: a TypeError naming points", () => {
    for (const points of [
      detached(new Float64Array([0, 0, 1, 1, 2, 0, 3, 1])),
      detached(new Float32Array([0, 0, 1, 1, 2, 0, 3, 1])),
    ]) {
      expect(() => new BSplineCurve(points)).toThrow(TypeError);
      expect(() => new BSplineCurve(points)).toThrow(
        /^points is a Float(64|32)Array whose ArrayBuffer is detached/,
      );
      expect(() => BSplineCurve.interpolate(points)).toThrow(
        /^data is a Float(64|32)Array whose ArrayBuffer is detached/,
      );
    }
  });

  it("as knots or weights: a TypeError naming them", () => {
    const points = [0, 0, 1, 1, 2, 0, 3, 1];
    const knots = detached(new Float64Array([0, 0, 0, 0, 1, 1, 1, 1]));
    expect(() => new BSplineCurve(points, { degree: 3, knots })).toThrow(
      /knots is a Float64Array whose ArrayBuffer is detached/,
    );
    const weights = detached(new Float64Array([1, 1, 1, 1]));
    expect(() => new BSplineCurve(points, { weights })).toThrow(
      /weights is a Float64Array whose ArrayBuffer is detached/,
    );
  });
});
