// The shared names and rules of web/src/model/model.ts: pure, no DOM, no wasm.
import { describe, expect, it } from "vitest";
import {
  DEFAULT_LAYERS,
  isSampleMethod,
  LAYER_KEYS,
  LAYERS,
  minimumPoints,
  NO_LAYERS,
  SAMPLE_METHODS,
  segmentCountFor,
  subscript,
} from "../../src/model/model.js";

describe("the point-count rule", () => {
  it("counts segments like the notes: n − 3 open, n closed, 0 with too few", () => {
    expect([0, 1, 3, 4, 7].map((n) => segmentCountFor(n, false))).toEqual([0, 0, 0, 1, 4]);
    expect([0, 2, 3, 4, 7].map((n) => segmentCountFor(n, true))).toEqual([0, 0, 3, 4, 7]);
    expect(minimumPoints(false)).toBe(4);
    expect(minimumPoints(true)).toBe(3);
  });
});

describe("the layer table", () => {
  it("names every layer once, with a distinct attribute name and label", () => {
    expect(new Set(LAYER_KEYS).size).toBe(LAYERS.length);
    expect(new Set(LAYERS.map((l) => l.attribute)).size).toBe(LAYERS.length);
    expect(new Set(LAYERS.map((l) => l.label)).size).toBe(LAYERS.length);
    expect(Object.keys(DEFAULT_LAYERS)).toEqual([...LAYER_KEYS]);
    expect(Object.values(NO_LAYERS).some(Boolean)).toBe(false);
  });
  it("shows polygon, curve in segment colours, labels and knots by default", () => {
    expect(LAYER_KEYS.filter((k) => DEFAULT_LAYERS[k])).toEqual([
      "polygon",
      "curve",
      "segmentColors",
      "labels",
      "knots",
    ]);
  });
});

describe("notation", () => {
  it("writes subscripts, negative ones too", () => {
    expect(subscript(12)).toBe("₁₂");
    expect(subscript(-1)).toBe("₋₁");
  });
  it("knows the sample methods", () => {
    expect(SAMPLE_METHODS).toEqual(["direct", "forward-differences"]);
    expect(isSampleMethod("direct")).toBe(true);
    expect(isSampleMethod("toString")).toBe(false);
  });
});
