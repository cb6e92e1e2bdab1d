import { beforeAll, describe, expect, it } from "vitest";
import {
  applyAffine,
  composeAffine,
  IDENTITY,
  multiply,
  NEUTRAL_CONTROLS,
} from "../../../src/demo/maths/affine.js";
import { compareAffine } from "../../../src/demo/panels/affine-panel.js";
import { init } from "../../../src/node.js";

beforeAll(() => init());

describe("affine maps", () => {
  it("neutral controls give the identity", () => {
    const m = composeAffine(NEUTRAL_CONTROLS, { x: 100, y: 50 });
    for (let i = 0; i < 6; i++) expect(m[i]).toBeCloseTo(IDENTITY[i], 12);
  });

  it("rotates about the centre", () => {
    const m = composeAffine({ ...NEUTRAL_CONTROLS, rotate: 90 }, { x: 10, y: 10 });
    const [x, y] = applyAffine(m, 20, 10);
    expect(x).toBeCloseTo(10, 12);
    expect(y).toBeCloseTo(20, 12);
    const c = applyAffine(m, 10, 10);
    expect(c[0]).toBeCloseTo(10, 12);
    expect(c[1]).toBeCloseTo(10, 12);
  });

  it("multiply applies the right factor first", () => {
    const scale: [number, number, number, number, number, number] = [2, 0, 0, 2, 0, 0];
    const shift: [number, number, number, number, number, number] = [1, 0, 0, 1, 5, 0];
    expect(applyAffine(multiply(shift, scale), 1, 1)).toEqual([7, 2]);
  });

  it("the curve of transformed points is the transformed curve (to rounding)", () => {
    const pts = [
      { x: 60, y: 280 },
      { x: 120, y: 90 },
      { x: 230, y: 70 },
      { x: 300, y: 250 },
      { x: 420, y: 290 },
    ];
    for (const closed of [false, true]) {
      const cmp = compareAffine(pts, closed, { rotate: 37, scaleX: 1.4, scaleY: 0.6, shear: 0.3 });
      expect(cmp).toBeDefined();
      expect(cmp?.deviation).toBeLessThan(1e-9);
      expect(cmp?.original.length).toBe(cmp?.transformedCurve.length);
    }
    expect(compareAffine(pts.slice(0, 3), false, NEUTRAL_CONTROLS)).toBeUndefined();
  });
});
