// The npm contract of issue #2, this part: sample (the joins, u = j / samplesPerSegment, forward
// differences far from the origin) and large curves. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are
// the contract of #2 as an outside check would exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { deBoor, mulberry32 } from "../../../tests/reference.js";
import { BSplineCurve, init } from "../../src/node.js";
import { awkwardCurve, expectError, expectSameBits, type P, SQUARE, ULP } from "./curve-checks.js";

beforeAll(async () => {
  await init();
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
