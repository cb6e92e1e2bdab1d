/**
 * Everything the entry points export besides `init`, in one place so that the browser, Node and
 * standalone entries cannot drift apart.
 * @module
 */

export type {
  BezierSegments,
  CurveOptions,
  JoinDerivatives,
  JoinSide,
  SampleMethod,
  SampleOptions,
  Vec2,
  WeightsAtParameter,
} from "./curve.js";
export {
  BASIS_MATRIX,
  BSplineCurve,
  blendingDerivatives,
  blendingFunctions,
  sampleBezierOfPolygon,
} from "./curve.js";
export { clampedKnots, periodicKnots, uniformKnots } from "./knots.js";
export { MAX_POINT_COUNT } from "./limits.js";
export { isReady, type WasmInput } from "./loader.js";
export {
  MAX_ABS_COORDINATE,
  type PointObject,
  type PointsInput,
  type PointTuple,
} from "./points.js";
