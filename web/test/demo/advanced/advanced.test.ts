// The demo's advanced mode without a page (#9): the knot editor's basis functions against an
// independent Cox–de Boor recursion, the link fields (bad ones named, never fatal), the JSON
// fields, and the string tables (same keys and parameters in English and German).
import { beforeAll, describe, expect, it } from "vitest";
import {
  basisFunctions,
  basisPieces,
  extendedKnots,
  greville,
} from "../../../src/demo/advanced/basis.js";
import { readSplineFields, splineFields } from "../../../src/demo/advanced/io.js";
import { knotGroups } from "../../../src/demo/advanced/knot-editor.js";
import { checkSpline, encodeAdvanced } from "../../../src/demo/advanced/state.js";
import {
  decodeState,
  defaultState,
  encodeState,
  limitProblems,
} from "../../../src/demo/page/state.js";
import { buildCurve, readSpline } from "../../../src/figure/spline.js";
import { clampedKnots, init } from "../../../src/node.js";
import { DEMO_LOCALES } from "../../i18n/demo-tables.js";

beforeAll(() => init());

/** N_{i,p}(u) by the Cox–de Boor recursion (right-continuous; the last knot closes the range). */
function coxDeBoor(knots: readonly number[], i: number, p: number, u: number): number {
  if (p === 0) {
    const last = knots[knots.length - 1];
    if (u === last) {
      // The last non-empty span includes its right end.
      let k = knots.length - 2;
      while (k > 0 && knots[k] === last) k--;
      return i === k ? 1 : 0;
    }
    return knots[i] <= u && u < knots[i + 1] ? 1 : 0;
  }
  const a = knots[i + p] - knots[i];
  const b = knots[i + p + 1] - knots[i + 1];
  const left = a > 0 ? ((u - knots[i]) / a) * coxDeBoor(knots, i, p - 1, u) : 0;
  const right = b > 0 ? ((knots[i + p + 1] - u) / b) * coxDeBoor(knots, i + 1, p - 1, u) : 0;
  return left + right;
}

describe("the knot editor's basis functions", () => {
  const vectors: [number, number[]][] = [
    [1, [0, 1, 2, 3, 4, 5]],
    [2, [0, 0, 0, 1, 1, 2.5, 4, 4, 5, 5, 5]],
    [3, [0, 0.5, 1, 1, 1, 2, 3.5, 4, 6, 7]],
    [5, [0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3]],
    [7, Array.from({ length: 17 }, (_, j) => j / 2)],
  ];
  it.each(vectors)(
    "degree %i: (u, N_i(u)) over the whole knot range, as Cox–de Boor",
    (p, knots) => {
      const n = knots.length - p - 1;
      const basis = basisFunctions(knots, p, 8);
      expect(basis).toHaveLength(n);
      for (let i = 0; i < n; i++) {
        const s = basis[i];
        expect(s[0]).toBeCloseTo(knots[0], 12);
        expect(s[s.length - 2]).toBeCloseTo(knots[knots.length - 1], 12);
        for (let j = 0; j < s.length; j += 2) {
          const expected = coxDeBoor(knots, i, p, s[j]);
          expect(Math.abs(s[j + 1] - expected), `N${i} at u = ${s[j]}`).toBeLessThan(1e-9);
        }
      }
      // Partition of unity on the domain [t_p, t_n].
      for (let j = 0; j < basis[0].length; j += 2) {
        const u = basis[0][j];
        if (u < knots[p] || u > knots[n]) continue;
        const sum = basis.reduce((acc, s) => acc + s[j + 1], 0);
        expect(sum).toBeCloseTo(1, 9);
      }
    },
  );

  it.each([3, 7])(
    "degree %i at 10,000 points: each function on its own p + 1 spans only, O(n · p) (#20)",
    (p) => {
      const n = 10_000;
      const knots = Array.from({ length: n + p + 1 }, (_, j) => j - p + (j % 3) * 0.25);
      const pieces = basisPieces(knots, p, 2);
      // Every function on its p + 1 spans, and nothing else.
      expect(pieces.length).toBe(n * (p + 1));
      const outside = pieces.filter((q) => q.span < q.index || q.span > q.index + p);
      expect(outside).toEqual([]);
      // Values as Cox–de Boor, at a few functions; a subset costs one curve, as many numbers.
      const some = [0, 997, 4000, 9999];
      const subset = basisPieces(knots, p, 2, some);
      expect(subset.map((q) => q.index)).toEqual(some.flatMap((i) => Array(p + 1).fill(i)));
      for (const piece of subset) {
        piece.values.forEach((v, s) => {
          const u = piece.a + ((piece.b - piece.a) * s) / 2;
          const expected = coxDeBoor(knots, piece.index, p, u);
          expect(Math.abs(v - expected), `N${piece.index} at ${u}`).toBeLessThan(1e-9);
        });
      }
    },
    30_000,
  );

  it("extends the knots by p unit steps and takes Greville abscissae", () => {
    expect(extendedKnots([0, 0, 1, 1], 1)).toEqual([-1, 0, 0, 1, 1, 2]);
    expect(greville([0, 0, 0, 1, 2, 2, 2], 2)).toEqual([0, 0.5, 1.5, 2]);
    expect(knotGroups([0, 0, 1, 2, 2, 2])).toEqual([
      [0, 1],
      [2, 2],
      [3, 5],
    ]);
  });
});

describe("advanced mode in the link", () => {
  const points = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170";

  it("round-trips degree, knots, weights (full precision), interpolation and the mode", () => {
    const s = defaultState();
    s.advanced = true;
    s.spline = {
      degree: 2,
      knots: [0, 0, 0, 1, 1.25, 3, 4, 4, 4],
      weights: [1, Math.SQRT1_2, 1, 2, 1, 1],
      interpolate: false,
    };
    s.points = s.points.slice(0, 6);
    const back = decodeState(encodeState(s));
    expect(back.advanced).toBe(true);
    expect(back.spline).toEqual(s.spline);
    expect(encodeAdvanced({})).toEqual([]);
    expect(decodeState(`${points}&ip=1`).spline).toEqual({
      degree: 3,
      knots: null,
      weights: null,
      interpolate: true,
    });
  });

  it("ignores a malformed field, names it, and keeps the rest", () => {
    const cases: [string, RegExp][] = [
      ["deg=0", /the degree \(an integer from 1 to 7, got "0"\)/],
      ["deg=2.5", /the degree/],
      ["k=0,1,,2", /the knots/],
      ["k=0,1,1e9", /the knots/],
      ["w=1,-1", /the weights/],
      ["w=1,NaN", /the weights/],
    ];
    for (const [field, pattern] of cases) {
      const problems: string[] = [];
      const s = decodeState(`${points}&a=1&${field}`, undefined, problems);
      expect(problems, field).toHaveLength(1);
      expect(problems[0]).toMatch(pattern);
      expect(s.points).toHaveLength(7);
      expect(s.advanced).toBe(true);
    }
  });

  it("settings the core rejects are dropped with its reason; too few points are not an error", () => {
    const problems: string[] = [];
    const pts = defaultState().points;
    const build = (
      p: readonly (typeof pts)[number][],
      closed: boolean,
      s: Parameters<typeof readSpline>[0],
    ) => buildCurve(p, closed, readSpline(s));
    const bad = { degree: 2, knots: [0, 1, 2], weights: null, interpolate: false };
    expect(checkSpline(pts, false, bad, build, problems)).toBeUndefined();
    expect(problems[0]).toMatch(/knots must have n \+ degree \+ 1 = 10/);
    const good = {
      degree: 2,
      knots: Array.from(clampedKnots(7, 2)),
      weights: null,
      interpolate: false,
    };
    expect(checkSpline(pts, false, good, build, [])).toBe(good);
  });
});

describe("advanced mode in JSON", () => {
  it("writes only what differs from the notes' curve and reads it back", () => {
    const s = { degree: 2, knots: [0, 0, 0, 1, 1, 1], weights: [1, 2, 1], interpolate: false };
    expect(splineFields({ degree: 3, knots: null, weights: null, interpolate: false })).toEqual({});
    expect(readSplineFields({ points: [], ...splineFields(s) })).toEqual({
      spline: s,
      problems: [],
    });
    expect(readSplineFields([[0, 0]]).spline.degree).toBe(3);
  });
  it("names and ignores malformed fields", () => {
    const { spline, problems } = readSplineFields({
      degree: 12,
      knots: "0,1",
      weights: [1, 0],
      interpolate: "yes",
    });
    expect(spline).toEqual({ degree: 3, knots: null, weights: null, interpolate: false });
    expect(problems).toHaveLength(4);
  });
  it("imports only what a link and a saved session hold (the same limits both ways)", () => {
    const far = readSplineFields({
      degree: 2,
      knots: [0, 0, 0, 1, 2, 2e6],
      weights: [1, 1e101, 1],
    });
    expect(far.spline).toEqual({ degree: 2, knots: null, weights: null, interpolate: false });
    expect(far.problems).toHaveLength(2);
    const edge = { degree: 2, knots: [-1e6, -1e6, 0, 1, 1e6, 1e6], weights: [1e-100, 1, 1e100] };
    const read = readSplineFields(edge);
    expect(read.problems).toEqual([]);
    // What was imported is written to the link and read back as it was.
    const state = { ...defaultState(), spline: read.spline };
    expect(limitProblems(state)).toEqual([]);
    expect(decodeState(encodeState(state)).spline).toEqual(read.spline);
  });
});

describe("the string tables", () => {
  it("have the same advanced keys and parameters in English and German", () => {
    const params = (text: string) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    const { en, de } = DEMO_LOCALES;
    const keys = Object.keys(en).filter((k) => k.startsWith("advanced."));
    expect(keys.length).toBeGreaterThan(80);
    for (const key of keys) {
      const german = (de as Record<string, string>)[key];
      expect(german, key).toBeTypeOf("string");
      expect(params(german), key).toEqual(params((en as Record<string, string>)[key]));
    }
  });
});
