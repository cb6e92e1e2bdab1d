/**
 * What {@link BSplineCurve} does for curves of any degree, knots and weights: reading those
 * options, and the operations that only general curves have (de Boor's triangle, knot
 * insertion, Bézier segments), and interpolation.
 * @module
 */
import { checkNumber, checkOptions, describeType, toNumberList } from "./arguments.js";
import { type Core, core } from "./core/raw.js";
import type { GeneralData } from "./core/residency.js";
import type { BezierSegments, CurveOptions, Vec2 } from "./curve-types.js";
import { type PointsInput, toFlatCoordinates } from "./points.js";

/** The curve options, read once: `general` is set unless the curve is the notes' uniform cubic
 * curve (degree 3, default knots, no weights), which has a faster path and more members. */
export function readCurveOptions(options: unknown): { closed: boolean; general?: GeneralData } {
  const {
    closed = false,
    degree,
    knots,
    weights,
  } = checkOptions<CurveOptions>(options, "{ closed: true } or { degree: 2, knots: [...] }");
  const isClosed = (closed as unknown) ?? false;
  if (typeof isClosed !== "boolean") {
    throw new TypeError(`options.closed must be a boolean, got ${describeType(isClosed)}`);
  }
  if (degree !== undefined) checkNumber(degree, "options.degree");
  const knotList = knots === undefined ? undefined : toNumberList(knots, "options.knots");
  const weightList = weights === undefined ? undefined : toNumberList(weights, "options.weights");
  if (knotList && isClosed) {
    throw new RangeError(
      "options.knots cannot be combined with closed: true (a closed curve uses periodic knots over its wrapped points; see periodicKnots)",
    );
  }
  if ((degree === undefined || degree === 3) && !knotList && !weightList) {
    return { closed: isClosed };
  }
  return {
    closed: isClosed,
    general: { degree: degree ?? 3, knots: knotList, weights: weightList },
  };
}

/** The de Boor triangle of the bound curve at u: level r holds degree + 1 − r points. */
export function deBoorTriangle(c: Core, u: number): Vec2[][] {
  const raw = c.requireGeneral("deBoorPoints");
  c.check(raw.bs_de_boor(u));
  const degree = c.result[1];
  const points = c.staging;
  const levels: Vec2[][] = [];
  let k = 0;
  for (let r = 0; r <= degree; r++) {
    const level: Vec2[] = [];
    for (let i = 0; i < degree + 1 - r; i++, k++) level.push([points[2 * k], points[2 * k + 1]]);
    levels.push(level);
  }
  return levels;
}

/** The bound curve with the knot u inserted, as constructor arguments. */
export function insertKnot(c: Core, u: number): { coords: Float64Array; options: CurveOptions } {
  const raw = c.requireGeneral("withKnotInserted");
  c.check(raw.bs_insert_knot(u));
  const [address, coords, knots, weights, degree] = c.result;
  const all = c.copyOut(address, coords + knots + weights);
  return {
    coords: all.subarray(0, coords),
    options: {
      degree,
      knots: all.subarray(coords, coords + knots),
      weights: weights > 0 ? all.subarray(coords + knots) : undefined,
    },
  };
}

/** The bound curve as Bézier segments. */
export function bezierSegments(c: Core): BezierSegments {
  const raw = c.requireGeneral("toBezierSegments");
  c.check(raw.bs_bezier_segments());
  const [address, count, degree, rational] = c.result;
  const pointNumbers = 2 * count * (degree + 1);
  const all = c.copyOut(address, pointNumbers + (rational ? count * (degree + 1) : 0));
  return {
    degree,
    count,
    points: all.slice(0, pointNumbers),
    weights: rational ? all.slice(pointNumbers) : null,
  };
}

/** `BSplineCurve.interpolate`'s work: its options read, and the control points of the uniform
 * cubic curve through `data` (interleaved), as constructor arguments. */
export function interpolation(
  data: PointsInput,
  options: unknown,
): { coords: Float64Array; options: { closed: boolean } } {
  const closed = checkOptions<{ closed?: unknown }>(options, "{ closed: true }").closed ?? false;
  if (typeof closed !== "boolean") {
    throw new TypeError(`options.closed must be a boolean, got ${describeType(closed)}`);
  }
  const c = core();
  const flat = toFlatCoordinates(data, "data");
  const raw = c.requireGeneral("interpolate");
  c.writeInput(flat);
  c.check(raw.bs_interpolate(flat.length, closed ? 1 : 0));
  return { coords: c.copyOut(c.result[0], c.result[1]), options: { closed } };
}
