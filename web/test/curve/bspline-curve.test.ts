// The TypeScript API of issue #2 against independent references: Cox–de Boor (tests/reference.ts),
// d3-shape's curveBasisOpen / curveBasisClosed, closed forms, and every documented error.
import { beforeAll, describe, expect, it } from "vitest";
import {
  close,
  d3BasisBezier,
  deBoor,
  magnitude,
  mulberry32,
  randomCurve,
} from "../../../tests/reference.js";
import { core } from "../../src/core/raw.js";
import {
  BASIS_MATRIX,
  BSplineCurve,
  blendingFunctions,
  init,
  isReady,
  sampleBezierOfPolygon,
} from "../../src/node.js";

type P = [number, number];
const SQUARE: P[] = [
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
  [6, 1],
];

beforeAll(async () => {
  await init();
});

describe("init", () => {
  it("is idempotent and reports readiness", async () => {
    const first = init();
    expect(init()).toBe(first);
    await first;
    expect(isReady()).toBe(true);
  });
});

describe("BASIS_MATRIX and blendingFunctions", () => {
  it("BASIS_MATRIX is frozen and equals the Rust core's matrix", () => {
    expect(Object.isFrozen(BASIS_MATRIX)).toBe(true);
    expect(BASIS_MATRIX.every((row) => Object.isFrozen(row))).toBe(true);
    const c = core();
    c.raw.bs_basis_matrix();
    expect(BASIS_MATRIX.flat()).toEqual(Array.from(c.result.subarray(0, 16)));
    expect(BASIS_MATRIX[3]).toEqual([1 / 6, 4 / 6, 1 / 6, 0]); // the notes print −1 here: a typo
  });

  it("matches the closed forms (B_{i−1} with +3t, not the notes' −3t)", () => {
    for (const t of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
      const [b0, b1, b2, b3] = blendingFunctions(t);
      expect(b0).toBeCloseTo((1 - t) ** 3 / 6, 14);
      expect(b1).toBeCloseTo((3 * t ** 3 - 6 * t ** 2 + 4) / 6, 14);
      expect(b2).toBeCloseTo((-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6, 14);
      expect(b3).toBeCloseTo(t ** 3 / 6, 14);
      expect(b0 + b1 + b2 + b3).toBeCloseTo(1, 14);
    }
  });

  it("refuses t outside [0, 1]", () => {
    expect(() => blendingFunctions(1.5)).toThrow(RangeError);
    expect(() => blendingFunctions(Number.NaN)).toThrow(RangeError);
    expect(() => blendingFunctions("0.5" as unknown as number)).toThrow(TypeError);
  });
});

describe("BSplineCurve: shape and accepted inputs", () => {
  it("counts segments for open and closed curves", () => {
    const open = new BSplineCurve(SQUARE);
    expect([open.pointCount, open.segmentCount, open.closed]).toEqual([5, 2, false]);
    expect(open.domain).toEqual([0, 2]);
    const closed = new BSplineCurve(SQUARE, { closed: true });
    expect([closed.segmentCount, closed.closed]).toEqual([5, true]);
    expect(closed.domain).toEqual([0, 5]);
  });

  it("accepts flat arrays, Float64Array, pairs and {x, y} objects alike", () => {
    const flat = SQUARE.flat();
    const shapes = [
      flat,
      Float64Array.from(flat),
      SQUARE,
      SQUARE.map(([x, y]) => ({ x, y })),
    ] as const;
    const results = shapes.map((s) => Array.from(new BSplineCurve(s).sample(4)));
    for (const r of results) expect(r).toEqual(results[0]);
  });

  it("Q(0) is (P0 + 4P1 + P2) / 6, the notes' condition for d", () => {
    const [x, y] = new BSplineCurve(SQUARE).pointAt(0);
    expect(x).toBeCloseTo((0 + 4 * 1 + 3) / 6, 14);
    expect(y).toBeCloseTo((0 + 4 * 2 + 2) / 6, 14);
  });
});

describe("BSplineCurve against independent references on random curves", () => {
  const kinds = ["plain", "huge", "tiny", "repeated"] as const;
  for (const kind of kinds) {
    for (const closed of [false, true]) {
      it(`pointAt equals de Boor (${kind}, ${closed ? "closed" : "open"})`, () => {
        const random = mulberry32(kinds.indexOf(kind) * 10 + Number(closed) + 1);
        for (let c = 0; c < 12; c++) {
          const points = randomCurve(random, kind);
          const curve = new BSplineCurve(points, { closed });
          const m = magnitude(points);
          for (let j = 0; j <= 40; j++) {
            const u = (curve.segmentCount * j) / 40;
            const got = curve.pointAt(u);
            const want = deBoor(points, closed, u);
            const ok = close(got[0], want[0], m, 1e-13) && close(got[1], want[1], m, 1e-13);
            if (!ok)
              throw new Error(`u=${u} got ${got} want ${want} for ${JSON.stringify(points)}`);
          }
          curve.free();
        }
      });

      it(`toBezier equals d3-shape's curveBasis${closed ? "Closed" : "Open"} (${kind})`, () => {
        const random = mulberry32(100 + kinds.indexOf(kind) * 10 + Number(closed));
        for (let c = 0; c < 12; c++) {
          const points = randomCurve(random, kind);
          const curve = new BSplineCurve(points, { closed });
          const bez = curve.toBezier();
          expect(bez.length).toBe(2 * (3 * curve.segmentCount + 1));
          const d3 = d3BasisBezier(points, closed);
          // d3's closed curve starts at the join of P_{n-1}, P_0, P_1 (our segment n−1's end); rotate
          // d3's cubics so that both start at our u = 0 (the join of P0, P1, P2).
          let cubics = d3.cubics;
          if (closed) {
            const start = cubics.findIndex((cb) =>
              cb[2].every((v, axis) => close(v, bez[axis], magnitude(points), 1e-12)),
            );
            cubics = [...cubics.slice(start + 1), ...cubics.slice(0, start + 1)];
          } else {
            expect(close(d3.start[0], bez[0], magnitude(points))).toBe(true);
            expect(close(d3.start[1], bez[1], magnitude(points))).toBe(true);
          }
          expect(cubics.length).toBe(curve.segmentCount);
          cubics.forEach((cubic, k) => {
            cubic.forEach((p, j) => {
              const index = 2 * (3 * k + 1 + j);
              const ok =
                close(p[0], bez[index], magnitude(points), 1e-12) &&
                close(p[1], bez[index + 1], magnitude(points), 1e-12);
              if (!ok)
                throw new Error(
                  `segment ${k} point ${j}: d3 ${p} ours ${bez[index]},${bez[index + 1]}`,
                );
            });
          });
          curve.free();
        }
      });
    }
  }

  it("forward differences agree with direct evaluation, closed curves end where they start", () => {
    const random = mulberry32(7);
    for (let c = 0; c < 20; c++) {
      const points = randomCurve(random, c % 2 ? "huge" : "plain");
      const closed = c % 3 === 0;
      const curve = new BSplineCurve(points, { closed });
      const direct = curve.sample(20);
      const forward = curve.sample(20, { method: "forward-differences" });
      expect(direct.length).toBe(2 * (curve.segmentCount * 20 + 1));
      for (let i = 0; i < direct.length; i++) {
        expect(close(direct[i], forward[i], magnitude(points), 1e-12)).toBe(true);
      }
      if (closed) {
        expect(direct.at(-2)).toBe(direct[0]);
        expect(direct.at(-1)).toBe(direct[1]);
      }
      curve.free();
    }
  });

  it("derivatives match central finite differences of pointAt", () => {
    const curve = new BSplineCurve(SQUARE, { closed: true });
    const h = 1e-5;
    for (const u of [0.3, 1.7, 2.5, 4.2]) {
      const [dx, dy] = curve.derivativeAt(u);
      const a = curve.pointAt(u - h);
      const b = curve.pointAt(u + h);
      expect(dx).toBeCloseTo((b[0] - a[0]) / (2 * h), 6);
      expect(dy).toBeCloseTo((b[1] - a[1]) / (2 * h), 6);
      const [ddx] = curve.derivativeAt(u, 2);
      const [d1a] = curve.derivativeAt(u - h);
      const [d1b] = curve.derivativeAt(u + h);
      expect(ddx).toBeCloseTo((d1b - d1a) / (2 * h), 5);
    }
  });

  it("segment coefficients are M_BS times the segment's points", () => {
    const curve = new BSplineCurve(SQUARE);
    const c = curve.segmentCoefficients(1);
    const xs = SQUARE.slice(1, 5).map((p) => p[0]);
    BASIS_MATRIX.forEach((row, r) => {
      expect(c[r]).toBeCloseTo(
        row.reduce((s, m, j) => s + m * xs[j], 0),
        14,
      );
    });
  });

  it("local control: segmentsAffectedBy and setPoint change only those segments", () => {
    const points: P[] = Array.from({ length: 9 }, (_, i) => [i * 10, (i % 2) * 10]);
    const curve = new BSplineCurve(points);
    expect(curve.segmentsAffectedBy(0)).toEqual([0]);
    expect(curve.segmentsAffectedBy(4)).toEqual([1, 2, 3, 4]);
    expect(curve.segmentsAffectedBy(8)).toEqual([5]);
    const before = Array.from({ length: curve.segmentCount }, (_, k) =>
      Array.from(curve.segmentCoefficients(k)),
    );
    curve.setPoint(4, 42, -17);
    const changed = before
      .map((coeffs, k) => (coeffs.some((v, j) => v !== curve.segmentCoefficients(k)[j]) ? k : -1))
      .filter((k) => k >= 0);
    expect(changed).toEqual([1, 2, 3, 4]);
    const closed = new BSplineCurve(points, { closed: true });
    expect(closed.segmentsAffectedBy(0)).toEqual([0, 6, 7, 8]);
  });

  it("a triplicated control point lies on the curve", () => {
    const curve = new BSplineCurve([
      [0, 0],
      [5, 5],
      [5, 5],
      [5, 5],
      [10, 0],
    ]);
    const [x, y] = curve.pointAt(1);
    expect(x).toBeCloseTo(5, 12);
    expect(y).toBeCloseTo(5, 12);
  });

  it("the Bézier of the whole polygon runs from the first to the last point", () => {
    const s = sampleBezierOfPolygon(SQUARE, 10);
    expect(s.length).toBe(22);
    expect([s[0], s[1], s[20], s[21]]).toEqual([0, 0, 6, 1]);
  });
});

describe("bad input gets a clear error and the curve stays usable", () => {
  const expectError = (fn: () => unknown, type: ErrorConstructor, pattern: RegExp) => {
    let caught: unknown;
    try {
      fn();
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(type);
    expect((caught as Error).message).toMatch(pattern);
    expect((caught as Error).message).not.toMatch(/unreachable|panicked|RuntimeError/);
  };

  it("too few points name the count and the minimum", () => {
    expectError(() => new BSplineCurve(SQUARE.slice(0, 3)), RangeError, /4.*3|3.*4/);
    expectError(
      () => new BSplineCurve(SQUARE.slice(0, 2), { closed: true }),
      RangeError,
      /3.*2|2.*3/,
    );
    expectError(() => new BSplineCurve([]), RangeError, /0/);
  });

  it("malformed points name the index", () => {
    expectError(() => new BSplineCurve([0, 0, 1, 1, 2, 2, 3]), TypeError, /odd/);
    expectError(
      () => new BSplineCurve([0, 0, 1, 1, 2, Number.NaN, 3, 3]),
      TypeError,
      /points\[5\]/,
    );
    expectError(
      () =>
        new BSplineCurve([
          [0, 0],
          [1, 1],
          [2, Number.POSITIVE_INFINITY],
          [3, 3],
        ] as P[]),
      TypeError,
      /points\[2\]\[1\]/,
    );
    expectError(
      () => new BSplineCurve([{ x: 0, y: 0 }, { x: 1 }, { x: 2, y: 2 }, { x: 3, y: 3 }] as never),
      TypeError,
      /points\[1\]/,
    );
    expectError(
      () =>
        new BSplineCurve([
          [0, 0],
          [1, "1"],
          [2, 2],
          [3, 3],
        ] as never),
      TypeError,
      /points\[1\]\[1\]/,
    );
    expectError(
      () => new BSplineCurve([[0, 0], [1], [2, 2], [3, 3]] as never),
      TypeError,
      /points\[1\]/,
    );
    expectError(() => new BSplineCurve("nope" as never), TypeError, /points/);
    expectError(() => new BSplineCurve(SQUARE, { closed: "yes" as never }), TypeError, /closed/);
  });

  it("coordinates that would overflow are refused; the largest accepted give finite results", () => {
    expectError(
      () =>
        new BSplineCurve([
          [0, 0],
          [1, 1],
          [1e308, 2],
          [3, 3],
        ]),
      TypeError,
      /points\[2\]\[0\]/,
    );
    const big = 1e300;
    const curve = new BSplineCurve([
      [-big, big],
      [big, -big],
      [-big, -big],
      [big, big],
      [-big, big],
    ]);
    const outputs = [
      ...curve.sample(8),
      ...curve.sample(8, { method: "forward-differences" }),
      ...curve.toBezier(),
      ...curve.derivativeAt(0.5, 1),
      ...curve.derivativeAt(0.5, 2),
      ...curve.derivativeAt(1.5, 3),
      ...curve.segmentCoefficients(1),
      ...curve.segmentHull(0),
      curve.curvatureAt(0.3),
    ];
    expect(outputs.every(Number.isFinite)).toBe(true);
  });

  it("parameters and indices out of range are RangeErrors, and the curve still works", () => {
    const curve = new BSplineCurve(SQUARE);
    expectError(() => curve.pointAt(2.0000001), RangeError, /u/);
    expectError(() => curve.pointAt(-1e-9), RangeError, /u/);
    expectError(() => curve.pointAt(Number.NaN), RangeError, /u/);
    expectError(() => curve.pointAt(Number.POSITIVE_INFINITY), RangeError, /u/);
    expectError(() => curve.derivativeAt(0.5, 4), RangeError, /order/);
    expectError(() => curve.derivativeAt(0.5, 0), RangeError, /order/);
    expectError(() => curve.segmentCoefficients(2), RangeError, /k/);
    expectError(() => curve.segmentCoefficients(-1), RangeError, /k/);
    expectError(() => curve.segmentCoefficients(0.5), RangeError, /k/);
    expectError(() => curve.sample(0), RangeError, /samplesPerSegment/);
    expectError(() => curve.sample(2.5), RangeError, /samplesPerSegment/);
    expectError(() => curve.sample(1e9), RangeError, /samplesPerSegment/);
    expectError(() => curve.sample(4, { method: "fast" as never }), RangeError, /method/);
    expectError(() => curve.segmentsAffectedBy(5), RangeError, /i/);
    expectError(() => curve.setPoint(7, 0, 0), RangeError, /i/);
    expectError(() => curve.setPoint(1, Number.NaN, 0), TypeError, /points\[1\]/);
    expectError(() => curve.pointAt("1" as never), TypeError, /u/);
    // Still usable and unchanged:
    expect(curve.pointAt(0)).toEqual(new BSplineCurve(SQUARE).pointAt(0));
    expect(curve.pointAt(2)).toEqual(new BSplineCurve(SQUARE).pointAt(2));
  });

  it("free() makes later calls throw a clear Error, and is idempotent", () => {
    const curve = new BSplineCurve(SQUARE);
    curve.free();
    curve.free();
    expect(() => curve.pointAt(0)).toThrow(/freed/);
  });
});
