// The npm contract of issue #2, this part: setPoint against freshly built curves, and independent
// references (de Boor, the hodograph) at awkward scales. The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together
// are the contract of #2 as an outside check would exercise it; bspline-curve.test.ts covers the basics.
import { beforeAll, describe, expect, it } from "vitest";
import { deBoor, mulberry32 } from "../../../tests/reference.js";
import { BSplineCurve, init, MAX_ABS_COORDINATE } from "../../src/node.js";
import {
  awkwardCurve,
  differenceScale,
  expectError,
  expectSameBits,
  hodograph,
  magnitude,
  type P,
  SQUARE,
  snapshot,
  ULP,
} from "./curve-checks.js";

beforeAll(async () => {
  await init();
});

describe("setPoint", () => {
  it("equals a freshly built curve, bit for bit, after random moves (open, closed, awkward)", () => {
    const random = mulberry32(77);
    for (let c = 0; c < 24; c++) {
      const closed = c % 2 === 0;
      const offset = [0, 1e9, 1e12, 0][c % 4];
      const spread = [100, 1e3, 1, 1e-12][c % 4];
      const pts = awkwardCurve(random, offset, spread, (closed ? 3 : 4) + (c % 7));
      const curve = new BSplineCurve(pts, { closed });
      for (let move = 0; move < 12; move++) {
        const i = Math.floor(random() * pts.length);
        const p: P =
          random() < 0.2
            ? [...pts[(i + 1) % pts.length]]
            : awkwardCurve(random, offset, spread, 1)[0];
        const before = Array.from({ length: curve.segmentCount }, (_, k) =>
          Array.from(curve.segmentCoefficients(k)),
        );
        curve.setPoint(i, p[0], p[1]);
        pts[i] = p;
        const fresh = new BSplineCurve(pts, { closed });
        expectSameBits(curve.getPoints(), fresh.getPoints(), "points");
        expectSameBits(curve.allCoefficients(), fresh.allCoefficients(), "coefficients");
        expectSameBits(curve.toBezier(), fresh.toBezier(), "toBezier");
        expectSameBits(curve.sample(3), fresh.sample(3), "sample");
        expectSameBits(
          curve.sample(3, { method: "forward-differences" }),
          fresh.sample(3, { method: "forward-differences" }),
          "fd",
        );
        // Only the segments that P_i influences may have changed.
        const affected = curve.segmentsAffectedBy(i);
        before.forEach((coeffs, k) => {
          if (!affected.includes(k))
            expectSameBits(curve.segmentCoefficients(k), coeffs, `segment ${k}`);
        });
        fresh.free();
      }
      curve.free();
    }
  });

  it("leaves the curve unchanged on every kind of error", () => {
    const curve = new BSplineCurve(SQUARE, { closed: true });
    const before = snapshot(curve);
    const cases: [unknown, unknown, unknown, ErrorConstructor, RegExp][] = [
      [5, 0, 0, RangeError, /\b5\b/],
      [-1, 0, 0, RangeError, /i/],
      [0.5, 0, 0, RangeError, /i/],
      [2 ** 53, 0, 0, RangeError, /i/],
      [Number.NaN, 0, 0, RangeError, /i/],
      ["1", 0, 0, TypeError, /i/],
      [null, 0, 0, TypeError, /i/],
      [1n, 0, 0, TypeError, /i/],
      [undefined, 0, 0, TypeError, /i/],
      [1, Number.NaN, 0, TypeError, /points\[1\]/],
      [1, 0, Number.NaN, TypeError, /points\[1\]/],
      [1, Number.POSITIVE_INFINITY, 0, TypeError, /points\[1\]/],
      [1, 0, Number.NEGATIVE_INFINITY, TypeError, /points\[1\]/],
      [1, 1e301, 0, TypeError, /points\[1\]/],
      [1, 0, -Number.MAX_VALUE, TypeError, /points\[1\]/],
      [1, "3", 0, TypeError, /x/],
      [1, 0, null, TypeError, /y/],
      [1, undefined, 0, TypeError, /x/],
      [1, 0, undefined, TypeError, /y/],
      [1, 2n, 0, TypeError, /x/],
      [1, true, 0, TypeError, /x/],
      [1, [3], 0, TypeError, /x/],
    ];
    for (const [i, x, y, type, pattern] of cases) {
      expectError(() => curve.setPoint(i as number, x as number, y as number), type, pattern);
      expect(snapshot(curve), `setPoint(${String(i)}, ${String(x)}, ${String(y)})`).toEqual(before);
    }
    curve.setPoint(1, -0, MAX_ABS_COORDINATE);
    expect(curve.getPoints()[2]).toBe(-0);
    expect([...curve.sample(4), ...curve.derivativeAt(2.5, 3)].every(Number.isFinite)).toBe(true);
  });
});

describe("independent references at awkward scales", () => {
  const cases: [string, number, number][] = [
    ["plain", 0, 100],
    ["offset 1e9", 1e9, 1e3],
    ["offset -1e12", -1e12, 1e3],
    ["offset 1e12, spread 1", 1e12, 1],
    ["tiny 1e-12", 0, 1e-12],
    ["tiny 1e-12 at offset 1", 1, 1e-12],
  ];
  for (const [name, offset, spread] of cases) {
    for (const closed of [false, true]) {
      it(`points (de Boor) and derivatives (hodograph) at 1e-12 relative: ${name}, ${closed ? "closed" : "open"}`, () => {
        const random = mulberry32(
          Math.round(Math.log2(Math.abs(offset) + 2) * 1000 + spread * 7) + Number(closed),
        );
        for (let c = 0; c < 12; c++) {
          let pts = awkwardCurve(
            random,
            offset,
            spread,
            (closed ? 3 : 4) + Math.floor(random() * 9),
          );
          if (c % 3 === 1) pts = pts.map((p, i) => (i > 0 && random() < 0.4 ? pts[i - 1] : p)); // repeats
          if (c % 3 === 2) pts = pts.map(([x]): P => [x, 3 * (x - offset) + offset]); // collinear
          const curve = new BSplineCurve(pts, { closed });
          const m = magnitude(pts);
          // A reference origin inside the cloud: de Boor's convex combinations then round
          // relative to the spread, not to the offset.
          const o = pts[0];
          const local = pts.map((p): P => [p[0] - o[0], p[1] - o[1]]);
          const scales = [1, 2, 3].map((r) => differenceScale(pts, closed, r));
          for (let j = 0; j <= 8 * curve.segmentCount; j++) {
            const u = j / 8;
            const got = curve.pointAt(u);
            const ref = deBoor(local, closed, u);
            for (const axis of [0, 1]) {
              const want = ref[axis] + o[axis];
              const tol = 4 * ULP * m + 1e-12 * spread;
              if (!(Math.abs(got[axis] - want) <= tol)) {
                throw new Error(
                  `pointAt(${u})[${axis}] = ${got[axis]}, de Boor ${want}: ${JSON.stringify(pts)}`,
                );
              }
            }
            for (const order of [1, 2, 3] as const) {
              const d = curve.derivativeAt(u, order);
              const want = hodograph(pts, closed, u, order);
              for (const axis of [0, 1]) {
                const tol = 1e-12 * scales[order - 1];
                if (!(Math.abs(d[axis] - want[axis]) <= tol)) {
                  throw new Error(
                    `derivativeAt(${u}, ${order})[${axis}] = ${d[axis]}, hodograph ${want[axis]} (tol ${tol}): ${JSON.stringify(pts)}`,
                  );
                }
              }
            }
          }
          if (c % 3 === 2) {
            // Collinear control points give a curve on the same line.
            const s = curve.sample(5);
            for (let i = 0; i < s.length; i += 2) {
              expect(Math.abs(s[i + 1] - offset - 3 * (s[i] - offset))).toBeLessThanOrEqual(
                8 * ULP * m + 1e-12 * spread,
              );
            }
          }
          curve.free();
        }
      });
    }
  }

  it("four coincident points: the curve is that point exactly, every derivative exactly 0", () => {
    for (const p of [
      [3, -7],
      [1e12 + 0.5, -1e9],
      [1e-12, 5e-324],
      [1e300, -1e300],
      [-0, 0],
    ] as P[]) {
      for (const closed of [false, true]) {
        const curve = new BSplineCurve([p, p, p, p], { closed });
        for (let j = 0; j <= 4 * curve.segmentCount; j++) {
          const u = j / 4;
          const [x, y] = curve.pointAt(u);
          expect(x === p[0] && y === p[1], `pointAt(${u}) of ${p}`).toBe(true);
          for (const order of [1, 2, 3]) {
            const [dx, dy] = curve.derivativeAt(u, order);
            expect(dx === 0 && dy === 0, `derivativeAt(${u}, ${order}) of ${p}: ${dx}, ${dy}`).toBe(
              true,
            );
          }
        }
        const s = curve.sample(5, { method: "forward-differences" });
        for (let i = 0; i < s.length; i += 2) expect(s[i] === p[0] && s[i + 1] === p[1]).toBe(true);
        const bez = curve.toBezier();
        for (let i = 0; i < bez.length; i++)
          expect(Math.abs(bez[i] - p[i % 2])).toBeLessThanOrEqual(2 * ULP * Math.abs(p[i % 2]));
        expect(curve.curvatureAt(0.5)).toBe(0);
        curve.free();
      }
    }
  });
});
