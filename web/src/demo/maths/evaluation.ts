/**
 * Four ways to evaluate a uniform cubic B-spline segment at n + 1 parameters, written twice:
 * once over a counting {@link Arithmetic} (so the demo's operation counts are counted, not
 * typed in), and once as plain JavaScript loops for the in-page speed measurement. They start
 * from what the library gives: the coefficients a, b, c, d of each segment
 * (`BSplineCurve.allCoefficients()`), and for de Casteljau the Bézier points (`toBezier()`).
 *
 * - brute force, as the notes write it: x = a·t·t·t + b·t·t + c·t + d;
 * - Horner's rule: x = ((a·t + b)·t + c)·t + d (what the library's "direct" method does);
 * - forward differences: x += Δx, Δx += Δ²x, Δ²x += Δ³x (after a set-up per segment);
 * - de Casteljau on the segment's Bézier form: three rounds of p + t·(q − p).
 * @module
 */
import { type Cubic, differenceStart } from "./plotting.js";

/** The evaluation methods, in the order the demo lists them. */
export const EVALUATION_METHODS = [
  "brute-force",
  "horner",
  "forward-differences",
  "de-casteljau",
] as const;
export type EvaluationMethod = (typeof EVALUATION_METHODS)[number];

/** Arithmetic that can count what it does (subtractions count as additions). */
export interface Arithmetic {
  add(a: number, b: number): number;
  sub(a: number, b: number): number;
  mul(a: number, b: number): number;
}

/** An {@link Arithmetic} that counts its operations. */
export class CountingArithmetic implements Arithmetic {
  multiplications = 0;
  additions = 0;
  add(a: number, b: number): number {
    this.additions++;
    return a + b;
  }
  sub(a: number, b: number): number {
    this.additions++;
    return a - b;
  }
  mul(a: number, b: number): number {
    this.multiplications++;
    return a * b;
  }
}

/** A segment on both axes: the cubics and the Bézier points B₀…B₃ (x and y). */
export interface SegmentForms {
  x: Cubic;
  y: Cubic;
  /** [B₀x, B₀y, B₁x, B₁y, B₂x, B₂y, B₃x, B₃y] */
  bezier: readonly number[];
}

/** Writes the n points of one segment at t = j / n, j = 0 … n − 1, into `out` (interleaved x, y). */
type Evaluator = (m: Arithmetic, s: SegmentForms, n: number, out: number[]) => void;

const bruteForceCounted: Evaluator = (m, s, n, out) => {
  const term = ([a, b, c, d]: Cubic, t: number) =>
    m.add(m.add(m.add(m.mul(m.mul(m.mul(a, t), t), t), m.mul(m.mul(b, t), t)), m.mul(c, t)), d);
  for (let j = 0; j < n; j++) {
    const t = j / n; // the loop's own parameter, not counted (the same for every method)
    out.push(term(s.x, t), term(s.y, t));
  }
};

const hornerCounted: Evaluator = (m, s, n, out) => {
  const run = ([a, b, c, d]: Cubic, t: number) =>
    m.add(m.mul(m.add(m.mul(m.add(m.mul(a, t), b), t), c), t), d);
  for (let j = 0; j < n; j++) {
    const t = j / n;
    out.push(run(s.x, t), run(s.y, t));
  }
};

/** The set-up of forward differences, counted: δ², δ³ once, then per axis 5 ×, 3 +. */
function differenceSetUp(m: Arithmetic, [a, b, c, d]: Cubic, delta: number, powers: number[]) {
  const [d2, d3] = powers;
  const a3 = m.mul(a, d3);
  const b2 = m.mul(b, d2);
  const d1 = m.add(m.add(a3, b2), m.mul(c, delta));
  const third = m.mul(6, a3);
  const second = m.add(third, m.mul(2, b2));
  return { f: d, d1, d2: second, d3: third };
}

const forwardCounted: Evaluator = (m, s, n, out) => {
  const delta = 1 / n;
  const d2 = m.mul(delta, delta);
  const powers = [d2, m.mul(d2, delta)];
  const x = differenceSetUp(m, s.x, delta, powers);
  const y = differenceSetUp(m, s.y, delta, powers);
  for (let j = 0; j < n; j++) {
    out.push(x.f, y.f);
    for (const v of [x, y]) {
      v.f = m.add(v.f, v.d1);
      v.d1 = m.add(v.d1, v.d2);
      v.d2 = m.add(v.d2, v.d3);
    }
  }
};

const deCasteljauCounted: Evaluator = (m, s, n, out) => {
  const b = s.bezier;
  const lerp = (p: number, q: number, t: number) => m.add(p, m.mul(t, m.sub(q, p)));
  for (let j = 0; j < n; j++) {
    const t = j / n;
    for (let axis = 0; axis < 2; axis++) {
      const [p0, p1, p2, p3] = [0, 1, 2, 3].map((k) => b[2 * k + axis]);
      const q0 = lerp(p0, p1, t);
      const q1 = lerp(p1, p2, t);
      const q2 = lerp(p2, p3, t);
      const r0 = lerp(q0, q1, t);
      const r1 = lerp(q1, q2, t);
      out.push(lerp(r0, r1, t));
    }
  }
};

const COUNTED: Record<EvaluationMethod, Evaluator> = {
  "brute-force": bruteForceCounted,
  horner: hornerCounted,
  "forward-differences": forwardCounted,
  "de-casteljau": deCasteljauCounted,
};

/** Evaluates one segment at t = j / n, j = 0 … n − 1, with `method` over `arithmetic`. */
export function evaluateSegment(
  method: EvaluationMethod,
  segment: SegmentForms,
  n: number,
  arithmetic: Arithmetic,
): number[] {
  const out: number[] = [];
  COUNTED[method](arithmetic, segment, n, out);
  return out;
}

/** Operations of one method: per sample point (x and y) and once per segment. */
export interface OperationCount {
  method: EvaluationMethod;
  perPoint: { multiplications: number; additions: number };
  perSegment: { multiplications: number; additions: number };
}

/**
 * Counts the operations of `method` by running it (over a {@link CountingArithmetic}) on a
 * segment at two sample counts n: the cost is α·n + β, α per point and β once per segment (the
 * set-up of forward differences). The loop parameter t = j / n is not counted (every method
 * needs it).
 */
export function countOperations(method: EvaluationMethod): OperationCount {
  const segment: SegmentForms = {
    x: [1, 2, 3, 4],
    y: [5, 6, 7, 8],
    bezier: [0, 0, 1, 2, 3, 2, 4, 0],
  };
  const run = (n: number) => {
    const m = new CountingArithmetic();
    evaluateSegment(method, segment, n, m);
    return m;
  };
  const a = run(10);
  const b = run(20);
  const per = (key: "multiplications" | "additions") => (b[key] - a[key]) / 10;
  const perPoint = { multiplications: per("multiplications"), additions: per("additions") };
  return {
    method,
    perPoint,
    perSegment: {
      multiplications: a.multiplications - 10 * perPoint.multiplications,
      additions: a.additions - 10 * perPoint.additions,
    },
  };
}

// ─── plain JavaScript, for the speed measurement ──────────────────────────────

/**
 * Samples every segment at t = j / n, j = 0 … n − 1 (and the curve's end point once), like
 * `BSplineCurve.sample(n)`, into `out` (length 2 · (segments · n + 1)). `coefficients` is
 * `allCoefficients()` (8 per segment), `bezier` is `toBezier()` (3 · segments + 1 points).
 */
export function sampleInJavaScript(
  method: EvaluationMethod,
  coefficients: Float64Array,
  bezier: Float64Array,
  n: number,
  out: Float64Array,
): Float64Array {
  const segments = coefficients.length / 8;
  let o = 0;
  for (let k = 0; k < segments; k++) {
    const last = k === segments - 1;
    const count = last ? n + 1 : n;
    o = SAMPLERS[method](coefficients, bezier, k, n, count, out, o);
  }
  return out;
}

type Sampler = (
  c: Float64Array,
  bz: Float64Array,
  k: number,
  n: number,
  count: number,
  out: Float64Array,
  o: number,
) => number;

const SAMPLERS: Record<EvaluationMethod, Sampler> = {
  "brute-force": (c, _bz, k, n, count, out, o) => {
    const i = 8 * k;
    const [ax, bx, cx, dx, ay, by, cy, dy] = [
      c[i],
      c[i + 1],
      c[i + 2],
      c[i + 3],
      c[i + 4],
      c[i + 5],
      c[i + 6],
      c[i + 7],
    ];
    for (let j = 0; j < count; j++) {
      const t = j / n;
      out[o++] = ax * t * t * t + bx * t * t + cx * t + dx;
      out[o++] = ay * t * t * t + by * t * t + cy * t + dy;
    }
    return o;
  },
  horner: (c, _bz, k, n, count, out, o) => {
    const i = 8 * k;
    const [ax, bx, cx, dx, ay, by, cy, dy] = [
      c[i],
      c[i + 1],
      c[i + 2],
      c[i + 3],
      c[i + 4],
      c[i + 5],
      c[i + 6],
      c[i + 7],
    ];
    for (let j = 0; j < count; j++) {
      const t = j / n;
      out[o++] = ((ax * t + bx) * t + cx) * t + dx;
      out[o++] = ((ay * t + by) * t + cy) * t + dy;
    }
    return o;
  },
  "forward-differences": (c, _bz, k, n, count, out, o) => {
    const i = 8 * k;
    const delta = 1 / n;
    const x = differenceStart([c[i], c[i + 1], c[i + 2], c[i + 3]], delta);
    const y = differenceStart([c[i + 4], c[i + 5], c[i + 6], c[i + 7]], delta);
    let { f: fx, d1: d1x, d2: d2x } = x;
    let { f: fy, d1: d1y, d2: d2y } = y;
    const d3x = x.d3;
    const d3y = y.d3;
    for (let j = 0; j < count; j++) {
      out[o++] = fx;
      out[o++] = fy;
      fx += d1x;
      d1x += d2x;
      d2x += d3x;
      fy += d1y;
      d1y += d2y;
      d2y += d3y;
    }
    return o;
  },
  "de-casteljau": (_c, bz, k, n, count, out, o) => {
    const i = 6 * k;
    const [x0, y0, x1, y1, x2, y2, x3, y3] = [
      bz[i],
      bz[i + 1],
      bz[i + 2],
      bz[i + 3],
      bz[i + 4],
      bz[i + 5],
      bz[i + 6],
      bz[i + 7],
    ];
    for (let j = 0; j < count; j++) {
      const t = j / n;
      const ax = x0 + t * (x1 - x0);
      const bx = x1 + t * (x2 - x1);
      const cx = x2 + t * (x3 - x2);
      const dx = ax + t * (bx - ax);
      const ex = bx + t * (cx - bx);
      out[o++] = dx + t * (ex - dx);
      const ay = y0 + t * (y1 - y0);
      const by = y1 + t * (y2 - y1);
      const cy = y2 + t * (y3 - y2);
      const dy = ay + t * (by - ay);
      const ey = by + t * (cy - by);
      out[o++] = dy + t * (ey - dy);
    }
    return o;
  },
};
