// Runs inside a fresh project where the packed bspline-lab tarball is installed: plain Node ESM,
// resolved through the package's "exports" map. Reads curves as JSON from argv[2], prints results
// as JSON for tests/package/package.test.ts to compare against independent references.
import { BASIS_MATRIX, BSplineCurve, blendingFunctions, init } from "bspline-lab";

const curves = JSON.parse(process.argv[2]);
await init();
await init(); // idempotent

const results = curves.map(({ points, closed }) => {
  const curve = new BSplineCurve(points, { closed });
  const us = Array.from({ length: 21 }, (_, j) => (curve.segmentCount * j) / 20);
  const result = {
    segmentCount: curve.segmentCount,
    pointAt: us.map((u) => curve.pointAt(u)),
    bezier: Array.from(curve.toBezier()),
    forwardDifferences: Array.from(curve.sample(10, { method: "forward-differences" })),
    direct: Array.from(curve.sample(10)),
  };
  curve.free();
  return result;
});

const errors = [];
for (const attempt of [
  () =>
    new BSplineCurve([
      [0, 0],
      [1, 1],
      [2, 2],
    ]),
  () => new BSplineCurve([0, 0, 1, 1, 2, 2, 3]),
  () =>
    new BSplineCurve([
      [0, 0],
      [1, 1],
      [2, Number.NaN],
      [3, 3],
    ]),
  () =>
    new BSplineCurve([
      [0, 0],
      [1, 1],
      [2, 2],
      [3, 3],
    ]).pointAt(9),
]) {
  try {
    attempt();
    errors.push(null);
  } catch (error) {
    errors.push({ name: error.constructor.name, message: error.message });
  }
}

console.log(
  JSON.stringify({ results, errors, blending: blendingFunctions(0.5), matrix: BASIS_MATRIX }),
);
