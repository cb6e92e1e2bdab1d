/**
 * {@link BSplineCurve}'s single results: one call into the core each, after the argument checks,
 * its result record read into the shape the member returns.
 * @module
 */
import { checkNumber } from "./arguments.js";
import type { CurveRecord } from "./core/residency.js";
import { coreOf, uniformCore } from "./curve-record.js";
import type { JoinDerivatives, JoinSide, Vec2, WeightsAtParameter } from "./curve-types.js";

function vec2At(r: Float64Array, at: number): Vec2 {
  return [r[at], r[at + 1]];
}

/** `BSplineCurve.pointAt`. */
export function pointAt(record: CurveRecord | undefined, u: number): Vec2 {
  checkNumber(u, "u");
  const c = coreOf(record);
  c.check(c.raw.bs_point_at(u));
  return vec2At(c.result, 0);
}

/** `BSplineCurve.derivativeAt`. */
export function derivativeAt(record: CurveRecord | undefined, u: number, order: number): Vec2 {
  checkNumber(u, "u");
  checkNumber(order, "order");
  const c = coreOf(record);
  c.check(c.raw.bs_derivative_at(u, order));
  return vec2At(c.result, 0);
}

/** `BSplineCurve.joinDerivatives`. */
export function joinDerivatives(record: CurveRecord | undefined, j: number): JoinDerivatives {
  checkNumber(j, "j");
  const c = uniformCore(record, "joinDerivatives");
  c.check(c.raw.bs_join(j));
  // The record's fields: [left segment, right segment, left Q Q′ Q″ Q‴, right Q Q′ Q″ Q‴].
  const r = c.result;
  const side = (segment: number, at: number): JoinSide => ({
    segment,
    point: vec2At(r, at),
    d1: vec2At(r, at + 2),
    d2: vec2At(r, at + 4),
    d3: vec2At(r, at + 6),
  });
  const left = side(r[0], 2);
  const right = side(r[1], 10);
  return {
    join: j,
    left,
    right,
    thirdDerivativeJump: [right.d3[0] - left.d3[0], right.d3[1] - left.d3[1]],
  };
}

/** `BSplineCurve.curvatureAt`. */
export function curvatureAt(record: CurveRecord | undefined, u: number): number {
  checkNumber(u, "u");
  const c = coreOf(record);
  c.check(c.raw.bs_curvature_at(u));
  return c.result[0];
}

/** `BSplineCurve.segmentCoefficients`. */
export function segmentCoefficients(record: CurveRecord | undefined, k: number): Float64Array {
  checkNumber(k, "k");
  const c = uniformCore(record, "segmentCoefficients");
  c.check(c.raw.bs_segment_coefficients(k));
  return c.result.slice(0, 8);
}

/** `BSplineCurve.segmentPointIndices`. */
export function segmentPointIndices(
  record: CurveRecord | undefined,
  k: number,
): [number, number, number, number] {
  checkNumber(k, "k");
  const c = uniformCore(record, "segmentPointIndices");
  c.check(c.raw.bs_segment_indices(k));
  const r = c.result;
  return [r[0], r[1], r[2], r[3]];
}

/** `BSplineCurve.segmentsAffectedBy`. */
export function segmentsAffectedBy(record: CurveRecord | undefined, i: number): number[] {
  checkNumber(i, "i");
  const c = uniformCore(record, "segmentsAffectedBy");
  c.check(c.raw.bs_segments_affected_by(i));
  const r = c.result;
  return Array.from(r.subarray(1, 1 + r[0]));
}

/** `BSplineCurve.segmentHull`. */
export function segmentHull(record: CurveRecord | undefined, k: number): Float64Array {
  checkNumber(k, "k");
  const c = uniformCore(record, "segmentHull");
  c.check(c.raw.bs_segment_hull(k));
  const r = c.result;
  return r.slice(1, 1 + 2 * r[0]);
}

/** `BSplineCurve.weightsAt`. */
export function weightsAt(record: CurveRecord | undefined, u: number): WeightsAtParameter {
  checkNumber(u, "u");
  const c = uniformCore(record, "weightsAt");
  c.check(c.raw.bs_weights_at(u));
  const w = c.result;
  return {
    segment: w[0],
    t: w[1],
    indices: [w[2], w[3], w[4], w[5]],
    weights: [w[6], w[7], w[8], w[9]],
  };
}
