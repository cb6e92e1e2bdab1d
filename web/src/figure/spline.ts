/**
 * What a figure's curve is besides its points (#9): the degree, the knot vector and the weights
 * of a general B-spline or NURBS, or interpolation (the points are data that the curve passes
 * through). Plain data and small pure functions; every rule (valid degrees, knots, weights) is
 * the core's, which the document meets when it builds the curve.
 *
 * {@link UNIFORM_CUBIC} (degree 3, default knots, no weights) is the notes' curve: the figure's
 * default, with the fast path and every uniform-cubic member of `BSplineCurve`.
 * @module
 */

import { isReady } from "../core/loader.js";
import { BSplineCurve, type CurveOptions } from "../curve/bspline-curve.js";
import { clampedKnots } from "../curve/knots.js";
import { minimumPoints, type WorldPoint } from "../model/model.js";

/** The curve options of a figure, immutable (a change makes a new object). */
export interface SplineSettings {
  /** The degree p (the demo offers 1 … 7); 3 with no knots and no weights is the notes' curve. */
  readonly degree: number;
  /** The knot vector t₀ … t_{n+p} (open curves), or null for the default uniform knots
   * (periodic when closed). */
  readonly knots: readonly number[] | null;
  /** One positive weight per point (a rational curve), or null: every weight 1. */
  readonly weights: readonly number[] | null;
  /** The points are data D₀ … and the curve is `BSplineCurve.interpolate(points)` (a uniform
   * cubic curve through them); degree, knots and weights are kept but not used. */
  readonly interpolate: boolean;
}

/** The notes' uniform cubic curve through its control points. */
export const UNIFORM_CUBIC: SplineSettings = Object.freeze({
  degree: 3,
  knots: null,
  weights: null,
  interpolate: false,
});

/** A frozen copy. */
export function freezeSpline(s: SplineSettings): SplineSettings {
  return Object.freeze({
    degree: s.degree,
    knots: s.knots ? Object.freeze([...s.knots]) : null,
    weights: s.weights ? Object.freeze([...s.weights]) : null,
    interpolate: s.interpolate,
  });
}

/** A mutable copy, for events and hosts. */
export function copySpline(s: SplineSettings): {
  degree: number;
  knots: number[] | null;
  weights: number[] | null;
  interpolate: boolean;
} {
  return {
    degree: s.degree,
    knots: s.knots ? [...s.knots] : null,
    weights: s.weights ? [...s.weights] : null,
    interpolate: s.interpolate,
  };
}

function sameList(a: readonly number[] | null, b: readonly number[] | null): boolean {
  if (a === b) return true;
  if (!a || !b || a.length !== b.length) return false;
  return a.every((v, i) => v === b[i]);
}

/** Equality of settings (exact numbers). */
export function sameSpline(a: SplineSettings, b: SplineSettings): boolean {
  return (
    a.degree === b.degree &&
    a.interpolate === b.interpolate &&
    sameList(a.knots, b.knots) &&
    sameList(a.weights, b.weights)
  );
}

/** Whether the settings make the notes' uniform cubic curve of the points. */
export function isUniformCubic(s: SplineSettings): boolean {
  return !s.interpolate && s.degree === 3 && s.knots === null && s.weights === null;
}

/** Whether `curve` is a general curve (the uniform-cubic-only members throw on it). */
export function isGeneralCurve(curve: BSplineCurve | undefined): boolean {
  return !!curve && (curve.degree !== 3 || curve.knots !== null || curve.weights !== null);
}

function numberList(value: unknown, name: string): readonly number[] | null {
  if (value === null || value === undefined) return null;
  if (!Array.isArray(value) && !ArrayBuffer.isView(value))
    throw new TypeError(`${name} must be an array of numbers or null`);
  const list = Array.from(value as ArrayLike<unknown>);
  list.forEach((v, i) => {
    if (typeof v !== "number") throw new TypeError(`${name}[${i}] must be a number`);
  });
  return list as number[];
}

/**
 * Reads settings given by a host: `null` is {@link UNIFORM_CUBIC}; missing fields keep `base`'s.
 * Only the shapes are checked here (TypeError); the values are the core's to judge.
 */
export function readSpline(value: unknown, base: SplineSettings = UNIFORM_CUBIC): SplineSettings {
  if (value === null) return UNIFORM_CUBIC;
  if (typeof value !== "object" || value === undefined)
    throw new TypeError("spline must be an object { degree, knots, weights, interpolate } or null");
  const v = value as Record<string, unknown>;
  const degree = v.degree === undefined ? base.degree : v.degree;
  if (typeof degree !== "number") throw new TypeError("spline.degree must be a number");
  const interpolate = v.interpolate === undefined ? base.interpolate : v.interpolate;
  if (typeof interpolate !== "boolean")
    throw new TypeError("spline.interpolate must be true or false");
  return freezeSpline({
    degree,
    knots: "knots" in v ? numberList(v.knots, "spline.knots") : base.knots,
    weights: "weights" in v ? numberList(v.weights, "spline.weights") : base.weights,
    interpolate,
  });
}

/** The constructor options of the curve the settings describe (closed curves: periodic knots). */
export function curveOptions(s: SplineSettings, closed: boolean): CurveOptions {
  if (isUniformCubic(s)) return { closed };
  return {
    closed,
    degree: s.degree,
    knots: closed || !s.knots ? undefined : s.knots,
    weights: s.weights ?? undefined,
  };
}

/** Fewest points for a curve: the notes' 4 / 3, degree + 1 for other open curves, 2 (open) /
 * 3 (closed) data points for interpolation. The core has the last word. */
export function minimumPointsFor(closed: boolean, s: SplineSettings): number {
  if (s.interpolate) return closed ? 3 : 2;
  if (isUniformCubic(s)) return minimumPoints(closed);
  return closed ? 3 : s.degree + 1;
}

/** The curve of `points` under the settings (throws the core's errors). */
export function buildCurve(
  points: readonly WorldPoint[],
  closed: boolean,
  s: SplineSettings,
): BSplineCurve {
  const xy = points.map((p) => [p.x, p.y] as [number, number]);
  if (s.interpolate) return BSplineCurve.interpolate(xy, { closed });
  return new BSplineCurve(xy, curveOptions(s, closed));
}

/** Whether the knots start and end with degree + 1 equal values (a clamped vector). */
export function isClampedVector(knots: readonly number[], degree: number): boolean {
  const n = knots.length;
  if (n < 2 * degree + 2) return false;
  for (let j = 1; j <= degree; j++) {
    if (knots[j] !== knots[0] || knots[n - 1 - j] !== knots[n - 1]) return false;
  }
  return true;
}

/** The weights after an edit: each kept point keeps its weight; a new point takes the weight
 * of the point before it (so a triplicated point's copies weigh the same), or 1. */
function adaptWeights(
  weights: readonly number[],
  before: number,
  after: number,
  remap: ((i: number) => number | undefined) | undefined,
): readonly number[] | null {
  if (!remap) return after === before ? weights : null;
  const next = new Array<number>(after).fill(Number.NaN);
  for (let i = 0; i < before; i++) {
    const j = remap(i);
    if (j !== undefined && j >= 0 && j < after) next[j] = weights[i];
  }
  for (let j = 0; j < after; j++) if (Number.isNaN(next[j])) next[j] = j > 0 ? next[j - 1] : 1;
  if (Number.isNaN(next[0])) next[0] = 1;
  return next.every((w) => w === 1) ? null : next;
}

/**
 * The settings after an edit changed the points from `before` to `after` of them (`remap`: old
 * index → new index, when the edit knows it) or opened / closed the curve: weights follow their
 * points; a knot vector of the wrong length becomes the clamped one of the new count if it was
 * clamped, else the default uniform one; a closed curve has no knot vector of its own.
 */
export function adaptSpline(
  s: SplineSettings,
  before: number,
  after: number,
  closed: boolean,
  remap?: (i: number) => number | undefined,
): SplineSettings {
  let { knots, weights } = s;
  if (weights) weights = adaptWeights(weights, before, after, remap);
  if (knots && closed) knots = null;
  else if (knots && knots.length !== after + s.degree + 1) {
    knots =
      isClampedVector(knots, s.degree) && after > s.degree && isReady()
        ? Array.from(clampedKnots(after, s.degree))
        : null;
  }
  if (knots === s.knots && weights === s.weights) return s;
  return freezeSpline({ ...s, knots, weights });
}
