// One workload: a curve of random control points, every case of the table timed on it in rounds,
// and the check that all of them compute the same points.
import { bsplinePeer, d3Peers, jsSample, jsSampleInto, sampleCount } from "./peers.mjs";
import { runRounds, seededRandom } from "./timing.mjs";

/** Agreement tolerance, relative to the largest |coordinate| of the control points. */
export const RELATIVE_TOLERANCE = 1e-9;
/** The library's limit on control points (`MAX_POINT_COUNT`). */
const MAX_POINT_COUNT = 1_000_000;
/** How many points the curveBasis check uses when the tripled polygon would exceed the limit. */
export const CLAMPED_CHECK_POINTS = 10_000;

/**
 * The cases, in table order. `kind` says what a case's output points are: curve samples, Bézier
 * points, or (rooflines) entries / 2 of an array of the sampling's size. `allocates`: the case
 * makes a new output array per call. The two groups are timed in separate sets of rounds: freeing
 * and mapping arrays of megabytes (munmap, TLB shootdowns, page zeroing) slows whatever runs
 * next, and an animation loop that reuses its array pays none of that.
 */
export const CASES = [
  { id: "sampleInto", label: "`sampleInto` direct (Horner), reused array", kind: "samples" },
  { id: "sampleIntoFd", label: "`sampleInto` forward differences, reused array", kind: "samples" },
  { id: "js", label: "tuned plain JS, reused array", kind: "samples" },
  { id: "fill", label: "roofline: `fill()` on a reused array", kind: "roofline" },
  { id: "compute", label: "diagnostic: core compute only (no copy out)", kind: "samples" },
  { id: "copy", label: "diagnostic: copy out of staging only", kind: "samples" },
  { id: "sample", label: "`sample()` direct, new array", kind: "samples", allocates: true },
  { id: "jsAlloc", label: "tuned plain JS, new array", kind: "samples", allocates: true },
  { id: "allocFill", label: "roofline: allocate and `fill()`", kind: "roofline", allocates: true },
  {
    id: "bspline",
    label: "`b-spline` 2.0.2 (de Boor per point)",
    kind: "samples",
    allocates: true,
  },
  { id: "toBezier", label: "`toBezier()`, new array", kind: "bezier", allocates: true },
  {
    id: "d3Open",
    label: "d3-shape `curveBasisOpen` (same points as `toBezier()`)",
    kind: "bezier",
    allocates: true,
  },
  {
    id: "d3Basis",
    label: "d3-shape `curveBasis` (ends clamped)",
    kind: "bezier",
    allocates: true,
  },
];

/** Random control points in [0, 1000)², interleaved, from a fixed seed. */
export function randomCoords(count, seed) {
  const random = seededRandom(seed);
  const coords = new Float64Array(2 * count);
  for (let i = 0; i < coords.length; i++) coords[i] = random() * 1000;
  return coords;
}

function maxRelativeDifference(a, b, scale, indexOfB = (i) => i) {
  let worst = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i] - b[indexOfB(i)]) / scale;
    if (!(d <= worst)) worst = d; // NaN counts as a disagreement
  }
  return worst;
}

/**
 * Runs one workload. `size`: `{ points, per, rounds, warmup, bsplineSubset, minMs }`.
 * `lib`: `{ BSplineCurve, core }`.
 * @returns `{ size, samples, bezierPoints, bsplinePoints, times, outPoints, agreement }`.
 */
export function runWorkload(size, lib) {
  const { BSplineCurve, core } = lib;
  const { points, per } = size;
  const coords = randomCoords(points, points);
  const curve = new BSplineCurve(coords);
  const samples = sampleCount(points, per);
  const length = 2 * samples;
  // One reused array per case: each finds its array as it left it a round earlier (a shared one
  // would still be in cache for whichever case runs right after another that wrote it).
  const [directOut, fdOut, jsReused, fillReused, copyOut] = Array.from(
    { length: 5 },
    () => new Float64Array(length),
  );
  const pairs = [];
  for (let i = 0; i < points; i++) pairs.push([coords[2 * i], coords[2 * i + 1]]);
  const d3 = d3Peers(pairs);
  const bspline = bsplinePeer(coords);
  const subset = Math.min(samples, size.bsplineSubset ?? samples);
  const subsetIndex = (i) =>
    subset === samples ? i : Math.round((i * (samples - 1)) / (subset - 1));
  const bsplineOut = new Float64Array(2 * subset);

  // The windows the core streams (for the copy-only diagnostic: the same copies, no compute).
  const c = core();
  curve.pointAt(0); // bind this curve: the raw calls below work on the current one
  const windows = [];
  c.check(c.raw.bs_sample_begin(per, 0));
  for (let first = 0; ; ) {
    const count = c.raw.bs_sample_next();
    if (count === 0) break;
    windows.push(first, count);
    first += count;
  }

  let value = 0;
  const run = {
    sampleInto: () => curve.sampleInto(directOut, per),
    sampleIntoFd: () => curve.sampleInto(fdOut, per, { method: "forward-differences" }),
    sample: () => curve.sample(per),
    js: () => jsSampleInto(coords, per, jsReused),
    jsAlloc: () => jsSample(coords, per),
    bspline: () => {
      for (let i = 0; i < subset; i++) bspline.pointInto(subsetIndex(i), samples, bsplineOut, i);
      return bsplineOut;
    },
    toBezier: () => curve.toBezier(),
    d3Open: () => d3.basisOpen(),
    d3Basis: () => d3.basis(),
    fill: () => fillReused.fill(++value),
    allocFill: () => new Float64Array(length).fill(++value),
    compute: () => {
      c.check(c.raw.bs_sample_begin(per, 0));
      let total = 0;
      for (;;) {
        const count = c.raw.bs_sample_next();
        if (count === 0) return total;
        total += count;
      }
    },
    copy: () => {
      const staging = c.staging;
      for (let w = 0; w < windows.length; w += 2) {
        copyOut.set(staging.subarray(0, 2 * windows[w + 1]), 2 * windows[w]);
      }
      return copyOut;
    },
  };
  const outPoints = {
    bspline: subset,
    toBezier: 3 * (points - 3) + 1,
    d3Open: d3.openPoints,
    d3Basis: d3.clampedPoints,
  };
  for (const { id } of CASES) outPoints[id] ??= samples;

  const group = (allocates) =>
    runRounds(
      CASES.filter((c) => !c.allocates === !allocates).map(({ id }) => ({ id, run: run[id] })),
      size,
    );
  const times = new Map([...group(false), ...group(true)]);
  const agreement = checkAgreement({ curve, coords, per, run, subsetIndex, d3 });
  curve.free();
  return { size, samples, subset, bezierPoints: outPoints.toBezier, times, outPoints, agreement };
}

/**
 * All methods against `sample()`: sampleInto (both methods), the tuned JS sampler and b-spline
 * (on the points it computed) within {@link RELATIVE_TOLERANCE}; `toBezier()` against d3's
 * curveBasisOpen, and against curveBasis through a curve with its end points tripled.
 */
function checkAgreement({ curve, coords, per, run, subsetIndex, d3 }) {
  let scale = 1;
  for (const v of coords) scale = Math.max(scale, Math.abs(v));
  const reference = curve.sample(per);
  const pointIndex = (i) => 2 * subsetIndex(i >> 1) + (i & 1);
  const bezier = curve.toBezier();
  const checks = {
    sampleInto: maxRelativeDifference(
      run.sampleInto().slice(0, reference.length),
      reference,
      scale,
    ),
    sampleIntoFd: maxRelativeDifference(
      run.sampleIntoFd().slice(0, reference.length),
      reference,
      scale,
    ),
    js: maxRelativeDifference(run.js(), reference, scale),
    bspline: maxRelativeDifference(run.bspline(), reference, scale, pointIndex),
    d3Open: maxRelativeDifference(d3.basisOpen(), bezier, scale),
    d3Basis: d3BasisDifference(coords, d3, curve.constructor, scale),
  };
  const worst = Math.max(...Object.values(checks));
  return { checks, worst, ok: worst <= RELATIVE_TOLERANCE };
}

/**
 * d3's curveBasis draws the curve of the polygon with P₀ and P_m tripled: moveTo P₀, a line to
 * (5P₀ + P₁)/6, one Bézier per inner segment, a line to P_m. `toBezier()` of that tripled
 * polygon gives the same points, with the two lines as degenerate Béziers (3 points each).
 */
function d3BasisDifference(allCoords, d3, BSplineCurve, scale) {
  // The tripled polygon has 4 more points: past the curve's limit, check on the first 10,000.
  const tooMany = (allCoords.length >> 1) + 4 > MAX_POINT_COUNT;
  const coords = tooMany ? allCoords.subarray(0, 2 * CLAMPED_CHECK_POINTS) : allCoords;
  const n = coords.length >> 1;
  let d3Points = d3.basis();
  if (tooMany) {
    const pairs = [];
    for (let i = 0; i < n; i++) pairs.push([coords[2 * i], coords[2 * i + 1]]);
    d3Points = d3Peers(pairs).basis();
  }
  const tripled = new Float64Array(2 * (n + 4));
  tripled.set([coords[0], coords[1], coords[0], coords[1]], 0);
  tripled.set(coords, 4);
  tripled.set(
    [coords[2 * n - 2], coords[2 * n - 1], coords[2 * n - 2], coords[2 * n - 1]],
    2 * n + 4,
  );
  const clamped = new BSplineCurve(tripled);
  const bezier = clamped.toBezier();
  clamped.free();
  const points = d3Points.length >> 1; // 3n
  // d3 point p ↔ Bézier point: 0 → 0, 1 → 3, 2 … 3n − 2 → p + 2, 3n − 1 → 3n + 3 (the last).
  const map = (p) =>
    p === 0 ? 0 : p === 1 ? 3 : p === points - 1 ? (bezier.length >> 1) - 1 : p + 2;
  if (bezier.length >> 1 !== points + 4) return Number.POSITIVE_INFINITY;
  return maxRelativeDifference(d3Points, bezier, scale, (i) => 2 * map(i >> 1) + (i & 1));
}
