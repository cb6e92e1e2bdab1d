// The plotting numbers (the notes' loop, the robust loop, forward differences) and the four
// evaluation methods with their counted operations, against the library's own sampling.
import { beforeAll, describe, expect, it } from "vitest";
import {
  CountingArithmetic,
  countOperations,
  EVALUATION_METHODS,
  evaluateSegment,
  type SegmentForms,
  sampleInJavaScript,
} from "../../../src/demo/maths/evaluation.js";
import {
  axisCubics,
  bruteForce,
  type Cubic,
  differenceStart,
  differenceTable,
  horner,
  notesLoop,
  robustLoop,
} from "../../../src/demo/maths/plotting.js";
import { BSplineCurve, init } from "../../../src/node.js";

beforeAll(() => init());

const POINTS: [number, number][] = [
  [60, 280],
  [120, 90],
  [230, 70],
  [300, 250],
  [420, 290],
  [500, 100],
];

describe("the notes' loop for (t = 0; t <= 1; t += δ)", () => {
  it("runs 20 times for δ = 0.05, not 21: t reaches 1.0000000000000002 and the knot is lost", () => {
    const loop = notesLoop(0.05);
    expect(loop.runs).toBe(20);
    expect(loop.intended).toBe(21);
    expect(loop.reachesOne).toBe(false);
    expect(loop.exit).toBe(1.0000000000000002);
    expect(loop.last).toBeCloseTo(0.95, 12);
  });

  it("is exact for binary fractions (δ = 0.25, 0.5) and lucky for δ = 0.1", () => {
    expect(notesLoop(0.25)).toMatchObject({ runs: 5, reachesOne: true, intended: 5 });
    expect(notesLoop(0.5)).toMatchObject({ runs: 3, reachesOne: true, intended: 3 });
    // 0.1 added ten times is 0.9999999999999999: eleven runs, the last one just short of 1.
    expect(notesLoop(0.1)).toMatchObject({ runs: 11, reachesOne: false, intended: 11 });
    expect(notesLoop(0.3).intended).toBeUndefined();
  });

  it("rejects a step that would never end", () => {
    expect(() => notesLoop(0)).toThrow(RangeError);
    expect(() => notesLoop(-1)).toThrow(RangeError);
    expect(() => notesLoop(Number.NaN)).toThrow(RangeError);
  });

  it("the robust loop t = j / n always ends exactly at 1", () => {
    for (const n of [1, 3, 20, 100]) {
      const ts = robustLoop(n);
      expect(ts).toHaveLength(n + 1);
      expect(ts[0]).toBe(0);
      expect(ts[n]).toBe(1);
    }
  });
});

describe("forward differences", () => {
  const cubic: Cubic = [2, -3, 5, 7];
  it("start values are f₀ = d, Δf₀ = aδ³ + bδ² + cδ, Δ²f₀ = 6aδ³ + 2bδ², Δ³f = 6aδ³", () => {
    const delta = 0.25;
    const f = (t: number) => horner(cubic, t);
    const s = differenceStart(cubic, delta);
    // Against the definitions: differences of f at 0, δ, 2δ, 3δ.
    const [f0, f1, f2, f3] = [0, 1, 2, 3].map((j) => f(j * delta));
    expect(s.f).toBe(f0);
    expect(s.d1).toBeCloseTo(f1 - f0, 12);
    expect(s.d2).toBeCloseTo(f2 - 2 * f1 + f0, 12);
    expect(s.d3).toBeCloseTo(f3 - 3 * f2 + 3 * f1 - f0, 12);
  });

  it("the table's f column is the cubic at t = jδ, by additions only", () => {
    const delta = 0.1;
    const rows = differenceTable(differenceStart(cubic, delta), delta, 11);
    for (const row of rows) {
      expect(row.f).toBeCloseTo(horner(cubic, row.j * delta), 10);
      expect(row.d1).toBeCloseTo(
        horner(cubic, (row.j + 1) * delta) - horner(cubic, row.j * delta),
        10,
      );
    }
    // Each row follows from the one before: f += Δf, Δf += Δ²f.
    for (let j = 1; j < rows.length; j++) {
      expect(rows[j].f).toBe(rows[j - 1].f + rows[j - 1].d1);
      expect(rows[j].d1).toBe(rows[j - 1].d1 + rows[j - 1].d2);
    }
  });

  it("match the library's forward-difference samples of a real segment", () => {
    const curve = new BSplineCurve(POINTS);
    const n = 8;
    const samples = curve.sample(n, { method: "forward-differences" });
    for (let k = 0; k < curve.segmentCount; k++) {
      const { x, y } = axisCubics(curve.segmentCoefficients(k));
      const xs = differenceTable(differenceStart(x, 1 / n), 1 / n, n);
      const ys = differenceTable(differenceStart(y, 1 / n), 1 / n, n);
      for (let j = 0; j < n; j++) {
        expect(xs[j].f).toBeCloseTo(samples[2 * (k * n + j)], 9);
        expect(ys[j].f).toBeCloseTo(samples[2 * (k * n + j) + 1], 9);
      }
    }
    curve.free();
  });

  it("brute force and Horner agree", () => {
    for (const t of [0, 0.3, 0.5, 1])
      expect(bruteForce(cubic, t)).toBeCloseTo(horner(cubic, t), 12);
  });
});

describe("evaluation methods", () => {
  it("count the operations per point and per segment (counted by running them)", () => {
    const counts = Object.fromEntries(EVALUATION_METHODS.map((m) => [m, countOperations(m)]));
    expect(counts["brute-force"].perPoint).toEqual({ multiplications: 12, additions: 6 });
    expect(counts.horner.perPoint).toEqual({ multiplications: 6, additions: 6 });
    expect(counts["forward-differences"].perPoint).toEqual({ multiplications: 0, additions: 6 });
    expect(counts["forward-differences"].perSegment).toEqual({ multiplications: 12, additions: 6 });
    expect(counts["de-casteljau"].perPoint).toEqual({ multiplications: 12, additions: 24 });
    for (const m of ["brute-force", "horner", "de-casteljau"] as const)
      expect(counts[m].perSegment).toEqual({ multiplications: 0, additions: 0 });
  });

  it("the counted and the plain JavaScript samplers give the library's points", () => {
    const curve = new BSplineCurve(POINTS);
    const n = 10;
    const expected = curve.sample(n);
    const coefficients = curve.allCoefficients();
    const bezier = curve.toBezier();
    for (const method of EVALUATION_METHODS) {
      const out = sampleInJavaScript(
        method,
        coefficients,
        bezier,
        n,
        new Float64Array(expected.length),
      );
      for (let i = 0; i < expected.length; i++) expect(out[i]).toBeCloseTo(expected[i], 8);
      for (let k = 0; k < curve.segmentCount; k++) {
        const { x, y } = axisCubics(coefficients.subarray(8 * k, 8 * k + 8));
        const forms: SegmentForms = { x, y, bezier: [...bezier.subarray(6 * k, 6 * k + 8)] };
        const pts = evaluateSegment(method, forms, n, new CountingArithmetic());
        for (let j = 0; j < n; j++) {
          expect(pts[2 * j]).toBeCloseTo(expected[2 * (k * n + j)], 8);
          expect(pts[2 * j + 1]).toBeCloseTo(expected[2 * (k * n + j) + 1], 8);
        }
      }
    }
    curve.free();
  });
});
