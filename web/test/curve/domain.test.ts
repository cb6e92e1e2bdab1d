// The npm contract of issue #2, this part: minimum-size curves, knots and the ends of the
// domain. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are the contract of #2 as an outside check would
// exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { deBoor, mulberry32 } from "../../../tests/reference.js";
import { BSplineCurve, init } from "../../src/node.js";
import {
  awkwardCurve,
  expectError,
  expectSameBits,
  magnitude,
  type P,
  ULP,
} from "./curve-checks.js";

beforeAll(async () => {
  await init();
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
