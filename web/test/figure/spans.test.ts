// The spans' binary searches against a walk over every span (open, closed, general knots).
import { beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve } from "../../src/curve/bspline-curve.js";
import { spanGeometry } from "../../src/figure/spans.js";
import { init } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

const points = (n: number) =>
  Array.from({ length: n }, (_, i): [number, number] => [i * 10, (i * 37) % 50]);

describe("spanGeometry", () => {
  const cases: [string, () => BSplineCurve][] = [
    ["open cubic", () => new BSplineCurve(points(12))],
    ["closed cubic", () => new BSplineCurve(points(9), { closed: true })],
    ["closed quadratic", () => new BSplineCurve(points(7), { closed: true, degree: 2 })],
    [
      "repeated knots",
      () => new BSplineCurve(points(8), { degree: 3, knots: [0, 0, 0, 0, 1, 1, 2, 3, 4, 4, 4, 4] }),
    ],
  ];
  for (const [name, make] of cases) {
    it(`${name}: affectedBy and spanAt agree with a walk over every span`, () => {
      const curve = make();
      const g = spanGeometry(curve);
      for (let i = 0; i < curve.pointCount; i++) {
        const walked = [];
        for (let k = 0; k < g.count; k++) if (g.pointsOf(k).includes(i)) walked.push(k);
        expect(g.affectedBy(i), `P${i}`).toEqual(walked);
      }
      const [a, b] = curve.domain;
      for (let j = 0; j <= 40; j++) {
        const u = a + ((b - a) * j) / 40;
        let k = 0;
        while (k + 1 < g.count && u >= g.ends[k + 1]) k++;
        expect(g.spanAt(u), `u = ${u}`).toBe(k);
      }
      curve.free();
    });
  }
});
