/**
 * Everything the entry points export besides `init`, in one place so that the browser, Node and
 * standalone entries cannot drift apart.
 * @module
 */

export { isReady, type WasmInput } from "./core/loader.js";
// The curve module exports just the package's curve API: the class, its option and result types
// and the free functions (see curve/bspline-curve.ts).
export * from "./curve/bspline-curve.js";
export { clampedKnots, periodicKnots, uniformKnots } from "./curve/knots.js";
export { MAX_POINT_COUNT } from "./curve/limits.js";
export {
  MAX_ABS_COORDINATE,
  type PointObject,
  type PointsInput,
  type PointTuple,
} from "./curve/point-input.js";
