/**
 * The English strings of the demo and the element: the default and the reference table. Every
 * user-visible string (accessible names included) has a key here; `{name}` marks a parameter.
 * Add a key here and its translation to every other table (`de.ts`); a unit test checks that
 * the tables have the same keys and parameters.
 * @module
 */
export const en = {
  "language.name": "English",
  // ── #9 advanced mode: the figure's words for general curves ──────────────────
  "advanced.figure.dataHandle": "Data point D{index} at ({x}, {y})",
  "advanced.figure.describe":
    "Open B-spline of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeClosed":
    "Closed B-spline of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeRational":
    "Open rational B-spline (NURBS) of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeRationalClosed":
    "Closed rational B-spline (NURBS) of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeInterpolation":
    "Uniform cubic B-spline through {points} data points: {spans} segments",
  "advanced.figure.describeInterpolationClosed":
    "Closed uniform cubic B-spline through {points} data points: {spans} segments",
  "advanced.figure.dataSelected":
    "{point} selected: the curve passes through it; moving it moves every control point.",
  "advanced.figure.pointShapes": "{point} selected: it shapes {spans}.",
  "advanced.figure.pointSelected": "{point} selected.",
  "advanced.figure.spanSelected": "{span} selected: made by {points}, inside their convex hull.",
} as const;

/** The keys of the string tables. */
export type StringKey = keyof typeof en;
