/**
 * Everything the entry points export besides `init`, in one place so that the browser, Node and
 * standalone entries cannot drift apart.
 * @module
 */

export { isReady, type WasmInput } from "./core/loader.js";
export type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  JoinSide,
  SampleMethod,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./curve/bspline-curve.js";
export {
  BASIS_MATRIX,
  BSplineCurve,
  blendingDerivatives,
  blendingFunctions,
  sampleBezierOfPolygon,
} from "./curve/bspline-curve.js";
export { clampedKnots, periodicKnots, uniformKnots } from "./curve/knots.js";
export { MAX_POINT_COUNT } from "./curve/limits.js";
export {
  MAX_ABS_COORDINATE,
  type PointObject,
  type PointsInput,
  type PointTuple,
} from "./curve/point-input.js";
