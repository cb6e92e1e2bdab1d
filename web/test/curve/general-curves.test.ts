// Curves of any degree, knots and weights through the package API (#9): the defaults, the de Boor
// triangle, knot insertion, Bézier segments, the exact circle, interpolation against d3-shape's
// curveNatural, and the errors. The maths is checked against scipy in the Rust core's tests.
import { curveNatural, line } from "d3-shape";
import { beforeAll, describe, expect, it } from "vitest";
import { mulberry32 } from "../../../tests/reference.js";
import { BSplineCurve, clampedKnots, init, periodicKnots, uniformKnots } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

type P = [number, number];
const close = (a: readonly number[], b: readonly number[], tol = 1e-9) => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++)
    expect(Math.abs(a[i] - b[i]), `[${i}] ${a[i]} vs ${b[i]}`).toBeLessThan(tol);
};

function randomPoints(random: () => number, n: number): P[] {
  return Array.from({ length: n }, () => [random() * 100, random() * 100]);
}

describe("general curves", () => {
  it("degree 3 with the default knots is the notes' curve, with the same domain", () => {
    const pts = randomPoints(mulberry32(1), 7);
    const cubic = new BSplineCurve(pts);
    const general = new BSplineCurve(pts, { degree: 3, knots: uniformKnots(7, 3) });
    expect(general.domain).toEqual(cubic.domain);
    expect(general.degree).toBe(3);
    for (let u = 0; u <= 4; u += 0.25) close(general.pointAt(u), cubic.pointAt(u));
    close(Array.from(general.sample(8)), Array.from(cubic.sample(8)));
  });

  it("clamped knots start at P0 and end at P_{n−1}; the domain is [knots[p], knots[n]]", () => {
    const pts = randomPoints(mulberry32(2), 6);
    for (let degree = 1; degree <= 5; degree++) {
      const knots = clampedKnots(6, degree);
      const curve = new BSplineCurve(pts, { degree, knots });
      expect(curve.domain).toEqual([knots[degree], knots[6]]);
      close(curve.pointAt(curve.domain[0]), pts[0]);
      close(curve.pointAt(curve.domain[1]), pts[5]);
    }
  });

  it("the de Boor triangle has degree + 1 levels and ends in pointAt(u)", () => {
    const pts = randomPoints(mulberry32(3), 9);
    for (let degree = 1; degree <= 7; degree++) {
      const curve = new BSplineCurve(pts, { degree, knots: clampedKnots(9, degree) });
      const [a, b] = curve.domain;
      const u = a + 0.37 * (b - a);
      const levels = curve.deBoorPoints(u);
      expect(levels.map((l) => l.length)).toEqual(
        Array.from({ length: degree + 1 }, (_, r) => degree + 1 - r),
      );
      close(levels[degree][0], curve.pointAt(u));
    }
    // The uniform cubic curve has one too.
    const cubic = new BSplineCurve(pts);
    close(cubic.deBoorPoints(2.5)[3][0], cubic.pointAt(2.5));
  });

  it("knot insertion adds a point and a knot and keeps the shape", () => {
    const random = mulberry32(4);
    for (let degree = 1; degree <= 7; degree++) {
      const pts = randomPoints(random, 10);
      const knots = clampedKnots(10, degree);
      const weights = Array.from({ length: 10 }, () => 0.5 + random());
      const curve = new BSplineCurve(pts, { degree, knots, weights });
      const [a, b] = curve.domain;
      const finer = curve.withKnotInserted(a + 0.4 * (b - a));
      expect(finer.pointCount).toBe(11);
      expect(finer.knots?.length).toBe(knots.length + 1);
      for (let f = 0; f <= 1; f += 0.05)
        close(finer.pointAt(a + f * (b - a)), curve.pointAt(a + f * (b - a)));
    }
  });

  it("Bézier segments reproduce the curve", () => {
    const pts = randomPoints(mulberry32(5), 8);
    const knots = [0, 0, 0, 1, 1.5, 3, 3, 4, 6, 6, 6];
    const curve = new BSplineCurve(pts, { degree: 2, knots });
    const { degree, count, points } = curve.toBezierSegments();
    expect(degree).toBe(2);
    expect(count).toBe(5); // the non-empty spans [0,1], [1,1.5], [1.5,3], [3,4], [4,6]
    const bernstein = (s: number, t: number): P => {
      const p = (j: number): P => [points[2 * (3 * s + j)], points[2 * (3 * s + j) + 1]];
      const w = [(1 - t) ** 2, 2 * t * (1 - t), t * t];
      return [0, 1].map((c) => w[0] * p(0)[c] + w[1] * p(1)[c] + w[2] * p(2)[c]) as P;
    };
    close(bernstein(0, 0.5), curve.pointAt(0.5));
    close(bernstein(3, 1), curve.pointAt(4));
  });

  it("the exact circle: a quadratic rational curve stays at distance 1", () => {
    const s = Math.SQRT1_2;
    const pts: P[] = [
      [1, 0],
      [1, 1],
      [0, 1],
      [-1, 1],
      [-1, 0],
      [-1, -1],
      [0, -1],
      [1, -1],
      [1, 0],
    ];
    const curve = new BSplineCurve(pts, {
      degree: 2,
      knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
      weights: [1, s, 1, s, 1, s, 1, s, 1],
    });
    const samples = curve.sample(16);
    for (let i = 0; i < samples.length; i += 2) {
      expect(Math.abs(Math.hypot(samples[i], samples[i + 1]) - 1)).toBeLessThan(1e-12);
    }
  });

  it("closed curves of any degree wrap: domain [0, n], first point = last point", () => {
    const pts = randomPoints(mulberry32(6), 5);
    for (let degree = 1; degree <= 4; degree++) {
      const curve = new BSplineCurve(pts, { degree, closed: true });
      expect(curve.domain).toEqual([0, 5]);
      close(curve.pointAt(0), curve.pointAt(5));
    }
    expect(periodicKnots(5, 2).length).toBe(5 + 2 * 2 + 1);
  });

  it("bad degree, knots and weights are RangeErrors naming the problem; nothing is half-made", () => {
    const pts = randomPoints(mulberry32(7), 5);
    const cases: [object, RegExp][] = [
      [{ degree: 0 }, /degree must be at least 1/],
      [{ degree: 5 }, /degree 5 needs at least 6 control points/],
      [{ degree: 1.5 }, /degree must be a non-negative integer/],
      [{ degree: 2, knots: [0, 1, 2] }, /knots must have n \+ degree \+ 1 = 8/],
      [
        { degree: 2, knots: [0, 1, 2, 3, 5, 4, 6, 7] },
        /knots\[5\] = 4 is less than knots\[4\] = 5/,
      ],
      [{ degree: 2, knots: [0, 0, 0, 0, 0, 0, 1, 1] }, /repeats|empty/],
      [{ degree: 2, weights: [1, 1, 1] }, /weights must have one entry per control point \(5\)/],
      [{ degree: 2, weights: [1, 0, 1, 1, 1] }, /weights\[1\] = 0 must be positive/],
      [{ degree: 2, weights: [1, -1, 1, 1, 1] }, /weights\[1\] = -1 must be positive/],
      [
        { degree: 2, weights: [1, Number.NaN, 1, 1, 1] },
        /weights\[1\] = NaN is not a finite number/,
      ],
    ];
    for (const [options, pattern] of cases) {
      let error: unknown;
      try {
        new BSplineCurve(pts, options);
      } catch (e) {
        error = e;
      }
      expect(error, JSON.stringify(options)).toBeInstanceOf(RangeError);
      expect((error as Error).message).toMatch(pattern);
    }
    expect(() => new BSplineCurve(pts, { degree: "2" as never })).toThrow(TypeError);
    expect(() => new BSplineCurve(pts, { degree: 2, knots: ["0"] as never })).toThrow(/knots\[0\]/);
    expect(() => new BSplineCurve(pts, { closed: true, knots: uniformKnots(5, 3) })).toThrow(
      RangeError,
    );
    const general = new BSplineCurve(pts, { degree: 2 });
    expect(() => general.joinDerivatives(1)).toThrow(/uniform cubic curve/);
    expect(() => general.withKnotInserted(1e9)).toThrow(RangeError);
    general.setPoint(1, 5, 5);
    expect(() => general.setPoint(9, 5, 5)).toThrow(RangeError);
    expect(() => general.setPoint(1, Number.NaN, 5)).toThrow(TypeError);
    close(Array.from(general.getPoints().subarray(2, 4)), [5, 5]);
  });
});

describe("BSplineCurve.interpolate", () => {
  it("passes through every data point at u = j, and is d3-shape's curveNatural", () => {
    const data = randomPoints(mulberry32(8), 9);
    const curve = BSplineCurve.interpolate(data);
    expect(curve.pointCount).toBe(11);
    expect(curve.domain).toEqual([0, 8]);
    for (let j = 0; j < 9; j++) close(curve.pointAt(j), data[j]);
    // Natural ends: Q″ = 0 at both ends.
    close(curve.derivativeAt(0, 2), [0, 0]);
    close(curve.derivativeAt(8, 2), [0, 0]);
    // curveNatural draws one cubic Bézier per interval; compare its control points.
    const beziers: number[] = [];
    const recorder = {
      moveTo: (x: number, y: number) => beziers.push(x, y),
      bezierCurveTo: (...v: number[]) => beziers.push(...v),
      lineTo: () => {},
      closePath: () => {},
    };
    line()
      .curve(curveNatural)
      .context(recorder as never)(data);
    close(Array.from(curve.toBezier()), beziers, 1e-9);
  });

  it("closed: n control points, through D_j at u = j", () => {
    const data = randomPoints(mulberry32(9), 6);
    const curve = BSplineCurve.interpolate(data, { closed: true });
    expect(curve.pointCount).toBe(6);
    for (let j = 0; j < 6; j++) close(curve.pointAt(j), data[j]);
  });

  it("too few data points are RangeErrors", () => {
    expect(() => BSplineCurve.interpolate([[0, 0]])).toThrow(/at least 2 data points, got 1/);
    expect(() =>
      BSplineCurve.interpolate(
        [
          [0, 0],
          [1, 1],
        ],
        { closed: true },
      ),
    ).toThrow(/at least 3/);
    expect(() => BSplineCurve.interpolate([[0, "x"]] as never)).toThrow(/data\[0\]\[1\]/);
  });
});
