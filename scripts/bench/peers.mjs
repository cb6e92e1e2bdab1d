// The peers the wasm core is measured against: a tuned plain-JavaScript sampler, the `b-spline`
// package (de Boor per point), d3-shape's curveBasis family (the Bézier form) and the two fill
// rooflines. Each takes the same flat `[x0, y0, x1, y1, …]` control points as the curve.
import bspline from "b-spline";
import { curveBasis, curveBasisOpen, line } from "d3-shape";

/** The number of output points of a sampling: `segmentCount × perSegment + 1` (open curve). */
export function sampleCount(pointCount, perSegment) {
  return (pointCount - 3) * perSegment + 1;
}

const tables = new Map();
/** `t = j / per` for `j = 0 … per − 1`, as the core tabulates them (same rounding). */
function parameterTable(per) {
  let table = tables.get(per);
  if (!table) {
    table = new Float64Array(per);
    for (let j = 0; j < per; j++) table[j] = j / per;
    tables.set(per, table);
  }
  return table;
}

/**
 * The tuned plain-JavaScript sampler, the peer the issue sets the goals against: per segment the
 * coefficients `[a b c d] = M_BS · [P_k … P_k+3]`, then Horner's rule at the tabulated
 * `t = j / per`, four points per iteration, written into one preallocated `Float64Array`. This was
 * the fastest of the variants tried (one point per iteration, unrolled by 2, the four points
 * sliding along in locals, t = j / per instead of a table, tables of t² and t³). Called only with
 * `Float64Array`s and integers, so every access stays monomorphic. Open curves; `out` holds at
 * least `2 × sampleCount(n, per)` entries.
 */
export function jsSampleInto(coords, per, out) {
  const n = coords.length >> 1;
  const ts = parameterTable(per);
  const per4 = per - (per % 4);
  let ax = 0;
  let bx = 0;
  let cx = 0;
  let dx = 0;
  let ay = 0;
  let by = 0;
  let cy = 0;
  let dy = 0;
  let o = 0;
  for (let k = 0; k < 2 * n - 6; k += 2) {
    const x0 = coords[k];
    const y0 = coords[k + 1];
    const x1 = coords[k + 2];
    const y1 = coords[k + 3];
    const x2 = coords[k + 4];
    const y2 = coords[k + 5];
    const x3 = coords[k + 6];
    const y3 = coords[k + 7];
    ax = (-x0 + 3 * x1 - 3 * x2 + x3) / 6;
    bx = (3 * x0 - 6 * x1 + 3 * x2) / 6;
    cx = (-3 * x0 + 3 * x2) / 6;
    dx = (x0 + 4 * x1 + x2) / 6;
    ay = (-y0 + 3 * y1 - 3 * y2 + y3) / 6;
    by = (3 * y0 - 6 * y1 + 3 * y2) / 6;
    cy = (-3 * y0 + 3 * y2) / 6;
    dy = (y0 + 4 * y1 + y2) / 6;
    let j = 0;
    for (; j < per4; j += 4) {
      const t = ts[j];
      const u = ts[j + 1];
      const v = ts[j + 2];
      const w = ts[j + 3];
      out[o] = ((ax * t + bx) * t + cx) * t + dx;
      out[o + 1] = ((ay * t + by) * t + cy) * t + dy;
      out[o + 2] = ((ax * u + bx) * u + cx) * u + dx;
      out[o + 3] = ((ay * u + by) * u + cy) * u + dy;
      out[o + 4] = ((ax * v + bx) * v + cx) * v + dx;
      out[o + 5] = ((ay * v + by) * v + cy) * v + dy;
      out[o + 6] = ((ax * w + bx) * w + cx) * w + dx;
      out[o + 7] = ((ay * w + by) * w + cy) * w + dy;
      o += 8;
    }
    for (; j < per; j++) {
      const t = ts[j];
      out[o] = ((ax * t + bx) * t + cx) * t + dx;
      out[o + 1] = ((ay * t + by) * t + cy) * t + dy;
      o += 2;
    }
  }
  // The end point, Q_last(1) = a + b + c + d.
  out[o] = ax + bx + cx + dx;
  out[o + 1] = ay + by + cy + dy;
  return out;
}

/** The same sampler, allocating its output (what `sample()` is measured against). */
export function jsSample(coords, per) {
  return jsSampleInto(coords, per, new Float64Array(2 * sampleCount(coords.length >> 1, per)));
}

/**
 * The `b-spline` package set up as our curve: degree 3, the uniform knot vector 0, 1, …, n + 3
 * (its domain [3, n] is our u ∈ [0, n − 3] shifted by 3) and unit weights, passed in so that it
 * does not build them per call. It maps t ∈ [0, 1] onto the domain; the output point j of a
 * sampling with `per` points per segment is at t = j / (segmentCount × per).
 */
export function bsplinePeer(coords) {
  const n = coords.length >> 1;
  const pairs = [];
  for (let i = 0; i < n; i++) pairs.push([coords[2 * i], coords[2 * i + 1]]);
  const knots = Array.from({ length: n + 4 }, (_, i) => i);
  const weights = new Array(n).fill(1);
  const result = [0, 0];
  return {
    /** Writes sample point j (of `total − 1` intervals) into out[2 × slot …]. */
    pointInto(j, total, out, slot) {
      bspline(j / (total - 1), 3, pairs, knots, weights, result);
      out[2 * slot] = result[0];
      out[2 * slot + 1] = result[1];
    },
  };
}

/**
 * A d3 path context that records the points it is given into a new `Float64Array` per path, so
 * that d3 produces the same kind of result as `toBezier()` (a flat array of Bézier points).
 */
class ArrayContext {
  out = new Float64Array(0);
  o = 0;
  begin(points) {
    this.out = new Float64Array(points * 2);
    this.o = 0;
  }
  moveTo(x, y) {
    this.out[this.o++] = x;
    this.out[this.o++] = y;
  }
  lineTo(x, y) {
    this.out[this.o++] = x;
    this.out[this.o++] = y;
  }
  bezierCurveTo(x1, y1, x2, y2, x, y) {
    const out = this.out;
    let o = this.o;
    out[o++] = x1;
    out[o++] = y1;
    out[o++] = x2;
    out[o++] = y2;
    out[o++] = x;
    out[o++] = y;
    this.o = o;
  }
  closePath() {}
}

/**
 * d3-shape's curveBasisOpen (what `toBezier()` computes: B₀ of the first segment, then three
 * Bézier points per segment) and curveBasis (the same over the polygon with its end points
 * tripled, so that the curve reaches P₀ and P_m: one line, the Bézier segments, one line), both
 * drawn into an {@link ArrayContext}. `pairs` is an array of `[x, y]` (what d3 takes).
 */
export function d3Peers(pairs) {
  const n = pairs.length;
  const open = new ArrayContext();
  const drawOpen = line().curve(curveBasisOpen).context(open);
  const clamped = new ArrayContext();
  const drawClamped = line().curve(curveBasis).context(clamped);
  return {
    /** 3 (n − 3) + 1 points, like toBezier(). */
    openPoints: 3 * (n - 3) + 1,
    basisOpen() {
      open.begin(3 * (n - 3) + 1);
      drawOpen(pairs);
      return open.out;
    },
    /** moveTo P₀, lineTo, n − 1 Béziers, lineTo P_m: 3n points. */
    clampedPoints: 3 * n,
    basis() {
      clamped.begin(3 * n);
      drawClamped(pairs);
      return clamped.out;
    },
  };
}
